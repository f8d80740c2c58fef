// 9. Understeer: the `understeer` maneuver (SAE J266 constant radius) on both models, beside the
// linear bicycle model's gradient from the vehicle file's own numbers.
//
// The closed form is independent of the code it checks: it reads only the file's numbers (mass,
// CG, axle positions, springs and bars, the tyres' cornering stiffness per load and load
// sensitivity, compliance and roll steer) and uses none of src/core's tyre, load or steering code.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "compare/experiments.hpp"
#include "vde/maneuvers.hpp"

namespace vde::compare {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double standard_gravity = 9.80665; // the g of "°/g", m/s²

// The tyre's cornering stiffness at a load, N/rad: C = (C/Fz)·f(Fz)·Fz, f = 1 − k·(Fz/Fz0 − 1),
// with f held past Fz0·(1 + k)/(2k), where the linear law would have more load give less force
// (docs/physics.md, "Load sensitivity").
double cornering_stiffness(const TyreSettings& t, double load) {
    double f = 1.0;
    if (t.load_sensitivity > 0.0 && t.reference_load_n > 0.0) {
        const double held = std::min(load, t.reference_load_n * (1.0 + t.load_sensitivity) / (2.0 * t.load_sensitivity));
        f = 1.0 - t.load_sensitivity * (held / t.reference_load_n - 1.0);
    }
    return t.cornering_stiffness_per_load * f * load;
}

// Static axle loads, N. Two axles: the moment balance about the CG. More: the body as a rigid
// plank on its axles' springs (axle rate n·k, loads n·k·(z + θ·x)), which the moment balance
// alone leaves undetermined.
std::vector<double> static_axle_loads(const VehicleSettings& v, double g) {
    const double W = v.body.curb_mass_kg * g, xc = v.body.cg_position_m.x;
    const std::size_t n = v.axles.size();
    std::vector<double> loads(n, 0.0);
    if (n == 2) {
        const double L = v.axles[0].position_x_m - v.axles[1].position_x_m;
        loads[0] = W * (xc - v.axles[1].position_x_m) / L;
        loads[1] = W - loads[0];
        return loads;
    }
    // Σ K_i (z + θ x_i) = W, Σ K_i (z + θ x_i)(x_i − x_c) = 0, x relative to the CG.
    double s0 = 0, s1 = 0, s2 = 0;
    for (const AxleSettings& a : v.axles) {
        const double k = a.wheel_count * a.spring_rate_n_per_m, x = a.position_x_m - xc;
        s0 += k;
        s1 += k * x;
        s2 += k * x * x;
    }
    const double det = s0 * s2 - s1 * s1;
    const double z = W * s2 / det, theta = -W * s1 / det;
    for (std::size_t i = 0; i < n; ++i) {
        const AxleSettings& a = v.axles[i];
        loads[i] = a.wheel_count * a.spring_rate_n_per_m * (z + theta * (a.position_x_m - xc));
    }
    return loads;
}
} // namespace

double bicycle_roll_gradient_rad_per_m_s2(const VehicleSettings& v) {
    // Rigid in roll about the roll axis (the analytic car, docs/physics.md "Roll centres"):
    // φ/a_y = M·(h − h_ra)/Σ K_φ, K_φ = k·t²/2 + k_bar·t² per two-wheel axle, h_ra the roll axis'
    // height under the CG (two axles; the ground for more).
    double k_roll = 0.0;
    for (const AxleSettings& a : v.axles) {
        if (a.wheel_count != 2) continue;
        double bar = 0.0;
        for (const AntiRollBarSettings& b : v.anti_roll_bars)
            if (b.axle == a.name) bar += b.rate_n_per_m;
        k_roll += a.spring_rate_n_per_m * a.track_m * a.track_m / 2.0 + bar * a.track_m * a.track_m;
    }
    double h_ra = 0.0;
    if (v.axles.size() == 2) {
        const double L = v.wheelbase_m(), lf = v.axles[0].position_x_m - v.body.cg_position_m.x;
        h_ra = (L - lf) / L * v.axles[0].roll_centre_height_m + lf / L * v.axles[1].roll_centre_height_m;
    }
    return k_roll > 0.0 ? v.body.curb_mass_kg * (v.body.cg_position_m.z - h_ra) / k_roll : 0.0;
}

