# SPDX-License-Identifier: GPL-3.0-or-later
add_test(NAME cli_readme_matches_ci COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/readme_matches_ci.sh ${CMAKE_SOURCE_DIR})
# Every command block of the README run (or, for the root set-up lines, checked against
# .ci/packages.txt); the engines' examples are run by cli_shard_ssh and cli_shard_slurm.
add_test(NAME cli_readme_blocks COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_blocks.py $<TARGET_FILE:flatride> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_readme_blocks PROPERTIES LABELS "cli;docs" TIMEOUT 600)
add_test(NAME cli_smoke COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh $<TARGET_FILE:flatride>)
add_test(NAME cli_shard_parallel COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shard_parallel.sh $<TARGET_FILE:flatride>)
add_test(NAME cli_study COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/study_cli.sh $<TARGET_FILE:flatride>)
add_test(NAME cli_lazy_gl COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lazy_gl.sh $<TARGET_FILE:flatride>)
flatride_test(test_cli_tune SOURCES test_tune.c ${CMAKE_SOURCE_DIR}/src/cli/tune.c LIBS fr_core)
add_test(NAME cli_output_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_safety.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_output_safety PROPERTIES LABELS "cli;faults" TIMEOUT 600)
add_test(NAME cli_batch_names_stdout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_names_stdout.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_batch_names_stdout PROPERTIES LABELS "cli" TIMEOUT 300)
add_test(NAME cli_handoff_determinism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handoff_determinism.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_handoff_determinism PROPERTIES LABELS "cli" TIMEOUT 300)
add_test(NAME cli_io_overlap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io_overlap.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_io_overlap PROPERTIES LABELS "cli;faults" TIMEOUT 600)
# The README's distributed examples on real engines (an sshd, a one-node Slurm cluster) that the
# tests start and stop themselves; exit 77 where the Debian packages are absent. Label
# "engines": they exercise the README's scripts and the daemons, not new code paths, so the
# sanitizer run leaves them out.
foreach(engine ssh slurm)
  add_test(NAME cli_shard_${engine}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shard_${engine}.sh $<TARGET_FILE:flatride> ${CMAKE_SOURCE_DIR}/README.md)
  set_tests_properties(cli_shard_${engine} PROPERTIES LABELS "cli;engines" SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
add_test(NAME cli_paper_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_paper_figures PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli_help_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_docs.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_help_docs PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli_help_quantities COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_quantities.sh $<TARGET_FILE:flatride> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_help_quantities PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli_vehicle_cmds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_cmds.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_vehicle_cmds PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli_jobs_progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jobs_progress.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_jobs_progress PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli_quiet_everywhere COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quiet_everywhere.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_quiet_everywhere PROPERTIES LABELS "cli" TIMEOUT 60)
add_test(NAME cli_data_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/data_scripts.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_data_scripts PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli_options_twice COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/options_twice.sh $<TARGET_FILE:flatride>)
set_tests_properties(cli_options_twice PROPERTIES LABELS "cli" TIMEOUT 120)
