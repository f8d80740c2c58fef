// Plays a scenario through a Simulation and sums up what happened.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "sim/scenario_ai.hpp"
#include "vde/files.hpp"
#include "vde/scenario.hpp"

namespace vde {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kFromRestMS = 1.0 / 3.6;  // below 1 km/h at t = 0 counts as a standing start
constexpr double kHundredKmhMS = 100.0 / 3.6;
constexpr double kQuarterMileM = 402.336;
constexpr double kMovingMS = 1.0 / 3.6;    // braking only counts once the car moves faster than 1 km/h
constexpr double kStoppedMS = 0.1;         // a car slower than this has stopped

double speed_of(const VehicleState& s) {
    return std::sqrt(s.velocity.x * s.velocity.x + s.velocity.y * s.velocity.y + s.velocity.z * s.velocity.z);
}

double horizontal_distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The time a quantity crossed a threshold between two steps, by linear interpolation: a step
// of 2 ms would otherwise quantise a 0-100 km/h time visibly in the last digit people compare.
double crossing_time(double t0, double v0, double t1, double v1, double threshold) {
    if (v1 == v0) return t1;
    return t0 + (t1 - t0) * std::clamp((threshold - v0) / (v1 - v0), 0.0, 1.0);
}

// Step index at which the k-th event of a regular series (interval_s apart) falls.
long long step_of(long long k, double interval_s, double step_s) {
    return std::llround(static_cast<double>(k) * interval_s / step_s);
}

class Tracker {
public:
    explicit Tracker(RunSummary& s) : s_(s) {}

    void first(const VehicleState& st, const DriverInputs& in) {
        s_.start_position_m = st.position;
        from_rest_ = speed_of(st) < kFromRestMS;
        // The gearbox has not acted on the first inputs yet, so t = 0's gear is not "used".
        observe(st, in, false);
    }

    void observe(const VehicleState& st, const DriverInputs& in, bool count_gear = true) {
        const double v = speed_of(st);
        const double t = st.time_s;
        s_.max_speed_kmh = std::max(s_.max_speed_kmh, v * 3.6);
        s_.max_engine_rpm = std::max(s_.max_engine_rpm, st.engine_rpm);
        if (count_gear) gears_.insert(st.gear);
        s_.max_lateral_accel_m_s2 = std::max(s_.max_lateral_accel_m_s2, std::abs(st.lateral_accel_m_s2));
        s_.max_longitudinal_accel_m_s2 = std::max(s_.max_longitudinal_accel_m_s2, st.longitudinal_accel_m_s2);
        s_.max_deceleration_m_s2 = std::max(s_.max_deceleration_m_s2, -st.longitudinal_accel_m_s2);
        const EulerAngles e = euler_angles(st.orientation);
        s_.max_abs_roll_deg = std::max(s_.max_abs_roll_deg, std::abs(e.roll_rad) * kRadToDeg);
        s_.max_abs_pitch_deg = std::max(s_.max_abs_pitch_deg, std::abs(e.pitch_rad) * kRadToDeg);
        s_.max_displacement_m = std::max(s_.max_displacement_m, horizontal_distance(st.position, s_.start_position_m));

        if (from_rest_ && has_prev_) {
            if (!s_.time_0_100_kmh_s && v >= kHundredKmhMS)
                s_.time_0_100_kmh_s = crossing_time(prev_t_, prev_v_, t, v, kHundredKmhMS);
            if (!s_.quarter_mile_s && st.distance_m >= kQuarterMileM) {
                s_.quarter_mile_s = crossing_time(prev_t_, prev_d_, t, st.distance_m, kQuarterMileM);
                s_.quarter_mile_speed_kmh = v * 3.6;
            }
        }
        // The pedal value is the one applied from t on, so the stop is timed from here.
        if (!s_.brake_start_time_s && in.brake > 0.0 && v > kMovingMS) {
            s_.brake_start_time_s = t;
            s_.brake_start_speed_kmh = v * 3.6;
            brake_start_distance_ = st.distance_m;
        } else if (s_.brake_start_time_s && !s_.stop_time_s && v < kStoppedMS) {
            s_.stop_time_s = t - *s_.brake_start_time_s;
            s_.stop_distance_m = st.distance_m - brake_start_distance_;
        }
        prev_t_ = t;
        prev_v_ = v;
        prev_d_ = st.distance_m;
        has_prev_ = true;
    }

