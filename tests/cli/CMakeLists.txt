# SPDX-License-Identifier: GPL-3.0-or-later
add_test(NAME cli_readme_matches_ci COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/readme_matches_ci.sh ${CMAKE_SOURCE_DIR})
add_test(NAME cli_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh $<TARGET_FILE:flatride>)
add_test(NAME cli_lazy_gl COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lazy_gl.sh $<TARGET_FILE:flatride>)
flatride_test(test_cli_tune SOURCES test_tune.c ${CMAKE_SOURCE_DIR}/src/cli/tune.c)
add_test(NAME cli_output_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_safety.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_output_safety PROPERTIES LABELS "cli;faults" TIMEOUT 600)
add_test(NAME cli_batch_names_stdout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_names_stdout.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_batch_names_stdout PROPERTIES LABELS "cli" TIMEOUT 300)
