// AI drivers (issue 12): a path follower for any vehicle, a racing driver on a computed racing
// line, traffic that keeps its lane and follows the car ahead (IDM), and a headless race. Each
// driver turns a VehicleState into DriverInputs, so the same car can be driven by a person, a
// scenario timeline or an AI, and switched between them at any step. ODE-free: only the race
// runner (run_race) steps a vde::Simulation. See docs/ai.md.
//
//   vde::DrivePath track = vde::load_track("worlds/tracks/oval.toml");
//   vde::PathFollower ai(track, car_settings, world_settings);
//   for (...) { sim.set_inputs(car, ai.drive(sim.state(car), sim.step_size())); sim.step(); }
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vde/driver_inputs.hpp"
#include "vde/simulation.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"
#include "vde/world_settings.hpp"

namespace vde {

// ---------------------------------------------------------------------------------------------
// Path geometry (src/ai/drive_path.cpp)

struct PlanePoint {
    double x_m = 0.0; // world x, m
    double y_m = 0.0; // world y, m
};

// Where a point lies relative to a path.
struct PathLocation {
    double station_m = 0.0;   // arc length of the nearest centre-line point, m, in [0, length)
    double offset_m = 0.0;    // signed distance from the centre line, left of the direction of travel positive, m
    double heading_rad = 0.0; // direction of travel at that point, rad
    std::size_t sample = 0;   // index of the sample before the foot point (a hint for the next search)
};

// A centre line through points (x, y) with a width: a world road, a racing line, a scenario's
// waypoints. The points are joined by a Catmull-Rom spline (through every point) and resampled
// every `spacing_m` of arc length; a closed path joins its last point to its first.
class DrivePath;
// A world road's centre line as a path (the spline the terrain was pressed along, sampled every
// 2 m) and its paved width. std::invalid_argument if the world has no road of that name.
DrivePath road_path(const WorldSettings& world, const std::string& road_name);

class DrivePath {
public:
    DrivePath() = default;
    // At least 2 points (3 when closed), finite, consecutive ones apart; width_m > 0, m;
    // spacing_m in [0.1, 50], m. Otherwise std::invalid_argument.
    DrivePath(const std::vector<PlanePoint>& points, double width_m, bool closed, double spacing_m = 1.0);

    bool closed() const { return closed_; }
    double width_m() const { return width_m_; }
    double length_m() const { return length_m_; }
    // The resampled centre line: sample k at station k·length/size (closed) or spaced evenly from
    // 0 to length (open; the last sample is the end).
    const std::vector<PlanePoint>& samples() const { return samples_; }
    double sample_station_m(std::size_t k) const { return stations_[k]; }

    // A station wrapped into [0, length) when closed, clamped to [0, length] when open, m.
    double wrap(double station_m) const;
    PlanePoint point_at(double station_m) const;
    double heading_at(double station_m) const;   // rad
    double curvature_at(double station_m) const; // 1/m, positive turning left
    // The nearest point of the centre line. With hint (the last answer's sample) it searches a
    // window of ±window_m around it, so a closed path's laps and a hairpin's other side never
    // alias; without it, the whole path.
    PathLocation locate(PlanePoint p) const;
    PathLocation locate(PlanePoint p, std::size_t hint, double window_m = 60.0) const;
    // The same path shifted sideways by offset_m (left positive), e.g. a lane, m. The copy has
    // no heights.
    DrivePath offset(double offset_m) const;

