# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_study_sweep SOURCES test_sweep.c LIBS fr_chart_testutil fr_study fr_pipeline fr_figures fr_chart fr_model fr_core)
flatride_test(test_study_shard SOURCES test_shard.c LIBS fr_study fr_pipeline fr_figures fr_chart fr_model fr_core)
