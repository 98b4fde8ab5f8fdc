# Benchmarks print figures (time, memory, sizes) for the stages and the whole book; tests never
# assert on time.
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
gamecomic_add_bench(bench_stylize SOURCES bench_stylize.cpp ../tests/stylize/synthetic_frame.cpp
  LIBS gc_stylize gc_lettering OpenCV::photo)
target_include_directories(bench_stylize PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Layout and publishing need only generated panels (tests/layout/synthetic_panels.cpp).
gamecomic_add_bench(bench_publish SOURCES bench_publish.cpp ${PROJECT_SOURCE_DIR}/tests/layout/synthetic_panels.cpp
  LIBS gc_publish PkgConfig::CAIRO)
target_include_directories(bench_publish PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gamecomic_add_bench(bench_sim SOURCES bench_sim.cpp LIBS gc_sim gc_world gc_log)
gamecomic_add_bench(bench_director SOURCES bench_director.cpp LIBS gc_director gc_render gc_sim gc_scener gc_world)
gamecomic_add_bench(bench_import SOURCES bench_import.cpp LIBS gc_importer gc_world gc_log)
