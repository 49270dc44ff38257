# SPDX-License-Identifier: GPL-3.0-or-later
# The comparison core needs only core; compiling its sources into the test keeps the test
# independent of the renderer and the catalogue (which fr_check links for the run).
set(CHECK_SRC ${CMAKE_SOURCE_DIR}/src/check)
flatride_test(test_check_compare SOURCES test_compare.c ${CHECK_SRC}/compare.c
              ${CHECK_SRC}/ssim.c ${CHECK_SRC}/pixhash.c LIBS fr_core)
