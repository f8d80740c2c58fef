// A scenario: one car, one world, a start, a duration and a driver timeline (scenarios/*.toml),
// and the runner that plays it through a Simulation.
//
//   vde::Scenario sc = vde::load_scenario("scenarios/launch.toml");
//   vde::CsvTelemetryWriter csv("launch.csv");
//   vde::RunSummary s = vde::run_scenario(sc, {}, &csv);
//
// Scenario file layout (every key is checked; unknown keys are errors):
//
//   name = "Launch"                      # optional; defaults to the file name
//   description = "..."                  # optional
//   vehicle = "../vehicles/x.toml"       # relative to this file
//   world = "../worlds/flat.toml"        # relative to this file
//   duration_s = 40.0
//   [start]                              # optional table, every key optional
//   x_m = 0.0, y_m = 0.0                 # world position of the vehicle-frame origin, m
//   z_m = 0.0                            # height above the terrain under the car, m, in [0, 1e4]
//                                        # (below 0 the wheels would start inside the terrain)
//   yaw_deg = 0.0                        # heading about world z, degrees
//   speed_kmh = 0.0                      # initial forward speed, km/h
//   [simulation]                         # optional
//   telemetry_rate_hz = 50.0, and SimulationConfig's step_s (in [min_step_s, max_step_s], the
//   range Simulation accepts), solver ("quickstep" | "dantzig"),
//   solver_iterations, seed (each defaults to SimulationConfig's value)
//   [driver]                             # optional
//   automatic = false, auto_clutch = true
//   steer_by = "angle" | "torque"        # torque: the hands' torque turns the steering column
//   [[keyframes]]                        # any number, times non-decreasing
//   time_s = 0.0, throttle, brake, clutch, steering (steer_by = "angle"), steering_torque_nm
//   (steer_by = "torque"), handbrake (numbers), gear (integer)
//   [[ai_cars]]                          # any number (at most 256): AI cars beside the scripted one
//   vehicle = "../vehicles/y.toml"       # relative to this file
//   driver = "traffic"                   # "traffic" (lane keeping, IDM car following),
//                                        # "path" (follows the road at its grip-planned speed),
//                                        # "racing" (a racing line on a closed road)
//   road = "loop"                        # a [[roads]] name of the world
//   start_station_m = 0.0                # where along the road it starts, m (optional)
//   lane_offset_m = 0.0                  # traffic, path: its lane, left of the centre line, m (optional)
//   speed_kmh = 50.0                     # traffic: its desired speed; path: its speed cap (optional)
//   limit_fraction = 0.6                 # path, racing: share of the grip limit it uses (optional)
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vde/driver_inputs.hpp"
#include "vde/file_overrides.hpp"
#include "vde/simulation.hpp"
#include "vde/telemetry.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"
#include "vde/world_settings.hpp"

namespace vde {

// One point of the driver timeline. Only the channels a keyframe sets take part in that
// channel's ramp; the others ramp on between the keyframes that do set them.
struct InputKeyframe {
    double time_s = 0.0;
    std::optional<double> throttle;  // 0..1
    std::optional<double> brake;     // 0..1
    std::optional<double> clutch;    // 0..1 pedal, 1 = disengaged
    std::optional<double> steering;  // -1..1, positive left
    std::optional<double> steering_torque_nm; // hands on the steering wheel, N·m, positive left (steer_by = "torque")
    std::optional<double> handbrake; // 0..1
    std::optional<int> gear;         // -1 reverse, 0 neutral, 1..n; a step change, never ramped
    int source_line = 0;             // line in the scenario file, for errors found later (0 if built in code)
};

// An AI car beside the scripted one ([[ai_cars]]; docs/ai.md). It starts on its lane at
// start_station_m, facing along the road, and is driven by its AI every step.
enum class ScenarioAiDriver { traffic, path, racing };
struct ScenarioAiCar {
    std::string vehicle_path;                          // resolved against the scenario file's directory
    ScenarioAiDriver driver = ScenarioAiDriver::traffic;
    std::string road;                                  // a [[roads]] name of the scenario's world
    double start_station_m = 0.0;                      // along the road's centre line, m
    double lane_offset_m = 0.0;                        // left of the centre line positive, m
    double speed_kmh = 50.0;                           // traffic: desired speed; path: speed cap, km/h
    double limit_fraction = 0.6;                       // path, racing: share of the grip limit, dimensionless, (0, 1]
    int source_line = 0; // the entry's line in the file (0 if built in code), for errors found at run time
};

struct Scenario {
    std::string name;
    std::string description;
    std::string source_path;  // the scenario file as given (empty if built in code)
    std::string vehicle_path; // resolved against the scenario file's directory
    std::string world_path;   // resolved against the scenario file's directory
    Pose start;               // yaw is in radians here (degrees in the file)
    double initial_speed_m_s = 0.0; // forward speed at t = 0, m/s (the file gives km/h)

    double duration_s = 10.0;       // simulated time, s
    double telemetry_rate_hz = 50.0; // rows per simulated second; at most 1 / step_s
    // Physics settings; absent from the file, they are SimulationConfig's defaults.
    double step_s = SimulationConfig{}.step_s; // fixed physics step, s
    SolverKind solver = SimulationConfig{}.solver;
    int solver_iterations = SimulationConfig{}.solver_iterations;
    std::uint32_t seed = SimulationConfig{}.seed;

    bool automatic = false;  // copied into every DriverInputs
    bool auto_clutch = true; // copied into every DriverInputs
    bool steer_by_torque = false; // [driver] steer_by = "torque": copied into every DriverInputs
    int steer_by_line = 0;        // its line in the file, for the error when the vehicle cannot (0 if absent)
    std::vector<InputKeyframe> keyframes; // times non-decreasing
    std::vector<ScenarioAiCar> ai_cars;

