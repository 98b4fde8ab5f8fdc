# Fuzz targets for the readers of untrusted input: session logs, style sheets, scenarios, WADs,
# demos.
# In the normal build each target is linked with replay_inputs.cpp and the test suite feeds it
# its seed inputs and the saved regressions. Configured with clang and -DGAMECOMIC_FUZZ=ON
# (./run.sh fuzz), each is a libFuzzer program instead.
add_executable(make_fuzz_seeds make_seeds.cpp)
target_include_directories(make_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(make_fuzz_seeds PRIVATE gamecomic_warnings)

set(seeds_log ${PROJECT_SOURCE_DIR}/samples/logs)
set(seeds_style_sheet ${PROJECT_SOURCE_DIR}/styles)
set(seeds_scenario ${PROJECT_SOURCE_DIR}/samples/scenarios)
set(seeds_wad ${CMAKE_CURRENT_BINARY_DIR}/seeds/wad)
set(seeds_demo ${CMAKE_CURRENT_SOURCE_DIR}/seeds/demo)
set(libs_log gc_log)
set(libs_style_sheet gc_core)
set(libs_scenario gc_sim)
set(libs_wad gc_world)
set(libs_demo gc_importer)

add_custom_target(gamecomic_fuzzers)
foreach(target IN ITEMS log style_sheet scenario wad demo)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${libs_${target}} gamecomic_warnings)
  if(GAMECOMIC_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE replay_inputs.cpp)
  endif()
  add_dependencies(gamecomic_fuzzers fuzz_${target})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  if(GAMECOMIC_TESTS)
    add_test(NAME "fuzz_${target}: the seed inputs and saved regressions"
             COMMAND fuzz_${target} ${seeds_${target}} ${regressions})
    set_tests_properties("fuzz_${target}: the seed inputs and saved regressions" PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz)
  endif()
endforeach()
add_dependencies(gamecomic_fuzzers make_fuzz_seeds)

if(GAMECOMIC_TESTS)
  add_test(NAME "fuzz: seed WADs are written" COMMAND make_fuzz_seeds ${seeds_wad})
  set_tests_properties("fuzz: seed WADs are written" PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)
endif()
