// Scenario files (scenarios/*.toml): see the layout in vde/scenario.hpp.
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/toml_overrides.hpp"
#include "io/toml_reader.hpp"
#include "vde/scenario.hpp"

namespace vde {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxDurationS = 7.0 * 24.0 * 3600.0; // a week: anything longer is a typo
constexpr int kMaxGear = 12;                           // the vehicle's own gear count is checked at run time

// Short, readable numbers for messages (std::to_string gives "40.000000").
std::string num(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

// Paths in a scenario are written relative to the scenario file so that a scenario directory
// can be moved or run from anywhere.
std::string resolve(const std::string& scenario_path, const std::string& relative) {
    std::filesystem::path p(relative);
    if (p.is_absolute()) return p.lexically_normal().string();
    std::filesystem::path base = std::filesystem::path(scenario_path).parent_path();
    return (base / p).lexically_normal().string();
}

std::string require_existing_file(io::TableReader& r, const std::string& key, const std::string& scenario_path) {
    std::string given = r.string(key);
    if (given.empty()) r.fail(key, "expected a path to a " + key + " file, got an empty string");
    std::string resolved = resolve(scenario_path, given);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec))
        r.fail(key, key + " file \"" + resolved + "\" does not exist (paths are relative to the scenario file)");
    return resolved;
}

std::optional<int> optional_integer(io::TableReader& r, const std::string& key, int lo, int hi, const char* what) {
    if (!r.has(key)) return std::nullopt;
    return r.integer(key, lo, hi, what);
}

bool optional_boolean(io::TableReader& r, const std::string& key, bool fallback) {
    return r.has(key) ? r.boolean(key) : fallback;
}

InputKeyframe read_keyframe(io::TableReader& r, double duration_s) {
    InputKeyframe k;
    k.source_line = r.line_of("time_s");
    k.time_s = r.number("time_s", 0.0, kMaxDurationS, "keyframe time, s");
    if (k.time_s > duration_s)
        r.fail("time_s", "keyframe at " + num(k.time_s) + " s is after the end of the run (duration_s = " +
                             num(duration_s) + " s)");
    k.throttle = r.optional_number("throttle", 0.0, 1.0, "throttle pedal, 0..1");
    k.brake = r.optional_number("brake", 0.0, 1.0, "brake pedal, 0..1");
    k.clutch = r.optional_number("clutch", 0.0, 1.0, "clutch pedal, 0 = engaged .. 1 = disengaged");
    k.steering = r.optional_number("steering", -1.0, 1.0, "steering, -1 = full right .. 1 = full left");
    k.steering_torque_nm =
        r.optional_number("steering_torque_nm", -100.0, 100.0, "hands' torque on the steering wheel, N·m, positive left");
    k.handbrake = r.optional_number("handbrake", 0.0, 1.0, "handbrake, 0..1");
    k.gear = optional_integer(r, "gear", -1, kMaxGear, "gear, -1 = reverse, 0 = neutral, 1..n");
    // Unknown keys first: a misspelt channel is the likely reason a keyframe sets nothing.
    r.finish();
    if (!k.throttle && !k.brake && !k.clutch && !k.steering && !k.steering_torque_nm && !k.handbrake && !k.gear)
        r.fail("time_s", "keyframe sets no input: give at least one of throttle, brake, clutch, steering, "
                         "steering_torque_nm, handbrake, gear");
    return k;
}

constexpr std::size_t kMaxAiCars = 256;

