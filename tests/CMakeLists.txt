include(GoogleTest)
# One test executable per layer: tests/<layer>/*.cpp -> test_<layer>.
set(MATRVO_TEST_DEFS MATRVO_ASSETS_DIR="${MATRVO_ASSETS_DIR}"
    MATRVO_SHADERS_DIR="${MATRVO_SHADERS_DIR}" MATRVO_SANDBOX_EXE="$<TARGET_FILE:sandbox>"
    MATRVO_TEST_TMP_BASE="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    MATRVO_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions"
    MATRVO_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

function(matrvo_test layer)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${layer} ${srcs})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock matrvo_warnings)
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # A scratch directory per test (tests/test_tmp.hpp), since ctest runs tests in parallel.
  target_compile_definitions(test_${layer} PRIVATE ${MATRVO_TEST_DEFS} "MATRVO_TEST_TMP=matrvo_test_tmp()")
  target_compile_options(test_${layer} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/test_tmp.hpp)
  # Each test carries its layer as a label (`ctest -L world`), so CI can pick subsets by layer.
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${layer})
endfunction()

# Box2D: the oracle of the exact-contact tests.
matrvo_test(geometry matrvo_geometry box2d::box2d)
matrvo_test(shape matrvo_shape)
matrvo_test(steer matrvo_steer)
matrvo_test(world matrvo_world)
matrvo_test(sandbox matrvo_engine nlohmann_json::nlohmann_json)
if(TARGET test_sandbox)
  add_dependencies(test_sandbox sandbox)
  # The commands' pure helpers (header-only, e.g. cli/soak_check.hpp).
  target_include_directories(test_sandbox PRIVATE ${PROJECT_SOURCE_DIR}/sandbox)
endif()
if(TARGET matrvo_frontend)
  matrvo_test(frontend matrvo_frontend)
endif()

# The layer rule (engine/CMakeLists.txt), shown by the compiler.
add_subdirectory(layering)
# cmake --install into a temporary prefix, then the example built against it with find_package.
add_subdirectory(install)

# Google Benchmark kernels (not part of ctest: speed is measured, not asserted).
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(bench_srcs)
  add_executable(bench_kernels ${bench_srcs})
  target_link_libraries(bench_kernels PRIVATE matrvo_engine matrvo_bench_scenes benchmark::benchmark_main nanoflann::nanoflann
                        matrvo_warnings)
  target_compile_definitions(bench_kernels PRIVATE ${MATRVO_TEST_DEFS})
  set_target_properties(bench_kernels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

# libFuzzer targets (MATRVO_FUZZ, clang only; docs/fuzzing.md). Each runs as a ctest labelled
# `fuzz` for a bounded time on a fresh copy of its seed corpus in the build tree.
if(MATRVO_FUZZ)
  set(MATRVO_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz ctest runs its target")
  set(fuzz_targets fuzz_shape fuzz_scenario)
  if(TARGET matrvo_frontend)
    list(APPEND fuzz_targets fuzz_session)
  endif()
  foreach(t ${fuzz_targets})
    add_executable(${t} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${t}.cpp)
    target_link_libraries(${t} PRIVATE matrvo_engine matrvo_warnings)
    target_compile_definitions(${t} PRIVATE ${MATRVO_TEST_DEFS})
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
    string(REPLACE "fuzz_" "" name ${t})
    add_test(NAME ${t}
      COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${t}>
              -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name}
              -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}.dict
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz/${name}
              -DSECONDS=${MATRVO_FUZZ_SECONDS}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.cmake)
    # COST: started first, so that the longest single-threaded tests are not the tail of a
    # parallel ctest run on a machine without cost data (a fresh CI machine).
    set_tests_properties(${t} PROPERTIES LABELS fuzz TIMEOUT 900 COST 1000)
  endforeach()
  if(TARGET fuzz_session)
    target_link_libraries(fuzz_session PRIVATE matrvo_frontend)
  endif()
endif()

# The corpus of scenes nobody tuned for (label `corpus`; `ctest -L corpus`): generation, loading,
# and a fast subset that matrvo and matrvo-pre must complete without an exact collision.
file(GLOB corpus_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*.cpp)
if(corpus_srcs)
  add_executable(test_corpus ${corpus_srcs})
  target_link_libraries(test_corpus PRIVATE matrvo_engine nlohmann_json::nlohmann_json GTest::gtest_main
                        matrvo_warnings)
  target_include_directories(test_corpus PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_corpus PRIVATE ${MATRVO_TEST_DEFS} "MATRVO_TEST_TMP=matrvo_test_tmp()")
  target_compile_options(test_corpus PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/test_tmp.hpp)
  gtest_discover_tests(test_corpus DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS corpus)
endif()
add_subdirectory(python)
