# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets, built only with -DFLATRIDE_FUZZ=ON and clang (not ctest tests; run them
# with tests/fuzz/run_fuzz.sh). The crash regression test below runs in every build: each
# file in tests/fuzz/regressions/<target>/ is an input that once crashed or broke an
# invariant and must now be handled cleanly.
set(FUZZ_TARGETS fuzz_vehicle_ini fuzz_vehicle_set fuzz_model)
# What each target links: the vehicle reader, or the physics alone (no INI parser).
set(fuzz_vehicle_ini_LIBS fr_vehicle)
set(fuzz_vehicle_set_LIBS fr_vehicle)
set(fuzz_model_LIBS fr_model)
# The manifest reader is in fr_compare (core, cJSON; no renderer).

if(FLATRIDE_FUZZ)
  foreach(t ${FUZZ_TARGETS})
    add_executable(${t} ${t}.c)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${t} PRIVATE ${${t}_LIBS})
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
    add_executable(${t}_replay ${t}.c fuzz_replay_main.c)
    target_link_libraries(${t}_replay PRIVATE ${${t}_LIBS})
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
      add_executable(${t}_replay_one ${t}.c fuzz_replay_main.c)
      target_compile_definitions(${t}_replay_one PRIVATE FR_REPLAY_FILES=1)
      target_link_libraries(${t}_replay_one PRIVATE ${${t}_LIBS})
    endif()
  endforeach()
endif()
