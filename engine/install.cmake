# cmake --install: the five layer libraries and matrvo::engine with their public headers, a
# package config for find_package(matrvo CONFIG), matrvo.pc for pkg-config, and the shapes,
# scenarios and shaders under share/matrvo. examples/ is a program built against that tree, and
# tests/install installs into a temporary prefix and builds it there.

# The public headers are C++20 (std::span, defaulted comparisons): a requirement of every user of
# the engine, whether it links the installed targets or adds this project with add_subdirectory.
target_compile_features(matrvo_geometry INTERFACE cxx_std_20)

# A project that adds this one with add_subdirectory rarely wants our files in its own install.
option(MATRVO_INSTALL "Generate the install rules" ${MATRVO_TOP_LEVEL})
if(NOT MATRVO_INSTALL)
  return()
endif()

include(CMakePackageConfigHelpers)

set(MATRVO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/matrvo)
set(MATRVO_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/matrvo)

# Only the layers' public headers (engine/include/matrvo) are installed, flat in include/matrvo;
# the internal engine/<layer>/ headers stay behind, and no public header includes one.
# matrvo_geometry_cgal needs no rule: its objects are inside libmatrvo_geometry.a.
install(TARGETS matrvo_geometry matrvo_shape matrvo_steer matrvo_scenario matrvo_world
                matrvo_engine
  EXPORT matrvoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/matrvo)

# The libraries are static, so whoever links them links what their objects call into: CGAL's
# GMP and MPFR (the exact kernels of the convex partition and the CTMAT triangulation). The build
# keeps CGAL out of the exported interface ($<BUILD_INTERFACE:...> in engine/CMakeLists.txt); the
# installed matrvo::geometry, last in the link order, names it link-only, so no CGAL compile flag
# (-frounding-math) reaches the consumer's sources.
target_link_libraries(matrvo_geometry INTERFACE $<INSTALL_INTERFACE:$<LINK_ONLY:CGAL::CGAL>>)

install(EXPORT matrvoTargets
  NAMESPACE matrvo::
  DESTINATION ${MATRVO_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/matrvoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/matrvoConfig.cmake
  INSTALL_DESTINATION ${MATRVO_INSTALL_CMAKEDIR}
  PATH_VARS MATRVO_INSTALL_DATADIR)
# The public API only grows within a major version (a removal or a changed signature bumps it),
# so any later release of the same major serves a request; AnyNewerVersion would also accept the
# next major, which is exactly the release that may break the caller.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/matrvoConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/matrvoConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/matrvoConfigVersion.cmake
  DESTINATION ${MATRVO_INSTALL_CMAKEDIR})

# matrvo.pc finds its prefix from its own location (${pcfiledir}), so that the tree still works
# when installed with `cmake --install --prefix` somewhere other than CMAKE_INSTALL_PREFIX.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(MATRVO_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(MATRVO_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(MATRVO_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH up "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
  string(REGEX REPLACE "/$" "" up "${up}")
  set(MATRVO_PC_PREFIX "\${pcfiledir}/${up}")
  set(MATRVO_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(MATRVO_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/matrvo.pc.in ${CMAKE_CURRENT_BINARY_DIR}/matrvo.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/matrvo.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The data the sandbox and the tests read: shape outlines, scenarios, recorded editor sessions
# and the editor's shaders.
install(DIRECTORY ${MATRVO_ASSETS_DIR}/shapes ${MATRVO_ASSETS_DIR}/scenarios
                  ${MATRVO_ASSETS_DIR}/sessions
  DESTINATION ${MATRVO_INSTALL_DATADIR})
install(DIRECTORY ${MATRVO_SHADERS_DIR}/
  DESTINATION ${MATRVO_INSTALL_DATADIR}/shaders)
