// Switching a running car's gameplay preset (vde::Simulation::set_gameplay_preset, issue 10's
// demo key): a car switched to "arcade" is from then on bit for bit the car its file would give
// with `preset = "arcade"`, the switch itself loses nothing of the car's motion, and a switch
// changes the assists only (the power, limiter, downforce and grip stay the file's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"

using namespace vde;

namespace {

// Every number of a state a step produces, for bit-for-bit comparisons.
std::vector<double> numbers(const VehicleState& s) {
    std::vector<double> n{s.position.x,         s.position.y,         s.position.z,         s.velocity.x,
                          s.velocity.y,         s.velocity.z,         s.orientation.w,      s.orientation.x,
                          s.orientation.y,      s.orientation.z,      s.angular_velocity.x, s.angular_velocity.y,
                          s.angular_velocity.z, s.engine_rpm,         s.steering_torque_nm, s.distance_m,
                          static_cast<double>(s.gear)};
    for (const WheelState& w : s.wheels)
        for (double v : {w.spin_rad_s, w.steer_rad, w.normal_load_n, w.longitudinal_force_n, w.lateral_force_n,
                         w.suspension_travel_m})
            n.push_back(v);
    return n;
}

// The shipped Corvette as a file with `[gameplay] preset = "arcade"` added: a car built with the
// preset from the start, the way a player's file gives it.
VehicleSettings arcade_corvette_file(const test::TempDir& dir) {
    std::ifstream in(test::repo_path("vehicles/corvette_c5.toml"));
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_EQ(text.find("[gameplay]"), std::string::npos); // the Corvette's file has none of its own
    return load_vehicle(dir.write("corvette_arcade.toml", text + "\n[gameplay]\npreset = \"arcade\"\n"));
}

struct Phase {
    DriverInputs inputs;
    double until_s;
};

// A drive in which every assist that can act on flat ground does: a launch, a hard turn at speed
// (steering assist and counter-steer help, the stability and drift assists), a braking turn and
// a handbrake slide.
const std::vector<Phase>& hard_drive() {
    static const std::vector<Phase> p = {
        {{.throttle = 1.0, .gear = 1, .automatic = true}, 4.0},
        {{.throttle = 0.8, .steering = 1.0, .gear = 1, .automatic = true}, 6.0},
        {{.brake = 0.6, .steering = -0.7, .gear = 1, .automatic = true}, 7.0},
        {{.steering = 0.9, .handbrake = 1.0, .gear = 1, .automatic = true}, 8.5},
    };
    return p;
}

// Runs a car through `phases`, calling `at_step(sim, id, step)` before each step, and returns
// the state after every step.
template <class AtStep>
std::vector<std::vector<double>> drive(const VehicleSettings& car, Model model, const std::vector<Phase>& phases,
                                       AtStep at_step) {
    Simulation sim(test::plane_world(), {.model = model});
    const VehicleId id = sim.add_vehicle(car, {{0, 0, 0}, 0});
    std::vector<std::vector<double>> trace;
    int step = 0;
    for (const Phase& p : phases) {
        sim.set_inputs(id, p.inputs);
        while (sim.time() < p.until_s - 0.5 * sim.step_size()) {
            at_step(sim, id, step++);
            sim.step();
            trace.push_back(numbers(sim.state(id)));
        }
    }
    return trace;
}

// The first step at which two traces differ, or -1.
int first_difference(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
    if (a.size() != b.size()) return 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i] != b[i]) return static_cast<int>(i);
    return -1;
}

const char* name(Model m) { return m == Model::ode ? "ode" : "analytic"; }

} // namespace

// The switch comes after a second at rest (no assist acts on a car standing still: the ones that
// read the body slip fade in from 2 m/s, and the others need steering, flight or a roll), so the
// two cars are the same there; from the switch on, through a drive in which the assists act, the
// switched car is the arcade file's car to the last bit.
TEST(GameplaySwitch, ACarSwitchedToArcadeIsBitForBitOneBuiltWithThePreset) {
    const test::TempDir dir;
    const VehicleSettings plain = test::shipped_vehicle("corvette_c5");
    const VehicleSettings arcade = arcade_corvette_file(dir);
    ASSERT_EQ(arcade.gameplay.preset_blend, 1.0);
    std::vector<Phase> phases = {{{.gear = 1, .automatic = true}, 1.0}};
    phases.insert(phases.end(), hard_drive().begin(), hard_drive().end());
    constexpr int switch_step = 500; // t = 1 s
    for (Model model : {Model::ode, Model::analytic}) {
        const auto from_start = drive(arcade, model, phases, [](Simulation&, VehicleId, int) {});
        const auto switched = drive(plain, model, phases, [](Simulation& sim, VehicleId id, int step) {
            if (step == switch_step) {
                sim.set_gameplay_preset(id, 1.0);
                EXPECT_EQ(sim.settings(id).gameplay.preset_blend, 1.0);
            }
        });
        const auto never = drive(plain, model, phases, [](Simulation&, VehicleId, int) {});
        EXPECT_EQ(first_difference(from_start, switched), -1) << name(model);
        // And the assists did act in that drive: the plain car parts from the arcade one, after the switch.
        const int parts = first_difference(from_start, never);
        EXPECT_GT(parts, switch_step) << name(model);
        ASSERT_EQ(from_start.size(), never.size());
        const double dx = from_start.back()[0] - never.back()[0], dy = from_start.back()[1] - never.back()[1];
        std::printf("[measured] %s: arcade and plain part at step %d; 7.5 s later they are %.2f m apart\n",
                    name(model), parts, std::hypot(dx, dy));
        EXPECT_GT(std::hypot(dx, dy), 0.5) << name(model);
    }
}

