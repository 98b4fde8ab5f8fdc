# importer: a Doom demo played in a real engine (engine/, built by ./run.sh build) and its trace
# turned into a session log.
add_library(gc_importer
  demo.cpp
  engine.cpp
  importer.cpp
  mapper.cpp
  trace.cpp)
file(RELATIVE_PATH GAMECOMIC_LIBEXEC_FROM_PROGRAM
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBEXECDIR})
target_compile_definitions(gc_importer PRIVATE GAMECOMIC_LIBEXEC_FROM_PROGRAM="${GAMECOMIC_LIBEXEC_FROM_PROGRAM}")
target_link_libraries(gc_importer PUBLIC gc_artifacts gc_log gc_world PRIVATE gc_sim fmt::fmt gamecomic_warnings)
