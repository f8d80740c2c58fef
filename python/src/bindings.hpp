// The parts of the _vde module, one file each; module.cpp calls them in order.
#pragma once

#include <pybind11/pybind11.h>

namespace vde::python {

void bind_errors(pybind11::module_& m);     // FileError, SimulationError
void bind_files(pybind11::module_& m);      // settings types and the file loaders
void bind_simulation(pybind11::module_& m); // Simulation, inputs, state
void bind_records(pybind11::module_& m);    // telemetry as NumPy arrays, run_scenario
void bind_bench(pybind11::module_& m);      // maneuvers, compare, validate
void bind_sweep(pybind11::module_& m);      // sweeps
void bind_outputs(pybind11::module_& m);    // the terrain mesh, the telemetry CSV writer
void bind_ai(pybind11::module_& m);         // paths, the path follower, DriverInputs (after Simulation)

} // namespace vde::python