    void last(const VehicleState& st) {
        s_.duration_s = st.time_s;
        s_.distance_m = st.distance_m;
        s_.final_speed_kmh = speed_of(st) * 3.6;
        s_.final_forward_speed_m_s = st.forward_speed_m_s;
        s_.final_position_m = st.position;
        s_.final_yaw_deg = euler_angles(st.orientation).yaw_rad * kRadToDeg;
        s_.final_displacement_m = horizontal_distance(st.position, s_.start_position_m);
        s_.final_gear = st.gear;
        s_.gears_used.assign(gears_.begin(), gears_.end());
    }

private:
    RunSummary& s_;
    std::set<int> gears_;
    bool from_rest_ = false;
    bool has_prev_ = false;
    double prev_t_ = 0.0;
    double prev_v_ = 0.0;
    double prev_d_ = 0.0;
    double brake_start_distance_ = 0.0;
};

RunProgress progress_of(const VehicleState& st, double duration_s, bool finished) {
    RunProgress p;
    p.time_s = st.time_s;
    p.duration_s = duration_s;
    p.speed_kmh = speed_of(st) * 3.6;
    p.engine_rpm = st.engine_rpm;
    p.gear = st.gear;
    p.finished = finished;
    return p;
}

} // namespace

RunSummary run_scenario(const Scenario& scenario, const RunOptions& options, TelemetrySink* telemetry) {
    // Only the first problem is reported, vehicle before world, like a compiler's first error.
    VehicleSettings vehicle = load_vehicle(scenario.vehicle_path);
    WorldSettings world = load_world(scenario.world_path);
    return run_scenario(scenario, vehicle, world, options, telemetry);
}

RunSummary run_scenario(const Scenario& scenario, const VehicleSettings& vehicle, const WorldSettings& world,
                        const RunOptions& options, TelemetrySink* telemetry) {
    validate_scenario(scenario, vehicle);

    RunSummary summary;
    summary.scenario_name = scenario.name;
    summary.vehicle_name = vehicle.name;
    summary.world_name = world.name;
    summary.model = options.model;
    summary.step_s = scenario.step_s;

    const auto wall_start = std::chrono::steady_clock::now();
    SimulationConfig config = scenario.simulation_config();
    config.model = options.model;
    Simulation sim(world, config);
    const VehicleId car = sim.add_vehicle(vehicle, scenario.start);
    if (scenario.initial_speed_m_s != 0.0) sim.set_velocity(car, scenario.initial_speed_m_s);
    ScenarioAiCars ai(scenario, world, sim, car, vehicle);

    const double step = scenario.step_s;
    const long long steps = std::max(1LL, std::llround(scenario.duration_s / step));
    // The small allowance keeps 40 s at 50 Hz from losing its last row to 1999.9999999.
    const long long rows = static_cast<long long>(std::floor(scenario.duration_s * scenario.telemetry_rate_hz + 1e-9)) + 1;
    const double row_interval = 1.0 / scenario.telemetry_rate_hz;
    const double progress_interval = options.progress_interval_s > 0.0 ? options.progress_interval_s : 1.0;

    long long next_row = 0;
    long long next_progress = 0;
    auto emit = [&](long long i, const VehicleState& st, const DriverInputs& in) {
        while (telemetry && next_row < rows && std::min(step_of(next_row, row_interval, step), steps) <= i) {
            telemetry->write(st, in);
            ++summary.telemetry_rows;
            ++next_row;
        }
        if (i == steps) {
            if (options.progress) options.progress(progress_of(st, scenario.duration_s, true));
            return;
        }
        if (options.progress && step_of(next_progress, progress_interval, step) <= i) {
            options.progress(progress_of(st, scenario.duration_s, false));
            while (step_of(next_progress, progress_interval, step) <= i) ++next_progress;
        }
    };

    Tracker tracker(summary);
    DriverInputs in = inputs_at(scenario, 0.0);
    sim.set_inputs(car, in); // so the t = 0 row can show what the driver does from the start
    VehicleState st = sim.state(car);
    tracker.first(st, in);
    emit(0, st, in);
    for (long long i = 1; i <= steps; ++i) {
        sim.set_inputs(car, in);
        ai.drive(step);
        sim.step();
        ai.observe(summary.car_contacts);
        // The timeline is read at i * step rather than the simulation's summed clock so that a
        // keyframe at 3.6 s takes effect on the step that starts at 3.6 s, whatever rounding.
        in = inputs_at(scenario, static_cast<double>(i) * step);
        st = sim.state(car);
        tracker.observe(st, in);
        emit(i, st, in);
    }
    tracker.last(st);
    summary.ai_cars = ai.summaries();
    summary.steps = steps;
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return summary;
}

} // namespace vde
