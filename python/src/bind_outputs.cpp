// What a program draws or saves: the terrain's triangles as NumPy arrays (the very triangles the
// wheels touch, vde/terrain_mesh.hpp) and the telemetry CSV writer of `vde run --out`
// (vde/telemetry.hpp), so a Python loop writes the same file the C++ tools do.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "vde/telemetry.hpp"
#include "vde/terrain_mesh.hpp"

namespace py = pybind11;

namespace vde::python {

namespace {

py::dict mesh_dict(const TerrainMesh& mesh) {
    const auto n = static_cast<py::ssize_t>(mesh.vertices.size());
    py::array_t<double> vertices({n, py::ssize_t{3}});
    auto v = vertices.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
        const Vec3& p = mesh.vertices[static_cast<std::size_t>(i)];
        v(i, 0) = p.x;
        v(i, 1) = p.y;
        v(i, 2) = p.z;
    }
    const auto t = static_cast<py::ssize_t>(mesh.indices.size() / 3);
    py::array_t<std::uint32_t> triangles({t, py::ssize_t{3}});
    std::copy(mesh.indices.begin(), mesh.indices.begin() + 3 * t, triangles.mutable_data());
    py::dict d;
    d["vertices"] = vertices;   // (columns·rows, 3), world frame, m
    d["triangles"] = triangles; // (triangles, 3) vertex indices, anticlockwise seen from above
    d["columns"] = mesh.columns;
    d["rows"] = mesh.rows;
    d["min_height_m"] = mesh.min_height_m;
    d["max_height_m"] = mesh.max_height_m;
    d["unbounded"] = mesh.unbounded;
    return d;
}

// The writer with Python's file manners: write() after close() is a ValueError, and a second
// close() does nothing (the C++ writer would report a closed stream as a failed write).
class TelemetryCsv {
public:
    TelemetryCsv(const std::string& path, int wheel_count) {
        if (wheel_count < 1 || wheel_count > 10)
            throw std::invalid_argument("wheel_count must be in [1, 10], got " + std::to_string(wheel_count));
        writer_ = std::make_unique<CsvTelemetryWriter>(path, wheel_count);
        path_ = path;
    }
    void write(const VehicleState& state, const DriverInputs& inputs) {
        if (!writer_) throw std::invalid_argument("the telemetry file " + path_ + " is closed");
        writer_->write(state, inputs);
        rows_ = writer_->rows();
    }
    void close() {
        if (!writer_) return;
        const std::unique_ptr<CsvTelemetryWriter> w = std::move(writer_); // closed even when close() throws
        w->close();
    }
    std::size_t rows() const { return rows_; }

private:
    std::unique_ptr<CsvTelemetryWriter> writer_;
    std::string path_;
    std::size_t rows_ = 0;
};

} // namespace

void bind_outputs(py::module_& m) {
    m.def(
        "terrain_mesh",
        [](const WorldSettings& world, double plane_extent_m) {
            if (!(plane_extent_m > 0.0)) throw std::invalid_argument("plane_extent_m must be > 0 m");
            std::optional<TerrainMesh> mesh;
            {
                py::gil_scoped_release free_python;
                mesh = terrain_mesh(world, plane_extent_m);
            }
            return mesh_dict(*mesh);
        },
        py::arg("world"), py::kw_only(), py::arg("plane_extent_m") = 4000.0,
        "The terrain's triangles, the ones the wheels touch: {'vertices': (n, 3) array in m, 'triangles': (t, 3) "
        "vertex indices, 'columns', 'rows', 'min_height_m', 'max_height_m', 'unbounded'} (a plane's is a square of "
        "plane_extent_m, m)");

    py::class_<TelemetryCsv>(m, "TelemetryCsv",
                                   "The telemetry CSV of `vde run --out`: a row per write(), numbers in their shortest "
                                   "exact form (vde/telemetry.hpp)")
        .def(py::init<const std::string&, int>(), py::arg("path"), py::arg("wheel_count") = 4,
             "Creates the file (FileError when it cannot) with a group of wheel columns per wheel")
        .def(
            "write",
            [](TelemetryCsv& w, const VehicleState& state, double throttle, double brake, double steering) {
                DriverInputs in;
                in.throttle = throttle;
                in.brake = brake;
                in.steering = steering;
                w.write(state, in);
            },
            py::arg("state"), py::kw_only(), py::arg("throttle") = 0.0, py::arg("brake") = 0.0, py::arg("steering") = 0.0,
            "Writes one row: the state and the inputs that drove it (pedals 0..1, steering -1..1)")
        .def("close", &TelemetryCsv::close, "Flushes; FileError if any write failed (a full disk)")
        .def_property_readonly("rows", &TelemetryCsv::rows)
        .def_static("columns", &CsvTelemetryWriter::columns, py::arg("wheel_count") = 4, "The header's column names")
        .def("__enter__", [](TelemetryCsv& w) -> TelemetryCsv& { return w; },
             py::return_value_policy::reference_internal)
        .def("__exit__", [](TelemetryCsv& w, const py::object& type, const py::object&, const py::object&) {
            // Closing on the way out of an exception would hide it behind a second one.
            if (type.is_none()) w.close();
        });
}

} // namespace vde::python
