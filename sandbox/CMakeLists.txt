# The sandbox executable: CLI subcommands (cli/), and the OSMesa/ImGui front end (render/, ui/),
# built when MATRVO_BUILD_FRONTEND is on (the CLI sees it as MATRVO_WITH_FRONTEND).

# The benchmark scenes (lattice, ring, mixed shapes) for `sandbox bench`, `sandbox soak` and the
# Google Benchmark kernels in tests/bench: not part of the engine library.
add_library(matrvo_bench_scenes STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_scenes.cpp)
target_include_directories(matrvo_bench_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(matrvo_bench_scenes PUBLIC matrvo_steer PRIVATE matrvo_warnings)

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sandbox ${cli_srcs})
target_include_directories(sandbox PRIVATE ${PROJECT_SOURCE_DIR}/sandbox)
target_link_libraries(sandbox PRIVATE matrvo_engine matrvo_bench_scenes CLI11::CLI11 matrvo_warnings)
# The shipped data (sandbox/shipped_dirs.hpp): the source tree's, or the install tree's,
# found from the executable's directory by this relative path.
file(RELATIVE_PATH MATRVO_INSTALL_DATA_FROM_BIN /p/${CMAKE_INSTALL_BINDIR}
     /p/${CMAKE_INSTALL_DATADIR}/matrvo)
set(MATRVO_DATA_DEFS MATRVO_ASSETS_DIR="${MATRVO_ASSETS_DIR}"
    MATRVO_SHADERS_DIR="${MATRVO_SHADERS_DIR}"
    MATRVO_INSTALL_DATA_FROM_BIN="${MATRVO_INSTALL_DATA_FROM_BIN}")
target_compile_definitions(sandbox PRIVATE MATRVO_WITH_FRONTEND=$<BOOL:${MATRVO_BUILD_FRONTEND}>
  ${MATRVO_DATA_DEFS})
set_target_properties(sandbox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Charts of run, audit and bench (--plot FILE.svg|png, cli/plot_*.cpp): cairo's SVG and image
# surfaces, so that one drawing code makes both formats.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(sandbox PRIVATE PkgConfig::CAIRO)

if(MATRVO_BUILD_FRONTEND)
  find_package(SDL2 REQUIRED CONFIG)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  file(GLOB_RECURSE fe_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
  if(fe_srcs)
    # An object library so that the front end can also be linked into its tests; its commands
    # register themselves with the CLI at static-initialisation time.
    add_library(matrvo_frontend OBJECT ${fe_srcs})
    target_include_directories(matrvo_frontend PUBLIC ${PROJECT_SOURCE_DIR}/sandbox)
    # Never libGL/libOpenGL beside OSMesa: every gl call would silently do nothing.
    target_compile_definitions(matrvo_frontend PUBLIC GL_GLEXT_PROTOTYPES ${MATRVO_DATA_DEFS})
    target_link_libraries(matrvo_frontend PUBLIC matrvo_engine CLI11::CLI11 SDL2::SDL2
      PkgConfig::IMGUI PkgConfig::OSMESA PkgConfig::STB PRIVATE matrvo_warnings)
    target_link_libraries(sandbox PRIVATE matrvo_frontend)
  endif()
endif()

# cmake --install puts the sandbox beside the libraries, and its data under share/matrvo
# (engine/install.cmake), where shipped_dirs.hpp finds it from the executable.
if(MATRVO_INSTALL)
  install(TARGETS sandbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
