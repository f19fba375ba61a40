# One library per layer; layers point one way:
# geometry -> shape -> steer -> world (Box2D, scenarios). The engine never sees SDL, OSMesa or ImGui.
function(matrvo_layer name)
  cmake_parse_arguments(L "" "" "DIRS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(srcs)
  foreach(d ${L_DIRS})
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  if(NOT srcs)  # a layer that has no sources yet still exists as a target
    set(stub ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${stub} "// empty layer\n")
    set(srcs ${stub})
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/engine)
  target_link_libraries(${name} PUBLIC ${L_PUBLIC_DEPS} PRIVATE matrvo_warnings ${L_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

matrvo_layer(matrvo_geometry DIRS geometry PUBLIC_DEPS Eigen3::Eigen)
# CGAL stays inside the shape layer's .cpp files (it adds -frounding-math to them only).
matrvo_layer(matrvo_shape DIRS shape PUBLIC_DEPS matrvo_geometry nlohmann_json::nlohmann_json
             PRIVATE_DEPS CGAL::CGAL)
matrvo_layer(matrvo_steer DIRS steer PUBLIC_DEPS matrvo_shape Threads::Threads)
matrvo_layer(matrvo_world DIRS world scenario PUBLIC_DEPS matrvo_steer box2d::box2d
             PRIVATE_DEPS CGAL::CGAL)

add_library(matrvo_engine INTERFACE)
target_link_libraries(matrvo_engine INTERFACE matrvo_world)
