// The understeer maneuver (SAE J266 constant radius) and the suspension's compliance and roll
// steer (core/compliance_steer.hpp), against closed forms written out here from the file's numbers.
//
// The linear bicycle model in steady state (Gillespie, Fundamentals of Vehicle Dynamics, ch. 6):
//   δ = L/R + K·a_y,   K = W_f/C_f − W_r/C_r   (rad per unit of a_y/g)
// W the static axle loads from the moment balance, C the axle's cornering stiffness (C/Fz × Fz
// with no load sensitivity). Each wheel of an axle steered by −c·F_y,wheel (compliance steer) is an
// axle steered by −c·F_y,axle/2, so with F_y,axle = W·a_y/g the axle's angle changes by −c·W/2
// per unit a_y/g, and
//   ΔK = c_f·W_f/2 − c_r·W_r/2.
// Roll steer −ε·φ with φ = (dφ/da_y)·a_y adds ΔK = (ε_f − ε_r)·g·dφ/da_y, with the roll gradient
// of each model (docs/physics.md, "Roll centres"; roll centres on the ground):
//   ODE:      dφ/da_y = (M·h + Σ I/R) / (K_f + K_r − M·g·h)
//   analytic: dφ/da_y = M·h / (K_f + K_r),   K_i = k_i·t_i²/2 + k_bar,i·t_i²
// And the yaw-velocity gain r/δ = u/(L + K·u²) with K in rad per m/s².
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/compliance_steer.hpp"
#include "support/fixtures.hpp"
#include "vde/errors.hpp"
#include "vde/maneuvers.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double g_world = 9.81;         // the test track's gravity, m/s²
constexpr double g_standard = 9.80665;   // the g of "°/g", m/s²

using vde::Model;
using vde::VehicleSettings;

// The Corvette made a linear car with a clear understeer: no load sensitivity (so the axle
// stiffness does not change with load transfer), an open differential (no yaw moment from it),
// and front tyres less stiff per load (13/rad against the rear's 18/rad).
VehicleSettings linear_car() {
    VehicleSettings v = vde::test::shipped_vehicle("corvette_c5");
    for (vde::AxleSettings& a : v.axles) a.tyre.load_sensitivity = 0.0;
    v.axles[0].tyre.cornering_stiffness_per_load = 13.0;
    v.axles[1].differential = vde::DifferentialSettings{};
    v.axles[1].differential.type = vde::DifferentialType::open;
    return v;
}

struct Numbers {
    double M, h, L, lf, lr, wf, wr, cf, cr, k_roll, spin_per_radius;
};

Numbers numbers(const VehicleSettings& v) {
    Numbers n{};
    const vde::AxleSettings& f = v.axles[0];
    const vde::AxleSettings& r = v.axles[1];
    n.M = v.body.curb_mass_kg;
    n.h = v.body.cg_position_m.z;
    n.lf = f.position_x_m - v.body.cg_position_m.x;
    n.lr = v.body.cg_position_m.x - r.position_x_m;
    n.L = n.lf + n.lr;
    n.wf = n.M * g_world * n.lr / n.L;
    n.wr = n.M * g_world - n.wf;
    n.cf = f.tyre.cornering_stiffness_per_load * n.wf; // no load sensitivity: C = (C/Fz)·Fz
    n.cr = r.tyre.cornering_stiffness_per_load * n.wr;
    auto bar = [&](const std::string& axle) {
        double k = 0.0;
        for (const vde::AntiRollBarSettings& b : v.anti_roll_bars)
            if (b.axle == axle) k += b.rate_n_per_m;
        return k;
    };
    n.k_roll = f.spring_rate_n_per_m * f.track_m * f.track_m / 2.0 + bar(f.name) * f.track_m * f.track_m +
               r.spring_rate_n_per_m * r.track_m * r.track_m / 2.0 + bar(r.name) * r.track_m * r.track_m;
    n.spin_per_radius = 2.0 * f.wheel_inertia_kgm2 / f.wheel_radius_m + 2.0 * r.wheel_inertia_kgm2 / r.wheel_radius_m;
    return n;
}

