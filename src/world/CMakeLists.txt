# world: Doom WAD maps as data: lumps, textures, 3D mesh, zones, spatial queries, nav graph.
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
find_package(glm REQUIRED)
add_library(gc_world
  map.cpp
  mesh.cpp
  nav.cpp
  spatial.cpp
  textures.cpp
  things.cpp
  wad.cpp
  wad_search.cpp
  world.cpp
  zones.cpp)
target_link_libraries(gc_world PUBLIC gc_core glm::glm PRIVATE PkgConfig::GLU gamecomic_warnings)
