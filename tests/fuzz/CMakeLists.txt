# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets, built only with -DFLATRIDE_FUZZ=ON and clang (not ctest tests; run them
# with tests/fuzz/run_fuzz.sh). The crash regression test below runs in every build: each
# file in tests/fuzz/regressions/<target>/ is an input that once crashed or broke an
# invariant and must now be handled cleanly.
set(FUZZ_TARGETS fuzz_vehicle_ini fuzz_vehicle_set fuzz_model fuzz_sweep_axis fuzz_sweep_merge
    fuzz_check_list fuzz_batch_lines)
# What each target links: the vehicle reader, or the physics alone (no INI parser), the study
# (sweep axes, shard merge); the line readers of the command line are compiled in from
# src/cli (<target>_SRCS), which is a program, not a library.
set(fuzz_vehicle_ini_LIBS fr_vehicle)
set(fuzz_vehicle_set_LIBS fr_vehicle)
set(fuzz_model_LIBS fr_model)
set(fuzz_sweep_axis_LIBS fr_study)
set(fuzz_sweep_merge_LIBS fr_study PkgConfig::FR_CJSON)
set(cli_dir ${CMAKE_SOURCE_DIR}/src/cli)
# A check-list line is read with the figure command's option table (cmd_figure.c).
set(fuzz_check_list_SRCS ${cli_dir}/check_list.c ${cli_dir}/common.c ${cli_dir}/args.c
    ${cli_dir}/cmd_figure.c ${cli_dir}/batch_read.c ${cli_dir}/io_guard.c ${cli_dir}/outformat.c
    ${cli_dir}/tune.c ${cli_dir}/progress.c ${cli_dir}/paper.c)
set(fuzz_check_list_LIBS fr_study fr_output fr_vector fr_pipeline fr_figures fr_render fr_chart fr_image
    fr_vehicle fr_core)
set(fuzz_batch_lines_SRCS ${cli_dir}/batch_read.c ${cli_dir}/common.c)
set(fuzz_batch_lines_LIBS fr_vehicle fr_core)
# fuzz_<target>(NAME ...): the target's own file, its extra sources, includes and libraries.
function(fuzz_executable name t)
  add_executable(${name} ${t}.c ${${t}_SRCS} ${ARGN})
  target_include_directories(${name} PRIVATE ${cli_dir} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ${${t}_LIBS})
endfunction()

# The dictionary (tests/fuzz/fuzz_dict.c): generated from the program's tables at build time,
# so it always names the keys, units and figures of the code being fuzzed.
add_executable(fuzz_dict fuzz_dict.c)
target_link_libraries(fuzz_dict PRIVATE fr_figures fr_vehicle)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/flatride.dict
                   COMMAND fuzz_dict > ${CMAKE_CURRENT_BINARY_DIR}/flatride.dict
                   DEPENDS fuzz_dict VERBATIM)
add_custom_target(fuzz_dictionary ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/flatride.dict)
# The manifest reader is in fr_compare (core, cJSON; no renderer).

if(FLATRIDE_FUZZ)
  foreach(t ${FUZZ_TARGETS})
    fuzz_executable(${t} ${t})
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  add_executable(fuzz_manifest fuzz_manifest.c)
  target_include_directories(fuzz_manifest PRIVATE ${CMAKE_SOURCE_DIR}/src/check)
  target_compile_options(fuzz_manifest PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_manifest PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_manifest PRIVATE fr_compare)
else()
  add_executable(fuzz_manifest_replay fuzz_manifest.c fuzz_replay_main.c)
  target_include_directories(fuzz_manifest_replay PRIVATE ${CMAKE_SOURCE_DIR}/src/check)
  target_link_libraries(fuzz_manifest_replay PRIVATE fr_compare)
  add_test(NAME fuzz_manifest_replay
           COMMAND fuzz_manifest_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/fuzz_manifest
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/fuzz_manifest)
  set_tests_properties(fuzz_manifest_replay PROPERTIES LABELS "fuzz")
  # The same entry points driven by a small main over the regression inputs and the seed
  # corpus, so that every build replays them.
  foreach(t ${FUZZ_TARGETS})
    fuzz_executable(${t}_replay ${t} fuzz_replay_main.c)
    add_test(NAME ${t}_replay
             COMMAND ${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    set_tests_properties(${t}_replay PROPERTIES LABELS "fuzz")
    # Inputs that still break an invariant, waiting for a fix in the owning code: each is a
    # test expected to fail (WILL_FAIL). When one starts passing, the bug is fixed: move the
    # file to regressions/<target>/.
    file(GLOB known ${CMAKE_CURRENT_SOURCE_DIR}/known_bugs/${t}/*)
    foreach(k ${known})
      get_filename_component(kname ${k} NAME_WE)
      add_test(NAME ${t}_known_bug_${kname} COMMAND ${t}_replay_one ${k})
      set_tests_properties(${t}_known_bug_${kname} PROPERTIES WILL_FAIL TRUE LABELS "fuzz;known-bug")
    endforeach()
    if(known)
      fuzz_executable(${t}_replay_one ${t} fuzz_replay_main.c)
      target_compile_definitions(${t}_replay_one PRIVATE FR_REPLAY_FILES=1)
    endif()
  endforeach()
endif()
# The dictionary in libFuzzer's syntax, with the tables' words in it.
add_test(NAME fuzz_dictionary_valid
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dict.sh ${CMAKE_CURRENT_BINARY_DIR}/flatride.dict)
set_tests_properties(fuzz_dictionary_valid PROPERTIES LABELS "fuzz")
