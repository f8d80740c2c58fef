// 1. Suspension: a drop test at every corner, and the hinge2 row against the closed forms at
// several step sizes.
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>

#include "analytic/car_geometry.hpp"
#include "analytic/oscillator.hpp"
#include "compare/experiments.hpp"
#include "compare/quarter_car_rig.hpp"
#include "compare/run_trace.hpp"
#include "compare/step_response.hpp"

namespace vde::compare {

namespace {
constexpr double drop_m = 0.02;      // the body starts this far above its design ride height, m
constexpr double record_s = 4.0;     // long enough to settle (ζ ≈ 0.3 at 1.4 Hz settles in ~1.5 s)
constexpr double final_from_s = 3.5; // the final value is the mean from here to the end
const std::array<double, 4> steps_s = {0.010, 0.005, 0.002, 0.001};
const char* corner_name[4] = {"FL", "FR", "RL", "RR"};

std::string with_step(const char* what, double h) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s, h = %g ms", what, h * 1000.0);
    return buf;
}

struct CornerResponse {
    double final_travel = 0.0;
    std::optional<StepMetrics> metrics;
    std::vector<double> travel; // relative to the final value
};

CornerResponse corner_response(const Trace& tr, int corner, double dt, double period) {
    CornerResponse r;
    const auto travel = tr.channel([corner](const VehicleState& s) { return s.wheels[static_cast<std::size_t>(corner)].suspension_travel_m; });
    r.final_travel = mean_between(tr.t, travel, final_from_s, record_s);
    for (double x : travel) r.travel.push_back(x - r.final_travel);
    r.metrics = measure_release(r.travel, dt, period);
    return r;
}

Trace drop(const VehicleSettings& v, Model model, double h) {
    RunSpec spec;
    spec.model = model;
    spec.world = standard_plane();
    spec.step_s = h;
    spec.pose = {{0.0, 0.0, drop_m}, 0.0};
    spec.duration_s = record_s;
    spec.sample_interval_s = h;
    spec.driver = [](double, const VehicleState&) {
        DriverInputs in;
        in.brake = 1.0; // held still on its brakes, as in a drop on a rig
        return in;
    };
    return run(v, spec);
}

std::vector<double> times(std::size_t n, double dt) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
    return t;
}

std::vector<double> scaled(const std::vector<double>& v, double k) {
    std::vector<double> out(v);
    for (double& x : out) x *= k;
    return out;
}
// The quarter car on its tyre (sprung m_s over spring k_s and damper c_s, unsprung m_u over the
// tyre's k_t and c_t): its body mode, the root of det(s²M + sC + K) = 0 of least |s|,
//     m_s·m_u·s⁴ + (m_s·(c_s + c_t) + m_u·c_s)·s³ + (m_s·(k_s + k_t) + m_u·k_s + c_s·c_t)·s²
//       + (c_s·k_t + c_t·k_s)·s + k_s·k_t = 0,
// found by Durand–Kerner iteration on the polynomial scaled by ω0 = √(k_s/m_s). Backward Euler at
// step h (ODE's ERP/CFM rows, suspension and tyre alike) maps each continuous root s to
// z = 1/(1 − h·s), so its equivalent continuous root is ln(z)/h. h = 0: the continuous root.
struct Mode {
    double natural_hz = 0.0;
    double damping_ratio = 0.0;
};
Mode quarter_car_body_mode(double ms, double mu, double ks, double cs, double kt, double ct, double h) {
    using C = std::complex<double>;
    const double w0 = std::sqrt(ks / ms);
    // Coefficients of u⁴ … u⁰ with s = ω0·u, divided by the leading one.
    double p[5] = {ms * mu * std::pow(w0, 4), (ms * (cs + ct) + mu * cs) * std::pow(w0, 3),
                   (ms * (ks + kt) + mu * ks + cs * ct) * w0 * w0, (cs * kt + ct * ks) * w0, ks * kt};
    for (int i = 4; i >= 0; --i) p[i] /= p[0];
    auto poly = [&](C u) { return (((u + p[1]) * u + p[2]) * u + p[3]) * u + p[4]; };
    C r[4];
    for (int i = 0; i < 4; ++i) r[i] = std::pow(C(0.4, 0.9), i) * (1.0 + 3.0 * i);
    for (int it = 0; it < 500; ++it)
        for (int i = 0; i < 4; ++i) {
            C d = 1.0;
            for (int j = 0; j < 4; ++j)
                if (j != i) d *= r[i] - r[j];
            r[i] -= poly(r[i]) / d;
        }
    C body = r[0];
    for (const C& u : r)
        if (u.imag() > 0.0 && (body.imag() <= 0.0 || std::abs(u) < std::abs(body))) body = u;
    C sroot = w0 * body;
    if (h > 0.0) sroot = std::log(1.0 / (1.0 - h * sroot)) / h;
    const double two_pi = 2.0 * 3.14159265358979323846;
    return {std::abs(sroot) / two_pi, -sroot.real() / std::abs(sroot)};
}

