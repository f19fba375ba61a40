# cmake -P script of the install test (tests/install/CMakeLists.txt). Every step that fails
# stops the test with a message naming it.
#   BUILD_DIR      the built tree to install          WORK        scratch directory (emptied)
#   EXAMPLES_DIR   examples/                          CONFIG      build configuration
#   GENERATOR, CXX, LAUNCHER, CXX_FLAGS               how the example is built (as the engine)
#   LIBDIR, INCLUDEDIR, DATADIR, BINDIR               the GNUInstallDirs of the build
#   PKG_CONFIG     the pkg-config program
cmake_minimum_required(VERSION 3.25)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${step} failed (${rc}):\n  ${ARGN}\n${out}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

function(expect_file step path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "install test: ${step}: ${path} is missing")
  endif()
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# 1. Install.
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${CONFIG})
foreach(f ${INCLUDEDIR}/matrvo/matrvo.hpp ${LIBDIR}/libmatrvo_geometry.a
          ${LIBDIR}/libmatrvo_world.a ${LIBDIR}/cmake/matrvo/matrvoConfig.cmake
          ${LIBDIR}/cmake/matrvo/matrvoConfigVersion.cmake ${LIBDIR}/pkgconfig/matrvo.pc
          ${DATADIR}/matrvo/shapes/sedan.json ${DATADIR}/matrvo/scenarios/hallway.json
          ${DATADIR}/matrvo/shaders/poly.frag ${DATADIR}/matrvo/sessions ${BINDIR}/sandbox)
  expect_file("the install tree" ${prefix}/${f})
endforeach()

# 2. The installed headers are self-contained: every quoted include names an installed header
# (an internal engine/<layer>/ header would be missing here), and only matrvo/ is installed.
file(GLOB top RELATIVE ${prefix}/${INCLUDEDIR} ${prefix}/${INCLUDEDIR}/*)
if(NOT top STREQUAL "matrvo")
  message(FATAL_ERROR "install test: ${INCLUDEDIR}/ should hold only matrvo/, holds: ${top}")
endif()
file(GLOB headers ${prefix}/${INCLUDEDIR}/matrvo/*)
foreach(h ${headers})
  file(STRINGS ${h} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line ${includes})
    string(REGEX REPLACE "^[^\"]*\"([^\"]+)\".*" "\\1" inc "${line}")
    expect_file("${h} includes \"${inc}\"" ${prefix}/${INCLUDEDIR}/${inc})
  endforeach()
endforeach()

# 3. find_package(matrvo CONFIG) from the prefix, build and run the example.
set(configure_args -S ${EXAMPLES_DIR} -B ${WORK}/example -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CONFIG}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring examples/ against the prefix" ${CMAKE_COMMAND} ${configure_args})
# Not some other matrvo on the machine.
file(STRINGS ${WORK}/example/CMakeCache.txt found REGEX "^matrvo_DIR:")
if(NOT found STREQUAL "matrvo_DIR:PATH=${prefix}/${LIBDIR}/cmake/matrvo")
  message(FATAL_ERROR "install test: find_package(matrvo) found ${found}, not the prefix")
endif()
run("building the example" ${CMAKE_COMMAND} --build ${WORK}/example --config ${CONFIG})
run("running the example (cmake build)" ${WORK}/example/steer_two_shapes)
message(STATUS "${output}")
if(NOT output MATCHES "\nboth agents at their goals after [0-9.]+ s, outlines never overlapped\n$")
  message(FATAL_ERROR "install test: the example did not end with both agents at their goals")
endif()

# 4. The same program with nothing but pkg-config's flags.
set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
run("pkg-config --cflags --libs matrvo" ${PKG_CONFIG} --cflags --libs matrvo)
string(STRIP "${output}" pc_flags)
message(STATUS "pkg-config: ${pc_flags}")
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
separate_arguments(extra UNIX_COMMAND "${CXX_FLAGS}")
if(CONFIG MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  list(APPEND extra -O2)
endif()
run("compiling the example with pkg-config's flags" ${LAUNCHER} ${CXX} -std=c++20 ${extra}
    ${EXAMPLES_DIR}/steer_two_shapes.cpp -o ${WORK}/steer_two_shapes_pc ${pc_flags})
run("running the example (pkg-config build)" ${WORK}/steer_two_shapes_pc)
if(NOT output MATCHES "\nboth agents at their goals after [0-9.]+ s, outlines never overlapped\n$")
  message(FATAL_ERROR "install test: the pkg-config build did not end with both agents at goal")
endif()

# 5. The installed sandbox reads the install tree's data: a scenario with no shapes of its own
# (away from both trees) runs on the installed library, and a shape that is nowhere is reported
# with the installed directory among those searched, not the source tree's.
file(MAKE_DIRECTORY ${WORK}/scene/s)
file(WRITE ${WORK}/scene/s/sedan.json [=[{"name": "one_sedan", "duration": 5,
  "agents": [{"shape": "sedan", "position": [0, 0], "goal": [3, 0]}]}]=])
file(WRITE ${WORK}/scene/s/missing.json [=[{"name": "missing", "duration": 5,
  "agents": [{"shape": "no_such_shape", "position": [0, 0], "goal": [3, 0]}]}]=])
run("the installed sandbox on a scenario with no shapes beside it"
    ${prefix}/${BINDIR}/sandbox run ${WORK}/scene/s/sedan.json --steps 3 --json)
execute_process(COMMAND ${prefix}/${BINDIR}/sandbox run ${WORK}/scene/s/missing.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REAL_PATH ${prefix}/${DATADIR}/matrvo/shapes installed_shapes)
string(FIND "${err}" "${installed_shapes}" at)
if(rc EQUAL 0 OR NOT err MATCHES "no_such_shape" OR at EQUAL -1)
  message(FATAL_ERROR "install test: the installed sandbox did not look for shapes in "
                      "${installed_shapes} (exit ${rc}):\n${err}")
endif()
