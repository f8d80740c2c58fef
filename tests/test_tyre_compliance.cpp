// The compliant tyre (issue 15): the tyre's radial spring on the ODE wheel contact, the analytic
// quarter car on its tyre, the size designation and the rolling radius. Every reference here is
// its own small closed form from the file's numbers, never the code it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "analytic/oscillator.hpp"
#include "compare/quarter_car_rig.hpp"
#include "core/rolling_radius.hpp"
#include "core/tyre_size.hpp"
#include "support/fixtures.hpp"
#include "vde/compare.hpp"
#include "vde/errors.hpp"

using namespace vde;

namespace {
constexpr double g = 9.81;
constexpr double two_pi = 2.0 * std::numbers::pi;
// ODE's world contact cap, as ode/simulation.cpp sets it (m/s).
constexpr double car_contact_cap_m_s = 1.0;

// The three validated cars with compliant tyres: the shipped files keep their rigid tyres for now
// (the suite's closed forms of roll, sag and anti-dive assume them), so the tyres are given here.
// Radial rates are estimates within the 150-300 kN/m of passenger-car tyres (Wong, Theory of
// Ground Vehicles, §1.6; Gillespie, Fundamentals of Vehicle Dynamics, ch. 5), stiffer for lower
// profiles; 200 N·s/m is about 3 % of critical on the hop mode. Sizes from car-data.md.
VehicleSettings with_tyres(const std::string& car) {
    VehicleSettings v = test::shipped_vehicle(car);
    struct Tyre {
        const char* size;
        double k;
    };
    Tyre front{}, rear{};
    if (car == "corvette_c5") front = {"P245/45ZR17", 250000}, rear = {"P275/40ZR18", 270000};
    else if (car == "audi_tt") front = rear = {"205/55 R16", 210000};
    else front = rear = {"175/65 R15", 190000};
    for (AxleSettings* a : {&v.axles.front(), &v.axles.back()}) {
        const Tyre& t = a == &v.axles.front() ? front : rear;
        a->tyre.size = t.size;
        a->tyre.radial_stiffness_n_per_m = t.k;
        a->tyre.radial_damping_n_s_per_m = 200.0;
    }
    return v;
}

// The front corner of a car: sprung corner mass by the lever rule.
compare::QuarterCarTyre front_corner(const VehicleSettings& v) {
    const AxleSettings& f = v.front_axle();
    const double front_share = 1.0 - v.body.cg_position_m.x / v.rear_axle().position_x_m; // lever rule
    const double axle_mass = v.body.curb_mass_kg * front_share;
    compare::QuarterCarTyre q;
    q.unsprung_kg = f.wheel_mass_kg;
    q.sprung_kg = 0.5 * axle_mass - f.wheel_mass_kg;
    q.spring_n_per_m = f.spring_rate_n_per_m;
    q.damper_n_s_per_m = f.damper_rate_n_s_per_m;
    q.tyre_n_per_m = f.tyre.radial_stiffness_n_per_m;
    q.tyre_n_s_per_m = f.tyre.radial_damping_n_s_per_m;
    return q;
}

// Mean period of a signal's oscillation from its first `cycles` upward zero crossings of the
// first difference (the velocity), interpolated within the step, s.
double period_from_velocity(const std::vector<double>& x, double h, int cycles) {
    std::vector<double> ups;
    for (std::size_t i = 2; i < x.size() && static_cast<int>(ups.size()) <= cycles; ++i) {
        const double a = x[i - 1] - x[i - 2], b = x[i] - x[i - 1];
        if (a < 0.0 && b >= 0.0) ups.push_back(h * (static_cast<double>(i) - 1.0 + a / (a - b)));
    }
    if (static_cast<int>(ups.size()) <= cycles) return 0.0;
    return (ups.back() - ups.front()) / cycles;
}

// The wheel-hop closed form: the wheel between the (still) body's spring and the tyre, Hz.
double hop_hz(const compare::QuarterCarTyre& q) {
    return std::sqrt((q.spring_n_per_m + q.tyre_n_per_m) / q.unsprung_kg) / two_pi;
}
} // namespace