// Mean period from the upward zero crossings of a signal's first difference, s; 0 when fewer
// than cycles + 1 are found.
double period_from_velocity(const std::vector<double>& x, double h, int cycles) {
    std::vector<double> ups;
    for (std::size_t i = 2; i < x.size() && static_cast<int>(ups.size()) <= cycles; ++i) {
        const double a = x[i - 1] - x[i - 2], b = x[i] - x[i - 1];
        if (a < 0.0 && b >= 0.0) ups.push_back(h * (static_cast<double>(i) - 1.0 + a / (a - b)));
    }
    if (static_cast<int>(ups.size()) <= cycles) return 0.0;
    return (ups.back() - ups.front()) / cycles;
}

void tyre_rows(Context& c, double g) {
    const VehicleSettings& v = c.vehicle;
    constexpr double two_pi = 2.0 * 3.14159265358979323846;
    constexpr double cap_m_s = 1.0; // the ODE car's contact max correcting velocity (ode/simulation.cpp)
    for (std::size_t ai : {std::size_t{0}, v.axles.size() - 1}) {
        const AxleSettings& a = v.axles[ai];
        if (a.tyre.radial_stiffness_n_per_m <= 0.0) continue; // a rigid tyre: nothing to compare
        // The sprung corner mass by the lever rule on the outer axles, from the file alone.
        const double x_f = v.axles.front().position_x_m, x_r = v.axles.back().position_x_m, x = v.body.cg_position_m.x;
        const double share = ai == 0 ? (x - x_r) / (x_f - x_r) : (x_f - x) / (x_f - x_r);
        QuarterCarTyre q;
        q.unsprung_kg = a.wheel_mass_kg;
        q.sprung_kg = 0.5 * v.body.curb_mass_kg * share - a.wheel_mass_kg;
        q.spring_n_per_m = a.spring_rate_n_per_m;
        q.damper_n_s_per_m = a.damper_rate_n_s_per_m;
        q.tyre_n_per_m = a.tyre.radial_stiffness_n_per_m;
        q.tyre_n_s_per_m = a.tyre.radial_damping_n_s_per_m;
        const std::string n = ai == 0 ? "front" : "rear";
        const double ks = q.spring_n_per_m, kt = q.tyre_n_per_m, ms = q.sprung_kg, mu = q.unsprung_kg;

        // Ride rate: a static force on the body over its static deflection, springs in series.
        const double h = 0.002, force = -1000.0;
        const int settle = 5000;
        const auto rest = ode_quarter_car_on_tyre(q, g, h, settle, 0.0, 0.0, 0.0, cap_m_s);
        const auto pushed = ode_quarter_car_on_tyre(q, g, h, settle, 0.0, 0.0, force, cap_m_s);
        analytic::ExactQuarterCar an(ms, mu, ks, q.damper_n_s_per_m, kt, q.tyre_n_s_per_m, h);
        for (int i = 0; i < settle; ++i) an.step(force, 0.0);
        const double series = ks * kt / (ks + kt);
        c.row(n + " ride rate, spring and tyre in series (N/m)", -force / (rest.body_m.back() - pushed.body_m.back()),
              -force / -an.body(), series, CompareCheck::both_vs_closed, 0.005, true,
              "k_s·k_t/(k_s + k_t): ERP/CFM is exact at rest, so the rig's static rate is the closed form's");

        // Wheel hop, undamped so the frequency is the natural one, at 1 ms (backward Euler's own
        // error, ω·h/3, is then 0.25 %): the wheel let go 5 mm above its static place.
        QuarterCarTyre free = q;
        free.damper_n_s_per_m = 0.0;
        free.tyre_n_s_per_m = 0.0;
        const double h1 = 0.001;
        const auto hop = ode_quarter_car_on_tyre(free, g, h1, 1000, 0.0, 0.005, 0.0, cap_m_s);
        analytic::ExactQuarterCar ah(ms, mu, ks, 0.0, kt, 0.0, h1);
        ah.set(0.0, 0.0, 0.005, 0.0);
        std::vector<double> wheel{ah.wheel()};
        for (int i = 0; i < 1000; ++i) {
            ah.step(0.0, 0.0);
            wheel.push_back(ah.wheel());
        }
        const double p_ode = period_from_velocity(hop.wheel_m, h1, 4), p_an = period_from_velocity(wheel, h1, 4);
        auto inverse = [](double p) -> std::optional<double> {
            if (p <= 0.0) return std::nullopt;
            return 1.0 / p;
        };
        c.row(n + " wheel hop, undamped, h = 1 ms (Hz)", inverse(p_ode), inverse(p_an), std::sqrt((ks + kt) / mu) / two_pi,
              CompareCheck::both_vs_closed, 0.05, true,
              "√((k_s + k_t)/m_u)/2π, the body held still; the body's own small motion raises it a little");
        // The two-mass system's exact undamped modes, from m_s·m_u·ω⁴ − (k_s·m_u + (k_s + k_t)·m_s)·ω² + k_s·k_t = 0.
        const double qa = ms * mu, qb = ks * mu + (ks + kt) * ms, qc = ks * kt;
        const double root = std::sqrt(qb * qb - 4.0 * qa * qc);
        c.row(n + " wheel hop, two-mass exact mode (Hz)", inverse(p_ode), inverse(p_an),
              std::sqrt((qb + root) / (2.0 * qa)) / two_pi, CompareCheck::analytic_vs_closed, 0.005, true,
              "ODE: backward Euler at 1 ms lowers it by about ω·h/3");
        c.row(n + " body mode on spring and tyre (Hz)", std::nullopt, std::nullopt, std::sqrt((qb - root) / (2.0 * qa)) / two_pi,
              CompareCheck::none, 0.0, true, "the two-mass exact mode; √(k_ride/m_s)/2π is within a few tenths of a per cent");
        c.row(n + " tyre pushes ODE capped (steps of 1000)", static_cast<double>(hop.capped_steps), std::nullopt, 0.0,
              CompareCheck::ode_vs_closed, 0.5, false,
              "the push rides on dContactMotionN + dContactBounce (ode/wheel_contact.hpp), past the 1 m/s contact cap");
    }
}
} // namespace

