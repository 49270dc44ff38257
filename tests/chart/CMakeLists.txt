# SPDX-License-Identifier: GPL-3.0-or-later
add_library(fr_chart_testutil STATIC chart_test_util.c)
target_include_directories(fr_chart_testutil PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(fr_chart_testutil PUBLIC fr_chart PkgConfig::FR_CMOCKA)

flatride_test(test_chart_ticks SOURCES test_ticks.c LIBS fr_chart)
flatride_test(test_chart_layout SOURCES test_layout.c LIBS fr_chart_testutil fr_chart)
flatride_test(test_chart_clip SOURCES test_clip.c LIBS fr_chart_testutil fr_chart)
flatride_test(test_chart_data SOURCES test_data.c LIBS fr_chart_testutil fr_chart)
flatride_test(test_chart_legend SOURCES test_legend.c LIBS fr_chart_testutil fr_chart)
flatride_test(test_chart_demo SOURCES test_demo.c LIBS fr_chart_testutil fr_figures fr_chart)
flatride_test(test_chart_robust SOURCES test_robust.c LIBS fr_chart_testutil fr_chart)
flatride_test(test_chart_compose SOURCES test_compose.c LIBS fr_chart)
flatride_test(test_chart_place SOURCES test_place.c LIBS fr_chart_testutil fr_chart)