    // The ground's height under each sample (samples().size() of them, finite, m), for a speed
    // plan that knows crests and dips; std::invalid_argument otherwise. road_path sets them.
    void set_heights(const std::vector<double>& heights_m);
    bool has_heights() const { return !heights_.empty(); }
    // Along the path: dz/ds (dimensionless) and the vertical curvature d²z/ds² over the
    // vertical_window_m around the station (1/m; negative over a crest, positive in a dip).
    // Both 0 without heights.
    double grade_at(double station_m) const;
    double vertical_curvature_at(double station_m) const;
    static constexpr double vertical_window_m = 10.0; // a long wheelbase: what a car's body follows, m

private:
    void build(std::vector<PlanePoint> dense);
    PathLocation foot_on_segment(PlanePoint p, std::size_t i) const;
    std::vector<PlanePoint> samples_;
    std::vector<double> stations_;   // m
    std::vector<double> headings_;   // rad
    std::vector<double> curvatures_; // 1/m
    std::vector<double> heading_steps_; // remainder(heading[i + 1] − heading[i], 2π), rad
    std::vector<double> heights_;        // ground under each sample, m (empty: unknown)
    std::vector<double> grades_;         // dz/ds at each sample, dimensionless
    std::vector<double> vertical_curvatures_; // d²z/ds² at each sample, 1/m
    double longest_segment_m_ = 0.0; // the longest chord between consecutive samples, m
    double width_m_ = 0.0;
    double length_m_ = 0.0;
    double spacing_m_ = 1.0;
    bool closed_ = false;
};

// A track file (docs/ai.md): name, width_m, closed, and either points_m = [[x, y], ...] or an
// [oval] table. Errors are vde::FileError (file, line, key).
DrivePath load_track(const std::string& path);

// ---------------------------------------------------------------------------------------------
// What a vehicle can do, from its file and the world (src/ai/vehicle_limits.cpp)

struct VehicleLimits {
    double friction = 0.0;      // usable tyre peak friction: the smallest axle's lateral peak × the world's friction scale × the axle grip scale, dimensionless
    // The vehicle's own steady-state lateral limit on level ground: each axle's tyres at their
    // peaks at the loads the lateral transfer leaves them (springs, bars, roll centres, the tyre
    // model's load sensitivity), capped by the rollover threshold g·t/(2h); without downforce.
    // What the speed plan takes in place of friction·g (docs/ai.md), m/s²
    double lateral_limit_m_s2 = 0.0;
    double gravity_m_s2 = 9.81; // m/s²
    double wheelbase_m = 0.0;   // m
    double cg_to_rear_axle_m = 0.0; // along the body, m (pure pursuit steers the rear axle)
    double lock_rad = 0.0;      // road-wheel angle at full lock, rad
    double front_m = 0.0;       // CG to the front bumper, m
    double rear_m = 0.0;        // CG to the rear bumper, m
    double half_width_m = 0.0;  // half the body width, m
    double top_speed_m_s = 0.0; // the governor's limit, or 0 for none, m/s
    std::vector<double> drive_peak_slip; // per axle: its tyre's peak slip ratio if driven, else 0, dimensionless
};
VehicleLimits vehicle_limits(const VehicleSettings& vehicle, const WorldSettings& world);

// Heading about world z of a vehicle state's orientation, rad.
double vehicle_yaw(const VehicleState& state);

// ---------------------------------------------------------------------------------------------
// Speed plan (src/ai/speed_profile.cpp)

struct SpeedProfileSettings {
    double limit_fraction = 0.6;    // share of the lateral limit a_lim used for cornering, dimensionless, (0, 1]
    double braking_fraction = 0.6;  // share of a_lim used for the planned braking, dimensionless, (0, 1]
    double max_speed_m_s = 80.0;    // never plan faster, m/s
};

// v(s) = min(sqrt(f·a_lim/|kappa|), max speed), a_lim = VehicleLimits::lateral_limit_m_s2 (the
// issue's mu·g with the vehicle's own mu), with acceleration out of bends within the friction
// circle, v(s + ds)² <= v(s)² + 2·f·sqrt(a_lim² - (v²·kappa)²)·ds, and braking points,
// v(s)² <= v(s + ds)² + 2·b·ds, b = braking_fraction·a_lim. A closed path wraps around; an open
// one ends at rest. On a path with heights each limit is scaled by the load share
// n(v) = cos θ + v²·κv/g the grade θ and the vertical curvature κv leave, so the bend limit is
// v² = f·a_lim·cos θ / (|kappa| − f·a_lim·κv/g), and over a crest v² <= f·g·cos θ / |κv| keeps
// 1 − f of the weight on the tyres.
class SpeedProfile {
public:
    SpeedProfile() = default;
    SpeedProfile(const DrivePath& path, const VehicleLimits& limits, const SpeedProfileSettings& settings);
    double speed_at(double station_m) const; // m/s
    // The cornering limit alone, without braking points, m/s.
    double corner_speed_at(double station_m) const;

private:
    std::vector<double> speed_m_s_;
    std::vector<double> corner_m_s_;
    std::vector<double> stations_m_; // the path's sample stations, m
    double length_m_ = 0.0;          // m
    bool closed_ = false;
    double interpolate(const std::vector<double>& v, double station_m) const;
};

// ---------------------------------------------------------------------------------------------
// Steering (src/ai/pure_pursuit.cpp) and pedals (src/ai/speed_control.cpp)

struct PurePursuitSettings {
    double lookahead_time_s = 0.5; // look-ahead distance grows with speed at this rate, s
    double min_lookahead_m = 4.0;  // m
    double min_lookahead_wheelbases = 3.0; // and never under this many wheelbases, dimensionless
    double max_lookahead_m = 40.0; // m
    // How fast the gain on the kinematic lock learns from the yaw-rate error (the car's
    // understeer), per s of relative curvature error, 1/s
    double yaw_trim_rate_per_s = 1.5;
};

// Pure pursuit (Coulter 1992) about the rear axle: steer = atan(2·L·sin(alpha)/l_d) times a gain
// learnt from the yaw rate, so an understeering car still reaches the wanted curvature.
class PurePursuit {
public:
    explicit PurePursuit(PurePursuitSettings settings = {}) : settings_(settings) {}
    // The steering input (-1..1) that drives towards the path point l_d ahead of `location`.
    double steer(const DrivePath& path, const PathLocation& location, const VehicleState& state,
                 const VehicleLimits& limits, double dt_s);
    void reset() { gain_ = 1.0; }
    double gain() const { return gain_; } // the learnt lock per kinematic lock, dimensionless

private:
    PurePursuitSettings settings_;
    double gain_ = 1.0; // dimensionless
};

struct SpeedControlSettings {
    double throttle_per_m_s = 0.3;      // proportional throttle per m/s of speed error, 1/(m/s)
    double throttle_integral_per_m = 0.15; // integral throttle per m of accumulated error, 1/m
    double brake_per_m_s = 0.25;        // brake pedal per m/s too fast past the dead band, 1/(m/s)
    double brake_dead_band_m_s = 0.3;   // lifting off is enough below this excess, m/s
    double brake_feedforward_s2_per_m = 0.08; // brake pedal per m/s² of planned deceleration, s²/m
    double traction_recovery_per_s = 1.0; // the throttle's share comes back at this rate once the wheels grip, 1/s
};

// Pedals for a target speed (and an optional planned deceleration), in drive with the library's
// automatic box (DriverInputs::automatic); PathFollower replaces the gear with GearChoice's
// unless PathFollowerSettings::own_gear_choice is false.
class SpeedControl {
public:
    explicit SpeedControl(SpeedControlSettings settings = {}) : settings_(settings) {}
    DriverInputs pedals(double target_m_s, double speed_m_s, double planned_decel_m_s2, double dt_s);
    // Eases the throttle as a driver does by feel when a driven wheel spins past its tyre's peak
    // slip, and gives it back at traction_recovery_per_s once it grips.
    void limit_traction(DriverInputs& inputs, const VehicleState& state, const VehicleLimits& limits, double dt_s);
    void reset() {
        integral_ = 0.0;
        traction_ = 1.0;
    }

private:
    SpeedControlSettings settings_;
    double integral_ = 0.0;
    double traction_ = 1.0; // share of the asked throttle the wheels' grip allows now, dimensionless
};

// The AI's own shifting (src/ai/gear_choice.cpp), from the vehicle's gear ratios and redline.
struct GearChoiceSettings {
    double upshift_redline_fraction = 0.95;          // up above this share of the redline, dimensionless
    double downshift_below_redline_fraction = 0.5;   // down only below this share, dimensionless
    double downshift_lands_below_redline_fraction = 0.8; // and only if the lower gear lands below this share, dimensionless
    double hold_s = 0.5;                             // no second shift within this, s
    double first_gear_below_m_s = 2.0;               // first gear at walking pace, m/s
};

class GearChoice {
public:
    explicit GearChoice(const VehicleSettings& vehicle, GearChoiceSettings settings = {});
    int choose(const VehicleState& state, double dt_s); // the forward gear to ask for
    void reset() { gear_ = 0; }

private:
    std::vector<double> ratios_;
    double redline_rpm_;
    // Engine rpm per m/s of road speed per unit gear ratio (final drive over the first driven
    // axle's wheel radius), rpm/(m/s)
    double rpm_per_m_s_ = 0.0;
    GearChoiceSettings settings_;
    int gear_ = 0;
    double since_shift_s_ = 1e9; // s
};

// ---------------------------------------------------------------------------------------------
// The path follower (src/ai/path_follower.cpp)

struct PathFollowerSettings {
    SpeedProfileSettings speed;
    PurePursuitSettings steering;
    SpeedControlSettings pedals;
    GearChoiceSettings gears;
    // true: the AI shifts by the revs itself (GearChoice); false: the library's automatic box
    bool own_gear_choice = true;
    double speed_preview_s = 0.4; // the speed plan is read this far ahead of the car, s
};

class PathFollower {
public:
    // Keeps a copy of the path; the grip and geometry come from the vehicle and the world.
    PathFollower(DrivePath path, const VehicleSettings& vehicle, const WorldSettings& world,
                 PathFollowerSettings settings = {});
    DriverInputs drive(const VehicleState& state, double dt_s);
    // Where the car was at the last drive(), and the speed it aimed for.
    const PathLocation& location() const { return location_; }
    double target_speed_m_s() const { return target_m_s_; }
    const DrivePath& path() const { return path_; }
    const SpeedProfile& profile() const { return profile_; }
    const VehicleLimits& limits() const { return limits_; }
    // Caps the target speed (traffic, a car ahead), m/s; infinity for none.
    void set_speed_cap(double cap_m_s) { cap_m_s_ = cap_m_s; }
    void reset(); // forget the integrators and the search hint (after a teleport, a driver switch)

private:
    DrivePath path_;
    VehicleLimits limits_;
    PathFollowerSettings settings_;
    SpeedProfile profile_;
    PurePursuit steering_;
    SpeedControl pedals_;
    GearChoice gears_;
    PathLocation location_;
    bool located_ = false;
    double target_m_s_ = 0.0;
    double cap_m_s_;
};

// ---------------------------------------------------------------------------------------------
// Car following (src/ai/idm.cpp): the Intelligent Driver Model, Treiber, Hennecke & Helbing,
// "Congested traffic states in empirical observations and microscopic simulations", Phys. Rev. E
// 62, 1805 (2000). Defaults are their Table I values for a car on a motorway, but a city v0.

struct IdmSettings {
    double desired_speed_m_s = 120.0 / 3.6; // v0, m/s (Table I: 120 km/h)
    double time_gap_s = 1.6;                // T, safe time headway, s (Table I: 1.6 s)
    double min_gap_m = 2.0;                 // s0, jam distance, bumper to bumper, m (Table I: 2 m)
    double max_accel_m_s2 = 0.73;           // a, m/s² (Table I: 0.73 m/s²)
    double comfortable_decel_m_s2 = 1.67;   // b, m/s² (Table I: 1.67 m/s²)
    double exponent = 4.0;                  // delta, dimensionless (Table I: 4)
};

// dv/dt = a·[1 - (v/v0)^delta - (s*/s)²], s* = s0 + v·T + v·dv/(2·sqrt(a·b)); dv = v - v_ahead,
// m/s; gap s bumper to bumper, m; a gap of +infinity is a free road. m/s².
double idm_acceleration(const IdmSettings& idm, double speed_m_s, double gap_m, double closing_speed_m_s);
// The steady gap at speed v behind a car at the same speed: (s0 + v·T) / sqrt(1 - (v/v0)^delta), m.
double idm_equilibrium_gap(const IdmSettings& idm, double speed_m_s);

// Something on or near the path: another car, a stopped car, a fallen tree.
struct PathObstacle {
    PlanePoint position;   // its reference point (a car's CG), m
    double speed_m_s = 0.0; // along its own heading, m/s
    double heading_rad = 0.0; // rad
    double rear_m = 0.0;    // reference point to its rear end, m
    double half_width_m = 1.0; // m
};

// The nearest obstacle ahead in a corridor of the path: its gap (bumper to bumper) and speed.
struct LeaderGap {
    bool found = false;
    double gap_m = 0.0;     // m
    double speed_m_s = 0.0; // its speed along the path, m/s
};
LeaderGap leader_ahead(const DrivePath& path, const PathLocation& self, double self_front_m, double corridor_half_width_m,
                       const std::vector<PathObstacle>& obstacles, double horizon_m = 250.0);

// ---------------------------------------------------------------------------------------------
// Traffic (src/ai/traffic_driver.cpp): keeps its lane at a set speed and follows the car ahead.

struct TrafficDriverSettings {
    IdmSettings idm;
    PurePursuitSettings steering;
    SpeedControlSettings pedals;
    double lane_half_width_m = 1.75; // what counts as in the lane, from its centre, m
    double stop_hold_speed_m_s = 0.3; // below this with the IDM asking to stop, the brake holds the car, m/s
};

class TrafficDriver {
public:
    // lane: the lane's centre line (DrivePath::offset of a road's centre line).
    TrafficDriver(DrivePath lane, const VehicleSettings& vehicle, const WorldSettings& world,
                  TrafficDriverSettings settings = {});
    DriverInputs drive(const VehicleState& state, double dt_s, const std::vector<PathObstacle>& others);
    const PathLocation& location() const { return location_; }
    const LeaderGap& leader() const { return leader_; }
    double commanded_accel_m_s2() const { return accel_m_s2_; }

private:
    DrivePath lane_;
    VehicleLimits limits_;
    TrafficDriverSettings settings_;
    PurePursuit steering_;
    SpeedControl pedals_;
    PathLocation location_;
    bool located_ = false;
    LeaderGap leader_;
    double reference_m_s_ = 0.0; // the IDM's speed, integrated from its acceleration, m/s
    bool started_ = false;
    double accel_m_s2_ = 0.0;
};

// ---------------------------------------------------------------------------------------------
// The racing line (src/ai/racing_line.cpp) and the racing driver (src/ai/racing_driver.cpp)

struct RacingLineSettings {
    double edge_margin_m = 1.5; // keep the line this far inside each edge (half a car and a bit), m
    int iterations = 200;       // smoothing passes at each resolution, dimensionless
    double spacing_m = 4.0;     // sample spacing of the line while it is smoothed, m
};
// A minimum-curvature line within the track: each point moves to the mean of its neighbours,
// then back inside the corridor, until it settles (the elastic-band approach). Closed tracks only.
DrivePath racing_line(const DrivePath& track, const RacingLineSettings& settings = {});

struct RacingDriverSettings {
    double limit_fraction = 0.8; // share of the friction limit used in corners, dimensionless, (0, 1]
    // 0..1: a skilled driver looks less far ahead (tighter tracking) and trims faster, dimensionless
    double skill = 0.7;
    // 0..1: an aggressive driver brakes later (nearer the limit) and follows closer, dimensionless
    double aggression = 0.5;
    RacingLineSettings line;
    // Recovery: beyond the edge by this much, or heading this far off the line, the driver slows
    // down and steers back, m and rad.
    double off_track_margin_m = 0.5;
    double spin_heading_rad = 1.2;
    double recovery_speed_m_s = 6.0; // m/s
};

class RacingDriver {
public:
    RacingDriver(const DrivePath& track, const VehicleSettings& vehicle, const WorldSettings& world,
                 RacingDriverSettings settings = {});
    // others: the other cars, so it does not drive into the one ahead.
    DriverInputs drive(const VehicleState& state, double dt_s, const std::vector<PathObstacle>& others = {});
    bool recovering() const { return recovering_; }
    const DrivePath& line() const { return follower_.path(); }
    const PathFollower& follower() const { return follower_; }
    // Where the car is on the track itself (not the line).
    const PathLocation& track_location() const { return track_location_; }

private:
    DrivePath track_;
    RacingDriverSettings settings_;
    PathFollower follower_;
    IdmSettings follow_;
    PathLocation track_location_;
    bool located_ = false;
    bool recovering_ = false;
};

// ---------------------------------------------------------------------------------------------
// Lap timing (src/ai/race_director.cpp) and a headless race (src/ai/race.cpp)

enum class IncidentKind { contact, off_track, spin };
struct RaceIncident {
    double time_s = 0.0;     // s
    int car = -1;            // index into the race's cars
    IncidentKind kind = IncidentKind::contact;
    int other_car = -1;      // contact with another car: its index; otherwise -1
    double impulse_n_s = 0.0; // contact: normal impulse, N·s
    double station_m = 0.0;  // where on the track, m
};

struct CarRaceResult {
    std::string name;                  // the vehicle's name
    std::vector<double> lap_times_s;   // one per finished lap, s
    double total_time_s = 0.0;         // finish time, s (NaN when not finished)
    bool finished = false;
    int position = 0;                  // 1-based, by laps done then distance, then finish time
    double distance_m = 0.0;           // along the track, from the start line, m
    double best_lap_s = 0.0;           // s (NaN without a lap)
};

// Follows each car round a closed track: laps (crossing the start line at station 0 going
// forward, timed between steps), positions and incidents.
class RaceDirector {
public:
    RaceDirector(const DrivePath& track, int cars, int laps);
    // Call after each step with each car's position; starts count from the first call.
    void update(double time_s, const std::vector<PlanePoint>& positions, const std::vector<double>& yaws_rad);
    void add_contact(double time_s, int car, int other_car, double impulse_n_s);
    bool all_finished() const;
    std::vector<CarRaceResult> results() const;
    const std::vector<RaceIncident>& incidents() const { return incidents_; }
    const PathLocation& location(int car) const { return cars_[static_cast<std::size_t>(car)].location; }

private:
    struct Car {
        PathLocation location;
        double start_station_m = 0.0;
        double progress_m = 0.0;    // along the track since the start, m
        int laps_done = 0;
        double last_line_time_s = 0.0;
        std::vector<double> laps_s;
        double finish_s = 0.0;
        bool finished = false;
        bool off_track = false;
        bool spun = false;
        std::vector<double> last_contact_s; // last contact with each car of higher index, s
    };
    DrivePath track_;
    int laps_;
    std::vector<Car> cars_;
    std::vector<RaceIncident> incidents_;
    bool started_ = false;
    double last_update_s_ = 0.0; // s
};

struct RaceSettings {
    std::vector<VehicleSettings> vehicles; // the grid, pole first
    WorldSettings world;
    DrivePath track;                       // closed
    int laps = 3;
    RacingDriverSettings driver;
    SimulationConfig simulation;
    double max_time_s = 0.0;  // stop here even if not all have finished; 0: laps × track length / (3 m/s), s
    double grid_spacing_m = 0.0; // between grid rows; 0: the longest car plus 4 m, m
};

struct RaceResult {
    std::vector<CarRaceResult> cars;     // grid order
    std::vector<RaceIncident> incidents; // in time order
    double duration_s = 0.0;             // simulated time, s
    double track_length_m = 0.0;         // m
    int laps = 0;
};

RaceResult run_race(const RaceSettings& settings);

} // namespace vde