// K of the bicycle model, rad per unit a_y/g (the world's g in the loads cancels against C/Fz).
double bicycle_k_rad_per_g(const Numbers& n) { return n.wf / n.cf - n.wr / n.cr; }
double deg_per_g(double rad_per_unit_g) { return rad_per_unit_g * 180.0 / pi; }

vde::ManeuverResult understeer(const VehicleSettings& v, Model model) {
    vde::ManeuverOptions o;
    o.model = model;
    return vde::run_maneuver(vde::ManeuverKind::understeer, v, o);
}

double measured_k(const VehicleSettings& v, Model model) {
    const vde::ManeuverResult r = understeer(v, model);
    const auto k = r.metric("understeer_gradient_deg_per_g");
    EXPECT_TRUE(k && std::isfinite(*k)) << "the maneuver did not hold its steady states";
    return k ? *k : 0.0;
}

const char* name(Model m) { return m == Model::ode ? "ode" : "analytic"; }

} // namespace

TEST(UndersteerManeuver, LinearCarMatchesTheBicycleModel) {
    const VehicleSettings v = linear_car();
    const double closed = deg_per_g(bicycle_k_rad_per_g(numbers(v)));
    ASSERT_GT(closed, 1.0); // a clear understeer, so 5 % means something
    for (Model m : {Model::ode, Model::analytic}) {
        const double k = measured_k(v, m);
        EXPECT_NEAR(k, closed, 0.05 * closed) << name(m);
    }
}

TEST(UndersteerManeuver, YawGainIsTheBicycleModelsAtItsSpeed) {
    const VehicleSettings v = linear_car();
    const Numbers n = numbers(v);
    // K in rad per m/s²: the standard g converts "per g" into per m/s².
    const double k = bicycle_k_rad_per_g(n) / g_standard;
    for (Model m : {Model::ode, Model::analytic}) {
        const vde::ManeuverResult r = understeer(v, m);
        const double u = *r.metric("yaw_gain_speed_kmh") / 3.6;
        const double closed = u / (n.L + k * u * u);
        ASSERT_TRUE(r.metric("yaw_gain_per_s")) << name(m);
        EXPECT_NEAR(*r.metric("yaw_gain_per_s"), closed, 0.05 * closed) << name(m) << " at " << u * 3.6 << " km/h";
    }
}

TEST(UndersteerManeuver, RunsOnEveryShippedVehicleOnBothModels) {
    // The sweep holds its eight steady states on the circle for every car (a trailer cannot run).
    for (const char* car : {"audi_tt", "mini_cooper", "kart", "dallara_f3", "mercedes_arocs_6x4"}) {
        const VehicleSettings v = vde::test::shipped_vehicle(car);
        for (Model m : {Model::ode, Model::analytic}) {
            if (m == Model::analytic && v.axles.size() != 2) continue; // the analytic car has two axles
            const vde::ManeuverResult r = understeer(v, m);
            ASSERT_EQ(r.runs.size(), 8u) << car;
            for (const vde::ManeuverRun& run : r.runs) EXPECT_TRUE(run.passed) << car << " " << name(m) << ": " << run.detail;
            EXPECT_TRUE(std::isfinite(*r.metric("understeer_gradient_deg_per_g"))) << car << " " << name(m);
        }
    }
}

TEST(ComplianceSteer, FrontComplianceAddsItsClosedFormUndersteer) {
    const VehicleSettings base = linear_car();
    VehicleSettings soft = base;
    const double c = 3e-6; // rad/N: 0.17 degrees per kN, a road car's figure
    soft.axles[0].compliance_steer_rad_per_n = c;
    const Numbers n = numbers(base);
    const double closed = deg_per_g(c * n.wf / 2.0);
    for (Model m : {Model::ode, Model::analytic}) {
        const double dk = measured_k(soft, m) - measured_k(base, m);
        EXPECT_NEAR(dk, closed, 0.05 * closed) << name(m);
    }
}

TEST(ComplianceSteer, RearComplianceAddsItsClosedFormOversteer) {
    const VehicleSettings base = linear_car();
    VehicleSettings soft = base;
    const double c = 3e-6; // rad/N, away from the force: the rear steers out of the turn
    soft.axles[1].compliance_steer_rad_per_n = c;
    const double closed = -deg_per_g(c * numbers(base).wr / 2.0);
    const double dk = measured_k(soft, Model::ode) - measured_k(base, Model::ode);
    EXPECT_NEAR(dk, closed, 0.05 * std::abs(closed));
}

