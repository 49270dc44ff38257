# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_text_fonts SOURCES test_fonts.c LIBS fr_text)
flatride_test(test_text_measure SOURCES test_measure.c LIBS fr_text)
