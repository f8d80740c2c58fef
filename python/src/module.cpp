// vde._vde: the compiled half of `import vde`; python/vde/__init__.py re-exports it.
#include "bindings.hpp"

PYBIND11_MODULE(_vde, m) {
    m.doc() = "VDE, the Vehicle Dynamics Engine: car physics on ODE (docs/python.md)";
    vde::python::bind_errors(m);
    vde::python::bind_files(m);
    vde::python::bind_simulation(m);
    vde::python::bind_records(m);
    vde::python::bind_bench(m);
    vde::python::bind_sweep(m);
    vde::python::bind_outputs(m);
    vde::python::bind_ai(m);
}