BicycleUndersteer bicycle_understeer(const VehicleSettings& v, double g, double roll_gradient_rad_per_m_s2) {
    // The linear single-track model with any number of axles, in steady state on a circle of
    // radius R at lateral acceleration a_y (r = u/R): axle i at x_i from the CG, steered by ρ_i·δ,
    // with cornering stiffness C_i (its wheels at their static loads) and slip angle
    //     α_i = ρ_i·δ − c_i·F_i/n_i − ε_i·φ − (v + x_i·r)/u,   F_i = C_i·α_i,   φ = (dφ/da_y)·a_y
    // (compliance and roll steer as core/compliance_steer.hpp defines them). So
    //     F_i = C̃_i·(ρ_i·δ − ε_i·φ − v/u − x_i/R),   C̃_i = C_i / (1 + C_i·c_i/n_i),
    // and ΣF_i = M·a_y, Σx_i·F_i = 0 are two linear equations in δ and v/u. δ is linear in a_y;
    // K = dδ/da_y. For two axles this is Gillespie's K = W_f/C_f − W_r/C_r + c_f·W_f/n_f −
    // c_r·W_r/n_r + (ε_f − ε_r)·dφ/d(a_y/g).
    const std::vector<double> loads = static_axle_loads(v, g);
    const double M = v.body.curb_mass_kg, xc = v.body.cg_position_m.x;
    // Coefficients of δ, v/u and the right-hand side's a_y part.
    double a11 = 0, a12 = 0, a21 = 0, a22 = 0, b1 = M, b2 = 0;
    for (std::size_t i = 0; i < v.axles.size(); ++i) {
        const AxleSettings& a = v.axles[i];
        const double n = a.wheel_count;
        const double c = n * cornering_stiffness(a.tyre, loads[i] / n);
        const double ct = c / (1.0 + c * a.compliance_steer_rad_per_n / n);
        const double x = a.position_x_m - xc, rho = a.steered ? a.steering_ratio : 0.0;
        a11 += ct * rho;
        a12 -= ct;
        a21 += ct * x * rho;
        a22 -= ct * x;
        // The roll steer's share moves to the right-hand side, per unit of a_y.
        b1 += ct * a.roll_steer_rad_per_rad * roll_gradient_rad_per_m_s2;
        b2 += ct * x * a.roll_steer_rad_per_rad * roll_gradient_rad_per_m_s2;
    }
    const double det = a11 * a22 - a12 * a21;
    BicycleUndersteer out;
    out.k_rad_per_m_s2 = (b1 * a22 - a12 * b2) / det;
    out.k_deg_per_g = out.k_rad_per_m_s2 * standard_gravity * 180.0 / pi;
    out.front_load_n = loads.front();
    out.rear_load_n = loads.back();
    return out;
}

double bicycle_yaw_gain_per_s(const VehicleSettings& v, double k_rad_per_m_s2, double speed_m_s) {
    // r/δ = u/(L + K·u²) (Gillespie, eq. 6-16 in the road-wheel angle).
    return speed_m_s / (v.wheelbase_m() + k_rad_per_m_s2 * speed_m_s * speed_m_s);
}

