# SPDX-License-Identifier: GPL-3.0-or-later
# The template engine depends only on core; its tests build its sources directly so that they
# do not wait on the areas the report assembler links.
set(FR_MUSTACHE_SOURCES
  ${CMAKE_SOURCE_DIR}/src/report/mval.c
  ${CMAKE_SOURCE_DIR}/src/report/mustache.c
  ${CMAKE_SOURCE_DIR}/src/report/mustache_parse.c
  ${CMAKE_SOURCE_DIR}/src/report/mustache_loader.c)

flatride_test(test_report_mustache_spec SOURCES test_mustache_spec.c ${FR_MUSTACHE_SOURCES}
              LIBS fr_core PkgConfig::FR_CJSON)
flatride_test(test_report_mustache SOURCES test_mustache.c ${FR_MUSTACHE_SOURCES} LIBS fr_core)

# libFuzzer target, built only on request (clang): not a ctest test.
if(FLATRIDE_FUZZ)
  add_executable(fuzz_mustache fuzz_mustache.c ${FR_MUSTACHE_SOURCES})
  target_include_directories(fuzz_mustache PRIVATE ${CMAKE_SOURCE_DIR}/src/report)
  target_compile_options(fuzz_mustache PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_mustache PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_mustache PRIVATE fr_core)
endif()
