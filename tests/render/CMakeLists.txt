# SPDX-License-Identifier: GPL-3.0-or-later
# Scene tool: draws a test scene to a PNG (cross-process determinism, visual checks).
add_executable(render_scene render_scene.c scenes.c)
target_include_directories(render_scene PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(render_scene PRIVATE fr_render m)

flatride_test(test_render_png SOURCES test_png.c LIBS fr_render)
target_include_directories(test_render_png PRIVATE ${CMAKE_SOURCE_DIR}/src/render)
flatride_test(test_render_pixels SOURCES test_pixels.c scenes.c LIBS fr_render m)
flatride_test(test_render_program_cache SOURCES test_program_cache.c scenes.c LIBS fr_render m)
add_dependencies(test_render_pixels render_scene)

# Benchmark (not a test): bench_render [N] [--png]
add_executable(bench_render ${CMAKE_SOURCE_DIR}/tests/bench/bench_render.c scenes.c)
target_include_directories(bench_render PRIVATE ${CMAKE_BINARY_DIR}/generated
                           ${CMAKE_SOURCE_DIR}/src/render ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_render PRIVATE fr_render m)