TEST(RollSteer, FrontRollSteerAddsItsClosedFormUndersteer) {
    const VehicleSettings base = linear_car();
    VehicleSettings steer = base;
    const double eps = 0.2; // rad/rad
    steer.axles[0].roll_steer_rad_per_rad = eps;
    const Numbers n = numbers(base);
    const double ode_gradient = (n.M * n.h + n.spin_per_radius) / (n.k_roll - n.M * g_world * n.h);
    const double analytic_gradient = n.M * n.h / n.k_roll;
    for (Model m : {Model::ode, Model::analytic}) {
        const double closed = deg_per_g(eps * g_standard * (m == Model::ode ? ode_gradient : analytic_gradient));
        const double dk = measured_k(steer, m) - measured_k(base, m);
        EXPECT_NEAR(dk, closed, 0.05 * closed) << name(m);
    }
}

TEST(ComplianceSteer, AnglesFollowTheSignConvention) {
    VehicleSettings v = vde::test::shipped_vehicle("corvette_c5");
    const vde::core::ComplianceSteer none(v);
    EXPECT_FALSE(none.active());
    v.axles[0].compliance_steer_rad_per_n = 2e-6;
    v.axles[1].roll_steer_rad_per_rad = 0.1;
    const vde::core::ComplianceSteer cs(v);
    ASSERT_TRUE(cs.active());
    // A left turn: lateral forces to the left, the body rolled right (right wheels compressed).
    std::vector<vde::core::WheelSample> s(4);
    for (std::size_t i = 0; i < 4; ++i) s[i].lateral_force_n = 1000.0;
    s[2].travel_m = -0.01; // rear left extended
    s[3].travel_m = 0.01;  // rear right compressed
    std::vector<double> out(4, 0.0);
    cs.angles(s, out);
    EXPECT_DOUBLE_EQ(out[0], -2e-3); // the front wheels steer out of the turn, away from the force
    EXPECT_DOUBLE_EQ(out[1], -2e-3);
    const double roll = 0.02 / v.axles[1].track_m;
    EXPECT_DOUBLE_EQ(out[2], -0.1 * roll); // towards the side rolled to (right)
    EXPECT_DOUBLE_EQ(out[3], -0.1 * roll);
}

namespace {
// The Corvette's file with one line inserted after the first axle's track; the load must fail.
vde::FileError bad_axle_key(const std::string& line, int& inserted_line, const std::string& car = "corvette_c5",
                            int axle = 1) {
    std::ifstream in(vde::test::repo_path("vehicles/" + car + ".toml"));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    int seen = 0;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        if (lines[k] == "[[axles]]") ++seen;
        if (seen == axle && lines[k].rfind("track_m =", 0) == 0) {
            lines.insert(lines.begin() + static_cast<long>(k) + 1, line);
            inserted_line = static_cast<int>(k) + 2;
            break;
        }
    }
    const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                    ("vde_understeer_test_" + std::to_string(std::random_device{}()) + ".toml");
    {
        std::ofstream out(p);
        for (const std::string& l : lines) out << l << '\n';
    }
    try {
        vde::load_vehicle(p.string());
    } catch (const vde::FileError& e) {
        std::filesystem::remove(p);
        EXPECT_EQ(e.file(), p.string());
        return e;
    }
    std::filesystem::remove(p);
    ADD_FAILURE() << "no FileError for " << line;
    return vde::FileError("", -1, "", "");
}
} // namespace

TEST(ComplianceSteerFile, OutOfRangeComplianceNamesFileLineAndKey) {
    int line = 0;
    const vde::FileError e = bad_axle_key("compliance_steer_rad_per_n = 1e-3", line);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.key(), "axles[1].compliance_steer_rad_per_n");
    EXPECT_NE(e.problem().find("rad/N"), std::string::npos) << e.problem();
}

TEST(ComplianceSteerFile, OutOfRangeRollSteerNamesFileLineAndKey) {
    int line = 0;
    const vde::FileError e = bad_axle_key("roll_steer_rad_per_rad = 0.9", line);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.key(), "axles[1].roll_steer_rad_per_rad");
    EXPECT_NE(e.problem().find("rad/rad"), std::string::npos) << e.problem();
}

