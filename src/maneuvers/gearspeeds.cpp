// gearspeeds: the speed at the rev limiter in each forward gear, driven there by the car itself,
// beside the speed its ratios and rolling radius give (docs/maneuvers.md).
//
// Each gear is a run of its own: the car starts rolling in that gear at start_share of the
// theoretical limiter speed, flat out with the gear held, and runs until its 1-s mean speed stops
// rising. If the engine touched the limiter in that last second, the mean speed is the gear's
// speed; if it never did (the car's drag beats the engine first, as in a road car's top gears),
// the gear's speed is not reached (NaN).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <numbers>

#include "maneuvers/maneuver_runs.hpp"
#include "maneuvers/path.hpp"
#include "maneuvers/path_driver.hpp"
#include "maneuvers/test_car.hpp"

namespace vde::maneuvers {

namespace {
// Starting below the limiter by this share leaves the engine room to pull up to it, and saves
// the long climb from rest through the lower gears, dimensionless.
constexpr double start_share = 0.85;
constexpr double min_start_m_s = 3.0;      // first gear's start, at least walking pace, m/s
constexpr double settled_gain_m_s = 0.05 / 3.6; // the last 1-s mean gained less than this, m/s
constexpr double run_limit_s = 90.0;       // per gear, s
constexpr double rpm_per_rad_s = 60.0 / (2.0 * std::numbers::pi);

// The driven wheels' rolling radius: the first driven axle's (the file's radius is the effective
// rolling radius at the static load, docs/vehicle-format.md), m.
double driven_radius(const VehicleSettings& v) {
    for (const AxleSettings& a : v.axles)
        if (a.driven) return a.wheel_radius_m;
    return v.axles.front().wheel_radius_m;
}
} // namespace

ManeuverResult run_gearspeeds(const VehicleSettings& v, const ManeuverOptions& o) {
    ManeuverResult r;
    const double radius = driven_radius(v);
    const double redline_rad_s = v.engine.redline_rpm / rpm_per_rad_s;
    std::vector<double> reached, theory;
    for (std::size_t gi = 0; gi < v.transmission.gear_ratios.size(); ++gi) {
        const int gear = static_cast<int>(gi) + 1;
        // v = ω_redline · R_e / (gear ratio · final drive)
        const double v_theory = redline_rad_s * radius / (v.transmission.gear_ratios[gi] * v.transmission.final_drive_ratio);
        theory.push_back(v_theory * 3.6);
        const double start = std::max(min_start_m_s, start_share * v_theory);
        TestCar car(v, o, 0.0, 0.0, 0.0, start, gear);
        char phase[48];
        std::snprintf(phase, sizeof phase, "flat out in gear %d", gear);
        car.set_phase(phase);
        const Path lane = Path::from_function([](double) { return 0.0; }, -10.0, 60000.0, 2.0);
        PathDriver steering(lane, v);
        DriverInputs in;
        in.throttle = 1.0;
        in.gear = gear;
        std::deque<double> means;
        double sum = 0.0, rpm_max = 0.0, last_rpm_max = 0.0;
        int count = 0;
        double next = 1.0;
        while (car.time() < run_limit_s) {
            in.steering = steering.steer(car);
            car.set_inputs(in);
            car.step();
            sum += car.speed();
            rpm_max = std::max(rpm_max, car.state().engine_rpm);
            ++count;
            if (car.time() < next - 0.5 * car.dt()) continue;
            means.push_back(sum / count);
            last_rpm_max = rpm_max;
            sum = rpm_max = 0.0;
            count = 0;
            next += 1.0;
            if (means.size() >= 2 && means.back() - means[means.size() - 2] < settled_gain_m_s) break;
        }
        r.simulated_s += car.time();
        const bool limited = last_rpm_max >= v.engine.redline_rpm - 1.0;
        reached.push_back(limited && !means.empty() ? means.back() * 3.6 : not_reached);
        if (!limited) {
            char note[96];
            std::snprintf(note, sizeof note, "gear %d: drag-limited below the rev limiter", gear);
            r.notes.push_back(note);
        }
    }
    add_metric_array(r, "gear_speeds_kmh", reached);
    add_metric_array(r, "gear_speeds_theory_kmh", theory);
    add_metric(r, "rolling_radius_m", radius);
    return r;
}

} // namespace vde::maneuvers
