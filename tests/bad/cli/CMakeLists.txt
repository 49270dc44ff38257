# SPDX-License-Identifier: GPL-3.0-or-later
# The command line's bad-input catalogue: cases.tsv run against the built binary.
add_test(NAME bad_cli_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.sh $<TARGET_FILE:flatride>
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(bad_cli_cases PROPERTIES LABELS "bad;cli" TIMEOUT 900)
