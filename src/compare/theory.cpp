#include "compare/theory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compare/reference_formulas.hpp"

namespace vde::compare {

double effective_mass(const VehicleSettings& v) {
    return v.body.curb_mass_kg + v.front_axle().wheel_mass_kg + v.rear_axle().wheel_mass_kg; // 2 wheels × m/2 per axle
}

double drag_force(const VehicleSettings& v, const WorldSettings& w, double speed) {
    return 0.5 * w.air_density_kg_m3 * v.aero.drag_coefficient * v.aero.frontal_area_m2 * speed * speed;
}

double static_front_load(const VehicleSettings& v, double weight) {
    return weight * (v.body.cg_position_m.x - v.rear_axle().position_x_m) / v.wheelbase_m();
}

double rolling_force(const VehicleSettings& v, const WorldSettings& w, double speed, double slope) {
    const double weight = v.body.curb_mass_kg * w.gravity_m_s2 * std::cos(slope);
    const double front = static_front_load(v, weight);
    return reference::rolling_coefficient(v.front_axle().tyre, speed) * front +
           reference::rolling_coefficient(v.rear_axle().tyre, speed) * (weight - front);
}

const AxleSettings& driven_axle(const VehicleSettings& v) {
    return v.driven_axle();
}

double front_axle_load(const VehicleSettings& v, double weight, double ground_force) {
    return static_front_load(v, weight) - v.body.cg_position_m.z / v.wheelbase_m() * ground_force;
}

namespace {
double overall_ratio(const VehicleSettings& v, int gear) {
    return v.transmission.gear_ratios[static_cast<std::size_t>(gear - 1)] * v.transmission.final_drive_ratio;
}

double driven_static_load(const VehicleSettings& v, double g) {
    const double weight = v.body.curb_mass_kg * g;
    const double front = static_front_load(v, weight);
    return &driven_axle(v) == &v.front_axle() ? front : weight - front;
}
} // namespace

double engine_speed(const VehicleSettings& v, int gear, double speed, double force, double g) {
    const AxleSettings& a = driven_axle(v);
    const double load = driven_static_load(v, g);
    // Slip ratio in the linear region: F / (Cκ of both wheels at their static load).
    const double slip = force / (2.0 * reference::longitudinal_stiffness(a.tyre, 0.5 * load));
    return speed * (1.0 + slip) / a.wheel_radius_m * overall_ratio(v, gear);
}

double drive_force(const VehicleSettings& v, int gear, double speed, double g) {
    const double k = overall_ratio(v, gear) * v.transmission.efficiency / driven_axle(v).wheel_radius_m;
    double force = 0.0;
    for (int i = 0; i < 30; ++i) force = reference::full_load_torque(v.engine, engine_speed(v, gear, speed, force, g)) * k;
    return force;
}

TopSpeed top_speed(const VehicleSettings& v, const WorldSettings& w) {
    const double g = w.gravity_m_s2;
    const double redline = v.engine.redline_rpm * std::numbers::pi / 30.0;
    TopSpeed best;
    for (int gear = 1; gear <= static_cast<int>(v.transmission.gear_ratios.size()); ++gear) {
        // Surplus force and engine speed both change monotonically enough over the range a gear
        // covers to bracket each limit on a coarse grid and refine it by bisection.
        auto surplus = [&](double s) { return drive_force(v, gear, s, g) - drag_force(v, w, s) - rolling_force(v, w, s); };
        auto over_rev = [&](double s) { return engine_speed(v, gear, s, drive_force(v, gear, s, g), g) > redline; };
        double lo = 0.5, hi = 0.5;
        bool drag_limited = false;
        for (double s = 0.5; s < 200.0; s += 0.25) {
            if (over_rev(s) || surplus(s) < 0.0) {
                hi = s;
                drag_limited = !over_rev(s);
                break;
            }
            lo = s;
        }
        if (hi <= lo) continue; // never reached a limit below 200 m/s
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            if (over_rev(mid) || surplus(mid) < 0.0) hi = mid;
            else lo = mid;
        }
        drag_limited = !over_rev(hi);
        if (lo > best.speed_m_s) best = {lo, gear, drag_limited};
    }
    return best;
}

double coasting_deceleration(const VehicleSettings& v, const WorldSettings& w, double speed) {
    return (drag_force(v, w, speed) + rolling_force(v, w, speed)) / effective_mass(v);
}

double free_roll_acceleration(const VehicleSettings& v, const WorldSettings& w, double slope, double speed) {
    const double weight = v.body.curb_mass_kg * w.gravity_m_s2;
    return (weight * std::sin(slope) - rolling_force(v, w, speed, slope) - drag_force(v, w, speed)) / effective_mass(v);
}

namespace {
// Σ μ(Fz)·Fz of an axle's two tyres at their peak, for an axle load split evenly.
double axle_peak_force(const AxleSettings& a, double axle_load, double friction_scale) {
    const double wheel = 0.5 * std::max(0.0, axle_load);
    return 2.0 * a.tyre.peak_friction * reference::load_factor(a.tyre, wheel) * wheel * friction_scale;
}
} // namespace

double peak_braking_deceleration(const VehicleSettings& v, const WorldSettings& w) {
    const double m = v.body.curb_mass_kg, weight = m * w.gravity_m_s2;
    double decel = v.front_axle().tyre.peak_friction * w.gravity_m_s2;
    for (int i = 0; i < 100; ++i) {
        const double front = front_axle_load(v, weight, -m * decel);
        const double force = axle_peak_force(v.front_axle(), front, w.friction_scale) + axle_peak_force(v.rear_axle(), weight - front, w.friction_scale);
        // The brakes, not the road, slow the wheels' spin, so the tyres decelerate the mass alone;
        // rolling resistance helps.
        decel = (force + rolling_force(v, w, 0.0)) / m;
    }
    return decel;
}

double traction_limited_acceleration(const VehicleSettings& v, const WorldSettings& w) {
    const double m = v.body.curb_mass_kg, weight = m * w.gravity_m_s2;
    const bool front_driven = &driven_axle(v) == &v.front_axle();
    double accel = 0.5 * w.gravity_m_s2;
    for (int i = 0; i < 100; ++i) {
        const double front = front_axle_load(v, weight, m * accel);
        const double load = front_driven ? front : weight - front;
        // The engine spins the driven wheels up itself; the road force accelerates the car and
        // spins up the other axle's wheels, less rolling resistance.
        const AxleSettings& other = front_driven ? v.rear_axle() : v.front_axle();
        const double mass = m + other.wheel_mass_kg; // two wheels of I/R² = m/2
        accel = (axle_peak_force(driven_axle(v), load, w.friction_scale) - rolling_force(v, w, 0.0)) / mass;
    }
    return accel;
}

} // namespace vde::compare