ScenarioAiCar read_ai_car(io::TableReader& r, const std::string& scenario_path) {
    ScenarioAiCar a;
    a.source_line = r.line_of("vehicle");
    a.vehicle_path = require_existing_file(r, "vehicle", scenario_path);
    const std::string driver = r.choice("driver", {"traffic", "path", "racing"});
    a.driver = driver == "path" ? ScenarioAiDriver::path : driver == "racing" ? ScenarioAiDriver::racing
                                                                              : ScenarioAiDriver::traffic;
    a.road = r.string("road");
    if (a.road.empty()) r.fail("road", "expected the name of one of the world's [[roads]], got an empty string");
    a.start_station_m =
        r.optional_number("start_station_m", -1e6, 1e6, "distance along the road's centre line, m").value_or(0.0);
    a.lane_offset_m =
        r.optional_number("lane_offset_m", -50.0, 50.0, "lane offset, left of the centre line, m").value_or(0.0);
    a.speed_kmh = r.optional_number("speed_kmh", 1.0, 500.0, "desired speed or speed cap, km/h").value_or(a.speed_kmh);
    a.limit_fraction =
        r.optional_number("limit_fraction", 0.05, 1.0, "share of the grip limit, dimensionless").value_or(a.limit_fraction);
    if (a.driver == ScenarioAiDriver::racing && r.has("lane_offset_m"))
        r.fail("lane_offset_m", "a racing driver drives its own racing line: expected no lane_offset_m");
    if (a.driver == ScenarioAiDriver::racing && r.has("speed_kmh"))
        r.fail("speed_kmh", "a racing driver's speed comes from the grip limit: expected limit_fraction instead");
    if (a.driver == ScenarioAiDriver::traffic && r.has("limit_fraction"))
        r.fail("limit_fraction", "a traffic driver keeps its desired speed: expected speed_kmh instead");
    r.finish();
    return a;
}

} // namespace

SimulationConfig Scenario::simulation_config() const {
    SimulationConfig c;
    c.step_s = step_s;
    c.solver = solver;
    c.solver_iterations = solver_iterations;
    c.seed = seed;
    return c;
}

Scenario load_scenario(const std::string& path) { return load_scenario(path, {}); }

Scenario load_scenario(const std::string& path, const FileOverrides& overrides) {
    toml::table root = io::parse_toml_file(path);
    io::apply_overrides(root, path, overrides);
    io::TableReader r(root, path, "");
    Scenario s;
    s.source_path = path;

    s.name = r.optional_string("name").value_or(std::filesystem::path(path).stem().string());
    s.description = r.optional_string("description").value_or("");
    s.vehicle_path = require_existing_file(r, "vehicle", path);
    s.world_path = require_existing_file(r, "world", path);
    s.duration_s = r.number("duration_s", 1e-6, kMaxDurationS, "simulated time, s");

    if (auto start = r.optional_table("start")) {
        s.start.position.x = start->optional_number("x_m", -max_start_coordinate_m, max_start_coordinate_m, "world x, m").value_or(0.0);
        s.start.position.y = start->optional_number("y_m", -max_start_coordinate_m, max_start_coordinate_m, "world y, m").value_or(0.0);
        s.start.position.z = start->optional_number("z_m", 0.0, max_start_height_m,
                                                          "height above the terrain, m (below 0 the wheels would start inside it)").value_or(0.0);
        s.start.yaw_rad = start->optional_number("yaw_deg", -360.0, 360.0, "heading, degrees").value_or(0.0) * kPi / 180.0;
        s.initial_speed_m_s =
            start->optional_number("speed_kmh", -100.0, 500.0, "initial forward speed, km/h").value_or(0.0) / 3.6;
        start->finish();
    }

    if (auto sim = r.optional_table("simulation")) {
        s.step_s = sim->optional_number("step_s", min_step_s, max_step_s, "physics step, s (the range vde::Simulation runs)").value_or(s.step_s);
        s.telemetry_rate_hz =
            sim->optional_number("telemetry_rate_hz", 1e-3, 1e5, "telemetry rows per second, Hz").value_or(s.telemetry_rate_hz);
        // A row can only be taken after a step, so rows cannot come faster than steps.
        if (s.telemetry_rate_hz * s.step_s > 1.0 + 1e-9)
            sim->fail(sim->has("telemetry_rate_hz") ? "telemetry_rate_hz" : "step_s",
                      "telemetry rate " + num(s.telemetry_rate_hz) + " Hz is faster than the physics (1 / step_s = " +
                          num(1.0 / s.step_s) + " Hz)");
        if (sim->has("solver"))
            s.solver = sim->choice("solver", {"quickstep", "dantzig"}) == "dantzig" ? SolverKind::dantzig : SolverKind::quickstep;
        s.solver_iterations =
            optional_integer(*sim, "solver_iterations", 1, 10000, "QuickStep iterations per step").value_or(s.solver_iterations);
        s.seed = static_cast<std::uint32_t>(
            optional_integer(*sim, "seed", 0, 2147483647, "random seed").value_or(static_cast<int>(s.seed)));
        sim->finish();
    }
    if (s.duration_s < s.step_s)
        r.fail("duration_s", "the run is shorter than one physics step (step_s = " + num(s.step_s) + " s)");

    if (auto driver = r.optional_table("driver")) {
        s.automatic = optional_boolean(*driver, "automatic", s.automatic);
        s.auto_clutch = optional_boolean(*driver, "auto_clutch", s.auto_clutch);
        if (driver->has("steer_by")) {
            s.steer_by_torque = driver->choice("steer_by", {"angle", "torque"}) == "torque";
            s.steer_by_line = driver->line_of("steer_by");
        }
        driver->finish();
    }

    if (r.has("keyframes")) {
        std::vector<io::TableReader> frames = r.tables("keyframes");
        for (auto& f : frames) {
            InputKeyframe k = read_keyframe(f, s.duration_s);
            // The other way of steering would be silently ignored.
            if (s.steer_by_torque && k.steering)
                f.fail("steering", "the driver steers by torque ([driver] steer_by = \"torque\"): expected "
                                   "steering_torque_nm instead, or steer_by = \"angle\"");
            if (!s.steer_by_torque && k.steering_torque_nm)
                f.fail("steering_torque_nm", "the driver steers by angle: expected steering instead, or [driver] "
                                             "steer_by = \"torque\"");
            if (!s.keyframes.empty() && k.time_s < s.keyframes.back().time_s)
                f.fail("time_s", "keyframe times must not decrease: " + num(k.time_s) + " s comes after " +
                                     num(s.keyframes.back().time_s) + " s");
            s.keyframes.push_back(k);
        }
    }
    if (r.has("ai_cars")) {
        std::vector<io::TableReader> cars = r.tables("ai_cars");
        if (cars.size() > kMaxAiCars)
            cars[kMaxAiCars].fail("vehicle", "at most " + std::to_string(kMaxAiCars) + " AI cars in a scenario");
        for (auto& c : cars) s.ai_cars.push_back(read_ai_car(c, path));
    }
    r.finish();
    return s;
}

