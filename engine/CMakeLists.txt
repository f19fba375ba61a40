# One library per layer; layers point one way:
#     geometry -> shape -> steer -> scenario -> world        (docs/architecture.md)
# The engine never sees SDL, OSMesa or ImGui.
#
# The build enforces the direction. Each layer gets its own include root in the build tree,
# holding only
#     <root>/<layer>/        -> engine/<layer>/           (the layer's internal headers)
#     <root>/matrvo/X.hpp    -> engine/include/matrvo/X.hpp, for the public headers it owns
# and a target sees the roots of its own layer and of the layers it links, never the ones above:
# a shape source that includes "steer/..." or "matrvo/simulation.hpp" does not compile
# (tests/layering shows it). Installed, the public headers sit flat in include/matrvo/.
set(MATRVO_LAYER_ROOTS ${PROJECT_BINARY_DIR}/layer_roots)
set(MATRVO_PUBLIC_HEADERS_CLAIMED "")

function(matrvo_layer name)
  cmake_parse_arguments(L "" "DIR" "PUBLIC_HEADERS;PUBLIC_DEPS;PRIVATE_DEPS;EXCLUDE" ${ARGN})
  set(root ${MATRVO_LAYER_ROOTS}/${L_DIR})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root}/matrvo)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${L_DIR} ${root}/${L_DIR} SYMBOLIC)
  set(pub)
  foreach(h ${L_PUBLIC_HEADERS})
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/include/matrvo/${h})
    if(NOT EXISTS ${src})
      message(FATAL_ERROR "layer ${L_DIR}: public header include/matrvo/${h} does not exist")
    endif()
    file(CREATE_LINK ${src} ${root}/matrvo/${h} SYMBOLIC)
    list(APPEND pub ${src})
  endforeach()
  set(MATRVO_PUBLIC_HEADERS_CLAIMED ${MATRVO_PUBLIC_HEADERS_CLAIMED} ${pub} PARENT_SCOPE)

  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${L_DIR}/*.cpp)
  foreach(x ${L_EXCLUDE})
    list(REMOVE_ITEM srcs ${CMAKE_CURRENT_SOURCE_DIR}/${L_DIR}/${x})
  endforeach()
  add_library(${name} STATIC ${srcs})
  add_library(matrvo::${L_DIR} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${root}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${L_PUBLIC_DEPS}
                        PRIVATE $<BUILD_INTERFACE:matrvo_warnings> ${L_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${L_DIR}
                                           PUBLIC_HEADER "${pub}")
endfunction()

# CGAL's optimal convex partition for the geometry layer, in a target of its own so that CGAL's
# -frounding-math reaches that one file only.
add_library(matrvo_geometry_cgal OBJECT geometry/convex_decomposition.cpp)
target_include_directories(matrvo_geometry_cgal PRIVATE ${MATRVO_LAYER_ROOTS}/geometry)
target_link_libraries(matrvo_geometry_cgal PRIVATE Eigen3::Eigen CGAL::CGAL matrvo_warnings)
set_target_properties(matrvo_geometry_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)

matrvo_layer(matrvo_geometry DIR geometry
  PUBLIC_HEADERS types.hpp tuple.hpp polygon.hpp broad_phase.hpp exact_contact.hpp
                 input_error.hpp limits.hpp
  PUBLIC_DEPS Eigen3::Eigen
  EXCLUDE convex_decomposition.cpp)
target_sources(matrvo_geometry PRIVATE $<TARGET_OBJECTS:matrvo_geometry_cgal>)
# Only CGAL's link libraries, not its compile flags, for the rest of the layer.
target_link_libraries(matrvo_geometry PRIVATE $<BUILD_INTERFACE:$<LINK_ONLY:CGAL::CGAL>>)

# CGAL stays inside the .cpp files (it adds -frounding-math to the layers that link it).
matrvo_layer(matrvo_shape DIR shape
  PUBLIC_HEADERS shape_model.hpp shape_file.hpp shape_library.hpp ctmat_builder.hpp
                 ctmat_measure.hpp
  PUBLIC_DEPS matrvo_geometry nlohmann_json::nlohmann_json
  PRIVATE_DEPS $<BUILD_INTERFACE:CGAL::CGAL>)
matrvo_layer(matrvo_steer DIR steer
  PUBLIC_HEADERS method.hpp agent_def.hpp half_plane.hpp liveness_params.hpp sim_params.hpp
                 simulation.hpp
  PUBLIC_DEPS matrvo_shape Threads::Threads)
matrvo_layer(matrvo_scenario DIR scenario
  PUBLIC_HEADERS scenario.hpp generators.hpp corpus.hpp
  PUBLIC_DEPS matrvo_steer
  PRIVATE_DEPS $<BUILD_INTERFACE:CGAL::CGAL>)
matrvo_layer(matrvo_world DIR world
  PUBLIC_HEADERS world.hpp audit.hpp scene_run.hpp route_planner.hpp route_follower.hpp
                 liveness_metrics.hpp
                 report_json.hpp
                 matrvo.hpp
  PUBLIC_DEPS matrvo_scenario box2d::box2d
  PRIVATE_DEPS $<BUILD_INTERFACE:CGAL::CGAL>)

# Every public header belongs to exactly one layer.
file(GLOB all_public CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/matrvo/*.hpp)
foreach(h ${all_public})
  list(FIND MATRVO_PUBLIC_HEADERS_CLAIMED ${h} at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${h} is in include/matrvo/ but no layer in engine/CMakeLists.txt owns it")
  endif()
endforeach()

# The whole engine: what applications link (matrvo::engine once installed).
add_library(matrvo_engine INTERFACE)
add_library(matrvo::engine ALIAS matrvo_engine)
target_link_libraries(matrvo_engine INTERFACE matrvo_world)
set_target_properties(matrvo_engine PROPERTIES EXPORT_NAME engine)

# cmake --install: headers, libraries, matrvoConfig.cmake, matrvo.pc, shapes and shaders.
include(${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
add_subdirectory(python)
