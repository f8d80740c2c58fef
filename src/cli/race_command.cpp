// vde race: a headless race of AI drivers on a track file's closed road, with lap times,
// positions and incidents.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "json_writer.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"

namespace vde::cli {

namespace {

const char* incident_name(IncidentKind k) {
    switch (k) {
    case IncidentKind::contact: return "contact";
    case IncidentKind::off_track: return "off_track";
    case IncidentKind::spin: return "spin";
    }
    return "unknown";
}

std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

void print_text(std::ostream& o, const RaceArgs& args, const RaceResult& r) {
    o << "track     " << (args.track.empty() ? "road \"" + args.road + "\"" : args.track) << " (" << fixed(r.track_length_m, 1) << " m)\n";
    o << "world     " << args.world << '\n';
    o << "laps      " << r.laps << '\n';
    o << "duration  " << fixed(r.duration_s, 3) << " s\n";
    // By position.
    for (int p = 1; p <= static_cast<int>(r.cars.size()); ++p)
        for (std::size_t i = 0; i < r.cars.size(); ++i) {
            const CarRaceResult& c = r.cars[i];
            if (c.position != p) continue;
            char buf[160];
            std::snprintf(buf, sizeof buf, "P%-2d car %zu  %-28s %s  best %s s  laps", p, i, c.name.c_str(),
                          c.finished ? (fixed(c.total_time_s, 3) + " s").c_str() : "not finished", fixed(c.best_lap_s, 3).c_str());
            o << buf;
            for (double t : c.lap_times_s) o << ' ' << fixed(t, 3);
            o << '\n';
        }
    o << "incidents " << r.incidents.size() << '\n';
    for (const RaceIncident& e : r.incidents) {
        o << "  t " << fixed(e.time_s, 3) << " s  car " << e.car << "  " << incident_name(e.kind);
        if (e.kind == IncidentKind::contact) o << " with car " << e.other_car << " (" << fixed(e.impulse_n_s, 1) << " N s)";
        o << " at " << fixed(e.station_m, 1) << " m\n";
    }
}

void print_json(std::ostream& o, const RaceArgs& args, const RaceResult& r) {
    JsonWriter j(o);
    j.begin_object();
    j.field("track_file", args.track);
    j.field("world_file", args.world);
    j.field("track_length_m", r.track_length_m);
    j.field("laps", r.laps);
    j.field("duration_s", r.duration_s);
    j.key("cars");
    j.begin_array();
    for (std::size_t i = 0; i < r.cars.size(); ++i) {
        const CarRaceResult& c = r.cars[i];
        j.begin_object();
        j.field("car", i);
        j.field("vehicle", c.name);
        j.field("vehicle_file", args.vehicles[i]);
        j.field("position", c.position);
        j.field("finished", c.finished);
        j.field("total_time_s", c.total_time_s);
        j.field("best_lap_s", c.best_lap_s);
        j.field("distance_m", c.distance_m);
        j.key("lap_times_s");
        j.begin_array();
        for (double t : c.lap_times_s) j.value(t);
        j.end_array();
        j.end_object();
    }
    j.end_array();
    j.key("incidents");
    j.begin_array();
    for (const RaceIncident& e : r.incidents) {
        j.begin_object();
        j.field("time_s", e.time_s);
        j.field("car", e.car);
        j.field("kind", incident_name(e.kind));
        if (e.kind == IncidentKind::contact) {
            j.field("other_car", e.other_car);
            j.field("impulse_n_s", e.impulse_n_s);
        }
        j.field("station_m", e.station_m);
        j.end_object();
    }
    j.end_array();
    j.end_object();
}

} // namespace

int race_command(const RaceArgs& args) {
    RaceSettings s;
    s.world = load_world(args.world);
    if (args.track.empty() == args.road.empty()) {
        print_error("vde race: give the track as --track FILE or --road NAME (one of them)");
        return exit_bad_input;
    }
    const std::string where = args.track.empty() ? args.world + ": road \"" + args.road + "\"" : args.track;
    try {
        s.track = args.track.empty() ? road_path(s.world, args.road) : load_track(args.track);
    } catch (const std::invalid_argument& e) {
        print_error(where + ": " + e.what());
        return exit_bad_input;
    }
    if (!s.track.closed()) {
        print_error(where + ": a race needs a closed track (closed = true)");
        return exit_bad_input;
    }
    for (const std::string& v : args.vehicles) s.vehicles.push_back(load_vehicle(v));
    s.laps = args.laps;
    s.driver.limit_fraction = args.limit_fraction;
    s.driver.skill = args.skill;
    s.driver.aggression = args.aggression;
    s.max_time_s = args.max_time_s;
    RaceResult result;
    try {
        result = run_race(s);
    } catch (const std::invalid_argument& e) {
        print_error(e.what());
        return exit_bad_input;
    }
    if (args.json) print_json(std::cout, args, result);
    else print_text(std::cout, args, result);
    std::cout.flush();
    if (!std::cout) {
        print_error("cannot write the result to standard output");
        return exit_failure;
    }
    return exit_ok;
}

} // namespace vde::cli