void understeer_experiment(Context& c) {
    const VehicleSettings& v = c.vehicle;
    const double g = test_track().gravity_m_s2;
    ManeuverOptions o;
    o.model = Model::ode;
    const ManeuverResult ode = run_maneuver(ManeuverKind::understeer, v, o);
    // The analytic car has two axles of two wheels; for any other vehicle its column stays empty.
    const bool analytic_runs = v.axles.size() == 2 && v.axles[0].wheel_count == 2 && v.axles[1].wheel_count == 2;
    auto analytic = [&](const VehicleSettings& car) {
        ManeuverOptions a = o;
        a.model = Model::analytic;
        return analytic_runs ? run_maneuver(ManeuverKind::understeer, car, a) : ManeuverResult{};
    };
    const ManeuverResult an = analytic(v);
    const BicycleUndersteer bike = bicycle_understeer(v, g, bicycle_roll_gradient_rad_per_m_s2(v));
    const double speed = *ode.metric("yaw_gain_speed_kmh") / 3.6;
    const auto k_o = ode.metric("understeer_gradient_deg_per_g"), k_a = an.metric("understeer_gradient_deg_per_g");

    // The same car with every differential open (a diagnostic, not the vehicle file): without a
    // limited-slip or locked differential's yaw moment the bicycle model has the whole car.
    VehicleSettings open = v;
    bool had_locking = false;
    for (AxleSettings& a : open.axles)
        if (a.driven && a.wheel_count == 2 && a.differential.type != DifferentialType::open) {
            a.differential = DifferentialSettings{};
            a.differential.type = DifferentialType::open;
            had_locking = true;
        }
    char q[128];
    std::snprintf(q, sizeof q, "understeer gradient, R = %.0f m (°/g)", *ode.metric("understeer_radius_m"));
    // What the closed form leaves out, so that a row is informational: the gameplay assists
    // change the road-wheel angle or brake single wheels (J266 measures at the steering wheel, so
    // the gradient includes them); a tandem's axles share their loads by the springs' preloads,
    // which the rigid-plank loads here only estimate.
    const GameplaySettings& gp = v.gameplay;
    const bool assisted = gp.steering_assist_speed_m_s > 0.0 || gp.counter_steer_gain != 0.0 ||
                          gp.stability_assist_gain_s_per_rad != 0.0 || gp.drift_assist_torque_nm_per_rad != 0.0;
    const bool comparable = !assisted && v.axles.size() == 2;
    auto check_against_closed = [&] {
        if (!comparable) return CompareCheck::none;
        return analytic_runs ? CompareCheck::both_vs_closed : CompareCheck::ode_vs_closed;
    };
    const CompareCheck check = had_locking ? (analytic_runs ? CompareCheck::ode_vs_analytic : CompareCheck::none)
                                           : check_against_closed();
    // ±0.1 °/g: 0.004° of lock over the sweep's 0.4 g, the scale of what a steady state resolves.
    c.row(q, k_o, k_a, bike.k_deg_per_g, check, 0.1, false,
          had_locking ? "0.05-0.4 g, slope at 0; the closed form has no locking differential's yaw moment"
          : assisted  ? "the gameplay assists steer and brake: not in the closed form"
          : comparable ? "0.05-0.4 g, slope at 0; K from the file's tyres, loads, compliance and roll steer"
                       : "more than two axles: the closed form's static loads are a rigid-plank estimate");
    if (had_locking) {
        const ManeuverResult ode_open = run_maneuver(ManeuverKind::understeer, open, o);
        const ManeuverResult an_open = analytic(open);
        c.row("understeer gradient, open differentials (°/g)", ode_open.metric("understeer_gradient_deg_per_g"),
              an_open.metric("understeer_gradient_deg_per_g"), bike.k_deg_per_g,
              check_against_closed(), 0.1, false,
              "the file's car with its differentials made open (a diagnostic)");
    }
    std::snprintf(q, sizeof q, "yaw-velocity gain r/δ at %.1f km/h (1/s)", speed * 3.6);
    c.row(q, ode.metric("yaw_gain_per_s"), an.metric("yaw_gain_per_s"),
          bicycle_yaw_gain_per_s(v, bike.k_rad_per_m_s2, speed),
          had_locking ? (analytic_runs ? CompareCheck::ode_vs_analytic : CompareCheck::none) : check_against_closed(), 0.05,
          true,
          had_locking ? "u / (L + K·u²) with the bicycle K, which has no locking differential"
                      : "u / (L + K·u²) with the bicycle K");
    c.explain("The `understeer` maneuver holds the car on a 100 m circle at eight steady states from 0.05 to 0.4 g "
              "(SAE J266's constant-radius method) and fits the commanded road-wheel angle less L/R against a_y with a "
              "quadratic, whose slope at 0 is the understeer gradient K: the linear range, where the bicycle model "
              "holds. The closed form is the linear single-track model from the file's own numbers: each axle's "
              "cornering stiffness at its static load (with the tyre's load sensitivity), plus its compliance steer "
              "(C̃ = C/(1 + C·c/n)) and roll steer (ε·dφ/da_y with the rigid roll gradient M·(h − h_ra)/ΣK_φ). "
              "A limited-slip or locked differential drives the slower inner wheel and brakes the outer, a yaw moment "
              "against the turn the bicycle model has not got: for such a car the models are checked against each "
              "other and, with the differentials made open, against the closed form.");
}

} // namespace vde::compare