TEST(ComplianceSteerFile, WrongTypeNamesFileLineAndKey) {
    int line = 0;
    const vde::FileError e = bad_axle_key("compliance_steer_rad_per_n = \"soft\"", line);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.key(), "axles[1].compliance_steer_rad_per_n");
}

TEST(ComplianceSteerFile, OptionalKeysDefaultToZeroAndLoad) {
    const VehicleSettings v = vde::test::shipped_vehicle("corvette_c5");
    for (const vde::AxleSettings& a : v.axles) {
        EXPECT_EQ(a.compliance_steer_rad_per_n, 0.0);
        EXPECT_EQ(a.roll_steer_rad_per_rad, 0.0);
    }
}

// A locked (solid) rear axle on a circle of radius R: both wheels spin at the mean speed, so the
// inner one drives with slip ratio +r·t/(2u) and the outer one brakes with −r·t/(2u), each with
// force Cκ·κ (Cκ = μ_peak/κ_peak·f(Fz)·Fz at its static load). The pair is a yaw moment against
// the turn, M_z = Cκ·t²/(2R), independent of speed (r/u = 1/R). The axles hold it with extra
// lateral forces ±M_z/L, which need extra slip angles, so at constant radius the lock adds a
// constant to the road-wheel angle:
//   Δδ = (M_z/L)·(1/C_f + 1/C_r)
// At the sweep's lowest level (0.05 g) the load transfer, which makes it grow with a_y, is small:
//   δ − L/R − K_bicycle·a_y = Δδ.
TEST(LockedAxle, ConstantRadiusLockAngleIsTheClosedFormOnBothModels) {
    const VehicleSettings v = vde::test::shipped_vehicle("kart");
    ASSERT_EQ(v.axles[1].differential.type, vde::DifferentialType::locked);
    const vde::AxleSettings& f = v.axles[0];
    const vde::AxleSettings& r = v.axles[1];
    const double M = v.body.curb_mass_kg, L = v.wheelbase_m();
    const double lr = v.body.cg_position_m.x - r.position_x_m;
    const double wf = M * g_world * lr / L, wr = M * g_world - wf;
    auto load_factor = [](const vde::TyreSettings& t, double fz) {
        return 1.0 - t.load_sensitivity * (fz / t.reference_load_n - 1.0);
    };
    const double fzf = wf / 2.0, fzr = wr / 2.0;
    const double cf = 2.0 * f.tyre.cornering_stiffness_per_load * load_factor(f.tyre, fzf) * fzf;
    const double cr = 2.0 * r.tyre.cornering_stiffness_per_load * load_factor(r.tyre, fzr) * fzr;
    const double ckappa = r.tyre.peak_friction / r.tyre.peak_slip_ratio * load_factor(r.tyre, fzr) * fzr;
    const double radius = vde::ManeuverOptions{}.understeer_radius_m;
    const double mz = ckappa * r.track_m * r.track_m / (2.0 * radius);
    const double closed = mz / L * (1.0 / cf + 1.0 / cr) * 180.0 / pi;
    const double k_bicycle = deg_per_g(wf / cf - wr / cr); // °/g
    ASSERT_GT(closed, 0.2); // deg: a clear signal against the steady state's resolution
    for (Model m : {Model::ode, Model::analytic}) {
        const vde::ManeuverResult res = understeer(v, m);
        ASSERT_FALSE(res.runs.empty());
        // "a_y 0.0500 g, road-wheel angle 0.9848 deg, radius 100.000 m, ..."
        double ay_g = 0.0, delta_deg = 0.0, r_m = 0.0;
        ASSERT_EQ(std::sscanf(res.runs[0].detail.c_str(), "a_y %lf g, road-wheel angle %lf deg, radius %lf m", &ay_g,
                              &delta_deg, &r_m),
                  3)
            << res.runs[0].detail;
        const double lock = delta_deg - L / r_m * 180.0 / pi - k_bicycle * ay_g;
        EXPECT_NEAR(lock, closed, 0.05 * closed) << name(m);
    }
}