    SimulationConfig simulation_config() const;
};

// Reads and checks a scenario file. Throws FileError (file, line, dotted key, problem) for a
// missing file, bad TOML, a missing/unknown/mistyped/out-of-range key, keyframes out of time
// order, or a vehicle/world file that does not exist.
Scenario load_scenario(const std::string& path);
// The same with numbers put at dotted keys first (vde/file_overrides.hpp).
Scenario load_scenario(const std::string& path, const FileOverrides& overrides);

// The driver's inputs at time t: each continuous channel ramps linearly between the keyframes
// that set it, holds its first value before them and its last value after them; a channel no
// keyframe sets keeps the DriverInputs default. Gear changes as a step at its keyframe. Two
// keyframes at the same time make a step in every channel both set (the later one wins).
DriverInputs inputs_at(const Scenario& scenario, double t);

// Checks the parts of a scenario that depend on the car (a gear the gearbox does not have).
// Throws FileError pointing at the scenario file.
void validate_scenario(const Scenario& scenario, const VehicleSettings& vehicle);

// The car model (vde::Model, simulation.hpp) by name: "ode" or "analytic". Throws
// std::invalid_argument with a message for the user for any other name.
Model parse_model(const std::string& name);
const char* model_name(Model model);

// Passed to the progress callback at regular simulated intervals and once at the end.
struct RunProgress {
    double time_s = 0.0;
    double duration_s = 0.0;
    double speed_kmh = 0.0;
    double engine_rpm = 0.0;
    int gear = 0;
    bool finished = false;
};

struct RunOptions {
    Model model = Model::ode; // overrides the scenario's SimulationConfig::model
    std::function<void(const RunProgress&)> progress; // may be empty
    double progress_interval_s = 1.0;                 // simulated time between progress calls, s
};

// What an AI car of the scenario did.
struct AiCarSummary {
    std::string vehicle_name;
    double distance_m = 0.0;       // path length travelled, m
    double max_speed_kmh = 0.0;
    double final_speed_kmh = 0.0;  // magnitude of the CG velocity
    double max_lane_offset_m = 0.0; // largest distance of the CG from its lane's centre line, m
    Vec3 final_position_m;          // CG at the end, world frame
    int car_contacts = 0;           // contacts with another car's body that began
};

struct RunSummary {
    std::string scenario_name;
    std::string vehicle_name;
    std::string world_name;
    Model model = Model::ode;
    double step_s = 0.0;
    long long steps = 0;
    std::size_t telemetry_rows = 0;
    double wall_time_s = 0.0; // host time spent stepping; the only field that is not deterministic

    double duration_s = 0.0;        // simulated, s
    double distance_m = 0.0;        // path length travelled, m
    double max_speed_kmh = 0.0;
    double final_speed_kmh = 0.0;   // magnitude of the CG velocity
    double final_forward_speed_m_s = 0.0;
    Vec3 start_position_m;          // CG at t = 0, world frame
    Vec3 final_position_m;          // CG at the end, world frame
    double final_yaw_deg = 0.0;
    double final_displacement_m = 0.0; // horizontal distance of the CG from its start, m
    double max_displacement_m = 0.0;   // largest horizontal distance of the CG from its start, m
    double max_engine_rpm = 0.0;
    int final_gear = 0;
    std::vector<int> gears_used;    // every gear the gearbox was in, ascending
    double max_lateral_accel_m_s2 = 0.0;     // largest |a_y|
    double max_longitudinal_accel_m_s2 = 0.0; // largest forward a_x
    double max_deceleration_m_s2 = 0.0;       // largest -a_x
    double max_abs_roll_deg = 0.0;
    double max_abs_pitch_deg = 0.0;

    // Only when the run started from rest (below 1 km/h).
    std::optional<double> time_0_100_kmh_s;
    std::optional<double> quarter_mile_s;        // 402.336 m
    std::optional<double> quarter_mile_speed_kmh;

    // The first brake application while moving (brake pedal > 0 above 1 km/h), and the stop
    // that followed it (speed below 0.1 m/s).
    std::optional<double> brake_start_time_s;
    std::optional<double> brake_start_speed_kmh;
    std::optional<double> stop_time_s;     // from brake_start_time_s to standstill, s
    std::optional<double> stop_distance_m; // travelled over that time, m

    std::vector<AiCarSummary> ai_cars; // the scenario's order
    int car_contacts = 0;              // the scripted car's contacts with another car's body that began
};

// Loads the scenario's vehicle and world, builds the Simulation, steps it for duration_s while
// feeding inputs_at(t), writes a telemetry row at t = k / telemetry_rate_hz (k = 0, 1, ...,
// floor(duration_s * rate)) and returns the summary. Throws FileError for bad files.
RunSummary run_scenario(const Scenario& scenario, const RunOptions& options = {},
                        TelemetrySink* telemetry = nullptr);

// The same with the vehicle and world already in memory (e.g. built in code); the scenario's
// paths are ignored.
RunSummary run_scenario(const Scenario& scenario, const VehicleSettings& vehicle, const WorldSettings& world,
                        const RunOptions& options = {}, TelemetrySink* telemetry = nullptr);

// What kind of VDE file a path holds, for `vde check`.
enum class FileKind { vehicle, world, scenario };

// Guesses from the top-level keys: `vehicle`/`world`/`keyframes` make a scenario, `engine`/
// `transmission`/`body` a vehicle, anything else a world. Throws FileError for a missing file
// or bad TOML.
FileKind guess_file_kind(const std::string& path);

} // namespace vde
