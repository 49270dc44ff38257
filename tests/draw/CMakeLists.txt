# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_draw_list SOURCES test_drawlist.c LIBS fr_draw)
flatride_test(test_drawgeom SOURCES test_drawgeom.c LIBS fr_draw m)
