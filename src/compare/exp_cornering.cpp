// 8. Steady cornering at a fixed steering angle and several speeds: lateral acceleration and yaw
// rate. In the linear range both models are the bicycle model's r = u·δ / (L + K·u²); at the
// limit the tyres saturate and the models part.
#include <cmath>
#include <cstdio>
#include <memory>

#include "analytic/steering.hpp"
#include "compare/experiments.hpp"
#include "compare/run_trace.hpp"
#include "compare/reference_formulas.hpp"

namespace vde::compare {

namespace {
constexpr double duration_s = 15.0;
constexpr double average_from_s = 11.0;
constexpr double coast_from_s = 2.5, coast_to_s = 4.0; // after the steering has eased in
constexpr double design_speed_m_s = 40.0 / 3.6; // the steering is chosen for 2 m/s² here
constexpr double design_lateral_m_s2 = 2.0;
// Below this share of the friction limit the linear model should hold.
constexpr double linear_share = 0.5;

struct Steady {
    double lateral = 0.0, yaw_rate = 0.0, speed = 0.0;
};

// powered: the speed is held with the throttle in a fixed gear. Otherwise the car coasts in
// neutral (losing a few per cent of its speed over the window), so no drive torque, and no
// limited-slip differential, acts on the turn.
Steady corner(const VehicleSettings& v, Model model, double speed, double steering, bool powered) {
    RunSpec spec;
    spec.model = model;
    spec.world = standard_plane();
    spec.initial_speed_m_s = speed;
    spec.duration_s = powered ? duration_s : coast_to_s;
    spec.sample_interval_s = 0.02;
    auto hold = std::make_shared<SpeedHold>(speed);
    const int gear = powered ? gear_for_speed(v, speed, 2000.0) : 0;
    const double dt = spec.step_s;
    spec.driver = [hold, gear, steering, dt, powered](double t, const VehicleState& s) {
        DriverInputs in;
        in.gear = gear;
        in.steering = steering * std::clamp(t / 1.0, 0.0, 1.0); // ease in over a second
        in.throttle = powered ? hold->throttle(s.forward_speed_m_s, dt) : 0.0;
        return in;
    };
    const Trace tr = run(v, spec);
    const double from = powered ? average_from_s : coast_from_s, to = spec.duration_s;
    Steady s;
    s.lateral = mean_between(tr.t, tr.channel([](const VehicleState& x) { return x.lateral_accel_m_s2; }), from, to);
    s.yaw_rate = mean_between(tr.t, tr.channel([](const VehicleState& x) { return x.angular_velocity.z; }), from, to);
    s.speed = mean_between(tr.t, tr.channel([](const VehicleState& x) { return x.forward_speed_m_s; }), from, to);
    return s;
}
} // namespace

void cornering_experiment(Context& c) {
    const VehicleSettings& v = c.vehicle;
    const WorldSettings world = standard_plane();
    const double L = v.wheelbase_m(), g = world.gravity_m_s2, M = v.body.curb_mass_kg;
    const double delta_design = design_lateral_m_s2 * L / (design_speed_m_s * design_speed_m_s);
    const double steering = delta_design / v.steering.lock_angle_rad;
    const auto angles = analytic::wheel_steer_angles(v, steering);
    const double delta = analytic::bicycle_angle(angles[0], angles[1]);

    // Linear bicycle model: axle cornering stiffnesses at the static loads; understeer gradient
    // K = (M/L)·(c/Cf − b/Cr), b and c the CG's distances to the front and rear axles.
    const double wf = M * g * (v.body.cg_position_m.x - v.rear_axle().position_x_m) / L, wr = M * g - wf;
    const TyreSettings& tf = v.front_axle().tyre;
    const TyreSettings& tr = v.rear_axle().tyre;
    const double cf = 2.0 * reference::cornering_stiffness(tf, 0.5 * wf), cr = 2.0 * reference::cornering_stiffness(tr, 0.5 * wr);
    const double b = v.front_axle().position_x_m - v.body.cg_position_m.x, cc = v.body.cg_position_m.x - v.rear_axle().position_x_m;
    const double K = M / L * (cc / cf - b / cr);
    // The friction limit: both axles at their lateral peak (load sensitivity at the static loads).
    const double limit = (2.0 * tf.lateral_peak_friction * reference::load_factor(tf, 0.5 * wf) * 0.5 * wf +
                          2.0 * tr.lateral_peak_friction * reference::load_factor(tr, 0.5 * wr) * 0.5 * wr) /
                         M * world.friction_scale;

    Plot pa, pr;
    pa.title = "Steady cornering at a fixed steering angle";
    pa.x_label = "speed (km/h)";
    pa.y_label = "lateral acceleration (m/s²)";
    pr.title = "Steady cornering: yaw rate";
    pr.x_label = "speed (km/h)";
    pr.y_label = "yaw rate (rad/s)";
    PlotSeries oa{"ODE, powered", {}, {}, palette(0), false, true}, aa{"analytic, powered", {}, {}, palette(1), false, true};
    PlotSeries orr = oa, ar = aa;
    PlotSeries oc{"ODE, coasting", {}, {}, palette(2), true, true}, ac{"analytic, coasting", {}, {}, palette(3), true, true};
    for (double kmh : {40.0, 60.0, 80.0, 100.0, 120.0}) {
        const double u = kmh / 3.6;
        // Coasting: the linear bicycle model at the speed the car has over the window.
        {
            const Steady o = corner(v, Model::ode, u, steering, false), a = corner(v, Model::analytic, u, steering, false);
            const double us = 0.5 * (o.speed + a.speed);
            const double r_lin = us * delta / (L + K * us * us), ay_lin = us * r_lin;
            const bool linear = ay_lin < linear_share * limit;
            char q[96];
            std::snprintf(q, sizeof q, "coasting from %g km/h: yaw rate (rad/s)", kmh);
            c.row(q, o.yaw_rate, a.yaw_rate, r_lin, linear ? CompareCheck::both_vs_closed : CompareCheck::none, 0.03, true,
                  linear ? "linear range: u·δ / (L + K·u²)" : "beyond the linear range: the tyres saturate");
            std::snprintf(q, sizeof q, "coasting from %g km/h: lateral acceleration (m/s²)", kmh);
            c.row(q, o.lateral, a.lateral, ay_lin, linear ? CompareCheck::both_vs_closed : CompareCheck::none, 0.03, true,
                  linear ? "u²·δ / (L + K·u²)" : "limited near μ·g");
            for (auto [sr, val] : {std::pair{&oc, o.lateral}, std::pair{&ac, a.lateral}}) {
                sr->x.push_back(kmh);
                sr->y.push_back(val);
            }
        }
        // Powered at a steady speed: the limited-slip differential drives the slower inner rear
        // wheel harder, a yaw moment against the turn that the plain bicycle model has not got.
        const Steady o = corner(v, Model::ode, u, steering, true), a = corner(v, Model::analytic, u, steering, true);
        const double us = o.speed;
        const double r_lin = us * delta / (L + K * us * us), ay_lin = us * r_lin;
        const bool linear = ay_lin < linear_share * limit;
        char q[96];
        std::snprintf(q, sizeof q, "powered at %g km/h: yaw rate (rad/s)", kmh);
        c.row(q, o.yaw_rate, a.yaw_rate, r_lin, linear ? CompareCheck::ode_vs_analytic : CompareCheck::none, 0.03, true,
              linear ? "closed form without the differential's yaw moment: both models understeer from it alike"
                     : "at the limit the models part");
        std::snprintf(q, sizeof q, "powered at %g km/h: lateral acceleration (m/s²)", kmh);
        c.row(q, o.lateral, a.lateral, ay_lin, linear ? CompareCheck::ode_vs_analytic : CompareCheck::none, 0.03, true, "");
        for (auto [sr, val] : {std::pair{&oa, o.lateral}, std::pair{&aa, a.lateral}}) {
            sr->x.push_back(kmh);
            sr->y.push_back(val);
        }
        for (auto [sr, val] : {std::pair{&orr, o.yaw_rate}, std::pair{&ar, a.yaw_rate}}) {
            sr->x.push_back(kmh);
            sr->y.push_back(val);
        }
    }
    c.row("friction limit μ·g (m/s²)", std::nullopt, std::nullopt, limit, CompareCheck::none, 0.0, true,
          "both axles at their lateral peak");
    oa.line = aa.line = orr.line = ar.line = oc.line = ac.line = true;
    PlotSeries lin{"linear bicycle", {}, {}, "#000000", true}, lim{"friction limit", {30.0, 130.0}, {limit, limit}, "#7f7f7f", true};
    PlotSeries lin_r{"linear bicycle", {}, {}, "#000000", true};
    for (double kmh = 30.0; kmh <= 130.0; kmh += 2.0) {
        const double u = kmh / 3.6, r = u * delta / (L + K * u * u);
        lin.x.push_back(kmh);
        lin.y.push_back(u * r);
        lin_r.x.push_back(kmh);
        lin_r.y.push_back(r);
    }
    lin.width = lim.width = lin_r.width = 1.2;
    pa.series = {oa, aa, oc, ac, lin, lim};
    pa.y_min = 0.0;
    pa.y_max = 1.5 * limit;
    pa.legend = LegendCorner::top_left;
    pr.series = {orr, ar, lin_r};
    pr.y_min = 0.0;
    pr.legend = LegendCorner::top_left;
    c.plot(pa, "cornering_lateral.svg");
    c.plot(pr, "cornering_yaw_rate.svg");
    c.explain("The steering is fixed at the angle that gives 2 m/s² at 40 km/h. Coasting in neutral (so no drive torque "
              "acts), both models follow the linear bicycle model r = u·δ/(L + K·u²) within about 1 % up to half the "
              "friction limit; the shipped tyres have the same cornering stiffness per load front and rear, so K is "
              "almost zero and the car is close to neutral steer. Powered at a steady speed, both models understeer "
              "alike, 6-9 % below the plain bicycle model, and agree with each other to a fraction of a per cent: the "
              "shared limited-slip differential drives the slower inner rear wheel and brakes the outer one, a yaw "
              "moment against the turn that the bicycle model has not got. Beyond about 80 km/h the tyres saturate: "
              "the lateral acceleration levels off just below μ·g, and there the models part, because their limit "
              "behaviour comes from different places (ODE: friction cones on each contact with lagged loads and roll "
              "dynamics; analytic: the friction ellipse of each wheel with the quasi-static weight transfer), and the "
              "yaw rate at the limit depends on which axle lets go first.");
}

} // namespace vde::compare
