# An outside project that embeds VDE, as an embedder would write it; tests/package/consume.cmake
# configures, builds and runs it against an installed VDE or a VDE source tree.
cmake_minimum_required(VERSION 3.25)
project(vde_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(VDE_CONSUMER_MODE "package" CACHE STRING "package (find_package) or subdirectory (add_subdirectory)")
if(VDE_CONSUMER_MODE STREQUAL "package")
  find_package(VDE 0.2 REQUIRED)
  add_executable(bench_app bench_app.cpp)
  target_link_libraries(bench_app PRIVATE VDE::vde_bench)
else()
  add_subdirectory(${VDE_SOURCE_DIR} vde EXCLUDE_FROM_ALL)
  # A subproject builds its libraries and nothing else, and leaves the build type alone.
  foreach(t vde_tests vde_cli vde_drive make_heightmap vde_python)
    if(TARGET ${t})
      message(FATAL_ERROR "VDE as a subproject defined ${t}: the demo, tools, tests, CLI and Python should be off")
    endif()
  endforeach()
  get_property(build_type_cached CACHE CMAKE_BUILD_TYPE PROPERTY VALUE)
  if(NOT "${build_type_cached}" STREQUAL "${VDE_CONSUMER_EXPECTED_BUILD_TYPE}")
    message(FATAL_ERROR "VDE as a subproject set CMAKE_BUILD_TYPE to '${build_type_cached}'")
  endif()
endif()

add_executable(app app.cpp)
target_link_libraries(app PRIVATE VDE::vde)
