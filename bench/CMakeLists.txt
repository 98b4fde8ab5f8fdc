# Benchmarks print the figures DESIGN.md sets targets for; tests never assert on time.
find_package(benchmark REQUIRED)

function(gamecomic_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark gc_test_support ${ARG_LIBS} gamecomic_warnings)
endfunction()

gamecomic_add_bench(bench_log SOURCES bench_log.cpp LIBS gc_log)
gamecomic_add_bench(bench_scener SOURCES bench_scener.cpp LIBS gc_scener)
gamecomic_add_bench(bench_world SOURCES bench_world.cpp LIBS gc_world)
gamecomic_add_bench(bench_render SOURCES bench_render.cpp LIBS gc_render)
gamecomic_add_bench(bench_sim SOURCES bench_sim.cpp LIBS gc_sim gc_world gc_log)