void validate_scenario(const Scenario& scenario, const VehicleSettings& vehicle) {
    if (scenario.steer_by_torque && !vehicle.steering.column)
        throw FileError(scenario.source_path.empty() ? "<code>" : scenario.source_path, scenario.steer_by_line,
                        "driver.steer_by",
                        "steering by torque needs the vehicle's [steering.column] table, and " +
                            (vehicle.name.empty() ? std::string("the vehicle") : vehicle.name) + " has none");
    const int top = static_cast<int>(vehicle.transmission.gear_ratios.size());
    for (std::size_t i = 0; i < scenario.keyframes.size(); ++i) {
        const InputKeyframe& k = scenario.keyframes[i];
        if (!k.gear) continue;
        const std::string file = scenario.source_path.empty() ? "<code>" : scenario.source_path;
        const std::string key = "keyframes[" + std::to_string(i + 1) + "].gear";
        if (*k.gear > top)
            throw FileError(file, k.source_line, key,
                            "gear " + std::to_string(*k.gear) + " does not exist: " +
                                (vehicle.name.empty() ? std::string("the vehicle") : vehicle.name) + " has " +
                                std::to_string(top) + " forward gears");
        if (*k.gear < 0 && vehicle.transmission.reverse_ratio <= 0.0)
            throw FileError(file, k.source_line, key, "the vehicle has no reverse gear");
    }
}

Model parse_model(const std::string& name) {
    if (name == "ode") return Model::ode;
    if (name == "analytic") return Model::analytic;
    throw std::invalid_argument("unknown model \"" + name + "\": expected \"ode\" or \"analytic\"");
}

const char* model_name(Model model) {
    switch (model) {
    case Model::ode: return "ode";
    case Model::analytic: return "analytic";
    }
    return "?";
}

FileKind guess_file_kind(const std::string& path) {
    toml::table root = io::parse_toml_file(path);
    if (root.contains("vehicle") || root.contains("keyframes") || root.contains("duration_s")) return FileKind::scenario;
    if (root.contains("engine") || root.contains("transmission") || root.contains("body")) return FileKind::vehicle;
    return FileKind::world;
}

} // namespace vde
