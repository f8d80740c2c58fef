// Gameplay parameters ([gameplay] in a vehicle file, vde::GameplaySettings): how a file gives
// them, that each default leaves the vehicle alone, and that each acts through the core on the
// same physics by the amount it says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <utility>

#include "core/vehicle_core.hpp"
#include "support/fixtures.hpp"
#include "support/file_errors.hpp"
#include "support/temp_dir.hpp"
#include "vde/errors.hpp"

using namespace vde;

namespace {
constexpr double g = 9.81;    // the test plane's gravity, m/s²
constexpr double rho = 1.225; // the test plane's air, kg/m³

// The shipped F3 file with a [gameplay] table appended (its mesh paths are only strings here).
std::string f3_with(const test::TempDir& dir, const std::string& table) {
    std::ifstream in(test::repo_path("vehicles/dallara_f3.toml"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return dir.write("f3_gameplay.toml", text + "\n[gameplay]\n" + table);
}

void expect_file_error(const std::string& table, const std::string& key, const std::string& part) {
    const test::TempDir dir;
    test::expect_vehicle_file_error(f3_with(dir, table), key, part);
}

// Engine speed and torque after 0.5 s at full throttle in 4th, placed rolling at 50 m/s (downforce
// keeps the rear tyres from spinning).
std::pair<double, double> full_throttle_engine(const VehicleSettings& v) {
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_inputs(id, {.gear = 4});
    sim.step();
    sim.set_velocity(id, 50.0);
    sim.set_inputs(id, {.throttle = 1.0, .gear = 4});
    test::run_until(sim, 0.5);
    return {sim.state(id).engine_rpm, sim.state(id).engine_torque_nm};
}

// The file's full-throttle curve at an engine speed, interpolated here.
double curve_torque(const VehicleSettings& v, double rpm) {
    const auto& c = v.engine.torque_curve;
    for (std::size_t i = 1; i < c.size(); ++i)
        if (rpm <= c[i].rpm) return c[i - 1].torque_nm + (rpm - c[i - 1].rpm) / (c[i].rpm - c[i - 1].rpm) * (c[i].torque_nm - c[i - 1].torque_nm);
    return c.back().torque_nm;
}

// Tyre braking force per unit of (m g) with every wheel locked at a low speed, where downforce and
// drag are small: the measured deceleration less the drag the file implies.
double locked_tyre_decel(const VehicleSettings& v) {
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, 20.0);
    sim.set_inputs(id, {.gear = 0});
    test::run_until(sim, 0.3);
    sim.set_inputs(id, {.brake = 1.0, .gear = 0});
    test::run_until(sim, 0.6);
    const double v0 = sim.state(id).forward_speed_m_s;
    test::run_until(sim, 0.7);
    const double v1 = sim.state(id).forward_speed_m_s;
    const double vm = 0.5 * (v0 + v1);
    const double drag = 0.5 * rho * v.aero.drag_coefficient * v.aero.frontal_area_m2 * vm * vm / v.body.curb_mass_kg;
    return (v0 - v1) / 0.1 - drag;
}
} // namespace

TEST(Gameplay, DefaultsLeaveTheVehicleAsItsDataSay) {
    const VehicleSettings v = test::shipped_vehicle("dallara_f3");
    EXPECT_EQ(v.gameplay.engine_power_scale, 1.0);
    EXPECT_EQ(v.gameplay.top_speed_limit_m_s, 0.0);
    EXPECT_EQ(v.gameplay.downforce_scale, 1.0);
    EXPECT_TRUE(v.gameplay.axle_grip_scale.empty());
}

TEST(Gameplay, FileGivesEveryParameter) {
    const test::TempDir dir;
    const VehicleSettings v = load_vehicle(f3_with(dir, "engine_power_scale = 1.5\ntop_speed_limit_m_s = 50\n"
                                                   "downforce_scale = 0.5\naxle_grip_scale = [0.9, 1.1]\n"));
    EXPECT_EQ(v.gameplay.engine_power_scale, 1.5);
    EXPECT_EQ(v.gameplay.top_speed_limit_m_s, 50.0);
    EXPECT_EQ(v.gameplay.downforce_scale, 0.5);
    EXPECT_EQ(v.gameplay.axle_grip_scale, (std::vector<double>{0.9, 1.1}));
}

TEST(Gameplay, BadValuesNameTheFileLineAndKey) {
    expect_file_error("engine_power_scale = 0\n", "gameplay.engine_power_scale", "out of range");
    expect_file_error("top_speed_limit_m_s = 0.5\n", "gameplay.top_speed_limit_m_s", "at least 1 m/s");
    expect_file_error("downforce_scale = -1\n", "gameplay.downforce_scale", "out of range");
    expect_file_error("axle_grip_scale = [1.0]\n", "gameplay.axle_grip_scale", "one scale per axle (2), got 1");
    expect_file_error("grip = 2\n", "gameplay.grip", "unknown");
}

TEST(Gameplay, APowerScaleTheClutchCannotHoldIsRefused) {
    VehicleSettings v = test::shipped_vehicle("dallara_f3");
    v.gameplay.engine_power_scale = 2.5; // 2.5 × 390 N·m > the 780 N·m clutch
    try {
        validate_vehicle(v);
        FAIL() << "no error";
    } catch (const FileError& e) {
        EXPECT_EQ(e.key(), "gameplay.engine_power_scale");
        EXPECT_NE(std::string(e.what()).find("clutch_max_torque_nm"), std::string::npos) << e.what();
    }
}

TEST(Gameplay, EnginePowerScaleMultipliesTheCurve) {
    VehicleSettings v = test::shipped_vehicle("dallara_f3");
    v.gameplay.engine_power_scale = 1.5;
    const core::VehicleCore core(v, 0.002);
    // 6,500 rpm is a point of the file's curve: 390 N·m.
    const double omega = 6500.0 * std::numbers::pi / 30.0;
    EXPECT_NEAR(core.powertrain().engine().full_torque(omega), 1.5 * 390.0, 1e-9);
    // And the car gets it: at full throttle the engine gives 1.5 × the curve at its speed.
    const auto [rpm, torque] = full_throttle_engine(v);
    EXPECT_NEAR(torque / (1.5 * curve_torque(v, rpm)), 1.0, 0.01) << rpm << " rpm";
    const auto [rpm0, torque0] = full_throttle_engine(test::shipped_vehicle("dallara_f3"));
    EXPECT_NEAR(torque0 / curve_torque(v, rpm0), 1.0, 0.01) << rpm0 << " rpm";
}

TEST(Gameplay, TopSpeedLimiterHoldsTheBusBelowItsLimit) {
    VehicleSettings v = test::shipped_vehicle("mercedes_citaro_empty");
    v.gameplay.top_speed_limit_m_s = 20.0; // 72 km/h, well below what the bus reaches
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_inputs(id, {.gear = 5});
    sim.step();
    sim.set_velocity(id, 17.0);
    sim.set_inputs(id, {.throttle = 1.0, .gear = 1, .automatic = true});
    double top = 0.0;
    while (sim.time() < 25.0) {
        sim.step();
        top = std::max(top, sim.state(id).forward_speed_m_s);
    }
    // Full throttle throughout: the governor, not the driver, holds it, inside its 0.5 m/s band.
    EXPECT_LE(top, 20.0 + 0.05);
    EXPECT_GT(sim.state(id).forward_speed_m_s, 20.0 - 0.5);
}

TEST(Gameplay, DownforceScaleMultipliesEachAxlesDownforce) {
    VehicleSettings v = test::shipped_vehicle("dallara_f3");
    v.gameplay.downforce_scale = 2.0;
    core::VehicleCore core(v, 0.002);
    core.aero(rho, {60.0, 0.0, 0.0});
    for (std::size_t k = 0; k < v.axles.size(); ++k)
        EXPECT_NEAR(core.axle_downforce_n()[k], 2.0 * 0.5 * rho * v.axles[k].downforce_area_m2 * 3600.0, 1e-6);
}

TEST(Gameplay, GripScaleHalvesTheLockedTyresForce) {
    const VehicleSettings plain = test::shipped_vehicle("dallara_f3");
    VehicleSettings half = plain;
    half.gameplay.axle_grip_scale = {0.5, 0.5};
    const double full_decel = locked_tyre_decel(plain), half_decel = locked_tyre_decel(half);
    std::printf("[measured] locked tyres at 20 m/s: %.3f g, with grip x 0.5: %.3f g\n", full_decel / g, half_decel / g);
    // Sliding at 1.35 (less the load sensitivity) on about the car's weight: more than 1 g.
    EXPECT_GT(full_decel, g);
    EXPECT_NEAR(half_decel / full_decel, 0.5, 0.025);
}
