cmake_minimum_required(VERSION 3.25)
project(matrvo_sandbox VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: the benchmarks and audits are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(MATRVO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MATRVO_WERROR "Treat warnings as errors" OFF)
option(MATRVO_BUILD_FRONTEND "Build the OSMesa/ImGui front end" ON)
set(MATRVO_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})

add_library(matrvo_warnings INTERFACE)
target_compile_options(matrvo_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${MATRVO_WERROR}>:-Werror>)
# GCC 12 at -O3 reports -Wrestrict inside libstdc++'s own std::string concatenation
# ("lit" + std::string&&), a false positive fixed in GCC 13 (GCC bug 105329). It fires on
# correct code anywhere a string is built that way, so it is off for GCC before 13.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(matrvo_warnings INTERFACE -Wno-restrict)
endif()
# Fuzzing (docs/fuzzing.md): libFuzzer needs clang; every target is built with coverage
# instrumentation (fuzzer-no-link) on top of ASan + UBSan, so that one build serves both the
# sanitizer test run and the fuzz targets (tests/fuzz, linked with -fsanitize=fuzzer).
option(MATRVO_FUZZ "Build the libFuzzer targets (clang only; implies MATRVO_SANITIZE)" OFF)
if(MATRVO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MATRVO_FUZZ needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with CXX=clang++")
  endif()
  if(NOT MATRVO_SANITIZE)
    message(STATUS "MATRVO_FUZZ: turning MATRVO_SANITIZE on")
    set(MATRVO_SANITIZE ON CACHE BOOL "Build with -fsanitize=address,undefined" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(MATRVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from a Debian package (see docs/architecture.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED CONFIG)
find_package(box2d 2.4 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

set(MATRVO_ASSETS_DIR "${PROJECT_SOURCE_DIR}/assets")
set(MATRVO_SHADERS_DIR "${PROJECT_SOURCE_DIR}/shaders")

add_subdirectory(engine)
add_subdirectory(sandbox)

# Our own switch: a dependency's CMake config resets the standard BUILD_TESTING variable to OFF.
option(MATRVO_BUILD_TESTS "Build the tests and benchmarks" ${MATRVO_TOP_LEVEL})
if(MATRVO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  find_package(benchmark REQUIRED CONFIG)
  find_package(nanoflann 1.4 REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
