# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(flatride VERSION 0.1.0 DESCRIPTION "Headless ride-dynamics figures and reports" LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLATRIDE_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(FLATRIDE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FLATRIDE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FLATRIDE_FAST_EXIT "The binary ends with _exit once its outputs are complete (off with sanitizers)" ON)

include(GNUInstallDirs)
# BUILD_TESTING (from CTest, ON by default): OFF builds only the tool, without the test
# libraries (cmocka) that the tests need.
include(CTest)
include(cmake/FlatrideDeps.cmake)
include(cmake/FlatrideFonts.cmake)

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
# No fused multiply-adds in the project's code: gcc contracts a*b+c into an FMA wherever the
# target has one (and clang and aarch64 do by default), so the same source would compute
# other layouts and data on another CPU or compiler. Only a scratch build that tests the
# data hash's robustness sets this to "fast".
set(FLATRIDE_FP_CONTRACT "off" CACHE STRING "-ffp-contract= for project code (off, fast)")
add_compile_options(-ffp-contract=${FLATRIDE_FP_CONTRACT})
if(FLATRIDE_WERROR)
  add_compile_options(-Werror)
endif()
if(FLATRIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # The binary keeps its ordinary start-up and shut-down paths for the sanitizers.
  add_compile_definitions(FLATRIDE_SANITIZED=1)
endif()
if(FLATRIDE_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLATRIDE_FUZZ needs clang (libFuzzer): cmake -DCMAKE_C_COMPILER=clang -DFLATRIDE_FUZZ=ON")
  endif()
  # Coverage instrumentation in all project code, so that libFuzzer sees inside the libraries
  # a target links; each fuzz target links libFuzzer itself with -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(FLATRIDE_SANITIZED=1)
endif()
# X/Open 7 (POSIX 2008 + XSI) for mkstemp, fsync, realpath, readlink under strict C11.
add_compile_definitions(_XOPEN_SOURCE=700)

# Layout of the build tree mirrors the install tree, so that the binary finds its data the
# same way in both: <prefix>/bin/flatride and <prefix>/share/flatride/{fonts,templates}.
set(FLATRIDE_STAGE_DIR ${CMAKE_BINARY_DIR}/stage)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${FLATRIDE_STAGE_DIR}/bin)
set(FLATRIDE_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/flatride)
set(FLATRIDE_STAGE_DATA ${FLATRIDE_STAGE_DIR}/${FLATRIDE_DATA_SUBDIR})

flatride_stage_fonts(${CMAKE_SOURCE_DIR}/fonts/fonts.manifest ${FLATRIDE_STAGE_DATA}/fonts)
# Templates are staged at build time, one copy rule per file, so that an edited template
# reaches the staged tree with the next `cmake --build` (a configure-time copy would not).
file(GLOB FLATRIDE_TEMPLATE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/templates/*.mustache)
set(staged_templates "")
foreach(src IN LISTS FLATRIDE_TEMPLATE_FILES)
  get_filename_component(name ${src} NAME)
  set(dst ${FLATRIDE_STAGE_DATA}/templates/${name})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${dst}
                     DEPENDS ${src} COMMENT "Staging template ${name}" VERBATIM)
  list(APPEND staged_templates ${dst})
endforeach()
add_custom_target(flatride_stage_templates ALL DEPENDS ${staged_templates})
# The catalogue's checksum manifest goes beside the fonts, so that an installed `flatride check`
# finds it from any directory (tests/golden/figures.json is the source tree's copy).
add_custom_command(OUTPUT ${FLATRIDE_STAGE_DATA}/figures.json
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different
                           ${CMAKE_SOURCE_DIR}/tests/golden/figures.json ${FLATRIDE_STAGE_DATA}/figures.json
                   DEPENDS ${CMAKE_SOURCE_DIR}/tests/golden/figures.json
                   COMMENT "Staging the figure manifest" VERBATIM)
add_custom_target(flatride_stage_manifest ALL DEPENDS ${FLATRIDE_STAGE_DATA}/figures.json)

# The soname of the OSMesa library that pkg-config found, for dlopen (see gl_context_osmesa.c).
set(_fr_osmesa_soname libOSMesa.so.8)
if(FR_OSMESA_LINK_LIBRARIES AND CMAKE_OBJDUMP)
  list(GET FR_OSMESA_LINK_LIBRARIES 0 _fr_osmesa_lib)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${_fr_osmesa_lib} OUTPUT_VARIABLE _fr_dump
                  ERROR_QUIET RESULT_VARIABLE _fr_rc)
  if(_fr_rc EQUAL 0 AND _fr_dump MATCHES "SONAME +([^ \n]+)")
    set(_fr_osmesa_soname ${CMAKE_MATCH_1})
  endif()
endif()
set(FLATRIDE_OSMESA_LIBRARY ${_fr_osmesa_soname} CACHE STRING "OSMesa library opened with dlopen")
message(STATUS "flatride: renderer opens ${FLATRIDE_OSMESA_LIBRARY}")
configure_file(cmake/config.h.in ${CMAKE_BINARY_DIR}/generated/flatride_config.h @ONLY)

add_subdirectory(src)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

install(DIRECTORY ${FLATRIDE_STAGE_DATA}/fonts ${FLATRIDE_STAGE_DATA}/templates
        DESTINATION ${FLATRIDE_DATA_SUBDIR})
install(FILES ${FLATRIDE_STAGE_DATA}/figures.json DESTINATION ${FLATRIDE_DATA_SUBDIR})
