# SPDX-License-Identifier: GPL-3.0-or-later
# Scene tool: draws a test scene to a PNG (cross-process determinism, visual checks).
add_executable(render_scene render_scene.c scenes.c)
target_include_directories(render_scene PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(render_scene PRIVATE fr_render m)
