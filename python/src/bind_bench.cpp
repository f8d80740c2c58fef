// The test bench as functions returning plain dicts: maneuvers, the model comparison and the
// validation against published figures. Each runs with the GIL released.
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "vde/compare.hpp"
#include "vde/files.hpp"
#include "vde/maneuvers.hpp"
#include "vde/scenario.hpp"
#include "vde/validation.hpp"

namespace py = pybind11;

namespace vde::python {

namespace {

py::dict maneuver_dict(const ManeuverResult& r) {
    py::dict d;
    d["maneuver"] = maneuver_name(r.kind);
    d["vehicle"] = r.vehicle;
    d["model"] = model_name(r.model);
    py::dict metrics;
    for (const ManeuverMetric& m : r.metrics) metrics[py::str(m.name)] = m.value;
    d["metrics"] = metrics;
    py::list runs;
    for (const ManeuverRun& run : r.runs) {
        py::dict x;
        x["speed_kmh"] = run.speed_kmh;
        x["passed"] = run.passed;
        x["detail"] = run.detail;
        runs.append(x);
    }
    d["runs"] = runs;
    d["notes"] = r.notes;
    d["simulated_s"] = r.simulated_s;
    return d;
}

py::dict compare_dict(const CompareReport& r) {
    static const char* checks[] = {"none", "ode_vs_closed", "analytic_vs_closed", "both_vs_closed", "ode_vs_analytic"};
    py::list rows;
    for (const CompareRow& row : r.rows) {
        py::dict x;
        x["experiment"] = row.experiment;
        x["quantity"] = row.quantity;
        x["ode"] = row.ode;
        x["analytic"] = row.analytic;
        x["closed_form"] = row.closed_form;
        x["check"] = checks[static_cast<int>(row.check)];
        x["band"] = row.band;
        x["relative"] = row.relative;
        x["passed"] = row.passed();
        x["note"] = row.note;
        rows.append(x);
    }
    py::dict d;
    d["vehicle"] = r.vehicle_name;
    d["rows"] = rows;
    d["checks"] = r.checks();
    d["failures"] = r.failures();
    d["table"] = format_compare_table(r);
    return d;
}

} // namespace

void bind_bench(py::module_& m) {
    m.def("maneuvers", [] {
        std::vector<std::string> names;
        for (ManeuverKind k : all_maneuvers()) names.emplace_back(maneuver_name(k));
        return names;
    });
    m.def(
        "run_maneuver",
        [](const std::string& name, const VehicleSettings& vehicle, const std::string& model,
           const std::optional<WorldSettings>& world) {
            ManeuverOptions o;
            o.model = parse_model(model);
            o.world = world;
            const ManeuverKind kind = parse_maneuver(name);
            std::optional<ManeuverResult> r;
            {
                py::gil_scoped_release free_python;
                r = run_maneuver(kind, vehicle, o);
            }
            return maneuver_dict(*r);
        },
        py::arg("name"), py::arg("vehicle"), py::kw_only(), py::arg("model") = "ode", py::arg("world") = py::none(),
        "Runs a standard maneuver (docs/maneuvers.md): {'maneuver', 'vehicle', 'model', 'metrics': {...}, ...}");
    m.def(
        "compare",
        [](const std::string& name, const VehicleSettings& vehicle, const std::string& plot_dir) {
            CompareOptions o;
            o.plot_dir = plot_dir;
            std::optional<CompareReport> r;
            {
                py::gil_scoped_release free_python;
                r = compare_maneuver(name, vehicle, o);
            }
            return compare_dict(*r);
        },
        py::arg("experiment"), py::arg("vehicle"), py::kw_only(), py::arg("plot_dir") = "",
        "Both models and the closed forms side by side (docs/comparison.md): {'rows': [...], 'checks', 'failures'}");
    m.def(
        "compare_scenario",
        [](const Scenario& scenario, const std::optional<VehicleSettings>& vehicle,
           const std::optional<WorldSettings>& world, const std::string& plot_dir) {
            // As `vde compare SCENARIO.toml`: the scenario's own car and world unless others are given.
            const VehicleSettings v = vehicle ? *vehicle : load_vehicle(scenario.vehicle_path);
            const WorldSettings w = world ? *world : load_world(scenario.world_path);
            CompareOptions o;
            o.plot_dir = plot_dir;
            std::optional<CompareReport> r;
            {
                py::gil_scoped_release free_python;
                r = compare_scenario(scenario, v, w, o);
            }
            return compare_dict(*r);
        },
        py::arg("scenario"), py::kw_only(), py::arg("vehicle") = py::none(), py::arg("world") = py::none(),
        py::arg("plot_dir") = "",
        "A scenario played by both models, its summaries side by side (no closed forms): the dict of compare()");
    m.def(
        "validate",
        [](const std::string& targets, const std::string& model) {
            const std::vector<ValidationCar> cars = load_validation_targets(targets);
            ManeuverOptions o;
            o.model = parse_model(model);
            std::vector<ValidationResult> results;
            {
                py::gil_scoped_release free_python;
                results = run_validation(cars, o);
            }
            py::list out;
            for (std::size_t i = 0; i < cars.size() && i < results.size(); ++i) {
                py::dict car;
                car["vehicle"] = results[i].vehicle_name;
                car["vehicle_path"] = results[i].vehicle_path;
                py::list figures;
                for (const auto* group : {&cars[i].figures, &cars[i].checks}) {
                    for (const ValidationFigure& f : *group) {
                        py::dict x;
                        x["kind"] = group == &cars[i].figures ? "figure" : "check";
                        x["maneuver"] = maneuver_name(f.maneuver);
                        x["metric"] = f.metric;
                        x["label"] = f.label;
                        x["low"] = f.low;
                        x["high"] = f.high;
                        const std::optional<double> v = results[i].of(f.maneuver).metric(f.metric);
                        x["result"] = v;
                        x["difference_pct"] = v ? py::object(py::float_(difference_from_range_pct(*v, f.low, f.high)))
                                                : py::object(py::none());
                        figures.append(x);
                    }
                }
                car["figures"] = figures;
                py::list maneuvers;
                for (const ManeuverResult& r : results[i].maneuvers) maneuvers.append(maneuver_dict(r));
                car["maneuvers"] = maneuvers;
                out.append(car);
            }
            return out;
        },
        py::arg("targets") = "docs/published-figures.toml", py::kw_only(), py::arg("model") = "ode",
        "Every maneuver on every car of a targets file, against the published figures");
}

} // namespace vde::python
