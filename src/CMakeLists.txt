# SPDX-License-Identifier: GPL-3.0-or-later
# One static library per area, so that each layer links only what it may use:
#   core <- draw <- chart, text <- render, vector;  core <- model <- figures <- pipeline (+ render) <- report (+ vector), check, study <- cli
# Sources are globbed per area (CONFIGURE_DEPENDS): a new file in an area joins its library.
find_package(Threads REQUIRED)

function(flatride_area name)
  cmake_parse_arguments(A "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.c)
  if(NOT srcs)
    add_library(fr_${name} INTERFACE)
    target_link_libraries(fr_${name} INTERFACE ${A_DEPS})
    return()
  endif()
  add_library(fr_${name} STATIC ${srcs})
  target_include_directories(fr_${name}
    PUBLIC ${CMAKE_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(fr_${name} PUBLIC ${A_DEPS})
endfunction()

flatride_area(core    DEPS PkgConfig::FR_NETTLE Threads::Threads m)
flatride_area(draw    DEPS fr_core)
flatride_area(text    DEPS fr_core PkgConfig::FR_FREETYPE)
flatride_area(chart   DEPS fr_draw fr_text fr_core)
# OSMesa: headers only; the renderer opens the library with dlopen when it first draws.
flatride_area(render  DEPS fr_draw fr_text fr_core PkgConfig::FR_PNG PkgConfig::FR_ISAL ${CMAKE_DL_LIBS})
target_include_directories(fr_render PRIVATE ${FR_OSMESA_INCLUDE_DIRS})
flatride_area(vector  DEPS fr_draw fr_text fr_core PkgConfig::FR_CAIRO_FT PkgConfig::FR_CAIRO_SVG PkgConfig::FR_CAIRO_PDF m)
flatride_area(model   DEPS fr_core PkgConfig::FR_GSL PkgConfig::FR_INIH)
flatride_area(figures DEPS fr_model fr_chart fr_core)
flatride_area(pipeline DEPS fr_figures fr_render fr_chart fr_model fr_core)
flatride_area(report  DEPS fr_vector fr_pipeline fr_figures fr_render fr_chart fr_model fr_core PkgConfig::FR_CJSON)
flatride_area(study   DEPS fr_pipeline fr_figures fr_chart fr_model fr_core)
flatride_area(check   DEPS fr_pipeline fr_figures fr_render fr_chart fr_model fr_core PkgConfig::FR_CJSON)

add_executable(flatride ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.c)
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.c)
target_sources(flatride PRIVATE ${cli_srcs})
target_include_directories(flatride PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(flatride PRIVATE fr_study fr_check fr_report fr_vector fr_pipeline fr_figures fr_render fr_chart fr_model fr_core)
add_dependencies(flatride flatride_stage_templates)
if(FLATRIDE_FAST_EXIT AND NOT FLATRIDE_SANITIZE AND NOT FLATRIDE_FUZZ)
  target_compile_definitions(flatride PRIVATE FLATRIDE_FAST_EXIT=1)
endif()
install(TARGETS flatride RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
