# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_model_pitch SOURCES test_pitch.c LIBS fr_model)
flatride_test(test_model_quarter SOURCES test_quarter.c LIBS fr_model)
flatride_test(test_model_quarter_contact SOURCES test_quarter_contact.c LIBS fr_model)
flatride_test(test_model_quarter_imbalance SOURCES test_quarter_imbalance.c LIBS fr_model)
flatride_test(test_model_quarter_gain SOURCES test_quarter_gain.c LIBS fr_model)
flatride_test(test_model_quarter_road SOURCES test_quarter_road.c LIBS fr_model)
flatride_test(test_model_quarter_comfort SOURCES test_quarter_comfort.c LIBS fr_model)
# Benchmark of the quarter-car gain sweeps (not a test: run by hand, prints milliseconds).
add_executable(bench_gain_sweep ${CMAKE_SOURCE_DIR}/tests/bench/bench_gain_sweep.c)
target_link_libraries(bench_gain_sweep PRIVATE fr_model)
flatride_test(test_model_olley SOURCES test_olley.c LIBS fr_model)
flatride_test(test_model_multidof SOURCES test_multidof.c LIBS fr_model)
flatride_test(test_model_response SOURCES test_response.c LIBS fr_model)
flatride_test(test_model_lmv SOURCES test_lmv.c LIBS fr_model)
# Units, vehicle files and built-in vehicles.
flatride_test(test_model_units SOURCES test_units.c LIBS fr_model)
flatride_test(test_model_vehicle_bad SOURCES test_vehicle_bad.c LIBS fr_model)
flatride_test(test_model_vehicle SOURCES test_vehicle.c LIBS fr_model)
