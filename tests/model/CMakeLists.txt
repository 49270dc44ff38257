# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_model_pitch SOURCES test_pitch.c LIBS fr_model)
flatride_test(test_model_quarter SOURCES test_quarter.c LIBS fr_model)
