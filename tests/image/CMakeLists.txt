# SPDX-License-Identifier: GPL-3.0-or-later
# Images and PNG files (fr_image: no renderer, no GL).
flatride_test(test_image_png SOURCES test_png.c LIBS fr_image)
target_include_directories(test_image_png PRIVATE ${CMAKE_SOURCE_DIR}/src/image)
