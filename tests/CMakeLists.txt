# One GoogleTest binary; every tests/test_*.cpp is part of it and each TEST is its own ctest case.
include(GoogleTest)
file(GLOB VDE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The fuzz harness too, so the saved fuzz regressions replay in the normal build.
add_executable(vde_tests ${VDE_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_harness.cpp)
# Tests reach into private headers (src/) to check components on their own.
target_include_directories(vde_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vde_tests PRIVATE vde_bench GTest::gtest GTest::gtest_main PkgConfig::ODE tomlplusplus::tomlplusplus)
target_compile_definitions(vde_tests PRIVATE VDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             VDE_BINARY_DIR="${PROJECT_BINARY_DIR}" dDOUBLE)
vde_warnings(vde_tests)
gtest_discover_tests(vde_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)
add_subdirectory(benchmarks)
if(VDE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The threaded-simulation and threaded-sweep tests on their own, for the ThreadSanitizer stage of
# .ci/run: building the whole suite under TSan would double that stage's time. Not part of `all`
# and not a ctest case of its own (vde_tests runs the same tests). The sweep runner's part of
# vde_bench (sweeps and the maneuvers a point runs) is compiled in, rather than vde_bench whole:
# the model comparison it leaves out is a third of vde_bench's build. That part adds about 60 s
# of compiler time (30 s of the stage on two cores); the sweep tests run in 1.5 s under TSan.
file(GLOB VDE_THREAD_TEST_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sweep/*.cpp
     ${PROJECT_SOURCE_DIR}/src/maneuvers/*.cpp)
add_executable(vde_thread_tests EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/test_threaded_simulation.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_threads.cpp ${VDE_THREAD_TEST_BENCH_SOURCES})
target_include_directories(vde_thread_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vde_thread_tests PRIVATE vde GTest::gtest GTest::gtest_main tomlplusplus::tomlplusplus Threads::Threads)
target_compile_definitions(vde_thread_tests PRIVATE VDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    VDE_BINARY_DIR="${PROJECT_BINARY_DIR}")
vde_warnings(vde_thread_tests)

# The soak of docs/reliability.md: a simulated hour of 20 vehicles, twice. Not in the normal run:
# configure with -DVDE_SOAK=ON, then `ctest -L soak` (or run build/tests/vde_soak SECONDS).
add_executable(vde_soak EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.cpp)
target_link_libraries(vde_soak PRIVATE vde)
vde_warnings(vde_soak)
if(VDE_SOAK)
  set_target_properties(vde_soak PROPERTIES EXCLUDE_FROM_ALL OFF)
  add_test(NAME soak COMMAND vde_soak 3600 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(soak PROPERTIES LABELS soak TIMEOUT 7200)
endif()

# The API reference (the vde_docs target) builds and documents the headers; a few seconds of
# doxygen. tools/install-deps.sh installs doxygen; without it the test reports itself skipped.
# With the consumer tests: .ci/run's sanitizer stages turn both off (the first stage ran them).
if(VDE_PACKAGE_TESTS)
  find_package(Doxygen QUIET)
  if(DOXYGEN_FOUND)
    add_test(NAME api_docs COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/api_docs.cmake)
    set_tests_properties(api_docs PROPERTIES TIMEOUT 300 LABELS package)
  else()
    add_test(NAME api_docs COMMAND ${CMAKE_COMMAND} -E echo "api_docs: doxygen not found (tools/install-deps.sh installs it)")
    set_tests_properties(api_docs PROPERTIES SKIP_REGULAR_EXPRESSION "doxygen not found" LABELS package)
  endif()
endif()

# find_package and add_subdirectory consumers (tests/package). They install the whole build, so
# they need the package's targets built and install rules generated.
if(VDE_PACKAGE_TESTS AND VDE_INSTALL)
  add_subdirectory(package)
endif()