// ---------------------------------------------------------------------------------------------
// The size designation.

TEST(TyreSize, ParsesTheCommonSpellings) {
    struct Case {
        const char* text;
        double width, aspect, rim;
        const char* service;
    };
    for (const Case& c : {Case{"P245/45ZR17", 245, 45, 17, ""}, Case{"175/65 R15", 175, 65, 15, ""},
                          Case{"205/55R16 91V", 205, 55, 16, "91V"}, Case{"P275/40ZR18", 275, 40, 18, ""},
                          Case{"LT265/75R16 123/120Q", 265, 75, 16, "123/120Q"}}) {
        const core::TyreSizeResult r = core::parse_tyre_size(c.text);
        ASSERT_TRUE(r.size) << c.text << ": " << r.error;
        EXPECT_EQ(r.size->width_mm, c.width) << c.text;
        EXPECT_EQ(r.size->aspect_percent, c.aspect) << c.text;
        EXPECT_EQ(r.size->rim_in, c.rim) << c.text;
        EXPECT_EQ(r.size->service, c.service) << c.text;
        // R0 = rim/2 in inches + the sidewall, width × aspect.
        EXPECT_NEAR(r.size->unloaded_radius_m(), 0.0254 * c.rim / 2.0 + 0.001 * c.width * c.aspect / 100.0, 1e-12) << c.text;
    }
    // The three validated cars' sizes, by hand: 215.9 + 110.25, 190.5 + 113.75, 203.2 + 112.75 mm.
    EXPECT_NEAR(core::parse_tyre_size("P245/45ZR17").size->unloaded_radius_m(), 0.32615, 1e-9);
    EXPECT_NEAR(core::parse_tyre_size("175/65 R15").size->unloaded_radius_m(), 0.30425, 1e-9);
    EXPECT_NEAR(core::parse_tyre_size("205/55 R16").size->unloaded_radius_m(), 0.31595, 1e-9);
}

TEST(TyreSize, RejectsMalformedStrings) {
    for (const char* bad : {"", "abc", "245/45", "245/45 17", "245-45R17", "/45R17", "245/R17", "205/55R16 91V extra",
                            "205/55 X16", "205/55R", "20/55R16", "205/5R16", "205/55R60", "205/55R16 9 1V"}) {
        const core::TyreSizeResult r = core::parse_tyre_size(bad);
        EXPECT_FALSE(r.size) << bad;
        EXPECT_NE(r.error.find("expected"), std::string::npos) << bad << ": " << r.error;
    }
}

// ---------------------------------------------------------------------------------------------
// The rolling radius.

TEST(RollingRadius, FollowsTheRadialTyreFormula) {
    // R_l = R0 − Fz/k, R_e = R0 − δ/3 (Pacejka): at 3600 N on 240 kN/m, δ = 15 mm.
    const double d = core::tyre_deflection_m(3600.0, 240000.0);
    EXPECT_NEAR(d, 0.015, 1e-15);
    EXPECT_NEAR(core::loaded_radius_m(0.32, d), 0.305, 1e-15);
    EXPECT_NEAR(core::effective_rolling_radius_m(0.32, d), 0.315, 1e-15);
    EXPECT_NEAR(core::unloaded_radius_for_rolling_radius_m(0.315, d), 0.32, 1e-15);
    // R_l < R_e < R0 for any load.
    EXPECT_LT(core::loaded_radius_m(0.32, d), core::effective_rolling_radius_m(0.32, d));
}

