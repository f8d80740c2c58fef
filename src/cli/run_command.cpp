// vde run: plays a scenario with a live status line and prints a summary.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "json_writer.hpp"
#include "output_guard.hpp"
#include "vde/files.hpp"
#include "vde/scenario.hpp"
#include "vde/telemetry.hpp"

namespace vde::cli {

namespace {

std::string status_text(const RunProgress& p) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "t %7.2f / %.2f s  %6.1f km/h  %5.0f rpm  gear %2d", p.time_s, p.duration_s,
                  p.speed_kmh, p.engine_rpm, p.gear);
    return buf;
}

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

void print_text(std::ostream& o, const Scenario& sc, const RunSummary& s, const std::string& out_path) {
    auto line = [&](const char* label, const std::string& text) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%-18s", label);
        o << buf << text << '\n';
    };
    line("scenario", s.scenario_name + " (" + sc.source_path + ")");
    line("vehicle", s.vehicle_name + " (" + sc.vehicle_path + ")");
    line("world", s.world_name + " (" + sc.world_path + ")");
    const double rt = s.wall_time_s > 0.0 ? s.duration_s / s.wall_time_s : 0.0;
    line("model", std::string(model_name(s.model)) + ", step " + fixed(s.step_s * 1000.0, 3) + " ms, " +
                      std::to_string(s.steps) + " steps, " + fixed(s.wall_time_s, 2) + " s wall (" + fixed(rt, 1) +
                      "x real time)");
    line("duration", fixed(s.duration_s, 3) + " s");
    line("distance", fixed(s.distance_m, 2) + " m");
    line("max speed", fixed(s.max_speed_kmh, 2) + " km/h");
    line("final speed", fixed(s.final_speed_kmh, 2) + " km/h (forward " + fixed(s.final_forward_speed_m_s, 3) + " m/s)");
    line("final position", "x " + fixed(s.final_position_m.x, 3) + " m, y " + fixed(s.final_position_m.y, 3) + " m, z " +
                               fixed(s.final_position_m.z, 3) + " m, yaw " + fixed(s.final_yaw_deg, 2) + " deg");
    line("displacement", "final " + fixed(s.final_displacement_m, 4) + " m, max " + fixed(s.max_displacement_m, 4) + " m");
    line("max engine speed", fixed(s.max_engine_rpm, 0) + " rpm");
    std::string gears;
    for (int g : s.gears_used) gears += (gears.empty() ? "" : " ") + std::to_string(g);
    line("gears used", gears + " (final " + std::to_string(s.final_gear) + ")");
    line("max accel", "longitudinal " + fixed(s.max_longitudinal_accel_m_s2, 2) + " m/s2, braking " +
                          fixed(s.max_deceleration_m_s2, 2) + " m/s2, lateral " + fixed(s.max_lateral_accel_m_s2, 2) +
                          " m/s2");
    line("max roll / pitch", fixed(s.max_abs_roll_deg, 2) + " / " + fixed(s.max_abs_pitch_deg, 2) + " deg");
    if (s.time_0_100_kmh_s) line("0-100 km/h", fixed(*s.time_0_100_kmh_s, 3) + " s");
    if (s.quarter_mile_s)
        line("quarter mile", fixed(*s.quarter_mile_s, 3) + " s at " + fixed(*s.quarter_mile_speed_kmh, 1) + " km/h");
    if (s.brake_start_time_s) {
        std::string b = "from " + fixed(*s.brake_start_speed_kmh, 2) + " km/h at " + fixed(*s.brake_start_time_s, 3) + " s: ";
        if (s.stop_time_s) b += "stopped in " + fixed(*s.stop_time_s, 3) + " s over " + fixed(*s.stop_distance_m, 2) + " m";
        else b += "did not stop";
        line("braking", b);
    }
    for (std::size_t i = 0; i < s.ai_cars.size(); ++i) {
        const AiCarSummary& a = s.ai_cars[i];
        line(("ai car " + std::to_string(i + 1)).c_str(),
             a.vehicle_name + ": " + fixed(a.distance_m, 1) + " m, max " + fixed(a.max_speed_kmh, 1) + " km/h, final " +
                 fixed(a.final_speed_kmh, 1) + " km/h, lane offset up to " + fixed(a.max_lane_offset_m, 2) + " m, " +
                 std::to_string(a.car_contacts) + " car contacts");
    }
    if (!s.ai_cars.empty()) line("car contacts", std::to_string(s.car_contacts) + " (the scripted car)");
    if (!out_path.empty()) line("telemetry", std::to_string(s.telemetry_rows) + " rows in " + out_path);
}

void xyz(JsonWriter& j, std::string_view key, const Vec3& v) {
    j.key(key);
    j.begin_object();
    j.field("x", v.x);
    j.field("y", v.y);
    j.field("z", v.z);
    j.end_object();
}

