// understeer: steady-state cornering on a constant radius at several speeds, the constant-radius
// method of SAE J266 (and ISO 4138): the understeer gradient and the yaw-velocity gain
// (docs/maneuvers.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/steering.hpp"
#include "core/wheel_list.hpp"
#include "maneuvers/cruise.hpp"
#include "maneuvers/maneuver_runs.hpp"
#include "maneuvers/path.hpp"
#include "maneuvers/path_driver.hpp"
#include "maneuvers/speed_driver.hpp"
#include "maneuvers/test_car.hpp"
#include "maneuvers/units.hpp"

namespace vde::maneuvers {

namespace {
// The steady states, as lateral accelerations in g: from 0.05 g to 0.4 g, well inside the linear
// range of a road tyre (its lateral force stays proportional to slip angle to about half its
// peak), and enough points for the gradient's slope and its curvature (load transfer on
// load-sensitive tyres bends the curve a little).
constexpr std::array<double, 8> levels_g = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40};
// The yaw-velocity gain is reported at this level's speed (61.8 km/h on the 100 m circle).
constexpr std::size_t yaw_gain_level = 5; // 0.30 g
// Each level: the speed settles and the path driver's yaw loop learns the lock, then the mean of
// a window is the steady state. The first level also lets the placement's transient die out.
constexpr double first_settle_s = 10.0;
constexpr double settle_s = 8.0;
// The target a_y moves from one level to the next over this time at the start of the settling, so
// the speed driver follows without winding up and overshooting, s.
constexpr double ramp_s = 3.0;
constexpr double window_s = 3.0;
// A level counts as steady only if the CG stayed this close to the circle over its window, m.
constexpr double line_tolerance_m = 0.5;

// The front axle's bicycle angle for a steering command: cot δ = (cot δl + cot δr)/2, the angle
// that turns the axle's midpoint about the same centre (exact for full Ackermann). It is the
// commanded angle, as SAE J266 takes the handwheel angle over the overall ratio: compliance and
// roll steer, which the car adds to it, are part of what the gradient measures.
double front_bicycle_angle(const VehicleSettings& v, const core::Steering& steering, double command) {
    const std::vector<core::WheelInfo> wheels = core::wheel_list(v);
    std::vector<double> angles(wheels.size(), 0.0);
    steering.angles(command, angles);
    double inv_tan_sum = 0.0, tan_sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < wheels.size(); ++i) {
        if (wheels[i].axle != 0) continue;
        tan_sum += std::tan(angles[i]);
        inv_tan_sum += angles[i] != 0.0 ? 1.0 / std::tan(angles[i]) : 0.0;
        ++n;
    }
    if (n == 0 || tan_sum == 0.0) return 0.0;
    if (n == 1 || inv_tan_sum == 0.0) return std::atan(tan_sum / n);
    return std::atan(n / inv_tan_sum);
}

// The cruising gear at the sweep's lowest speed (the highest that keeps the engine clear of
// labouring), or the lowest above it that keeps the highest speed below 90 % of the redline.
int sweep_gear(const VehicleSettings& v, double low_m_s, double high_m_s) {
    const TransmissionSettings& t = v.transmission;
    const double radius = v.driven_axle().wheel_radius_m;
    int gear = cruise_gear(v, low_m_s);
    auto rpm = [&](int g, double speed) {
        return speed / radius * t.gear_ratios[static_cast<std::size_t>(g - 1)] * t.final_drive_ratio * 30.0 / pi;
    };
    while (gear < static_cast<int>(t.gear_ratios.size()) && rpm(gear, high_m_s) > 0.9 * v.engine.redline_rpm) ++gear;
    return gear;
}

struct Level {
    double ay = 0.0;       // v²/r of the CG, m/s²
    double delta = 0.0;    // commanded front bicycle angle, rad
    double radius = 0.0;   // the CG's mean distance from the centre, m
    double speed = 0.0;    // horizontal speed of the CG, m/s
    double yaw_rate = 0.0; // rad/s
    double throttle = 0.0; // mean pedal, 0..1
    int gear = 0;          // at the end of the window
    bool held = true;
};

// Least squares y = a + b·x + c·x²; returns b, the slope at x = 0.
double quadratic_slope_at_zero(const std::vector<double>& x, const std::vector<double>& y) {
    // Normal equations for the basis 1, x, x².
    double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0};
    for (std::size_t i = 0; i < x.size(); ++i) {
        double p = 1.0;
        for (int k = 0; k < 5; ++k) {
            s[k] += p;
            if (k < 3) t[k] += p * y[i];
            p *= x[i];
        }
    }
    double m[3][4] = {{s[0], s[1], s[2], t[0]}, {s[1], s[2], s[3], t[1]}, {s[2], s[3], s[4], t[2]}};
    for (int c = 0; c < 3; ++c) // Gauss-Jordan; the matrix is positive definite, no pivoting needed
        for (int r = 0; r < 3; ++r) {
            if (r == c) continue;
            const double f = m[r][c] / m[c][c];
            for (int k = 0; k < 4; ++k) m[r][k] -= f * m[c][k];
        }
    return m[1][3] / m[1][1];
}
} // namespace

