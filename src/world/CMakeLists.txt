# world: Doom WAD maps as data: lumps, textures, 3D mesh, zones, spatial queries, nav graph, and
# the map as it stands at a tick of a session.
add_library(gc_world
  level_names.cpp
  line_specials.cpp
  map.cpp
  map_at_tick.cpp
  mesh.cpp
  nav.cpp
  player_translation.cpp
  spatial.cpp
  textures.cpp
  things.cpp
  wad.cpp
  wad_digest.cpp
  wad_search.cpp
  world.cpp
  zones.cpp)
target_link_libraries(gc_world PUBLIC gc_artifacts gc_log gc_core glm::glm PRIVATE PkgConfig::GLU OpenSSL::Crypto gamecomic_warnings)
