# `cmake --install build [--prefix DIR]`: the libraries, the public headers, the `vde` tool, the
# shipped data, a CMake package (find_package(VDE 0.2); VDE::vde, VDE::vde_bench) and vde.pc.
include(CMakePackageConfigHelpers)

set(VDE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/VDE CACHE STRING "Where VDEConfig.cmake is installed")

install(TARGETS vde vde_bench EXPORT VDETargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/public/vde DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
if(TARGET vde_cli)
  install(TARGETS vde_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The shipped cars, worlds and scenarios, so an installed `vde` has something to run.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/vehicles ${PROJECT_SOURCE_DIR}/worlds ${PROJECT_SOURCE_DIR}/scenarios
  DESTINATION ${CMAKE_INSTALL_DATADIR}/vde)

install(EXPORT VDETargets NAMESPACE VDE:: DESTINATION ${VDE_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VDEConfig.cmake.in
  ${PROJECT_BINARY_DIR}/VDEConfig.cmake INSTALL_DESTINATION ${VDE_INSTALL_CMAKEDIR} PATH_VARS CMAKE_INSTALL_DATADIR)
# Before 1.0 a minor version may change the API, so 0.2 accepts 0.2.x only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/VDEConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/VDEConfig.cmake ${PROJECT_BINARY_DIR}/VDEConfigVersion.cmake
  DESTINATION ${VDE_INSTALL_CMAKEDIR})

# pkg-config: a static libvde needs ODE, stb and toml++ on the link line too; a shared one has them
# as its own dependencies (Requires.private).
if(VDE_SHARED)
  set(VDE_PC_REQUIRES_PRIVATE "ode stb assimp tomlplusplus")
  set(VDE_PC_REQUIRES "")
else()
  set(VDE_PC_REQUIRES "ode stb assimp tomlplusplus")
  set(VDE_PC_REQUIRES_PRIVATE "")
endif()
# The prefix is found from the .pc file's own place, so `cmake --install --prefix DIR` works.
file(RELATIVE_PATH VDE_PC_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" VDE_PC_PREFIX "${VDE_PC_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/vde.pc.in ${PROJECT_BINARY_DIR}/vde.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/vde.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
