# cmake --install of this build into a temporary prefix, then examples/ configured against that
# prefix alone with find_package(matrvo CONFIG), built, and run; the same program is also compiled
# with the flags of `pkg-config --cflags --libs matrvo`. It fails when a public header includes
# something that is not installed, when an exported target or the .pc misses a library, or when
# the example's two agents do not both reach their goals without overlapping; and the installed
# sandbox must run a scenario with the shapes of the install tree, not the source tree's.
if(NOT MATRVO_INSTALL)
  return()
endif()

# The engine's archives carry the instrumentation of a sanitizer or fuzzing build, whose runtime
# only the same flags link: the example is built with them too, so that the test holds there.
set(instrument "")
if(MATRVO_SANITIZE)
  string(APPEND instrument " -fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
if(MATRVO_FUZZ)
  string(APPEND instrument " -fsanitize=fuzzer-no-link")
endif()
string(STRIP "${instrument}" instrument)

add_test(NAME Install.ExampleBuildsAgainstTheInstallTree
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DCONFIG=$<CONFIG>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
          -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX=${CMAKE_CXX_COMPILER}
          -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
          -DCXX_FLAGS=${instrument}
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
          -DDATADIR=${CMAKE_INSTALL_DATADIR}
          -DBINDIR=${CMAKE_INSTALL_BINDIR}
          -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_example.cmake)
set_tests_properties(Install.ExampleBuildsAgainstTheInstallTree PROPERTIES LABELS install
  TIMEOUT 300)
