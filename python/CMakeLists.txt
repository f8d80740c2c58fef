# `import vde`: pybind11 bindings over the public API (docs/python.md). The package is laid out in
# build/python/vde (the compiled _vde module beside __init__.py), so PYTHONPATH=build/python
# imports it from the build tree; `cmake --install` puts it in VDE_PYTHON_INSTALL_DIR.
pybind11_add_module(vde_python MODULE
  src/module.cpp src/bind_errors.cpp src/bind_files.cpp src/bind_simulation.cpp src/bind_records.cpp src/recorder.cpp
  src/bind_bench.cpp src/bind_sweep.cpp src/bind_outputs.cpp src/bind_ai.cpp)
set_target_properties(vde_python PROPERTIES OUTPUT_NAME _vde LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/vde)
target_link_libraries(vde_python PRIVATE vde_bench)
# src/ for the sweep journal (src/sweep/sweep_journal.hpp): the Dask runner keeps the journal in
# the client, in the same format as `vde sweep`'s.
target_include_directories(vde_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
vde_warnings(vde_python)

# `vde sweep --dask` runs `python3 -m vde sweep` (src/cli/python_handoff.cpp): it needs the
# interpreter these bindings are for, and where the package sits relative to an installed `vde`.
if(TARGET vde_cli)
  cmake_path(ABSOLUTE_PATH VDE_PYTHON_INSTALL_DIR BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE vde_py_abs)
  cmake_path(ABSOLUTE_PATH CMAKE_INSTALL_BINDIR BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE vde_bin_abs)
  file(RELATIVE_PATH vde_py_rel ${vde_bin_abs} ${vde_py_abs})
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/cli/python_handoff.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/src APPEND PROPERTY
               COMPILE_DEFINITIONS VDE_PYTHON_EXECUTABLE="${Python_EXECUTABLE}" VDE_PYTHON_RELATIVE_DIR="${vde_py_rel}")
endif()

file(GLOB VDE_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vde/*.py)
foreach(f ${VDE_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/vde/${name} COPYONLY)
endforeach()

if(VDE_INSTALL)
  install(TARGETS vde_python LIBRARY DESTINATION ${VDE_PYTHON_INSTALL_DIR}/vde)
  install(FILES ${VDE_PYTHON_FILES} DESTINATION ${VDE_PYTHON_INSTALL_DIR}/vde)
endif()

# pytest from ctest, with Debian's interpreter (the one pybind11 built for). The Dask tests start a
# scheduler and two workers on loopback; they skip themselves without python3-distributed.
if(VDE_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE vde_pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(vde_pytest_missing)
    message(WARNING "${Python_EXECUTABLE} has no pytest or numpy (python3-pytest, python3-numpy): "
                    "the Python tests are not registered")
  else()
    add_test(NAME python_tests
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # Two Dask workers and two-thread sweeps: both of ctest -j2's slots.
    set_tests_properties(python_tests PROPERTIES TIMEOUT 600 PROCESSORS 2 LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VDE_SOURCE_DIR=${PROJECT_SOURCE_DIR};VDE_BINARY_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
