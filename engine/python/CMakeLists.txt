# The `matrvo` Python module (pybind11; docs/python.md): built into ${PROJECT_BINARY_DIR}/python/
# (the tests put that directory on PYTHONPATH) and installed into the interpreter's Debian
# package directory under the install prefix.
option(MATRVO_BUILD_PYTHON "Build the matrvo Python module (pybind11)" ON)
if(NOT MATRVO_BUILD_PYTHON)
  return()
endif()

# Debian's pybind11-dev (config in /usr/lib/cmake/pybind11) with python3-dev. numpy and the
# headers come from Debian packages, which belong to /usr/bin/python3: prefer it to whatever
# python3 comes first on PATH (a pyenv or virtualenv interpreter would build a module that its
# own numpy-less interpreter then runs). -DPython3_EXECUTABLE=... chooses another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter of the matrvo module")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

file(GLOB python_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO (the engine libraries it links are not LTO objects, and GCC's serial LTO
# link only warns and takes longer) and no stripping.
pybind11_add_module(matrvo_python MODULE NO_EXTRAS ${python_srcs})
# The module is static-linked against the engine (the layer libraries are position-independent).
target_link_libraries(matrvo_python PRIVATE matrvo_engine matrvo_warnings)
# Scenarios look for the shapes they name beside themselves first; this directory comes last,
# as with `sandbox run`.
target_compile_definitions(matrvo_python PRIVATE
  MATRVO_DEFAULT_SHAPES_DIR="${MATRVO_ASSETS_DIR}/shapes")
set_target_properties(matrvo_python PROPERTIES
  OUTPUT_NAME matrvo
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# Under the default prefix /usr/local this is /usr/local/lib/python3/dist-packages, which Debian's
# python3 searches; another prefix needs PYTHONPATH (docs/python.md).
set(MATRVO_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where cmake --install puts the matrvo module (relative to the prefix)")
if(MATRVO_INSTALL)
  install(TARGETS matrvo_python LIBRARY DESTINATION ${MATRVO_PYTHON_INSTALL_DIR})
endif()
