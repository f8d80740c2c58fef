// AI drivers from Python (vde/ai.hpp, docs/ai.md): paths (a track file, a world's road, points),
// the path follower, the DriverInputs it returns, and Simulation.drive(), which lets a driver
// steer a car for many steps in C++ without returning to Python in between.
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "vde/ai.hpp"
#include "vde/simulation.hpp"

namespace py = pybind11;

namespace vde::python {

void bind_ai(py::module_& m) {
    py::class_<DriverInputs>(m, "DriverInputs", "A driver's inputs for one step (vde/driver_inputs.hpp)")
        .def(py::init([](double throttle, double brake, double clutch, double steering, double handbrake, int gear,
                         bool automatic, bool auto_clutch) {
                 DriverInputs in;
                 in.throttle = throttle;
                 in.brake = brake;
                 in.clutch = clutch;
                 in.steering = steering;
                 in.handbrake = handbrake;
                 in.gear = gear;
                 in.automatic = automatic;
                 in.auto_clutch = auto_clutch;
                 return in;
             }),
             py::kw_only(), py::arg("throttle") = 0.0, py::arg("brake") = 0.0, py::arg("clutch") = 0.0,
             py::arg("steering") = 0.0, py::arg("handbrake") = 0.0, py::arg("gear") = 0, py::arg("automatic") = false,
             py::arg("auto_clutch") = true)
        .def_readwrite("throttle", &DriverInputs::throttle, "0..1")
        .def_readwrite("brake", &DriverInputs::brake, "0..1")
        .def_readwrite("clutch", &DriverInputs::clutch, "pedal: 0 engaged, 1 fully disengaged")
        .def_readwrite("steering", &DriverInputs::steering, "-1..1, positive steers left")
        .def_readwrite("handbrake", &DriverInputs::handbrake, "0..1")
        .def_readwrite("gear", &DriverInputs::gear, "-1 reverse, 0 neutral, 1..n forward")
        .def_readwrite("automatic", &DriverInputs::automatic)
        .def_readwrite("auto_clutch", &DriverInputs::auto_clutch)
        .def("__repr__", [](const DriverInputs& in) {
            return "DriverInputs(throttle=" + std::to_string(in.throttle) + ", brake=" + std::to_string(in.brake) +
                   ", steering=" + std::to_string(in.steering) + ", gear=" + std::to_string(in.gear) + ")";
        });

    py::class_<DrivePath>(m, "DrivePath", "A centre line with a width: a track, a road, a lane (vde/ai.hpp)")
        .def(py::init([](const std::vector<std::pair<double, double>>& points, double width_m, bool closed,
                         double spacing_m) {
                 std::vector<PlanePoint> p;
                 for (const auto& [x, y] : points) p.push_back({x, y});
                 return DrivePath(p, width_m, closed, spacing_m);
             }),
             py::arg("points"), py::arg("width_m"), py::kw_only(), py::arg("closed") = false, py::arg("spacing_m") = 1.0,
             "Through points [(x, y), ...] in m, a Catmull-Rom spline resampled every spacing_m (m)")
        .def_property_readonly("length_m", &DrivePath::length_m)
        .def_property_readonly("width_m", &DrivePath::width_m)
        .def_property_readonly("closed", &DrivePath::closed)
        .def(
            "point_at", [](const DrivePath& p, double s) { const PlanePoint q = p.point_at(s); return py::make_tuple(q.x_m, q.y_m); },
            py::arg("station_m"), "(x, y) of the centre line at a station, m")
        .def("heading_at", &DrivePath::heading_at, py::arg("station_m"), "rad")
        .def(
            "locate",
            [](const DrivePath& p, double x, double y) {
                const PathLocation l = p.locate({x, y});
                py::dict d;
                d["station_m"] = l.station_m;
                d["offset_m"] = l.offset_m;
                d["heading_rad"] = l.heading_rad;
                return d;
            },
            py::arg("x"), py::arg("y"), "The nearest centre-line point: {'station_m', 'offset_m' (left +), 'heading_rad'}");
    m.def("load_track", &load_track, py::arg("path"), "A track file (docs/ai.md) as a DrivePath");
    m.def("road_path", &road_path, py::arg("world"), py::arg("road"), "A world road's centre line as a DrivePath");

    py::class_<PathFollower>(m, "PathFollower", "An AI driver that follows a path at a share of the grip limit")
        .def(py::init([](const DrivePath& path, const VehicleSettings& vehicle, const WorldSettings& world,
                         double limit_fraction, double max_speed_m_s) {
                 PathFollowerSettings s;
                 s.speed.limit_fraction = limit_fraction;
                 s.speed.max_speed_m_s = max_speed_m_s;
                 return PathFollower(path, vehicle, world, s);
             }),
             py::arg("path"), py::arg("vehicle"), py::arg("world"), py::kw_only(),
             py::arg("limit_fraction") = SpeedProfileSettings{}.limit_fraction,
             py::arg("max_speed_m_s") = SpeedProfileSettings{}.max_speed_m_s,
             "limit_fraction: share of the friction limit used in bends, (0, 1]; max_speed_m_s: never faster, m/s")
        .def("drive", &PathFollower::drive, py::arg("state"), py::arg("dt_s"),
             "The inputs for the next dt_s (s) from the car's state")
        .def_property_readonly("target_speed_m_s", &PathFollower::target_speed_m_s)
        .def_property_readonly("station_m", [](const PathFollower& f) { return f.location().station_m; })
        .def_property_readonly("offset_m", [](const PathFollower& f) { return f.location().offset_m; })
        .def("set_speed_cap", &PathFollower::set_speed_cap, py::arg("cap_m_s"), "Caps the target speed, m/s")
        .def("reset", &PathFollower::reset, "Forgets the integrators and the search hint (after a teleport)");

    auto sim = py::reinterpret_borrow<py::class_<Simulation>>(m.attr("Simulation"));
    sim.def(
           "set_inputs", [](Simulation& s, VehicleId id, const DriverInputs& in) { s.set_inputs(id, in); },
           py::arg("id"), py::arg("inputs"), "Inputs as a DriverInputs (what an AI driver returns)")
        .def(
            "drive",
            [](Simulation& s, VehicleId id, PathFollower& driver, long long steps, long long every) {
                if (steps < 0 || every < 1) throw std::invalid_argument("drive needs steps >= 0 and every >= 1");
                py::gil_scoped_release free_python;
                for (long long k = 0; k < steps; ++k) {
                    if (k % every == 0) s.set_inputs(id, driver.drive(s.state(id), s.step_size() * static_cast<double>(every)));
                    s.step();
                }
            },
            py::arg("id"), py::arg("driver"), py::arg("steps"), py::kw_only(), py::arg("every") = 1,
            "Steps `steps` times with the driver choosing the car's inputs every `every` steps, all in C++");
}

} // namespace vde::python
