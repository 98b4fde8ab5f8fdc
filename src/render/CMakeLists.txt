# render: headless OpenGL (EGL + libepoxy) drawing of a map into colour, depth, ids, materials
# and normals; PNG output of those buffers.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLM REQUIRED IMPORTED_TARGET glm)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(gc_render
  atlas.cpp
  camera.cpp
  edge_antialias.cpp
  gl_context.cpp
  png_output.cpp
  renderer.cpp
  shaders.cpp
  world_scene.cpp)
target_include_directories(gc_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gc_render
  PUBLIC gc_core gc_log gc_world PkgConfig::GLM
  PRIVATE PkgConfig::EPOXY PkgConfig::LIBPNG gamecomic_warnings)
