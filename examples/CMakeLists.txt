# The examples, built against an installed engine (not part of the main build):
#     cmake --install <build> --prefix <prefix>
#     cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#     cmake --build build-example && build-example/steer_two_shapes
cmake_minimum_required(VERSION 3.25)
project(matrvo_examples LANGUAGES CXX)

# Release unless asked otherwise, like the engine the example links.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# matrvo::engine brings the include directory, C++20, and every library to link (the five layers,
# Box2D, CGAL's GMP and MPFR): nothing else needs to be named here.
find_package(matrvo 0.1 CONFIG REQUIRED)
message(STATUS "matrvo ${matrvo_VERSION}: ${matrvo_DIR}")

add_executable(steer_two_shapes steer_two_shapes.cpp)
target_link_libraries(steer_two_shapes PRIVATE matrvo::engine)
