# SPDX-License-Identifier: GPL-3.0-or-later
# One static library per area, so that each layer links only what it may use ("a <- b": b
# links a; nothing links upward):
#   core <- image (libpng); core <- draw <- chart, text <- render (+ image), vector
#   render, vector <- output (the one interface to both backends)
#   core <- model (the physics: GSL only)          core <- vehicle (files and units: inih)
#   core <- mustache (the template engine)          core, draw <- compare (check's comparisons)
#   model, vehicle, chart <- figures <- pipeline (+ render) <- report (+ mustache, output),
#   check (+ compare, output), study <- cli
# The vehicle reader and the physics are siblings: the models take plain parameter structs
# (model_params.h), so they build, link and fuzz without the INI parser. The reader may come
# to use the models (vehicle -> model); the models never use the reader.
# Sources are globbed per area (CONFIGURE_DEPENDS): a new file in an area joins its library.
find_package(Threads REQUIRED)

# flatride_area(name [DIR dir] [FILES f.c ...] DEPS ...): library fr_<name> from every .c file
# in src/<dir> (dir defaults to name), or from the listed FILES of that directory only.
function(flatride_area name)
  cmake_parse_arguments(A "" "DIR" "DEPS;FILES" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY FLATRIDE_AREAS ${name})
  if(NOT A_DIR)
    set(A_DIR ${name})
  endif()
  if(A_FILES)
    list(TRANSFORM A_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${A_DIR}/ OUTPUT_VARIABLE srcs)
  else()
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${A_DIR}/*.c)
  endif()
  if(NOT srcs)
    add_library(fr_${name} INTERFACE)
    target_link_libraries(fr_${name} INTERFACE ${A_DEPS})
    return()
  endif()
  add_library(fr_${name} STATIC ${srcs})
  target_include_directories(fr_${name}
    PUBLIC ${CMAKE_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${A_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(fr_${name} PUBLIC ${A_DEPS})
endfunction()

flatride_area(core    DEPS PkgConfig::FR_NETTLE Threads::Threads m)
# An RGB pixel buffer and its PNG codec: all that comparing or storing images needs, no GL.
flatride_area(image   DEPS fr_core PkgConfig::FR_PNG)
# draw takes only the side limit (a constant) from image.h.
flatride_area(draw    DEPS fr_core)
flatride_area(text    DEPS fr_core PkgConfig::FR_FREETYPE)
flatride_area(chart   DEPS fr_draw fr_text fr_core)
# OSMesa: headers only; the renderer opens the library with dlopen when it first draws.
flatride_area(render  DEPS fr_image fr_draw fr_text fr_core ${CMAKE_DL_LIBS})
target_include_directories(fr_render PRIVATE ${FR_OSMESA_INCLUDE_DIRS})
flatride_area(vector  DEPS fr_draw fr_text fr_core PkgConfig::FR_CAIRO_FT PkgConfig::FR_CAIRO_SVG PkgConfig::FR_CAIRO_PDF m)
# One interface over both figure backends (PNG through render + image, SVG/PDF through vector).
flatride_area(output  DEPS fr_render fr_vector fr_image fr_draw fr_text fr_core)
# The ride models (GSL) and the vehicle files with their units (inih) are separate libraries;
# the models must never link the INI parser.
flatride_area(model   DEPS fr_core PkgConfig::FR_GSL m)
flatride_area(vehicle DEPS fr_model fr_core PkgConfig::FR_INIH m)
flatride_area(mustache DEPS fr_core)
flatride_area(figures DEPS fr_model fr_vehicle fr_chart fr_core)
flatride_area(pipeline DEPS fr_figures fr_render fr_chart fr_model fr_vehicle fr_core)
flatride_area(report  DEPS fr_mustache fr_output fr_vector fr_pipeline fr_figures fr_render fr_chart fr_model fr_vehicle fr_core PkgConfig::FR_CJSON)
flatride_area(study   DEPS fr_pipeline fr_figures fr_chart fr_model fr_vehicle fr_core PkgConfig::FR_CJSON)
# check's comparisons (hashes, tolerances, the manifest, the HTML diff page) draw nothing and
# link no renderer; the run that renders every figure is fr_check.
flatride_area(compare DIR check FILES compare.c ssim.c pixhash.c manifest.c manifest_lock.c html.c
              summary.c fpdiff.c results.c datahash.c dlhash.c DEPS fr_image fr_draw fr_core PkgConfig::FR_CJSON)
flatride_area(check   FILES run.c fingerprint.c png_writer.c
              DEPS fr_compare fr_output fr_vector fr_pipeline fr_figures fr_render fr_chart fr_model fr_vehicle fr_core PkgConfig::FR_CJSON)
# src/check is split by list, not by glob: a new file there must be placed in one of the two.
file(GLOB check_all RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/check CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/check/*.c)
get_target_property(check_listed fr_check SOURCES)
get_target_property(compare_listed fr_compare SOURCES)
foreach(f IN LISTS check_all)
  if(NOT "${check_listed};${compare_listed}" MATCHES "/check/${f}(;|$)")
    message(FATAL_ERROR "src/check/${f} is in neither fr_compare nor fr_check (src/CMakeLists.txt)")
  endif()
endforeach()

# The direction of the layers, checked at configure time (cmake/FlatrideLayers.cmake): a
# library links, directly or through others, only libraries of a lower layer, and includes
# only its own and lower layers' public headers. Siblings of one layer (the models and the
# template engine, the renderer and the vector writer) use neither each other nor each other's
# headers.
set(FLATRIDE_LAYER_core 0)
foreach(a image model mustache)
  set(FLATRIDE_LAYER_${a} 1)
endforeach()
# draw takes the image side limit (a constant) from image.h; text its style types from draw.h;
# the reader may use the models (a damping rule, say), the models never use the reader.
foreach(a draw vehicle)
  set(FLATRIDE_LAYER_${a} 2)
endforeach()
foreach(a text compare)
  set(FLATRIDE_LAYER_${a} 3)
endforeach()
foreach(a chart render vector)
  set(FLATRIDE_LAYER_${a} 4)
endforeach()
foreach(a output figures)
  set(FLATRIDE_LAYER_${a} 5)
endforeach()
set(FLATRIDE_LAYER_pipeline 6)
foreach(a report study check)
  set(FLATRIDE_LAYER_${a} 7)
endforeach()
# The physics must do without the INI parser, through any path.
set(FLATRIDE_FORBID_model PkgConfig::FR_INIH)
# Known and waiting for its fix: the model headers take unit constants from the vehicle
# reader's units.h (the constants belong in core).
set(FLATRIDE_LAYER_EXCEPTIONS model:units.h)
include(${CMAKE_SOURCE_DIR}/cmake/FlatrideLayers.cmake)
flatride_layers_check()

add_executable(flatride ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.c)
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.c)
target_sources(flatride PRIVATE ${cli_srcs})
target_include_directories(flatride PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(flatride PRIVATE fr_study fr_check fr_report fr_output fr_vector fr_pipeline fr_figures fr_render fr_chart fr_model fr_vehicle fr_core)
add_dependencies(flatride flatride_stage_templates)
if(FLATRIDE_FAST_EXIT AND NOT FLATRIDE_SANITIZE AND NOT FLATRIDE_FUZZ)
  target_compile_definitions(flatride PRIVATE FLATRIDE_FAST_EXIT=1)
endif()
install(TARGETS flatride RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page and the shell completions are printed by the binary from its own option tables
# (help --man, help --completion), so they list exactly what the parser takes.
set(fr_generated_docs ${FLATRIDE_STAGE_DIR}/share/man/man1/flatride.1
                      ${FLATRIDE_STAGE_DIR}/share/bash-completion/completions/flatride
                      ${FLATRIDE_STAGE_DIR}/share/zsh/site-functions/_flatride)
set(fr_doc_words "--man" "--completion bash" "--completion zsh")
set(fr_doc_commands "")
foreach(out words IN ZIP_LISTS fr_generated_docs fr_doc_words)
  get_filename_component(dir ${out} DIRECTORY)
  list(APPEND fr_doc_commands
       COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
       COMMAND sh -c "\"$0\" help ${words} >\"$1.tmp\" && mv \"$1.tmp\" \"$1\"" $<TARGET_FILE:flatride> ${out})
endforeach()
add_custom_command(OUTPUT ${fr_generated_docs} ${fr_doc_commands}
                   DEPENDS flatride COMMENT "man page and shell completions from the option tables"
                   VERBATIM)
add_custom_target(flatride_docs ALL DEPENDS ${fr_generated_docs})
install(FILES ${FLATRIDE_STAGE_DIR}/share/man/man1/flatride.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${FLATRIDE_STAGE_DIR}/share/bash-completion/completions/flatride
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${FLATRIDE_STAGE_DIR}/share/zsh/site-functions/_flatride
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/flatride)
