# Builds tests/package/consumer against VDE the way an embedder would, runs it and checks what it
# prints. Run by ctest as `cmake -P consume.cmake` with:
#   MODE       package: `cmake --install` the build into WORK/prefix, then find_package(VDE) and
#                       pkg-config (vde.pc) against it
#              subdirectory: add_subdirectory(SOURCE_DIR) from the consumer's own build
#   BUILD_DIR  VDE's build folder (package mode installs from it)
#   SOURCE_DIR VDE's source folder
#   WORK       a scratch folder, emptied first
#   CXX        the C++ compiler VDE was built with
#   PYTHON     (optional) the interpreter the bindings were built for; PYTHON_DIR, where they install
cmake_minimum_required(VERSION 3.25)
foreach(v MODE BUILD_DIR SOURCE_DIR WORK CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consume.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " line "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${line}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# The car must have left the line: 3 s of full throttle from rest is well past 40 km/h in first
# or second for the Corvette (0-100 km/h in about 4.8 s), and a build that links but does not
# simulate prints 0.
function(check_app_output text what)
  string(REGEX MATCH "consumer: 3\\.0 s, ([0-9.]+) km/h, gear ([0-9]+)" m "${text}")
  if(NOT m)
    message(FATAL_ERROR "${what}: unexpected output: '${text}'")
  endif()
  if(CMAKE_MATCH_1 LESS 40 OR CMAKE_MATCH_1 GREATER 120 OR CMAKE_MATCH_2 LESS 1)
    message(FATAL_ERROR "${what}: implausible run: '${m}'")
  endif()
  message(STATUS "${what}: ${m}")
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(vehicle ${SOURCE_DIR}/vehicles/corvette_c5.toml)
set(world ${SOURCE_DIR}/worlds/flat.toml)
set(generator_args -DCMAKE_CXX_COMPILER=${CXX})

if(MODE STREQUAL "package")
  set(prefix ${WORK}/prefix)
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  foreach(f include/vde/simulation.hpp include/vde/maneuvers.hpp share/vde/vehicles/corvette_c5.toml)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "cmake --install did not install ${f}")
    endif()
  endforeach()
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${WORK}/build ${generator_args}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DVDE_CONSUMER_MODE=package)
  run(${CMAKE_COMMAND} --build ${WORK}/build -j2)
  # The data the package installed, found through VDE_DATA_DIR's folder layout.
  run(${WORK}/build/app ${prefix}/share/vde/vehicles/corvette_c5.toml ${prefix}/share/vde/worlds/flat.toml)
  check_app_output("${run_output}" "find_package")
  run(${WORK}/build/bench_app)
  if(NOT run_output MATCHES "^bench: accel topspeed brake skidpad coastdown stepsteer lanechange \\(track g 9\\.81\\)")
    message(FATAL_ERROR "bench_app: unexpected output '${run_output}'")
  endif()

  # The Python package, from the prefix alone (not the build tree).
  if(PYTHON)
    set(ENV{PYTHONPATH} "${prefix}/${PYTHON_DIR}")
    # A script file: a ; in `python -c "..."` would split the CMake argument.
    file(WRITE ${WORK}/import_vde.py "import vde\nprint(vde.__file__)\nprint(vde.load_vehicle('${vehicle}').name)\n")
    run(${PYTHON} ${WORK}/import_vde.py)
    if(NOT run_output MATCHES "^${prefix}/" OR NOT run_output MATCHES "Corvette")
      message(FATAL_ERROR "the installed Python package did not import from the prefix: '${run_output}'")
    endif()
    message(STATUS "python: ${run_output}")

    # The installed `vde sweep --dask` finds the installed package beside it (bin/../PYTHON_DIR)
    # and hands the run to it: with a dask that fails to import first on PYTHONPATH, the error is
    # Python's about Dask, not the tool's about a missing package.
    foreach(m dask distributed)
      file(WRITE ${WORK}/nodask/${m}/__init__.py "raise ImportError('no ${m} (consumer test)')\n")
    endforeach()
    file(WRITE ${WORK}/sweep.toml "[run]\nmaneuver = \"brake\"\nmodel = \"analytic\"\nvehicle = \"${vehicle}\"\n"
               "[[parameters]]\nkey = \"vehicle.brakes.max_torque_nm\"\nvalues = [3000]\n")
    set(ENV{PYTHONPATH} "${WORK}/nodask")
    execute_process(COMMAND ${prefix}/bin/vde sweep ${WORK}/sweep.toml --dask tcp://127.0.0.1:9 --out ${WORK}/sweep.csv
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    unset(ENV{PYTHONPATH})
    string(FIND "${err}" "--dask needs Dask distributed" at)
    if(NOT rc EQUAL 2 OR at EQUAL -1)
      message(FATAL_ERROR "the installed vde sweep --dask did not reach the installed package (${rc}):\n${out}\n${err}")
    endif()
    message(STATUS "vde sweep --dask: the installed tool found the installed package")
  endif()

  # pkg-config: the same program compiled by hand with vde.pc's flags.
  file(GLOB pc_dirs ${prefix}/lib*/pkgconfig ${prefix}/lib/*/pkgconfig)
  set(ENV{PKG_CONFIG_PATH} "${pc_dirs}")
  run(pkg-config --cflags --libs vde)
  string(STRIP "${run_output}" pc_flags)
  separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
  run(${CXX} -std=c++20 ${SOURCE_DIR}/tests/package/consumer/app.cpp ${pc_flags} -o ${WORK}/app_pc)
  run(${WORK}/app_pc ${vehicle} ${world})
  check_app_output("${run_output}" "pkg-config")
elseif(MODE STREQUAL "subdirectory")
  # No build type: the quickest compile (-O0, no -g), and the check that VDE does not set one.
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${WORK}/build ${generator_args}
      -DVDE_CONSUMER_MODE=subdirectory -DVDE_SOURCE_DIR=${SOURCE_DIR} -DVDE_CONSUMER_EXPECTED_BUILD_TYPE=)
  run(${CMAKE_COMMAND} --build ${WORK}/build --target app -j2)
  run(${WORK}/build/app ${vehicle} ${world})
  check_app_output("${run_output}" "add_subdirectory")
else()
  message(FATAL_ERROR "consume.cmake: MODE must be package or subdirectory, not '${MODE}'")
endif()
