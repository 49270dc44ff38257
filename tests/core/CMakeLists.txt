# SPDX-License-Identifier: GPL-3.0-or-later
flatride_test(test_core_status SOURCES test_status.c LIBS fr_core)
flatride_test(test_core_numfmt SOURCES test_numfmt.c LIBS fr_core)
flatride_test(test_core_fileio SOURCES test_fileio.c LIBS fr_core)
flatride_test(test_core_dataset SOURCES test_dataset.c LIBS fr_core PkgConfig::FR_CJSON)
flatride_test(test_core_worker SOURCES test_worker.c LIBS fr_core)
flatride_test(test_core_numfmt_roundtrip SOURCES test_numfmt_roundtrip.c LIBS fr_core m)
flatride_test(test_core_utf8 SOURCES test_utf8.c LIBS fr_core)
flatride_test(test_core_spell SOURCES test_spell.c LIBS fr_core)
flatride_test(test_core_title SOURCES test_title.c LIBS fr_core)
flatride_test(test_core_grow SOURCES test_grow.c LIBS fr_core)
flatride_test(test_core_quantity SOURCES test_quantity.c LIBS fr_core)
add_test(NAME quantity_name_checked
         COMMAND ${CMAKE_COMMAND} -DCC=${CMAKE_C_COMPILER} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/bad_quantity_name.c
                 -DINC=${CMAKE_SOURCE_DIR}/include -P ${CMAKE_CURRENT_SOURCE_DIR}/quantity_name_check.cmake)
flatride_test(test_core_dataset_describe SOURCES test_dataset_describe.c LIBS fr_core)
flatride_test(test_core_strbuf_xml SOURCES test_strbuf_xml.c LIBS fr_core)
