# GameComic: turns a recorded session of a 3D game into comic books.
cmake_minimum_required(VERSION 3.25)
project(GameComic VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(GAMECOMIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAMECOMIC_TESTS "Build the tests" ON)
option(GAMECOMIC_BENCH "Build the benchmarks" ON)

if(GAMECOMIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors in our own code; third-party headers come in as SYSTEM includes.
add_library(gamecomic_warnings INTERFACE)
target_compile_options(gamecomic_warnings INTERFACE -Wall -Wextra -Werror -Wno-missing-field-initializers)

find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

configure_file(src/core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)

# One library per stage, in pipeline order; a stage depends only on earlier ones and on core.
set(GAMECOMIC_MODULES core log world render sim scener director stylize lettering panels layout publish book)
foreach(module IN LISTS GAMECOMIC_MODULES)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(src/cli)

if(GAMECOMIC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAMECOMIC_BENCH)
  add_subdirectory(bench)
endif()
