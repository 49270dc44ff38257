# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks: executables run by hand or by run_bench.py, never timed tests.
add_executable(bench_figures bench_figures.c)
target_link_libraries(bench_figures PRIVATE fr_pipeline fr_figures fr_render fr_model fr_core)
add_executable(bench_sweep bench_sweep.c)
target_link_libraries(bench_sweep PRIVATE fr_study fr_pipeline fr_figures fr_model fr_core)
