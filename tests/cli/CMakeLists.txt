# SPDX-License-Identifier: GPL-3.0-or-later
add_test(NAME cli_readme_matches_ci COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/readme_matches_ci.sh ${CMAKE_SOURCE_DIR})
add_test(NAME cli_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh $<TARGET_FILE:flatride>)
add_test(NAME cli_shard_parallel COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shard_parallel.sh $<TARGET_FILE:flatride>)
add_test(NAME cli_study COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/study_cli.sh $<TARGET_FILE:flatride>)
