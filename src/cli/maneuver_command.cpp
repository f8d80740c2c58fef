// vde maneuver: runs one standard maneuver on a vehicle and prints its metrics.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <unistd.h>

#include "commands.hpp"
#include "json_writer.hpp"
#include "maneuver_output.hpp"
#include "vde/files.hpp"
#include "vde/maneuvers.hpp"
#include "vde/scenario.hpp"

namespace vde::cli {

namespace {

void print_text(std::ostream& o, const ManeuverResult& r, const std::string& vehicle_file) {
    o << "maneuver  " << maneuver_name(r.kind) << '\n';
    o << "vehicle   " << r.vehicle << " (" << vehicle_file << ")\n";
    o << "model     " << model_name(r.model) << '\n';
    for (const ManeuverMetric& m : r.metrics) {
        char buf[96];
        if (std::isnan(m.value)) std::snprintf(buf, sizeof buf, "%-32s not reached", m.name.c_str());
        else std::snprintf(buf, sizeof buf, "%-32s %.4g", m.name.c_str(), m.value);
        o << buf << '\n';
    }
    for (const ManeuverArrayMetric& m : r.array_metrics) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%-32s", m.name.c_str());
        o << buf;
        for (double x : m.values) {
            if (std::isnan(x)) std::snprintf(buf, sizeof buf, " not-reached");
            else std::snprintf(buf, sizeof buf, " %.4g", x);
            o << buf;
        }
        o << '\n';
    }
    for (const ManeuverRun& run : r.runs) {
        char buf[192];
        std::snprintf(buf, sizeof buf, "run %6.1f km/h  %s%s%s", run.speed_kmh, run.passed ? "pass" : "fail",
                      run.detail.empty() ? "" : ": ", run.detail.c_str());
        o << buf << '\n';
    }
    for (const std::string& n : r.notes) o << "note      " << n << '\n';
}

} // namespace

void print_maneuver_json(std::ostream& o, const ManeuverResult& r) {
    JsonWriter j(o);
    j.begin_object();
    j.field("maneuver", maneuver_name(r.kind));
    j.field("vehicle", r.vehicle);
    j.field("model", model_name(r.model));
    j.key("metrics");
    j.begin_object();
    for (const ManeuverMetric& m : r.metrics) j.field(m.name, m.value);
    for (const ManeuverArrayMetric& m : r.array_metrics) {
        j.key(m.name);
        j.begin_array();
        for (double x : m.values) j.value(x);
        j.end_array();
    }
    j.end_object();
    if (!r.runs.empty()) {
        j.key("runs");
        j.begin_array();
        for (const ManeuverRun& run : r.runs) {
            j.begin_object();
            j.field("speed_kmh", run.speed_kmh);
            j.field("passed", run.passed);
            j.field("detail", run.detail);
            j.end_object();
        }
        j.end_array();
    }
    j.end_object();
}

std::function<void(const ManeuverProgress&)> progress_printer(bool quiet) {
    if (quiet) return {};
    // On a terminal the line is redrawn in place; in a log or pipe it is one line per report.
    const bool tty = isatty(STDERR_FILENO) == 1;
    return [tty](const ManeuverProgress& p) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%-28s t %7.1f s  %6.1f km/h", p.phase.c_str(), p.time_s, p.speed_kmh);
        if (tty) std::cerr << '\r' << buf << "   " << std::flush;
        else std::cerr << buf << '\n';
    };
}

int maneuver_command(const ManeuverArgs& args) {
    ManeuverKind kind;
    ManeuverOptions options;
    try {
        kind = parse_maneuver(args.name);
        options.model = parse_model(args.model);
    } catch (const std::invalid_argument& e) {
        print_error(e.what());
        return exit_bad_input;
    }
    const VehicleSettings vehicle = load_vehicle(args.vehicle);
    if (!args.world.empty()) options.world = load_world(args.world);
    options.skidpad_diameter_m = args.skidpad_diameter_m;
    options.skidpad_max_g = args.skidpad_max_g;
    options.understeer_radius_m = args.understeer_radius_m;
    options.barrier_speed_kmh = args.barrier_speed_kmh;
    if (!args.trailer.empty()) options.trailer = load_vehicle(args.trailer);
    // Short maneuvers finish before a report would help; long ones report every 5 simulated s.
    options.progress_interval_s = 5.0;
    options.progress = progress_printer(args.quiet);
    ManeuverResult result;
    try {
        result = run_maneuver(kind, vehicle, options);
    } catch (const std::invalid_argument& e) {
        // A model that cannot run (e.g. not built in) is the user's choice, not a crash.
        if (options.progress && isatty(STDERR_FILENO) == 1) std::cerr << '\n';
        print_error(e.what());
        return exit_bad_input;
    }
    if (options.progress && isatty(STDERR_FILENO) == 1) std::cerr << '\n';
    if (args.json) print_maneuver_json(std::cout, result);
    else print_text(std::cout, result, args.vehicle);
    std::cout.flush();
    if (!std::cout) {
        print_error("cannot write the result to standard output");
        return exit_failure;
    }
    return exit_ok;
}

} // namespace vde::cli