void suspension_experiment(Context& c) {
    const VehicleSettings& v = c.vehicle;
    const WorldSettings world = standard_plane();
    const double g = world.gravity_m_s2;
    const analytic::CarGeometry geo = analytic::make_car_geometry(v, g);
    std::array<Oscillator, 4> corner{};
    for (std::size_t i = 0; i < 4; ++i)
        corner[i] = {geo.corner_mass_kg[i], geo.spring_n_per_m[i], geo.damper_n_s_per_m[i]};

    // A. The whole car dropped 20 mm onto its wheels, ODE at the default 2 ms, analytic, closed form.
    const double h0 = 0.002;
    const Trace ode = drop(v, Model::ode, h0), an = drop(v, Model::analytic, h0);
    std::array<CornerResponse, 4> ro{}, ra{};
    for (int i = 0; i < 4; ++i) {
        const Oscillator& o = corner[static_cast<std::size_t>(i)];
        const double period = 1.0 / o.natural_hz();
        ro[static_cast<std::size_t>(i)] = corner_response(ode, i, h0, period);
        ra[static_cast<std::size_t>(i)] = corner_response(an, i, h0, period);
        const double sag = o.mass_kg * g / o.spring_n_per_m;
        const std::string n = corner_name[i];
        auto m_ode = ro[static_cast<std::size_t>(i)].metrics, m_an = ra[static_cast<std::size_t>(i)].metrics;
        // The closed form's settling time is measured on its own fine-grained response.
        const auto m_cf = measure_release(continuous_release(o, -drop_m, 1e-4, static_cast<int>(record_s / 1e-4)), 1e-4, period);
        auto get = [](const std::optional<StepMetrics>& m, double StepMetrics::*f) -> std::optional<double> {
            if (!m) return std::nullopt;
            return (*m).*f;
        };
        c.row(n + " static sag (mm)", 1000.0 * (sag + ro[static_cast<std::size_t>(i)].final_travel),
              1000.0 * (sag + ra[static_cast<std::size_t>(i)].final_travel), 1000.0 * sag, CompareCheck::both_vs_closed, 0.01,
              true, "sprung corner load / k; hinge2 ERP/CFM is exact at rest");
        c.row(n + " natural frequency (Hz)", get(m_ode, &StepMetrics::natural_hz), get(m_an, &StepMetrics::natural_hz),
              o.natural_hz(), CompareCheck::analytic_vs_closed, 0.005, true,
              "ODE: backward Euler lowers the frequency (checked below)");
        c.row(n + " damping ratio", get(m_ode, &StepMetrics::damping_ratio), get(m_an, &StepMetrics::damping_ratio),
              o.damping_ratio(), CompareCheck::analytic_vs_closed, 0.01, true, "ODE: backward Euler adds damping (checked below)");
        c.row(n + " overshoot (%)", m_ode ? std::optional<double>(100.0 * m_ode->overshoot) : std::nullopt,
              m_an ? std::optional<double>(100.0 * m_an->overshoot) : std::nullopt,
              100.0 * overshoot_fraction(o.damping_ratio()), CompareCheck::analytic_vs_closed, 0.01, true,
              "exp(−πζ/√(1−ζ²)); ODE: the body is already moving when its falling wheels land");
        c.row(n + " settling time, 2 % (s)", get(m_ode, &StepMetrics::settling_s), get(m_an, &StepMetrics::settling_s),
              get(m_cf, &StepMetrics::settling_s), CompareCheck::analytic_vs_closed, 0.02, true,
              "last exit from ±2 % of the drop");
    }

    // B. The hinge2 row alone (one corner mass on a fixed wheel) at 10, 5, 2 and 1 ms, against
    // backward Euler's closed form at the same step and against the exact analytic integrator.
    std::array<std::vector<double>, 4> rig_front{};
    for (std::size_t ci : {std::size_t{0}, std::size_t{2}}) {
        const Oscillator& o = corner[ci];
        const double period = 1.0 / o.natural_hz(), sag = o.mass_kg * g / o.spring_n_per_m;
        const std::string n = ci == 0 ? "front corner" : "rear corner";
        for (std::size_t k = 0; k < steps_s.size(); ++k) {
            const double h = steps_s[k];
            const int count = static_cast<int>(std::lround(record_s / h));
            const RigDrop rig = ode_quarter_car_drop(o, g, h, count);
            std::vector<double> rel;
            for (double d : rig.deflection_m) rel.push_back(d - sag);
            if (ci == 0) rig_front[k] = rel;
            const auto m_ode = measure_release(rel, h, period);
            const auto m_be = measure_release(backward_euler_release(o, -sag, h, count + 1), h, period);
            // The analytic corner is stepped by its exact integrator at the same h.
            const auto m_an = measure_release(continuous_release(o, -sag, h, count + 1), h, period);
            auto pick = [](const std::optional<StepMetrics>& m, double StepMetrics::*f) -> std::optional<double> {
                if (!m) return std::nullopt;
                return (*m).*f;
            };
            c.row(with_step((n + " rig natural frequency (Hz)").c_str(), h), pick(m_ode, &StepMetrics::natural_hz),
                  pick(m_an, &StepMetrics::natural_hz), pick(m_be, &StepMetrics::natural_hz), CompareCheck::ode_vs_closed,
                  0.002, true, "closed form: backward Euler at h; analytic: exact (continuous)");
            c.row(with_step((n + " rig damping ratio").c_str(), h), pick(m_ode, &StepMetrics::damping_ratio),
                  pick(m_an, &StepMetrics::damping_ratio), pick(m_be, &StepMetrics::damping_ratio), CompareCheck::ode_vs_closed,
                  0.002, true, "closed form: backward Euler at h; analytic: exact (continuous)");
            if (k == 0)
                c.row(with_step((n + " rig static sag (mm)").c_str(), h), 1000.0 * (rig.deflection_m.back()), std::nullopt,
                      1000.0 * sag, CompareCheck::ode_vs_closed, 0.001, true, "ERP/CFM: exact at rest whatever h");
        }
    }

    // C. The whole ODE car at the same steps, against each corner's backward-Euler closed form.
    std::array<CornerResponse, 4> car_steps{};
    for (std::size_t k = 0; k < steps_s.size(); ++k) {
        const double h = steps_s[k];
        const Trace tr = h == h0 ? ode : drop(v, Model::ode, h);
        for (int i : {0, 2}) {
            const Oscillator& o = corner[static_cast<std::size_t>(i)];
            const double period = 1.0 / o.natural_hz();
            const CornerResponse r = corner_response(tr, i, h, period);
            if (i == 0) car_steps[k] = r;
            const auto m_be = measure_release(backward_euler_release(o, -drop_m, h, static_cast<int>(record_s / h)), h, period);
            const auto m_an = measure_release(continuous_release(o, -drop_m, h, static_cast<int>(record_s / h)), h, period);
            const auto& m = r.metrics;
            auto pick = [](const std::optional<StepMetrics>& x, double StepMetrics::*f) -> std::optional<double> {
                if (!x) return std::nullopt;
                return (*x).*f;
            };
            const std::string n = corner_name[i];
            std::optional<double> closed_hz = pick(m_be, &StepMetrics::natural_hz), closed_zeta = pick(m_be, &StepMetrics::damping_ratio);
            std::optional<double> an_hz = pick(m_an, &StepMetrics::natural_hz), an_zeta = pick(m_an, &StepMetrics::damping_ratio);
            std::string what = "the corner alone";
            const AxleSettings& ax = i < 2 ? v.axles.front() : v.axles.back();
            if (ax.tyre.radial_stiffness_n_per_m > 0.0) {
                // A compliant tyre: the corner on its tyre, two masses (the unsprung one the wheel's).
                const double mu = ax.wheel_mass_kg, ms = o.mass_kg;
                const Mode be = quarter_car_body_mode(ms, mu, o.spring_n_per_m, o.damper_n_s_per_m, ax.tyre.radial_stiffness_n_per_m,
                                                      ax.tyre.radial_damping_n_s_per_m, h);
                const Mode cont = quarter_car_body_mode(ms, mu, o.spring_n_per_m, o.damper_n_s_per_m,
                                                        ax.tyre.radial_stiffness_n_per_m, ax.tyre.radial_damping_n_s_per_m, 0.0);
                closed_hz = be.natural_hz;
                closed_zeta = be.damping_ratio;
                an_hz = cont.natural_hz;
                an_zeta = cont.damping_ratio;
                what = "the corner on its tyre (two masses)";
            }
            c.row(with_step((n + " whole-car natural frequency (Hz)").c_str(), h), pick(m, &StepMetrics::natural_hz), an_hz,
                  closed_hz, CompareCheck::ode_vs_closed, 0.01, true,
                  "closed form: " + what + " under backward Euler at h; pitch couples the car's corners a little");
            c.row(with_step((n + " whole-car damping ratio").c_str(), h), pick(m, &StepMetrics::damping_ratio), an_zeta,
                  closed_zeta, CompareCheck::ode_vs_closed, 0.03, true, "closed form: " + what + " under backward Euler at h");
        }
    }

    {
        const Oscillator& o = corner[0];
        const auto be10 = backward_euler_equivalent(o, 0.010), be1 = backward_euler_equivalent(o, 0.001);
        char t[3400];
        std::snprintf(
            t, sizeof t,
            "**Static sag** is exact in both models: ODE's hinge2 suspension row is softened with ERP = h·k/(h·k + c), "
            "CFM = 1/(h·k + c), which at rest is exactly the spring, and the analytic corner settles at m·g/k.\n\n"
            "**Frequency and damping.** The analytic corner is stepped by the exact solution of m·x'' + c·x' + k·x = f "
            "(the force held over each step), so it equals the continuous closed form at any step. ODE's row is a "
            "backward-Euler spring-damper: its closed form is the recurrence (m + c·h + k·h²)·x[n+1] − (2m + c·h)·x[n] + "
            "m·x[n−1] = 0, with roots |z| = √(m/(m + c·h + k·h²)) and tan θ = h·√(4mk − c²)/(2m + c·h). On the rig (one "
            "corner mass on a hinge2 to a fixed wheel) ODE matches that recurrence to rounding at every step. For the "
            "front corner (%.2f Hz, ζ = %.3f continuous) it means %.3f Hz and ζ = %.3f at 10 ms, %.3f Hz and ζ = %.3f at "
            "1 ms: backward Euler lowers the frequency and adds damping, more at the longer step. The shift is small here "
            "because this soft road spring has ω·h = %.3f even at 10 ms; stiffer modes (tyres, bump stops) shift far more.\n\n"
            "**Whole car.** Each corner of the ODE car rings at its own backward-Euler frequency to within a few tenths of a "
            "per cent and its damping within about 1.5 %%: the springs nearly balance about the sprung CG, so heave and pitch "
            "hardly couple. Its **overshoot and settling time** differ from the release-from-rest closed form because of how "
            "a drop starts: the car is placed 20 mm up with its springs at their design length, its wheels fall for about "
            "25 ms before they touch down, and by then the body is already moving. The damping ratio is measured from the "
            "decay after the first overshoot, which does not depend on that start.\n\n"
            "**The tyre.** A vehicle file that gives its tyres a radial stiffness k_t puts a second spring under each "
            "corner: the ODE wheel contact is that spring (ERP/CFM like the suspension, its push given as the surface's "
            "normal motion so that ODE's 1 m/s contact cap never clips it). The whole car's corners are then checked "
            "against the two-mass quarter car, m_s·m_u·s⁴ + … + k_s·k_t = 0 solved for its body root and mapped "
            "through backward Euler's z = 1/(1 − h·s); the analytic column is that body root continuous. The ride "
            "rate is k_s·k_t/(k_s + k_t) on the rig and in the analytic quarter car, and the wheel hops near "
            "√((k_s + k_t)/m_u)/2π (rows at the end). These tyre references are independent of the code they "
            "check: the series rate, the hop formula and the quartic are computed in this experiment from the "
            "file's masses, rates and lever arms alone, not from the ODE rig, the analytic quarter car or "
            "analytic::CarGeometry; the whole-car rows above take the sprung corner mass from analytic::CarGeometry, "
            "as the rest of this experiment does, so that mass is shared with the analytic model.",
            o.natural_hz(), o.damping_ratio(), be10.natural_hz, be10.damping_ratio, be1.natural_hz, be1.damping_ratio,
            2.0 * 3.14159265358979 * o.natural_hz() * 0.010);
        c.explain(t);
    }

    // D. The quarter car on its tyre (issue 15): ride rate and wheel hop, the ODE rig (hinge2 plus
    // the car's tyre contact row) and the analytic quarter car (exact steps) against closed forms
    // computed here from the file's numbers alone.
    tyre_rows(c, g);

    // Plots.
    for (int i : {0, 2}) {
        const Oscillator& o = corner[static_cast<std::size_t>(i)];
        Plot p;
        p.title = std::string(i == 0 ? "Front-left" : "Rear-left") + " corner, whole car dropped 20 mm (2 ms step)";
        p.x_label = "time (s)";
        p.y_label = "suspension travel from rest (mm, + = bump)";
        const auto t = times(ro[static_cast<std::size_t>(i)].travel.size(), h0);
        p.series.push_back({"ODE car (hinge2)", t, scaled(ro[static_cast<std::size_t>(i)].travel, 1000.0), palette(0)});
        p.series.push_back({"analytic m-k-c", t, scaled(ra[static_cast<std::size_t>(i)].travel, 1000.0), palette(1)});
        const auto cf = continuous_release(o, -drop_m, h0, static_cast<int>(t.size()));
        PlotSeries s{"closed form", t, scaled(cf, 1000.0), "#000000", true};
        s.width = 1.2;
        p.series.push_back(s);
        p.x_max = 2.5;
        p.legend = LegendCorner::bottom_right;
        c.plot(p, i == 0 ? "suspension_drop_front.svg" : "suspension_drop_rear.svg");
    }
    {
        const Oscillator& o = corner[0];
        const double sag = o.mass_kg * g / o.spring_n_per_m;
        Plot p;
        p.title = "Front corner on a hinge2 rig: ODE step size against the closed forms";
        p.x_label = "time (s)";
        p.y_label = "deflection from equilibrium (mm)";
        for (std::size_t k = 0; k < steps_s.size(); ++k) {
            char name[48];
            std::snprintf(name, sizeof name, "ODE h = %g ms", steps_s[k] * 1000.0);
            p.series.push_back({name, times(rig_front[k].size(), steps_s[k]), scaled(rig_front[k], 1000.0), palette(static_cast<int>(k))});
        }
        const double h_be = steps_s[0];
        const auto be = backward_euler_release(o, -sag, h_be, static_cast<int>(record_s / h_be) + 1);
        PlotSeries sb{"backward Euler, 10 ms", times(be.size(), h_be), scaled(be, 1000.0), "#000000", false, true, false};
        // Every 5th point, so the markers do not hide the ODE line under them.
        PlotSeries thin = sb;
        thin.x.clear();
        thin.y.clear();
        for (std::size_t i = 0; i < sb.x.size(); i += 5) {
            thin.x.push_back(sb.x[i]);
            thin.y.push_back(sb.y[i]);
        }
        p.series.push_back(thin);
        const auto cf = continuous_release(o, -sag, 1e-3, static_cast<int>(record_s / 1e-3));
        PlotSeries sc{"continuous (= analytic)", times(cf.size(), 1e-3), scaled(cf, 1000.0), "#000000", true};
        sc.width = 1.2;
        p.series.push_back(sc);
        p.x_max = 1.6;
        p.y_min = -30.0;
        p.y_max = 50.0;
        p.legend = LegendCorner::bottom_right;
        c.plot(p, "suspension_rig_steps.svg");
    }
    {
        Plot p;
        p.title = "Whole ODE car dropped 20 mm: front-left travel at four step sizes";
        p.x_label = "time (s)";
        p.y_label = "suspension travel from rest (mm)";
        for (std::size_t k = 0; k < steps_s.size(); ++k) {
            char name[48];
            std::snprintf(name, sizeof name, "ODE h = %g ms", steps_s[k] * 1000.0);
            p.series.push_back({name, times(car_steps[k].travel.size(), steps_s[k]), scaled(car_steps[k].travel, 1000.0),
                                palette(static_cast<int>(k))});
        }
        const auto cf = continuous_release(corner[0], -drop_m, 1e-3, static_cast<int>(record_s / 1e-3));
        PlotSeries sc{"closed form (corner alone)", times(cf.size(), 1e-3), scaled(cf, 1000.0), "#000000", true};
        sc.width = 1.2;
        p.series.push_back(sc);
        p.x_max = 2.5;
        p.legend = LegendCorner::bottom_right;
        c.plot(p, "suspension_car_steps.svg");
    }
}

} // namespace vde::compare
