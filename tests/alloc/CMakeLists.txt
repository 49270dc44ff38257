# SPDX-License-Identifier: GPL-3.0-or-later
# Allocation fault injection: the project's malloc, calloc, realloc, strdup and free are
# wrapped at link time (this test's link only), so that each allocation of a job can be made
# to fail in turn. Not under the sanitizers: they replace the allocator themselves.
if(NOT FLATRIDE_SANITIZE AND NOT FLATRIDE_FUZZ)
  flatride_test(test_alloc_faults SOURCES test_alloc_faults.c alloc_fail.c
                LIBS fr_report fr_output)
  target_link_options(test_alloc_faults PRIVATE
                      -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=strdup,--wrap=free,--wrap=posix_memalign)
  set_tests_properties(test_alloc_faults PROPERTIES TIMEOUT 1200 LABELS "faults")
endif()
