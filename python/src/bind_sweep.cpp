// Sweeps: load_sweep, the points, one point at a time (what a Dask worker runs), a whole sweep
// on local threads, and the journal on its own for the Dask runner (python/vde/sweeps.py), which
// keeps it in the client process. Results are the dicts of `vde sweep`'s JSON.
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "sweep/sweep_journal.hpp" // private (src/): the same journal format as `vde sweep`'s
#include "vde/sweep.hpp"

namespace py = pybind11;

namespace vde::python {

namespace {

py::dict result_dict(const SweepSpec& spec, const SweepResult& r) {
    py::dict values, metrics;
    for (std::size_t i = 0; i < r.values.size() && i < spec.parameters.size(); ++i)
        values[py::str(spec.parameters[i].key)] = r.values[i];
    for (const SweepMetric& m : r.metrics) metrics[py::str(m.name)] = m.value;
    py::dict d;
    d["point"] = r.index;
    d["values"] = values;
    d["ok"] = r.ok;
    d["metrics"] = metrics;
    d["error"] = r.error;
    return d;
}

// Back from a point's dict to a SweepResult, so what is written is the bytes `vde sweep` writes.
SweepResult result_from_dict(const SweepSpec& spec, const py::handle& h) {
    const py::dict p = py::reinterpret_borrow<py::dict>(h);
    SweepResult r;
    r.index = p["point"].cast<int>();
    const py::dict values = p["values"].cast<py::dict>();
    for (const SweepParameter& param : spec.parameters) r.values.push_back(values[py::str(param.key)].cast<double>());
    r.ok = p["ok"].cast<bool>();
    r.error = p["error"].cast<std::string>();
    for (const auto& [name, value] : p["metrics"].cast<py::dict>())
        r.metrics.push_back({name.cast<std::string>(), value.cast<double>()});
    return r;
}

} // namespace

void bind_sweep(py::module_& m) {
    py::class_<SweepSpec>(m, "SweepSpec", "A sweep file, as load_sweep read it (docs/sweeps.md)")
        .def_readonly("name", &SweepSpec::name)
        .def_readonly("source_path", &SweepSpec::source_path)
        .def_property_readonly("keys", [](const SweepSpec& s) {
            std::vector<std::string> keys;
            for (const SweepParameter& p : s.parameters) keys.push_back(p.key);
            return keys;
        })
        .def("__len__", [](const SweepSpec& s) { return sweep_points(s).size(); })
        .def("__repr__", [](const SweepSpec& s) { return "<vde.SweepSpec '" + s.name + "'>"; });

    m.def("load_sweep", &load_sweep, py::arg("path"));
    m.def(
        "sweep_points",
        [](const SweepSpec& spec) {
            std::vector<std::vector<double>> out;
            for (const SweepPoint& p : sweep_points(spec)) out.push_back(p.values);
            return out;
        },
        py::arg("spec"), "Every point's values, in point order");
    m.def(
        "run_sweep_points",
        [](const SweepSpec& spec, const std::vector<int>& indices) {
            const std::vector<SweepPoint> points = sweep_points(spec);
            for (int i : indices)
                if (i < 0 || static_cast<std::size_t>(i) >= points.size())
                    throw std::invalid_argument("point " + std::to_string(i) + " is not in the sweep");
            std::vector<SweepResult> results;
            {
                py::gil_scoped_release free_python;
                for (int i : indices) results.push_back(run_sweep_point(spec, points[static_cast<std::size_t>(i)]));
            }
            py::list out;
            for (const SweepResult& r : results) out.append(result_dict(spec, r));
            return out;
        },
        py::arg("spec"), py::arg("indices"), "Runs the given points one after another (a Dask task's chunk)");
    m.def(
        "write_sweep_results",
        [](const SweepSpec& spec, const py::dict& result, const std::string& csv_path, const std::string& json_path) {
            std::vector<SweepResult> results;
            for (const py::handle& h : result["points"]) results.push_back(result_from_dict(spec, h));
            auto write = [&](const std::string& path, auto&& writer) {
                std::ofstream out(path, std::ios::binary | std::ios::trunc);
                writer(out, spec, results);
                out.flush();
                if (!out) throw FileError(path, 0, "", "cannot write the results file");
            };
            if (!csv_path.empty()) write(csv_path, write_sweep_csv);
            if (!json_path.empty()) write(json_path, write_sweep_json);
        },
        py::arg("spec"), py::arg("result"), py::arg("csv_path"), py::arg("json_path") = "",
        "Writes a sweep's result dict as `vde sweep` writes its CSV and JSON");
    m.def(
        "run_sweep",
        [](const SweepSpec& spec, int jobs, const std::string& journal) {
            SweepOptions o;
            o.jobs = jobs;
            o.journal = journal;
            std::optional<SweepRun> run;
            {
                py::gil_scoped_release free_python;
                run = run_sweep(spec, o);
            }
            py::list points;
            for (const SweepResult& r : run->results) points.append(result_dict(spec, r));
            py::dict d;
            d["name"] = spec.name;
            py::list keys;
            for (const SweepParameter& p : spec.parameters) keys.append(p.key);
            d["parameters"] = keys;
            d["points"] = points;
            d["resumed"] = run->resumed;
            d["wall_time_s"] = run->wall_time_s;
            return d;
        },
        py::arg("spec"), py::kw_only(), py::arg("jobs") = 1, py::arg("journal") = "",
        "Runs every point on `jobs` threads; a journal file keeps finished points so a stopped sweep resumes");

    // The journal, for a runner that is not run_sweep (the Dask one): the finished points it
    // holds, and a writer that appends each point as its result arrives.
    m.def(
        "read_sweep_journal",
        [](const SweepSpec& spec, const std::string& path) {
            py::list out;
            for (const std::optional<SweepResult>& r : sweep::read_journal(path, sweep_points(spec)))
                if (r) out.append(result_dict(spec, *r));
            return out;
        },
        py::arg("spec"), py::arg("path"),
        "The points a sweep journal holds, in point order (none if the file does not exist); FileError when "
        "it is another sweep's");
    py::class_<sweep::JournalWriter>(m, "SweepJournal", "Appends finished points to a sweep journal (docs/sweeps.md)")
        .def(py::init<const std::string&>(), py::arg("path"))
        .def(
            "append", [](sweep::JournalWriter& w, const SweepSpec& spec, const py::dict& point) {
                w.append(result_from_dict(spec, point));
            },
            py::arg("spec"), py::arg("point"), "Writes one point's dict and flushes it to the file");
}

} // namespace vde::python
