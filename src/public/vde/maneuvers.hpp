// Standard test maneuvers, driven by closed-loop drivers the way magazines and ISO standards run
// them, on a flat test track. docs/maneuvers.md defines each one and its metrics.
//
//   vde::ManeuverResult r = vde::run_maneuver(vde::parse_maneuver("accel"),
//                                             vde::load_vehicle("vehicles/corvette_c5.toml"));
//   double t = *r.metric("t_0_60_mph_s");
//
// Every maneuver takes the model (ODE or analytic) as an option and passes it to the Simulation,
// so the same driver drives either model.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vde/simulation.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/world_settings.hpp"

namespace vde {

enum class ManeuverKind { accel, topspeed, brake, skidpad, coastdown, stepsteer, lanechange, tilttable, jturn, barrier, snaking,
                          understeer, gearspeeds };

// The performance and handling maneuvers, in the order of the table: the ones `vde validate`
// runs against published road-test figures.
const std::vector<ManeuverKind>& all_maneuvers();
// The rollover maneuvers of the vehicle types (issue 10): tilt table and J-turn. Rigs rather than
// road tests, so not in the validation (no published figure exists for the shipped cars); ODE only.
const std::vector<ManeuverKind>& rollover_maneuvers();
// The crash maneuvers (issue 13): the full-width rigid barrier. ODE only.
const std::vector<ManeuverKind>& crash_maneuvers();
// The towing maneuvers (issue 10): snaking, a car with ManeuverOptions::trailer. ODE only.
const std::vector<ManeuverKind>& towing_maneuvers();
// The steady-state handling maneuvers (issue 15): understeer (SAE J266 constant radius). No
// published figure exists for the shipped cars, so not in the validation.
const std::vector<ManeuverKind>& handling_maneuvers();
// The drivetrain maneuvers (issue 15): gearspeeds, the speed at the rev limiter in each gear.
const std::vector<ManeuverKind>& drivetrain_maneuvers();
const char* maneuver_name(ManeuverKind kind);
// "accel" -> ManeuverKind::accel (any maneuver of either list); throws std::invalid_argument naming the valid names otherwise.
ManeuverKind parse_maneuver(const std::string& name);

// Reported at regular simulated intervals while a maneuver runs.
struct ManeuverProgress {
    std::string phase;      // e.g. "launch at 3000 rpm", "run at 85 km/h"
    double time_s = 0.0;    // simulated time of the current run, s
    double speed_kmh = 0.0; // forward speed, km/h
};

struct ManeuverOptions {
    Model model = Model::ode;
    SimulationConfig simulation;          // step etc.; its model is replaced by `model`
    std::optional<WorldSettings> world;   // default: test_track()
    double skidpad_diameter_m = 91.44;    // 300 ft, the magazines' circle
    // The skidpad's ramp ends at this lateral acceleration, g: 1.6 is past any road tyre; a car
    // with slicks and downforce needs more.
    double skidpad_max_g = 1.6;
    // understeer: the constant radius of the steady states, m (SAE J266's constant-radius method;
    // 100 m puts 0.05-0.4 g between 25 and 71 km/h, clear of walking-pace tyre effects)
    double understeer_radius_m = 100.0;
    double barrier_speed_kmh = 56.0;      // barrier: impact speed, km/h (NCAP's full-width frontal test)
    std::optional<VehicleSettings> trailer; // snaking: the trailer the vehicle tows (a file with a [hitch])
    std::function<void(const ManeuverProgress&)> progress; // may be empty
    double progress_interval_s = 1.0;     // simulated time between progress calls, s
};

struct ManeuverMetric {
    std::string name;  // with its unit in the name, e.g. "t_0_60_mph_s"
    double value = 0.0;
};

// A metric with one value per item, e.g. per forward gear ("gear_speeds_kmh"); NaN where not reached.
struct ManeuverArrayMetric {
    std::string name; // with its unit in the name
    std::vector<double> values;
};

// One attempt of a maneuver run at several speeds (the lane change).
struct ManeuverRun {
    double speed_kmh = 0.0; // entry speed, km/h
    bool passed = false;
    std::string detail;     // why it failed, e.g. "left section 3 at x = 52.1 m"
};

struct ManeuverResult {
    ManeuverKind kind = ManeuverKind::accel;
    std::string vehicle; // the vehicle's name
    Model model = Model::ode;
    std::vector<ManeuverMetric> metrics; // in a fixed order per maneuver
    std::vector<ManeuverArrayMetric> array_metrics; // in a fixed order per maneuver; most have none
    std::vector<ManeuverRun> runs;       // empty unless the maneuver runs a speed ladder
    std::vector<std::string> notes;      // how the result came about (launch chosen, gear, ...)
    double simulated_s = 0.0;            // total simulated time over all runs, s

    std::optional<double> metric(const std::string& name) const;
    std::optional<std::vector<double>> metric_array(const std::string& name) const;
};

// The flat, level, dry test track: an infinite plane, ISA sea-level air (1.225 kg/m³), g 9.81 m/s².
WorldSettings test_track();

// Runs one maneuver. Throws std::invalid_argument for a model that cannot run, FileError for bad
// settings, SimulationError for a model failure.
ManeuverResult run_maneuver(ManeuverKind kind, const VehicleSettings& vehicle, const ManeuverOptions& options = {});

// ISO 3888-1 double lane-change course for a vehicle of this width (docs/maneuvers.md).
struct LaneChangeSection {
    double x_start_m = 0.0; // along the track from the entry of section 1, m
    double x_end_m = 0.0;
    double y_right_m = 0.0; // lane boundaries (lines tangent to the cones), y left positive, m
    double y_left_m = 0.0;
};
struct LaneChangeCourse {
    std::vector<LaneChangeSection> gated; // sections 1, 3 and 5-6, which have cones
    double length_m = 0.0;                // sections 1-6, m
};
LaneChangeCourse iso3888_1_course(double vehicle_width_m);

} // namespace vde
