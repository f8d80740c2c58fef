// Hands a command to the Python package (python/vde): `vde sweep --dask` runs on a Dask cluster
// through `python3 -m vde sweep`, since Dask's client is Python. The interpreter is the one the
// bindings were built for; the package is found beside this executable (the build tree's
// python/, or the install's Python folder), so no PYTHONPATH has to be set by hand.
#pragma once

#include <string>
#include <vector>

namespace vde::cli {

// Where the handoff looked and what it found. Empty interpreter or package_dir: not found, and
// problem says why and what to do.
struct PythonPackage {
    std::string interpreter;  // e.g. /usr/bin/python3
    std::string package_dir;  // the folder holding vde/__init__.py and vde/_vde*.so
    std::string problem;
};

// VDE_PYTHON (an interpreter) and VDE_PYTHONPATH (a folder holding vde/) override the built-in
// choices.
PythonPackage find_python_package();

// Replaces this process with `interpreter -m vde ARGS...`, the package's folder first on
// PYTHONPATH. Returns only when that fails, with the reason.
std::string exec_python_module(const PythonPackage& package, const std::vector<std::string>& args);

} // namespace vde::cli
