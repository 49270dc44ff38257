# SPDX-License-Identifier: GPL-3.0-or-later
# The comparison core and the manifest need only core (and cJSON); compiling their sources
# into the tests keeps those tests independent of the renderer and the catalogue, which
# fr_check links for the run.
# The comparisons link fr_compare only (no renderer, no figures).
flatride_test(test_check_compare SOURCES test_compare.c LIBS fr_compare)
flatride_test(test_check_manifest SOURCES test_manifest.c LIBS fr_compare PkgConfig::FR_CJSON)
flatride_test(test_check_html SOURCES test_html.c LIBS fr_compare)
flatride_test(test_check_summary SOURCES test_summary.c LIBS fr_compare)
flatride_test(test_check_datahash SOURCES test_datahash.c LIBS fr_compare)

# The display-list hash (and, with a renderer, the same change seen in the pixels).
flatride_test(test_check_dlhash SOURCES test_dlhash.c LIBS fr_check)

# The whole run on the real catalogue (needs the renderer; skips without one).
flatride_test(test_check_run SOURCES test_run.c LIBS fr_check)
set_tests_properties(test_check_run PROPERTIES TIMEOUT 600)

# Load: 2000 figures in one process with flat memory (needs the renderer; skips without one).
flatride_test(test_check_load SOURCES test_load.c LIBS fr_pipeline LABELS load)
set_tests_properties(test_check_load PROPERTIES TIMEOUT 1500)

# Faults: full disk, read-only directory and killed runs keep the previous output.
add_test(NAME check_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh $<TARGET_FILE:flatride>)
set_tests_properties(check_faults PROPERTIES LABELS "faults" TIMEOUT 600)

# Machine-independent pixels: byte-identical figures under a simulated CPU without FMA,
# 128-bit vectors and FREETYPE_PROPERTIES (one vehicle with every figure kind).
add_test(NAME check_cpu_independent
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cpu_independent.sh $<TARGET_FILE:flatride>)
set_tests_properties(check_cpu_independent PROPERTIES TIMEOUT 300)

# The command line: vehicle files, missing baselines, --strict, concurrent updates.
add_test(NAME check_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.sh $<TARGET_FILE:flatride>)
set_tests_properties(check_cli PROPERTIES TIMEOUT 300)

# A user's check list end to end (vehicle file, input changes, diff page, bad lists).
add_test(NAME check_list COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_list.sh $<TARGET_FILE:flatride>)
set_tests_properties(check_list PROPERTIES TIMEOUT 300)
add_test(NAME check_list_lines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_list_lines.sh $<TARGET_FILE:flatride> ${CMAKE_SOURCE_DIR})
set_tests_properties(check_list_lines PROPERTIES TIMEOUT 300)
# generated from the figure command's option table (figure --help)
add_test(NAME check_list_options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_list_options.sh $<TARGET_FILE:flatride>)
set_tests_properties(check_list_options PROPERTIES TIMEOUT 300)
