# Every dependency is a Debian 12 package; tools/install-deps.sh installs the missing ones.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Static collision meshes of world objects (OBJ, glTF, FBX).
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(tomlplusplus 3 REQUIRED)
# The libraries need only ODE, stb, assimp and toml++; CLI11 is for the `vde` tool and the demo.
if(VDE_BUILD_CLI OR VDE_BUILD_DEMO)
  find_package(CLI11 QUIET CONFIG)
  if(NOT CLI11_FOUND AND NOT TARGET CLI11::CLI11)
    find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
    add_library(CLI11::CLI11 INTERFACE IMPORTED)
    target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
  endif()
endif()
if(VDE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# std::thread for the sweep runner (vde_bench).
find_package(Threads REQUIRED)
include(GNUInstallDirs)
