# SPDX-License-Identifier: GPL-3.0-or-later
# Bad-input catalogues, one subdirectory per interface.
file(GLOB bad_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${bad_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
