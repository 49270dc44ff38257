# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_vector_figures SOURCES test_vector_figures.c
              LIBS fr_vector fr_check fr_pipeline fr_figures fr_render fr_chart fr_model fr_core)
flatride_test(test_vector_unit SOURCES test_vector_unit.c LIBS fr_vector fr_chart fr_text fr_core)
add_test(NAME vector_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/vector_cli.sh $<TARGET_FILE:flatride>)
