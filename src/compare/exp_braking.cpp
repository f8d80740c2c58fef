// 3. Braking from 100 km/h: the stopping distance and the axle loads while braking.
#include <cmath>

#include "analytic/car_geometry.hpp"
#include "compare/experiments.hpp"
#include "compare/load_balance.hpp"
#include "compare/run_trace.hpp"
#include "compare/theory.hpp"
#include "compare/reference_formulas.hpp"

namespace vde::compare {

namespace {
constexpr double v0_m_s = 100.0 / 3.6;
constexpr double brake_on_s = 0.5;   // coast first, so the suspension has settled
constexpr double ramp_s = 0.1;       // the pedal goes from 0 to 1 over this time
constexpr double stopped_m_s = 0.1;

struct Stop {
    Trace trace;
    std::optional<double> distance, time;
};

Stop brake(const VehicleSettings& v, Model model) {
    RunSpec spec;
    spec.model = model;
    spec.world = standard_plane();
    spec.initial_speed_m_s = v0_m_s;
    spec.duration_s = 8.0;
    spec.sample_interval_s = 0.01;
    spec.driver = [](double t, const VehicleState&) {
        DriverInputs in;
        in.brake = std::clamp((t - brake_on_s) / ramp_s, 0.0, 1.0);
        return in;
    };
    spec.stop = [](double t, const VehicleState& s) { return t > brake_on_s + 0.5 && s.forward_speed_m_s < 0.02; };
    Stop r;
    r.trace = run(v, spec);
    double start = 0.0;
    for (std::size_t i = 0; i < r.trace.t.size(); ++i) {
        const VehicleState& s = r.trace.states[i];
        if (r.trace.t[i] <= brake_on_s + 1e-9) start = s.distance_m;
        if (r.trace.t[i] > brake_on_s && s.forward_speed_m_s < stopped_m_s) {
            r.distance = s.distance_m - start;
            r.time = r.trace.t[i] - brake_on_s;
            break;
        }
    }
    return r;
}
} // namespace

void braking_experiment(Context& c) {
    const VehicleSettings& v = c.vehicle;
    const WorldSettings world = standard_plane();
    const analytic::CarGeometry geo = analytic::make_car_geometry(v, world.gravity_m_s2);
    const Stop o = brake(v, Model::ode), a = brake(v, Model::analytic);

    // Ideal ABS holds every tyre at its peak: d = v0·τ/2 + v0²/(2·a), with τ the part of the pedal
    // ramp before the tyres' limit is reached.
    const double decel = peak_braking_deceleration(v, world);
    const double capacity = v.brakes.max_torque_nm / (0.5 * (v.front_axle().wheel_radius_m + v.rear_axle().wheel_radius_m)) / v.body.curb_mass_kg;
    const double tau = ramp_s * std::min(1.0, decel / capacity);
    const double distance = v0_m_s * tau / 2.0 + v0_m_s * v0_m_s / (2.0 * decel);
    c.row("stopping distance from 100 km/h (m)", o.distance, a.distance, distance, CompareCheck::both_vs_closed, 0.05, true,
          "ideal ABS: every tyre at its peak with the weight transfer; ABS hunts a little below it");
    c.row("stopping time (s)", o.time, a.time, tau / 2.0 + v0_m_s / decel, CompareCheck::both_vs_closed, 0.05, true, "");

    // The steady part of the stop: after the pedal is down and the pitch has settled.
    const double from = brake_on_s + 0.6;
    const double to_o = brake_on_s + (o.time ? *o.time : 2.0) - 0.4, to_a = brake_on_s + (a.time ? *a.time : 2.0) - 0.4;
    const LoadBalance bo = load_balance(o.trace, geo, from, to_o), ba = load_balance(a.trace, geo, from, to_a);
    c.row("mean deceleration (m/s²)", -bo.accel_m_s2, -ba.accel_m_s2, decel, CompareCheck::both_vs_closed, 0.05, true,
          "drag adds about 1 %");
    // How close each axle's tyres come to their own peak while braking: −Fx / (μ_peak·f(Fz)·Fz).
    auto utilisation = [&](const Stop& r, double to, bool front) -> std::optional<double> {
        const TyreSettings& tyre = front ? v.front_axle().tyre : v.rear_axle().tyre;
        const double peak = (front ? v.front_axle().tyre : v.rear_axle().tyre).peak_friction;
        double force = 0.0, limit = 0.0;
        for (std::size_t k = 0; k < r.trace.t.size(); ++k) {
            if (r.trace.t[k] < from || r.trace.t[k] > to) continue;
            for (std::size_t i = front ? 0 : 2; i < (front ? 2u : 4u); ++i) {
                const WheelState& w = r.trace.states[k].wheels[i];
                force -= w.longitudinal_force_n;
                limit += peak * reference::load_factor(tyre, w.normal_load_n) * w.normal_load_n * world.friction_scale;
            }
        }
        if (limit <= 0.0) return std::nullopt;
        return force / limit;
    };
    const auto uf_o = utilisation(o, to_o, true), uf_a = utilisation(a, to_a, true);
    const auto ur_o = utilisation(o, to_o, false), ur_a = utilisation(a, to_a, false);
    c.row("front tyres' force / their peak", uf_o, uf_a, 1.0, CompareCheck::none, 0.0, true, "ideal ABS: 1");
    c.row("rear tyres' force / their peak", ur_o, ur_a, 1.0, CompareCheck::none, 0.0, true, "ideal ABS: 1");
    c.row("front axle load while braking (N)", bo.front_transfer_n + geo.static_load_n[0] + geo.static_load_n[1],
          ba.front_transfer_n + geo.static_load_n[0] + geo.static_load_n[1],
          front_axle_load(v, geo.mass_kg * world.gravity_m_s2, -geo.mass_kg * decel), CompareCheck::none, 0.0, true,
          "closed form at the ideal deceleration");
    c.row("load transfer / report formula (h/L)·ΣF", bo.report_ratio(), ba.report_ratio(), 1.0, CompareCheck::analytic_vs_closed,
          0.01, true, "ODE: the wheels' spin inertia adds a little");
    c.row("ODE load transfer / (hΣF + ΣI·dω/dt)/L", bo.corrected_ratio(), std::nullopt, 1.0, CompareCheck::ode_vs_closed,
          0.03, true, "the moment balance of the ODE car's joints (load_balance.hpp)");

    double grip_loss = 0.0;
    {
        auto grip = [&](double front_load) {
            const double rear_load = geo.mass_kg * world.gravity_m_s2 - front_load;
            return 2.0 * (v.front_axle().tyre.peak_friction * reference::load_factor(v.front_axle().tyre, 0.5 * front_load) * 0.5 * front_load +
                          v.rear_axle().tyre.peak_friction * reference::load_factor(v.rear_axle().tyre, 0.5 * rear_load) * 0.5 * rear_load);
        };
        const double statics = geo.static_load_n[0] + geo.static_load_n[1];
        grip_loss = 1.0 - grip(statics + bo.front_transfer_n) / grip(statics + ba.front_transfer_n);
    }
    {
        char t[1700];
        std::snprintf(t, sizeof t,
                      "The analytic car stops within a fraction of a per cent of ideal ABS (every tyre at its peak, with "
                      "the weight transfer and load sensitivity): its ABS holds its tyres at %.1f %% (front) and %.1f %% "
                      "(rear) of their peak; the ODE car's tyres %.1f %% and %.1f %% of theirs. The cause is the "
                      "contact, not the ABS: the ODE contact gives its friction as a coefficient of the normal force "
                      "(dContactApprox1), and in ODE's Dantzig solve a tyre at a slip past its peak passes only about "
                      "96 %% of that coefficient times its load (the ABS holds the slip steady at 1.2 times the peak "
                      "slip in both cars). Limits given as forces from the previous step's load pass 100 %% and stop "
                      "within 0.2 %% of the closed form, but are not used yet (issue 15). The ABS reads the slip of "
                      "the step it acts in. Its "
                      "front axle also carries %.0f N more than the analytic car's (a load transfer %.2f times the "
                      "formula's, from the wheels' spin-down, experiment 4), which through load "
                      "sensitivity costs the four tyres about %.1f %% of their grip. Together: %.1f %% less "
                      "deceleration and %.1f m more to stop. With the wheels' spin moment the ODE car's loads close the "
                      "moment balance.",
                      100.0 * uf_a.value_or(0.0), 100.0 * ur_a.value_or(0.0), 100.0 * uf_o.value_or(0.0),
                      100.0 * ur_o.value_or(0.0), bo.front_transfer_n - ba.front_transfer_n, bo.report_ratio(),
                      100.0 * grip_loss, 100.0 * (1.0 - bo.accel_m_s2 / ba.accel_m_s2),
                      (o.distance && a.distance) ? *o.distance - *a.distance : 0.0);
        c.explain(t);
    }
    auto kmh = [](const VehicleState& s) { return 3.6 * s.forward_speed_m_s; };
    Plot p;
    p.title = "Full braking from 100 km/h (ABS)";
    p.x_label = "time (s)";
    p.y_label = "speed (km/h)";
    p.series.push_back({"ODE", o.trace.t, o.trace.channel(kmh), palette(0)});
    p.series.push_back({"analytic", a.trace.t, a.trace.channel(kmh), palette(1)});
    {
        PlotSeries s{"closed form (ideal ABS)", {}, {}, "#000000", true};
        for (double t = 0.0; t <= 4.5; t += 0.02) {
            double vv = v0_m_s;
            const double tb = t - brake_on_s;
            if (tb > 0.0) {
                // Deceleration ramps up over τ, then holds.
                vv = tb < tau ? v0_m_s - 0.5 * decel * tb * tb / tau : v0_m_s - decel * (tb - 0.5 * tau);
            }
            s.x.push_back(t);
            s.y.push_back(3.6 * std::max(0.0, vv));
        }
        s.width = 1.2;
        p.series.push_back(s);
    }
    p.legend = LegendCorner::top_right;
    p.y_min = 0.0;
    c.plot(p, "braking_speed.svg");

    auto front = [](const VehicleState& s) { return s.wheels[0].normal_load_n + s.wheels[1].normal_load_n; };
    auto rear = [](const VehicleState& s) { return s.wheels[2].normal_load_n + s.wheels[3].normal_load_n; };
    Plot l;
    l.title = "Axle loads while braking from 100 km/h";
    l.x_label = "time (s)";
    l.y_label = "axle load (N)";
    l.series.push_back({"ODE front", o.trace.t, o.trace.channel(front), palette(0)});
    l.series.push_back({"ODE rear", o.trace.t, o.trace.channel(rear), palette(0), true});
    l.series.push_back({"analytic front", a.trace.t, a.trace.channel(front), palette(1)});
    l.series.push_back({"analytic rear", a.trace.t, a.trace.channel(rear), palette(1), true});
    {
        // The formula with each sample's measured deceleration (the ODE car's).
        PlotSeries f{"formula, ODE's a", o.trace.t, {}, "#000000"};
        for (const VehicleState& s : o.trace.states)
            f.y.push_back(front_axle_load(v, geo.mass_kg * world.gravity_m_s2, geo.mass_kg * s.longitudinal_accel_m_s2));
        f.width = 1.0;
        l.series.push_back(f);
    }
    l.legend = LegendCorner::bottom_right;
    l.y_min = 0.0;
    c.plot(l, "braking_loads.svg");
}

} // namespace vde::compare
