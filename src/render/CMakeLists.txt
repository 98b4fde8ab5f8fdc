# render: headless OpenGL (EGL + libepoxy) drawing of a map into colour, depth, ids, materials
# and normals; the views of a session that the director and the panels stage ask for; PNG
# output of those buffers.
add_library(gc_render
  atlas.cpp
  edge_antialias.cpp
  gl_context.cpp
  gl_objects.cpp
  png_output.cpp
  renderer.cpp
  session_views.cpp
  shaders.cpp
  world_scene.cpp)
target_link_libraries(gc_render
  PUBLIC gc_artifacts gc_world gc_log gc_core glm::glm
  PRIVATE PkgConfig::EPOXY PkgConfig::LIBPNG gamecomic_warnings)
