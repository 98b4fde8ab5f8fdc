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
option(GAMECOMIC_FUZZ "Build the fuzz targets as libFuzzer programs (needs clang)" OFF)

if(GAMECOMIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC warns of uninitialized use inside libstdc++'s <regex> once AddressSanitizer is on, a
    # false positive its manual warns of; the other builds keep the warning as an error.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(GAMECOMIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAMECOMIC_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Our own code warns with -Wall -Wextra; ./run.sh and CI turn the warnings into errors, a user's
# build (perhaps with a newer compiler) is left to warn. Third-party headers come in as SYSTEM
# includes.
option(GAMECOMIC_WERROR "Treat warnings in GameComic's own code as errors" OFF)
add_library(gamecomic_warnings INTERFACE)
target_compile_options(gamecomic_warnings INTERFACE -Wall -Wextra -Wno-missing-field-initializers
  $<$<BOOL:${GAMECOMIC_WERROR}>:-Werror>)

# Every dependency, found once for all the libraries (Debian 12's packages: see run.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg cairo-png)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(QPDF REQUIRED IMPORTED_TARGET libqpdf)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBJPEG REQUIRED IMPORTED_TARGET libjpeg)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
find_package(glm CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(pugixml REQUIRED)
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc imgcodecs photo)
find_path(MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)

# Where the installed program finds styles/, templates/ and samples/: relative to itself, so
# that an installed prefix still works once moved. A program in the build tree finds them
# through share/gamecomic beside it (links into the source tree).
include(GNUInstallDirs)
file(RELATIVE_PATH GAMECOMIC_DATA_FROM_PROGRAM
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/gamecomic)
set(GAMECOMIC_DATA_DIRS styles templates samples)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/gamecomic)
foreach(data IN LISTS GAMECOMIC_DATA_DIRS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${data} ${PROJECT_BINARY_DIR}/share/gamecomic/${data} SYMBOLIC)
endforeach()

configure_file(src/core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)

# One library per stage, in pipeline order, after core (what all share) and artifacts (the file
# types stages hand each other, and the seam in front of the renderer); a library depends only
# on those before it.
set(GAMECOMIC_MODULES core artifacts log world render sim importer scener director stylize lettering panels layout publish pipeline batch)
foreach(module IN LISTS GAMECOMIC_MODULES)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(src/cli)

install(TARGETS gamecomic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The Doom engine that `gamecomic import` runs, when ./run.sh build (engine/build.sh) made it.
install(PROGRAMS ${PROJECT_BINARY_DIR}/libexec/gamecomic-doom DESTINATION ${CMAKE_INSTALL_LIBEXECDIR} OPTIONAL)
foreach(data IN LISTS GAMECOMIC_DATA_DIRS)
  install(DIRECTORY ${data}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gamecomic/${data})
endforeach()
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(GAMECOMIC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAMECOMIC_BENCH)
  add_subdirectory(bench)
endif()
if(GAMECOMIC_FUZZ AND NOT GAMECOMIC_TESTS)
  add_subdirectory(tests/fuzz)
endif()
