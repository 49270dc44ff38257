# SPDX-License-Identifier: GPL-3.0-or-later
# The comparison core and the manifest need only core (and cJSON); compiling their sources
# into the tests keeps those tests independent of the renderer and the catalogue, which
# fr_check links for the run.
set(CHECK_SRC ${CMAKE_SOURCE_DIR}/src/check)
set(CHECK_CORE_SOURCES ${CHECK_SRC}/compare.c ${CHECK_SRC}/ssim.c ${CHECK_SRC}/pixhash.c)
flatride_test(test_check_compare SOURCES test_compare.c ${CHECK_CORE_SOURCES} LIBS fr_core)
flatride_test(test_check_manifest SOURCES test_manifest.c ${CHECK_CORE_SOURCES}
              ${CHECK_SRC}/manifest.c LIBS fr_core PkgConfig::FR_CJSON)
