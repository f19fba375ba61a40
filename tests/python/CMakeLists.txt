# The matrvo Python module's tests (label `python`): one ctest per test_*.py, run with
# `python3 -m unittest` against the module in ${PROJECT_BINARY_DIR}/python. The CLI's path goes
# in MATRVO_SANDBOX_EXE, so that the tests can compare the module's dicts with `sandbox --json`.
if(NOT TARGET matrvo_python)
  return()
endif()
# Not under AddressSanitizer: the module is dlopen'ed by an uninstrumented python3, and the ASan
# runtime must then be loaded first (LD_PRELOAD=libasan.so), which ctest here does not arrange.
if(MATRVO_SANITIZE)
  return()
endif()

file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    LABELS python
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MATRVO_SANDBOX_EXE=$<TARGET_FILE:sandbox>;MATRVO_ASSETS_DIR=${MATRVO_ASSETS_DIR}")
endforeach()