// Switched off and on again in the middle of the hard turn, at speed and sliding, the car goes
// on exactly as if nothing had happened: the engine, gearbox, suspension, tyres and what the
// assists sensed of the body all carry over the switch.
TEST(GameplaySwitch, TheSwitchItselfLosesNothingOfTheCarsMotion) {
    const test::TempDir dir;
    const VehicleSettings arcade = arcade_corvette_file(dir);
    constexpr int switch_step = 2600; // t = 5.2 s, in the turn at full lock
    for (Model model : {Model::ode, Model::analytic}) {
        const auto straight = drive(arcade, model, hard_drive(), [](Simulation&, VehicleId, int) {});
        const auto off_and_on = drive(arcade, model, hard_drive(), [](Simulation& sim, VehicleId id, int step) {
            if (step != switch_step) return;
            EXPECT_GT(sim.state(id).forward_speed_m_s, 10.0);
            sim.set_gameplay_preset(id, 0.0);
            sim.set_gameplay_preset(id, 1.0);
        });
        EXPECT_EQ(first_difference(straight, off_and_on), -1) << name(model);
    }
}

// "simulation" turns every assist off and leaves the rest of [gameplay] alone: the bus keeps its
// 100 km/h governor; a blend in between scales the arcade strengths.
TEST(GameplaySwitch, SimulationTurnsTheAssistsOffAndKeepsTheRestOfTheTable) {
    Simulation sim(test::plane_world());
    const VehicleSettings bus = test::shipped_vehicle("mercedes_citaro_empty");
    const VehicleId id = sim.add_vehicle(bus, {{0, 0, 0}, 0});
    sim.set_gameplay_preset(id, 1.0);
    const GameplaySettings& g = sim.settings(id).gameplay;
    EXPECT_GT(g.stability_assist_gain_s_per_rad, 0.0);
    EXPECT_GT(g.self_righting_torque_nm, 0.0);
    EXPECT_EQ(g.top_speed_limit_m_s, bus.gameplay.top_speed_limit_m_s);
    const double arcade_righting = g.self_righting_torque_nm;
    sim.set_gameplay_preset(id, 0.5);
    EXPECT_DOUBLE_EQ(sim.settings(id).gameplay.self_righting_torque_nm, 0.5 * arcade_righting);
    sim.set_gameplay_preset(id, 0.0);
    const GameplaySettings& off = sim.settings(id).gameplay;
    EXPECT_EQ(off.preset_blend, 0.0);
    EXPECT_EQ(off.steering_assist_speed_m_s, 0.0);
    EXPECT_EQ(off.steering_assist_min_scale, 1.0);
    EXPECT_EQ(off.counter_steer_gain, 0.0);
    EXPECT_EQ(off.stability_assist_gain_s_per_rad, 0.0);
    EXPECT_EQ(off.drift_assist_torque_nm_per_rad, 0.0);
    EXPECT_EQ(off.air_control_pitch_torque_nm, 0.0);
    EXPECT_EQ(off.air_control_roll_torque_nm, 0.0);
    EXPECT_EQ(off.self_righting_torque_nm, 0.0);
    EXPECT_EQ(off.top_speed_limit_m_s, bus.gameplay.top_speed_limit_m_s);
    EXPECT_EQ(off.engine_power_scale, bus.gameplay.engine_power_scale);
    // The governor still holds the bus.
    sim.set_inputs(id, {.throttle = 1.0, .gear = 1, .automatic = true});
    for (int i = 0; i < 40 * 500; ++i) sim.step();
    EXPECT_LT(sim.state(id).forward_speed_m_s, bus.gameplay.top_speed_limit_m_s + 0.2);
}

TEST(GameplaySwitch, ABlendOutsideZeroToOneOrAnUnknownCarIsRefused) {
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(test::shipped_vehicle("mini_cooper"), {{0, 0, 0}, 0});
    EXPECT_THROW(sim.set_gameplay_preset(id, -0.1), std::invalid_argument);
    EXPECT_THROW(sim.set_gameplay_preset(id, 1.5), std::invalid_argument);
    EXPECT_THROW(sim.set_gameplay_preset(id, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    EXPECT_THROW(sim.set_gameplay_preset(id + 1, 1.0), std::invalid_argument);
    EXPECT_EQ(sim.settings(id).gameplay.preset_blend, 0.0); // a refused call changes nothing
}
