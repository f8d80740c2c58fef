// Telemetry as NumPy arrays: Simulation.record(id, steps, every) steps and samples in C++, and
// run_scenario plays a scenario file with its telemetry collected the same way (and, with csv=,
// written to the CSV of `vde run --out` too).
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "recorder.hpp"
#include "vde/files.hpp"
#include "vde/scenario.hpp"
#include "vde/simulation.hpp"
#include "vde/telemetry.hpp"

namespace py = pybind11;

namespace vde::python {

namespace {

py::dict summary_dict(const RunSummary& s) {
    py::dict d;
    d["scenario"] = s.scenario_name;
    d["vehicle"] = s.vehicle_name;
    d["world"] = s.world_name;
    d["model"] = model_name(s.model);
    d["step_s"] = s.step_s;
    d["steps"] = s.steps;
    d["wall_time_s"] = s.wall_time_s;
    d["duration_s"] = s.duration_s;
    d["distance_m"] = s.distance_m;
    d["max_speed_kmh"] = s.max_speed_kmh;
    d["final_speed_kmh"] = s.final_speed_kmh;
    d["final_displacement_m"] = s.final_displacement_m;
    d["final_yaw_deg"] = s.final_yaw_deg;
    d["max_engine_rpm"] = s.max_engine_rpm;
    d["final_gear"] = s.final_gear;
    d["gears_used"] = s.gears_used;
    d["max_lateral_accel_m_s2"] = s.max_lateral_accel_m_s2;
    d["max_longitudinal_accel_m_s2"] = s.max_longitudinal_accel_m_s2;
    d["max_deceleration_m_s2"] = s.max_deceleration_m_s2;
    d["max_abs_roll_deg"] = s.max_abs_roll_deg;
    d["max_abs_pitch_deg"] = s.max_abs_pitch_deg;
    d["time_0_100_kmh_s"] = s.time_0_100_kmh_s;
    d["quarter_mile_s"] = s.quarter_mile_s;
    d["stop_time_s"] = s.stop_time_s;
    d["stop_distance_m"] = s.stop_distance_m;
    return d;
}

// Every row to two sinks: the arrays and the CSV file.
class Tee final : public TelemetrySink {
public:
    Tee(TelemetrySink& a, TelemetrySink& b) : a_(a), b_(b) {}
    void write(const VehicleState& s, const DriverInputs& in) override {
        a_.write(s, in);
        b_.write(s, in);
    }

private:
    TelemetrySink& a_;
    TelemetrySink& b_;
};

} // namespace

void bind_records(py::module_& m) {
    auto sim = py::reinterpret_borrow<py::class_<Simulation>>(m.attr("Simulation"));
    sim.def(
        "record",
        [](Simulation& s, VehicleId id, long long steps, long long every) {
            if (steps < 0 || every < 1) throw std::invalid_argument("record needs steps >= 0 and every >= 1");
            Recorder r;
            {
                py::gil_scoped_release free_python;
                for (long long k = 1; k <= steps; ++k) {
                    s.step();
                    if (k % every == 0) r.add(s.state(id));
                }
            }
            return r.arrays();
        },
        py::arg("id"), py::arg("steps"), py::arg("every") = 1,
        "Steps `steps` times and returns the car's state every `every` steps as {channel: numpy array}");

    m.def(
        "run_scenario",
        [](const Scenario& scenario, const std::string& model, bool telemetry, const std::string& csv_path) {
            Recorder r;
            r.with_inputs = true;
            RunOptions o;
            o.model = parse_model(model);
            // The file `vde run --out` writes, with a group of columns per wheel of the car.
            std::unique_ptr<CsvTelemetryWriter> csv;
            if (!csv_path.empty())
                csv = std::make_unique<CsvTelemetryWriter>(csv_path, load_vehicle(scenario.vehicle_path).wheel_count());
            std::optional<Tee> both;
            if (csv) both.emplace(r, *csv);
            TelemetrySink* sink = csv ? static_cast<TelemetrySink*>(&*both) : telemetry ? &r : nullptr;
            std::optional<RunSummary> s;
            {
                py::gil_scoped_release free_python;
                s = run_scenario(scenario, o, sink);
                if (csv) csv->close();
            }
            py::dict out;
            out["summary"] = summary_dict(*s);
            out["telemetry"] = telemetry ? py::object(r.arrays()) : py::object(py::none());
            return out;
        },
        py::arg("scenario"), py::kw_only(), py::arg("model") = "ode", py::arg("telemetry") = true, py::arg("csv") = "",
        "Plays a scenario: {'summary': {...}, 'telemetry': {channel: numpy array} at its telemetry rate}; csv=PATH "
        "also writes the telemetry CSV of `vde run --out`");
}

} // namespace vde::python