ManeuverResult run_understeer(const VehicleSettings& v, const ManeuverOptions& o) {
    const double radius = o.understeer_radius_m;
    const double L = v.wheelbase_m();
    const core::Steering steering_geometry(v);
    auto target_speed = [&](std::size_t k) { return std::sqrt(levels_g[k] * standard_gravity * radius); };
    // On the circle at its lowest point, heading along +x: an anticlockwise (left-hand) circle.
    TestCar car(v, o, 0.0, 0.0, 0.0, target_speed(0), sweep_gear(v, target_speed(0), target_speed(levels_g.size() - 1)));
    car.set_phase("understeer");
    const Vec2 centre{0.0, radius};
    const Path circle = Path::circle(centre, radius, -0.5 * pi, 60, 0.25);
    PathDriver steering(circle, v);
    SpeedDriver speed;
    speed.preset(0.1);

    // One gear for the whole sweep: an automatic box shifts while the speed settles, and with a
    // gear per level each upshift took about 0.01 degrees off the Corvette's lock (its
    // limited-slip differential's share of the turn changes with the gear), which halved the
    // measured gradient.
    const int gear = sweep_gear(v, target_speed(0), target_speed(levels_g.size() - 1));
    std::vector<Level> levels;
    DriverInputs in;
    in.automatic = false;
    in.gear = gear;
    for (std::size_t k = 0; k < levels_g.size(); ++k) {
        const double settle = k == 0 ? first_settle_s : settle_s;
        const double t_start = car.time();
        Level lv;
        int n = 0;
        while (car.time() < t_start + settle + window_s) {
            const double share = k == 0 ? 1.0 : std::min(1.0, (car.time() - t_start) / ramp_s);
            const double target_g = k == 0 ? levels_g[0] : levels_g[k - 1] + share * (levels_g[k] - levels_g[k - 1]);
            const Pedals p = speed.update(std::sqrt(target_g * standard_gravity * radius), car.speed(), car.dt());
            in.throttle = p.throttle;
            in.brake = p.brake;
            in.steering = steering.steer(car);
            car.set_inputs(in);
            car.step();
            if (car.time() < t_start + settle) continue;
            const Vec2 cg = car.cg();
            const double r = std::hypot(cg.x - centre.x, cg.y - centre.y);
            const double vh = std::hypot(car.state().velocity.x, car.state().velocity.y);
            lv.ay += vh * vh / r;
            lv.delta += front_bicycle_angle(v, steering_geometry, in.steering);
            lv.radius += r;
            lv.speed += vh;
            lv.yaw_rate += car.yaw_rate();
            lv.throttle += in.throttle;
            lv.gear = car.state().gear;
            lv.held = lv.held && std::abs(r - radius) <= line_tolerance_m && !steering.saturated();
            ++n;
        }
        for (double* q : {&lv.ay, &lv.delta, &lv.radius, &lv.speed, &lv.yaw_rate, &lv.throttle}) *q /= n;
        levels.push_back(lv);
    }

    ManeuverResult r;
    r.simulated_s = car.time();
    // SAE J266, constant radius: K = d(δ)/d(a_y) − d(L/R)/d(a_y). The path radius is held, so the
    // second term is nearly 0; the measured radius keeps it honest.
    std::vector<double> x, y;
    bool all_held = true;
    for (const Level& lv : levels) {
        if (!lv.held) {
            all_held = false;
            continue;
        }
        x.push_back(lv.ay / standard_gravity);
        y.push_back(lv.delta - L / lv.radius);
    }
    const double k_rad_per_g = x.size() >= 4 ? quadratic_slope_at_zero(x, y) : not_reached;
    const Level& yg = levels[yaw_gain_level];
    add_metric(r, "understeer_gradient_deg_per_g", all_held ? k_rad_per_g * 180.0 / pi : not_reached);
    add_metric(r, "yaw_gain_per_s", yg.held ? yg.yaw_rate / yg.delta : not_reached);
    add_metric(r, "yaw_gain_speed_kmh", yg.speed * 3.6);
    add_metric(r, "understeer_radius_m", radius);
    add_metric(r, "understeer_max_lateral_g", levels.back().ay / standard_gravity);
    for (const Level& lv : levels) {
        char detail[200];
        std::snprintf(detail, sizeof detail,
                      "a_y %.4f g, road-wheel angle %.4f deg, radius %.3f m, yaw rate %.4f rad/s, gear %d, throttle %.3f%s",
                      lv.ay / standard_gravity, lv.delta * 180.0 / pi, lv.radius, lv.yaw_rate, lv.gear, lv.throttle,
                      lv.held ? "" : ": not held on the circle");
        r.runs.push_back({lv.speed * 3.6, lv.held, detail});
    }
    r.notes.push_back("constant radius " + std::to_string(radius) + " m (SAE J266 / ISO 4138 constant-radius method)");
    return r;
}

} // namespace vde::maneuvers