void print_json(std::ostream& o, const Scenario& sc, const RunSummary& s, const std::string& out_path) {
    JsonWriter j(o);
    j.begin_object();
    j.field("scenario", s.scenario_name);
    j.field("scenario_file", sc.source_path);
    j.field("vehicle", s.vehicle_name);
    j.field("vehicle_file", sc.vehicle_path);
    j.field("world", s.world_name);
    j.field("world_file", sc.world_path);
    j.field("model", model_name(s.model));
    j.field("step_s", s.step_s);
    j.field("steps", s.steps);
    j.field("wall_time_s", s.wall_time_s);
    j.field("duration_s", s.duration_s);
    j.field("distance_m", s.distance_m);
    j.field("max_speed_kmh", s.max_speed_kmh);
    j.field("final_speed_kmh", s.final_speed_kmh);
    j.field("final_forward_speed_m_s", s.final_forward_speed_m_s);
    xyz(j, "start_position_m", s.start_position_m);
    xyz(j, "final_position_m", s.final_position_m);
    j.field("final_yaw_deg", s.final_yaw_deg);
    j.field("final_displacement_m", s.final_displacement_m);
    j.field("max_displacement_m", s.max_displacement_m);
    j.field("max_engine_rpm", s.max_engine_rpm);
    j.field("final_gear", s.final_gear);
    j.key("gears_used");
    j.begin_array();
    for (int g : s.gears_used) j.value(g);
    j.end_array();
    j.field("max_longitudinal_accel_m_s2", s.max_longitudinal_accel_m_s2);
    j.field("max_deceleration_m_s2", s.max_deceleration_m_s2);
    j.field("max_lateral_accel_m_s2", s.max_lateral_accel_m_s2);
    j.field("max_abs_roll_deg", s.max_abs_roll_deg);
    j.field("max_abs_pitch_deg", s.max_abs_pitch_deg);
    j.field("time_0_100_kmh_s", s.time_0_100_kmh_s);
    j.field("quarter_mile_s", s.quarter_mile_s);
    j.field("quarter_mile_speed_kmh", s.quarter_mile_speed_kmh);
    j.field("brake_start_time_s", s.brake_start_time_s);
    j.field("brake_start_speed_kmh", s.brake_start_speed_kmh);
    j.field("stop_time_s", s.stop_time_s);
    j.field("stop_distance_m", s.stop_distance_m);
    j.key("telemetry_file");
    if (out_path.empty()) j.null();
    else j.value(out_path);
    j.field("telemetry_rows", s.telemetry_rows);
    j.field("car_contacts", s.car_contacts);
    j.key("ai_cars");
    j.begin_array();
    for (const AiCarSummary& a : s.ai_cars) {
        j.begin_object();
        j.field("vehicle", a.vehicle_name);
        j.field("distance_m", a.distance_m);
        j.field("max_speed_kmh", a.max_speed_kmh);
        j.field("final_speed_kmh", a.final_speed_kmh);
        j.field("max_lane_offset_m", a.max_lane_offset_m);
        xyz(j, "final_position_m", a.final_position_m);
        j.field("car_contacts", a.car_contacts);
        j.end_object();
    }
    j.end_array();
    j.end_object();
}

} // namespace

int run_command(const RunArgs& args) {
    RunOptions options;
    try {
        options.model = parse_model(args.model);
    } catch (const std::invalid_argument& e) {
        print_error(e.what());
        return exit_bad_input;
    }

    const Scenario scenario = load_scenario(args.scenario);
    if (!args.out.empty()) {
        // A typo such as `--out s.toml` for the scenario itself would replace it with CSV.
        const std::vector<std::string> inputs{args.scenario, scenario.vehicle_path, scenario.world_path,
                                              load_world(scenario.world_path).heightmap};
        const std::string clash = input_overwritten_by(args.out, inputs);
        if (!clash.empty()) {
            print_error("--out " + args.out + " is the input file " + clash +
                        "; refusing to overwrite it with telemetry (choose another file)");
            return exit_bad_input;
        }
    }
    std::unique_ptr<CsvTelemetryWriter> csv;
    if (!args.out.empty())
        csv = std::make_unique<CsvTelemetryWriter>(args.out, load_vehicle(scenario.vehicle_path).wheel_count());

    // On a terminal the line is redrawn in place four times per simulated second; in a log or
    // pipe \r would pile up, so there it is one line per simulated second.
    const bool tty = isatty(STDERR_FILENO) == 1;
    std::size_t last_width = 0;
    if (!args.quiet) {
        options.progress_interval_s = tty ? 0.25 : 1.0;
        options.progress = [&](const RunProgress& p) {
            std::string text = status_text(p);
            if (tty) {
                std::string pad(last_width > text.size() ? last_width - text.size() : 0, ' ');
                std::cerr << '\r' << text << pad << (p.finished ? "\n" : "") << std::flush;
                last_width = text.size();
            } else {
                std::cerr << text << '\n' << std::flush;
            }
        };
    }

    const RunSummary summary = run_scenario(scenario, options, csv.get());
    if (csv) csv->close();

    if (args.json) print_json(std::cout, scenario, summary, args.out);
    else print_text(std::cout, scenario, summary, args.out);
    std::cout.flush();
    if (!std::cout) {
        print_error("cannot write the summary to standard output");
        return exit_failure;
    }
    return exit_ok;
}

} // namespace vde::cli
