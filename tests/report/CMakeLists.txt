# SPDX-License-Identifier: GPL-3.0-or-later
# The template engine is its own library (src/mustache, on core only): its tests link it alone.
flatride_test(test_report_mustache_spec SOURCES test_mustache_spec.c
              LIBS fr_mustache PkgConfig::FR_CJSON)
flatride_test(test_report_mustache SOURCES test_mustache.c LIBS fr_mustache)

# The fuzz target's corpus replayed as an ordinary test (no libFuzzer needed).
add_executable(test_report_mustache_corpus fuzz_replay.c fuzz_mustache.c)
target_include_directories(test_report_mustache_corpus PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(test_report_mustache_corpus PRIVATE fr_mustache)
add_test(NAME test_report_mustache_corpus COMMAND test_report_mustache_corpus)

# libFuzzer target, built only on request (clang): not a ctest test.
if(FLATRIDE_FUZZ)
  add_executable(fuzz_mustache fuzz_mustache.c)
  target_include_directories(fuzz_mustache PRIVATE ${CMAKE_SOURCE_DIR}/src/mustache)
  target_compile_options(fuzz_mustache PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_mustache PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_mustache PRIVATE fr_mustache)
endif()

flatride_test(test_report_build SOURCES test_report.c
              LIBS fr_report PkgConfig::FR_CJSON)
flatride_test(test_report_titles SOURCES test_report_titles.c LIBS fr_report)

# One of every kind of HTML document flatride writes (reports in both profiles and unit
# systems, self-contained, slides, comparison, check pages), written once for the tests
# below: a ctest fixture, so that -R of any of them writes the documents first.
find_program(FR_PYTHON3 NAMES python3 PATHS /usr/bin)
if(FR_PYTHON3)
  include(${CMAKE_SOURCE_DIR}/cmake/FlatrideCheckers.cmake)
  set(FR_DOCUMENTS_DIR ${CMAKE_CURRENT_BINARY_DIR}/documents)
  add_test(NAME report_documents
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_documents.py
                   $<TARGET_FILE:flatride> ${FR_DOCUMENTS_DIR} ${CMAKE_SOURCE_DIR}/templates)
  set_tests_properties(report_documents PROPERTIES FIXTURES_SETUP report_documents TIMEOUT 300
                       ENVIRONMENT "FLATRIDE_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

  # The real-browser test: chromium opens the documents from file:// (skips when absent).
  add_test(NAME test_report_browser
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py ${FR_DOCUMENTS_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/browser
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                       LABELS browser FIXTURES_REQUIRED report_documents)

  # The same documents through checkers nobody here wrote (checkers/package-lock.json pins
  # them; cmake/FlatrideCheckers.cmake installs them into the build tree): axe-core in
  # chromium, and the W3C Nu HTML Checker. They skip where a checker is absent, except in CI.
  add_test(NAME test_report_a11y
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/a11y_test.py ${FR_DOCUMENTS_DIR}
                   ${FR_CHECKERS_DIR}/node_modules/axe-core/axe.min.js
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_a11y PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                       LABELS browser FIXTURES_REQUIRED report_documents)
  add_test(NAME test_report_html_valid
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/html_check_test.py ${FR_DOCUMENTS_DIR}
                   ${FR_CHECKERS_DIR}/node_modules/vnu-jar/build/dist/vnu.jar ${FR_JAVA}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_html_valid PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                       FIXTURES_REQUIRED report_documents)
endif()

# Every number on the report pages read back and checked, in the unit its header or label
# states, against `flatride data` (every built-in vehicle, two test cars, and the comparison
# report in either unit system).
if(FR_PYTHON3)
  add_test(NAME test_report_units
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/unit_crosscheck.py $<TARGET_FILE:flatride>
                   ${CMAKE_CURRENT_BINARY_DIR}/units course slide28 jaguar mustang lightcar sedan
                   clio lmv ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/imperial_saloon.ini
                   jaguar+${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini+${CMAKE_CURRENT_SOURCE_DIR}/cars/imperial_saloon.ini
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_units PROPERTIES TIMEOUT 600)
endif()
flatride_test(test_report_plan SOURCES test_report_plan.c
              LIBS fr_report fr_pipeline fr_figures fr_render fr_chart fr_model fr_core)
flatride_test(test_report_params SOURCES test_report_params.c LIBS fr_report)
target_include_directories(test_report_params PRIVATE ${CMAKE_SOURCE_DIR}/src/report)
flatride_test(test_report_table SOURCES test_report_table.c LIBS fr_report)
target_include_directories(test_report_table PRIVATE ${CMAKE_SOURCE_DIR}/src/report)

# The comparison report as a reader sees it: its visible text (no raw keys, no value beside
# itself, rows named apart, only verdicts as verdicts, % only of magnitudes, the study
# conditions said, one "Output created" line), and in chromium (no sideways scrolling at 1280
# and 800 px, figures within the column, printed on A4 with no figure past the page).
if(FR_PYTHON3)
  add_test(NAME test_report_compare_text
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_text_test.py $<TARGET_FILE:flatride>
                   ${CMAKE_CURRENT_BINARY_DIR}/compare-text
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini ${CMAKE_CURRENT_SOURCE_DIR}/cars/imperial_saloon.ini
                   jaguar sedan
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_compare_text PROPERTIES TIMEOUT 300)
  add_test(NAME test_report_compare_browser
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_browser_test.py $<TARGET_FILE:flatride>
                   ${CMAKE_CURRENT_BINARY_DIR}/compare-browser
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini ${CMAKE_CURRENT_SOURCE_DIR}/cars/imperial_saloon.ini
                   jaguar clio
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_compare_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                       LABELS browser)
endif()

# The visible text of one-car reports in both profiles: no raw key, no value said twice, no
# internal id or other car's number in a review, no empty table column or row.
if(FR_PYTHON3)
  add_test(NAME test_report_visible_text
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/visible_text.py $<TARGET_FILE:flatride>
                   ${CMAKE_CURRENT_BINARY_DIR}/visible ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/imperial_saloon.ini
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_van.ini course)
  set_tests_properties(test_report_visible_text PROPERTIES TIMEOUT 300)
endif()

# Print is an output of its own: a one-car report printed to PDF in chromium keeps every
# table's caption with its first row and its last row with the one before, and prints no
# data links (skips when chromium or pdftotext is absent).
if(FR_PYTHON3)
  add_test(NAME test_report_print
           COMMAND ${FR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/print_test.py $<TARGET_FILE:flatride>
                   ${CMAKE_CURRENT_BINARY_DIR}/print ${CMAKE_CURRENT_SOURCE_DIR}/cars/si_hatch.ini
                   ${CMAKE_CURRENT_SOURCE_DIR}/cars/imperial_saloon.ini
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_report_print PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       LABELS browser)
endif()
flatride_test(test_report_verdicts SOURCES test_report_verdicts.c LIBS fr_report)
target_include_directories(test_report_verdicts PRIVATE ${CMAKE_SOURCE_DIR}/src/report)