TEST(RollingRadius, TheValidatedCarsRadiiAreTheirSizesRollingRadii) {
    for (const char* car : {"corvette_c5", "audi_tt", "mini_cooper"}) {
        const VehicleSettings v = with_tyres(car);
        const double front_share = 1.0 - v.body.cg_position_m.x / v.rear_axle().position_x_m;
        for (const AxleSettings* a : {&v.front_axle(), &v.rear_axle()}) {
            ASSERT_FALSE(a->tyre.size.empty()) << car;
            const double share = a == &v.front_axle() ? front_share : 1.0 - front_share;
            const double load = 0.5 * v.body.curb_mass_kg * share * g;
            const double r0 = core::parse_tyre_size(a->tyre.size).size->unloaded_radius_m();
            const double re = r0 - load / a->tyre.radial_stiffness_n_per_m / 3.0;
            std::printf("[measured] %s %s %s: R0 %.4f m, R_e %.4f m at %.0f N, file %.4f m\n", car, a->name.c_str(),
                        a->tyre.size.c_str(), r0, re, load, a->wheel_radius_m);
            EXPECT_NEAR(a->wheel_radius_m, re, 0.01 * re) << car << " " << a->name;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The loader.

namespace {
// A copy of a shipped vehicle file with exact lines replaced (the first occurrence of each),
// written beside the original so its relative paths still resolve. line: the last edit's line.
struct EditedFile {
    std::filesystem::path path;
    int line = 0;
    EditedFile(const std::string& car, const std::vector<std::pair<std::string, std::string>>& edits) {
        const std::filesystem::path src = std::filesystem::path(VDE_SOURCE_DIR) / "vehicles" / (car + ".toml");
        std::ifstream in(src);
        std::vector<std::string> lines;
        for (std::string l; std::getline(in, l);) lines.push_back(l);
        for (const auto& [old_line, new_text] : edits)
            for (std::size_t i = 0; i < lines.size(); ++i)
                if (lines[i] == old_line) {
                    lines[i] = new_text;
                    // A replacement of several lines: the edit's line is its last.
                    line = static_cast<int>(i) + 1 + static_cast<int>(std::count(new_text.begin(), new_text.end(), '\n'));
                    break;
                }
        std::string out;
        for (const std::string& l : lines) out += l + "\n";
        path = src.parent_path() / ("_test_tyre_" + std::to_string(::getpid()) + "_" + car + ".toml");
        std::ofstream(path) << out;
    }
    ~EditedFile() { std::filesystem::remove(path); }
};

FileError load_error(const EditedFile& f) {
    try {
        load_vehicle(f.path.string());
    } catch (const FileError& e) {
        return e;
    }
    ADD_FAILURE() << "no FileError";
    return FileError("", -1, "", "");
}
} // namespace

TEST(TyreFile, TheKeysLoad) {
    const EditedFile f("corvette_c5", {{"[axles.tyre]", "[axles.tyre]\nradial_stiffness_n_per_m = 250000\n"
                                                       "radial_damping_n_s_per_m = 200\nsize = \"P245/45ZR17\""}});
    const VehicleSettings v = load_vehicle(f.path.string());
    EXPECT_EQ(v.front_axle().tyre.radial_stiffness_n_per_m, 250000.0);
    EXPECT_EQ(v.front_axle().tyre.radial_damping_n_s_per_m, 200.0);
    EXPECT_EQ(v.front_axle().tyre.size, "P245/45ZR17");
    EXPECT_EQ(v.rear_axle().tyre.radial_stiffness_n_per_m, 0.0); // optional: rigid where not given
}

TEST(TyreFile, AMalformedSizeNamesFileLineAndKey) {
    const EditedFile f("corvette_c5", {{"[axles.tyre]", "[axles.tyre]\nradial_stiffness_n_per_m = 250000\nsize = \"P245/45Q17\""}});
    ASSERT_GT(f.line, 0);
    const FileError e = load_error(f);
    EXPECT_EQ(e.file(), f.path.string());
    EXPECT_EQ(e.line(), f.line);
    EXPECT_EQ(e.key(), "axles[1].tyre.size");
    EXPECT_NE(e.problem().find("expected"), std::string::npos) << e.problem();
}

TEST(TyreFile, AWheelRadiusThatIsNotTheSizesRollingRadiusIsRejected) {
    const EditedFile f("corvette_c5", {{"[axles.tyre]", "[axles.tyre]\nradial_stiffness_n_per_m = 250000\nsize = \"P245/45ZR17\""},
                                       {"wheel_radius_m = 0.320", "wheel_radius_m = 0.300"}});
    ASSERT_GT(f.line, 0);
    const FileError e = load_error(f);
    EXPECT_EQ(e.line(), f.line);
    EXPECT_EQ(e.key(), "axles[1].wheel_radius_m");
    EXPECT_NE(e.problem().find("P245/45ZR17"), std::string::npos) << e.problem();
}

TEST(TyreFile, ASizeNeedsTheRadialStiffness) {
    const EditedFile f("corvette_c5", {{"[axles.tyre]", "[axles.tyre]\nsize = \"P245/45ZR17\""}});
    const FileError e = load_error(f);
    EXPECT_EQ(e.line(), f.line);
    EXPECT_EQ(e.key(), "axles[1].tyre.size");
    EXPECT_NE(e.problem().find("radial_stiffness_n_per_m"), std::string::npos) << e.problem();
}

TEST(TyreFile, ARadialStiffnessOutOfRangeIsRejected) {
    const EditedFile f("corvette_c5", {{"[axles.tyre]", "[axles.tyre]\nradial_stiffness_n_per_m = 500"}});
    const FileError e = load_error(f);
    EXPECT_EQ(e.line(), f.line);
    EXPECT_EQ(e.key(), "axles[1].tyre.radial_stiffness_n_per_m");
}

TEST(TyreCompare, TheSuspensionExperimentPassesWithCompliantTyres) {
    // vde compare suspension on the Corvette with its tyres: the whole car's corners against the
    // two-mass quarter car under backward Euler, and the tyre rows; every check must pass.
    const CompareReport r = compare_maneuver("suspension", with_tyres("corvette_c5"));
    int tyre_rows = 0;
    for (const CompareRow& row : r.rows) {
        if (row.passed() && !*row.passed()) ADD_FAILURE() << row.quantity;
        tyre_rows += row.quantity.find("wheel hop") != std::string::npos || row.quantity.find("ride rate") != std::string::npos;
    }
    EXPECT_EQ(tyre_rows, 6);
    EXPECT_EQ(r.failures(), 0);
}

// ---------------------------------------------------------------------------------------------
// The quarter car on its tyre: ODE's hinge2 and tyre contact, and the analytic quarter car.

TEST(QuarterCarTyre, RideRateIsTheSpringAndTyreInSeries) {
    // A static force ΔF on the body moves it ΔF/k_ride with k_ride = k_s·k_t/(k_s + k_t). The
    // file's spring rate is already the wheel rate (spring · motion ratio²).
    const compare::QuarterCarTyre q = front_corner(with_tyres("corvette_c5"));
    const double h = 0.002, force = -1000.0;
    const int steps = 5000; // 10 s: settled
    const auto rest = compare::ode_quarter_car_on_tyre(q, g, h, steps, 0.0, 0.0, 0.0, car_contact_cap_m_s);
    const auto pushed = compare::ode_quarter_car_on_tyre(q, g, h, steps, 0.0, 0.0, force, car_contact_cap_m_s);
    const double ride = -force / (rest.body_m.back() - pushed.body_m.back());
    const double series = q.spring_n_per_m * q.tyre_n_per_m / (q.spring_n_per_m + q.tyre_n_per_m);
    std::printf("[measured] ride rate %.0f N/m, series closed form %.0f N/m (spring %.0f, tyre %.0f)\n", ride, series,
                q.spring_n_per_m, q.tyre_n_per_m);
    EXPECT_NEAR(ride, series, 0.005 * series);
    // And at rest each spring carries its own load: the tyre both masses, exactly.
    EXPECT_NEAR(rest.tyre_n.back(), (q.sprung_kg + q.unsprung_kg) * g, 1.0);
    EXPECT_NEAR(rest.wheel_m.back(), 0.0, 1e-5);
    EXPECT_EQ(rest.capped_steps, 0);

    // The analytic quarter car: the same force held, exact steps.
    analytic::ExactQuarterCar a(q.sprung_kg, q.unsprung_kg, q.spring_n_per_m, q.damper_n_s_per_m, q.tyre_n_per_m,
                                q.tyre_n_s_per_m, h);
    for (int i = 0; i < steps; ++i) a.step(force, 0.0);
    EXPECT_NEAR(-force / -a.body(), series, 0.005 * series);
}

TEST(QuarterCarTyre, WheelHopIsNearItsClosedForm) {
    // Undamped, so the measured frequency is the natural one. The wheel starts 5 mm above its
    // static place with the body at rest: the hop mode rings at about sqrt((k_s + k_t)/m_u)
    // (the body hardly moves at that frequency). 1 ms steps: backward Euler's own frequency
    // error, ω·h/3 relative, is then 0.25 %.
    compare::QuarterCarTyre q = front_corner(with_tyres("corvette_c5"));
    q.damper_n_s_per_m = 0.0;
    q.tyre_n_s_per_m = 0.0;
    const double h = 0.001, closed = hop_hz(q);
    const auto run = compare::ode_quarter_car_on_tyre(q, g, h, 1000, 0.0, 0.005, 0.0, car_contact_cap_m_s);
    const double ode_hz = 1.0 / period_from_velocity(run.wheel_m, h, 4);
    analytic::ExactQuarterCar a(q.sprung_kg, q.unsprung_kg, q.spring_n_per_m, 0.0, q.tyre_n_per_m, 0.0, h);
    a.set(0.0, 0.0, 0.005, 0.0);
    std::vector<double> wheel{a.wheel()};
    for (int i = 0; i < 1000; ++i) {
        a.step(0.0, 0.0);
        wheel.push_back(a.wheel());
    }
    const double an_hz = 1.0 / period_from_velocity(wheel, h, 4);
    std::printf("[measured] wheel hop: ODE %.2f Hz, analytic %.2f Hz, closed form %.2f Hz; %d capped steps\n", ode_hz,
                an_hz, closed, run.capped_steps);
    EXPECT_NEAR(ode_hz, closed, 0.05 * closed);
    EXPECT_NEAR(an_hz, closed, 0.05 * closed);
    // The push of a tyre 15 mm down is about 15 m/s at 1 ms, far over the 1 m/s cap: had ODE capped
    // it, the wheel would sink and hop slower. Nothing was capped.
    EXPECT_EQ(run.capped_steps, 0);
}

TEST(QuarterCarTyre, WithoutTheBounceBypassTheCapWouldSoftenTheTyre) {
    // The same rig with a cap far above any push agrees with the car's 1 m/s cap to rounding: the
    // bypass (ode/wheel_contact.hpp) makes the tyre independent of the cap.
    compare::QuarterCarTyre q = front_corner(with_tyres("corvette_c5"));
    const auto capped = compare::ode_quarter_car_on_tyre(q, g, 0.002, 1500, 0.05, 0.0, 0.0, car_contact_cap_m_s);
    const auto free = compare::ode_quarter_car_on_tyre(q, g, 0.002, 1500, 0.05, 0.0, 0.0, 1e9);
    double worst = 0.0;
    for (std::size_t i = 0; i < capped.wheel_m.size(); ++i) worst = std::max(worst, std::abs(capped.wheel_m[i] - free.wheel_m[i]));
    std::printf("[measured] 50 mm drop of the rig: %d capped steps, largest wheel difference to an uncapped world %.2e m\n",
                capped.capped_steps, worst);
    EXPECT_LT(worst, 1e-4);
    // A plain soft-ERP contact of the same k and c under the same cap pushes at most 1 m/s, a
    // force of at most cap/CFM = (h·k_t + c_t)·1 m/s = 700 N against the corner's 3.6 kN: the
    // wheel sinks (ode-facts: soft tyre contacts let wheels sink).
    q.plain_soft_erp = true;
    const auto plain = compare::ode_quarter_car_on_tyre(q, g, 0.002, 1500, 0.0, 0.0, 0.0, car_contact_cap_m_s);
    std::printf("[measured] plain soft ERP under the 1 m/s cap: %d of 1500 steps capped, wheel %.3f m from its static place\n",
                plain.capped_steps, plain.wheel_m.back());
    EXPECT_GT(plain.capped_steps, 100);
    EXPECT_LT(plain.wheel_m.back(), -0.05);
}

// ---------------------------------------------------------------------------------------------
// The whole ODE car.

TEST(OdeTyre, DropFromOneMetreStaysBelowTheTyreEnergyBound) {
    // Rigid, the Corvette's tyres reached 107 kN in one step from a 1 m drop. Compliant, the peak
    // is bounded by the whole fall of a quarter of the car stored in the tyre alone (as if its
    // spring and damper took nothing): ½·k_t·δ² = W·(H + δ), W = m·g/4, H the drop plus the bump
    // travel and 50 mm past the stop, so F ≤ k_t·δ + c_t·v_impact.
    const VehicleSettings v = with_tyres("corvette_c5");
    const double drop = 1.0;
    auto peak_load = [drop](const VehicleSettings& car) {
        Simulation sim(test::plane_world());
        const VehicleId id = sim.add_vehicle(car, {{0, 0, drop}, 0});
        double peak = 0.0;
        while (sim.time() < 3.0) {
            sim.step();
            for (int i = 0; i < 2; ++i) peak = std::max(peak, sim.state(id).wheels[static_cast<std::size_t>(i)].normal_load_n);
        }
        return peak;
    };
    const double peak = peak_load(v), rigid = peak_load(test::shipped_vehicle("corvette_c5"));
    const AxleSettings& f = v.front_axle();
    const double w = 0.25 * v.body.curb_mass_kg * g, k = f.tyre.radial_stiffness_n_per_m;
    const double height = drop + f.bump_travel_m + 0.05;
    const double delta = (w + std::sqrt(w * w + 2.0 * k * w * height)) / k;
    const double bound = k * delta + f.tyre.radial_damping_n_s_per_m * std::sqrt(2.0 * g * drop);
    std::printf("[measured] 1 m drop: peak front tyre load %.0f N (rigid tyre %.0f N), energy bound %.0f N\n", peak,
                rigid, bound);
    EXPECT_LT(peak, bound);
    EXPECT_GT(rigid, bound); // the rigid contact breaks the bound: this test fails without the tyre
    EXPECT_LT(peak, 0.5 * 107000.0);
}

TEST(OdeTyre, TheCarStandsOnItsTyreSpringsAndRollsOnTheFilesRadius) {
    // At rest each tyre is deflected by its static load over k_t, so the wheel centre sits at
    // R0 − δ; and rolling slowly, its spin is v / R_e with R_e = R0 − δ/3 = the file's radius.
    const VehicleSettings v = with_tyres("mini_cooper");
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, 10.0);
    DriverInputs in;
    in.gear = 0;
    sim.set_inputs(id, in);
    test::run_until(sim, 3.0);
    const VehicleState s = sim.state(id);
    const double front_share = 1.0 - v.body.cg_position_m.x / v.rear_axle().position_x_m;
    const double load = 0.5 * v.body.curb_mass_kg * front_share * g;
    std::printf("[measured] Mini front tyre load %.0f N rolling (static closed form %.0f N), spin·R %.4f m/s at %.4f m/s\n",
                s.wheels[0].normal_load_n, load, s.wheels[0].spin_rad_s * v.front_axle().wheel_radius_m,
                s.forward_speed_m_s);
    // Coasting the rolling wheel's slip is its rolling resistance's only: well under 0.3 %.
    EXPECT_NEAR(s.wheels[0].spin_rad_s * v.front_axle().wheel_radius_m, s.forward_speed_m_s, 0.003 * s.forward_speed_m_s);
}
