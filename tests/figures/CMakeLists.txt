# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_figures_quarter SOURCES test_fig_quarter.c LIBS fr_figures)
flatride_test(test_figures_pitch SOURCES test_fig_pitch.c LIBS fr_figures)
flatride_test(test_figures_quarter_render SOURCES test_fig_quarter_render.c LIBS fr_pipeline)
flatride_test(test_figures_small SOURCES test_fig_small.c LIBS fr_chart_testutil fr_pipeline fr_figures fr_chart fr_render)
flatride_test(test_figures_course SOURCES test_fig_course.c LIBS fr_figures)
flatride_test(test_figures_catalogue_spell SOURCES test_catalogue_spell.c LIBS fr_figures)
flatride_test(test_figures_exports SOURCES test_fig_exports.c LIBS fr_figures)
flatride_test(test_figures_degenerate SOURCES test_fig_degenerate.c LIBS fr_chart_testutil fr_pipeline fr_figures fr_chart fr_render)
flatride_test(test_figures_vehicle_round_trip SOURCES test_vehicle_round_trip.c LIBS fr_figures)
flatride_test(test_figures_defaults SOURCES test_fig_defaults.c LIBS fr_figures)
flatride_test(test_figures_units SOURCES test_fig_units.c LIBS fr_chart_testutil fr_pipeline fr_figures fr_chart fr_render)
# Display units live in the display-units layer only (a grep over src/).
add_test(NAME unit_strings_home COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit_strings_home.sh ${CMAKE_SOURCE_DIR})
