// The gameplay assists ([gameplay] in a vehicle file, core/assists.hpp) on the cartoon car: how a
// file gives them, that switched off they leave the car as plain physics to the last bit, and that
// each does what its law says, against closed forms worked out here from the file's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "core/vehicle_core.hpp"
#include "support/fixtures.hpp"
#include "support/file_errors.hpp"
#include "support/temp_dir.hpp"
#include "vde/errors.hpp"

using namespace vde;

namespace {
constexpr double g = 9.81; // the test plane's gravity, m/s²

std::string shipped_text(const std::string& name) {
    std::ifstream in(test::repo_path("vehicles/" + name + ".toml"));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The cartoon file with its [gameplay] table (its last) replaced by `table`, or dropped if empty.
std::string cartoon_with(const test::TempDir& dir, const std::string& table, const std::string& name = "c.toml") {
    const std::string text = shipped_text("cartoon");
    const std::size_t at = text.find("\n[gameplay]");
    const std::string head = text.substr(0, at + 1);
    return dir.write(name, table.empty() ? head : head + "[gameplay]\n" + table);
}

void expect_file_error(const std::string& table, const std::string& key, const std::string& part) {
    const test::TempDir dir;
    test::expect_vehicle_file_error(cartoon_with(dir, table), key, part);
}

// The body's axes in the world from the state's quaternion (vehicle frame to world).
Vec3 body_x(const Quat& q) {
    return {1 - 2 * (q.y * q.y + q.z * q.z), 2 * (q.x * q.y + q.w * q.z), 2 * (q.x * q.z - q.w * q.y)};
}
Vec3 body_y(const Quat& q) {
    return {2 * (q.x * q.y - q.w * q.z), 1 - 2 * (q.x * q.x + q.z * q.z), 2 * (q.y * q.z + q.w * q.x)};
}
Vec3 body_z(const Quat& q) {
    return {2 * (q.x * q.z + q.w * q.y), 2 * (q.y * q.z - q.w * q.x), 1 - 2 * (q.x * q.x + q.y * q.y)};
}
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Every number of a state a step produces, for bit-for-bit comparisons.
std::vector<double> numbers(const VehicleState& s) {
    std::vector<double> n{s.position.x,         s.position.y,         s.position.z,         s.velocity.x,
                          s.velocity.y,         s.velocity.z,         s.orientation.w,      s.orientation.x,
                          s.orientation.y,      s.orientation.z,      s.angular_velocity.x, s.angular_velocity.y,
                          s.angular_velocity.z, s.engine_rpm,         s.steering_torque_nm, s.distance_m};
    for (const WheelState& w : s.wheels) {
        n.push_back(w.spin_rad_s);
        n.push_back(w.steer_rad);
        n.push_back(w.normal_load_n);
        n.push_back(w.longitudinal_force_n);
        n.push_back(w.lateral_force_n);
        n.push_back(w.suspension_travel_m);
    }
    return n;
}

// A drive that uses every input: launch, a turn on the throttle, a braking turn, the handbrake.
std::vector<std::vector<double>> scripted_drive(const VehicleSettings& v, Model model) {
    Simulation sim(test::plane_world(), {.model = model});
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    std::vector<std::vector<double>> trace;
    auto phase = [&](const DriverInputs& in, double until) {
        sim.set_inputs(id, in);
        while (sim.time() < until - 0.5 * sim.step_size()) {
            sim.step();
            trace.push_back(numbers(sim.state(id)));
        }
    };
    phase({.throttle = 1.0, .gear = 1, .automatic = true}, 2.0);
    phase({.throttle = 0.6, .steering = 0.6, .gear = 1, .automatic = true}, 4.0);
    phase({.brake = 0.5, .steering = -0.4, .gear = 1, .automatic = true}, 5.0);
    phase({.steering = 0.8, .handbrake = 1.0, .gear = 1, .automatic = true}, 6.0);
    return trace;
}

// The whole car's inertia about its CG about the body's x (roll) or y (pitch), kg·m², in the air:
// the chassis (the file's sprung inertia about the sprung CG), each wheel a point mass at its
// droop stop plus, in roll, its cylinder's transverse inertia m(3r² + w²)/12 (in pitch a free
// wheel keeps its spin and adds no inertia of its own; a braked one turns with the body and adds
// its spin inertia). Worked from the file here.
double airborne_inertia(const VehicleSettings& v, bool roll, bool braked = false) {
    const double M = v.body.curb_mass_kg;
    struct Point {
        double m, a, z; // mass, the coordinate across the axis (y for roll, x for pitch), height
    };
    std::vector<Point> wheels;
    double mw = 0.0, sa = 0.0, sz = 0.0; // the wheels' mass and design moments
    for (const AxleSettings& a : v.axles)
        for (int k = 0; k < a.wheel_count; ++k) {
            const double y = a.wheel_count == 1 ? 0.0 : (k == 0 ? 0.5 : -0.5) * a.track_m;
            const Point p{a.wheel_mass_kg, roll ? y : a.position_x_m, a.wheel_radius_m - a.droop_travel_m};
            wheels.push_back(p);
            mw += p.m;
            sa += p.m * (roll ? y : a.position_x_m);
            sz += p.m * a.wheel_radius_m;
        }
    const double ms = M - mw;
    // The chassis carries the sprung mass at the sprung CG (from the design wheel positions).
    const double cg_a = roll ? v.body.cg_position_m.y : v.body.cg_position_m.x;
    const double sprung_a = (M * cg_a - sa) / ms, sprung_z = (M * v.body.cg_position_m.z - sz) / ms;
    double ca = ms * sprung_a, cz = ms * sprung_z;
    for (const Point& p : wheels) ca += p.m * p.a, cz += p.m * p.z;
    ca /= M;
    cz /= M;
    double inertia = (roll ? v.body.inertia_kgm2.x : v.body.inertia_kgm2.y) +
                     ms * ((sprung_a - ca) * (sprung_a - ca) + (sprung_z - cz) * (sprung_z - cz));
    for (std::size_t i = 0; i < wheels.size(); ++i) {
        const Point& p = wheels[i];
        inertia += p.m * ((p.a - ca) * (p.a - ca) + (p.z - cz) * (p.z - cz));
    }
    if (braked && !roll)
        for (const AxleSettings& a : v.axles) inertia += a.wheel_count * a.wheel_inertia_kgm2;
    if (roll)
        for (const AxleSettings& a : v.axles)
            inertia += a.wheel_count * a.wheel_mass_kg *
                       (3 * a.wheel_radius_m * a.wheel_radius_m + a.wheel_width_m * a.wheel_width_m) / 12.0;
    return inertia;
}

// Angular acceleration about the body's x or y measured in free fall 20 m above the plane, the
// input held from the start: the slope of the body-frame rate between 0.4 s (the wheels have
// dropped to their stops) and 0.6 s.
double airborne_accel(const VehicleSettings& v, const DriverInputs& in, bool roll) {
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 20.0}, 0});
    sim.set_inputs(id, in);
    auto rate = [&] {
        const VehicleState s = sim.state(id);
        return dot(s.angular_velocity, roll ? body_x(s.orientation) : body_y(s.orientation));
    };
    test::run_until(sim, 0.4);
    const double w0 = rate();
    test::run_until(sim, 0.6);
    EXPECT_FALSE(sim.state(id).wheels[0].in_contact);
    return (rate() - w0) / 0.2;
}
} // namespace

TEST(GameplayAssists, DefaultsAreOff) {
    const GameplaySettings d;
    EXPECT_EQ(d.steering_assist_speed_m_s, 0.0);
    EXPECT_EQ(d.counter_steer_gain, 0.0);
    EXPECT_EQ(d.stability_assist_gain_s_per_rad, 0.0);
    EXPECT_EQ(d.drift_assist_torque_nm_per_rad, 0.0);
    EXPECT_EQ(d.air_control_pitch_torque_nm, 0.0);
    EXPECT_EQ(d.air_control_roll_torque_nm, 0.0);
    EXPECT_EQ(d.self_righting_torque_nm, 0.0);
    const VehicleSettings mini = test::shipped_vehicle("mini_cooper");
    EXPECT_EQ(mini.gameplay.stability_assist_gain_s_per_rad, 0.0);
    EXPECT_EQ(mini.gameplay.self_righting_torque_nm, 0.0);
}

TEST(GameplayAssists, FileGivesEveryAssist) {
    const test::TempDir dir;
    const VehicleSettings v = load_vehicle(cartoon_with(
        dir, "steering_assist_speed_m_s = 15\nsteering_assist_min_scale = 0.5\ncounter_steer_gain = 0.7\n"
             "stability_assist_gain_s_per_rad = 3\ndrift_assist_max_slip_rad = 0.3\n"
             "drift_assist_torque_nm_per_rad = 5000\nair_control_pitch_torque_nm = 1000\n"
             "air_control_roll_torque_nm = 800\nself_righting_torque_nm = 9000\nself_righting_max_speed_m_s = 1.5\n"));
    const GameplaySettings& p = v.gameplay;
    EXPECT_EQ(p.steering_assist_speed_m_s, 15.0);
    EXPECT_EQ(p.steering_assist_min_scale, 0.5);
    EXPECT_EQ(p.counter_steer_gain, 0.7);
    EXPECT_EQ(p.stability_assist_gain_s_per_rad, 3.0);
    EXPECT_EQ(p.drift_assist_max_slip_rad, 0.3);
    EXPECT_EQ(p.drift_assist_torque_nm_per_rad, 5000.0);
    EXPECT_EQ(p.air_control_pitch_torque_nm, 1000.0);
    EXPECT_EQ(p.air_control_roll_torque_nm, 800.0);
    EXPECT_EQ(p.self_righting_torque_nm, 9000.0);
    EXPECT_EQ(p.self_righting_max_speed_m_s, 1.5);
    EXPECT_EQ(p.preset_blend, 0.0);
}

TEST(GameplayAssists, BadValuesNameTheFileLineAndKey) {
    expect_file_error("counter_steer_gain = 3\n", "gameplay.counter_steer_gain", "out of range");
    expect_file_error("steering_assist_min_scale = 0\n", "gameplay.steering_assist_min_scale", "out of range");
    expect_file_error("stability_assist_gain_s_per_rad = -1\n", "gameplay.stability_assist_gain_s_per_rad",
                      "out of range");
    expect_file_error("air_control_roll_torque_nm = \"strong\"\n", "gameplay.air_control_roll_torque_nm", "expected");
    expect_file_error("self_righting_max_speed_m_s = 0\n", "gameplay.self_righting_max_speed_m_s", "out of range");
    expect_file_error("preset = \"fun\"\n", "gameplay.preset", "expected one of \"arcade\", \"simulation\"");
    expect_file_error("preset = 1.5\n", "gameplay.preset", "out of range");
    expect_file_error("air_control = 1\n", "gameplay.air_control", "unknown");
}

TEST(GameplayAssists, BadValuesInCodeAreRefused) {
    VehicleSettings v = test::shipped_vehicle("cartoon");
    v.gameplay.drift_assist_max_slip_rad = 2.0;
    try {
        validate_vehicle(v);
        FAIL() << "no error";
    } catch (const FileError& e) {
        EXPECT_EQ(e.key(), "gameplay.drift_assist_max_slip_rad");
    }
}

// The preset's law (core/assist_preset.hpp), worked here from the file: b times the arcade
// strengths per unit of the car; an explicit key overrides it.
TEST(GameplayAssists, PresetScalesWithTheVehicle) {
    const test::TempDir dir;
    const VehicleSettings v = load_vehicle(cartoon_with(dir, "preset = 0.5\nair_control_roll_torque_nm = 700\n"));
    const GameplaySettings& p = v.gameplay;
    const double m = 650.0, w = 1.60, Ix = 185.0, Iy = 362.0, Iz = 398.0; // the file's [body]
    EXPECT_EQ(p.preset_blend, 0.5);
    EXPECT_EQ(p.steering_assist_speed_m_s, 20.0);
    EXPECT_DOUBLE_EQ(p.steering_assist_min_scale, 1.0 - 0.5 * 0.6);
    EXPECT_DOUBLE_EQ(p.counter_steer_gain, 0.25);
    EXPECT_DOUBLE_EQ(p.stability_assist_gain_s_per_rad, 2.0);
    EXPECT_DOUBLE_EQ(p.drift_assist_torque_nm_per_rad, 0.5 * 20.0 * Iz);
    EXPECT_DOUBLE_EQ(p.air_control_pitch_torque_nm, 0.5 * 4.0 * Iy);
    EXPECT_EQ(p.air_control_roll_torque_nm, 700.0);
    EXPECT_DOUBLE_EQ(p.self_righting_torque_nm, 0.5 * 1.5 * m * 9.80665 * w / 2);
    (void)Ix;
    const VehicleSettings sim = load_vehicle(cartoon_with(dir, "preset = \"simulation\"\n", "s.toml"));
    EXPECT_EQ(sim.gameplay.stability_assist_gain_s_per_rad, 0.0);
    EXPECT_EQ(sim.gameplay.air_control_roll_torque_nm, 0.0);
    EXPECT_EQ(sim.gameplay.self_righting_torque_nm, 0.0);
    EXPECT_EQ(sim.gameplay.steering_assist_speed_m_s, 0.0);
}

// Switched off, by the simulation preset or by zeros, the assists leave the car exactly as a file
// without them, in both models; the arcade car, on the same drive, does differ.
TEST(GameplayAssists, SwitchedOffTheyAreBitIdenticalToPlainPhysics) {
    const test::TempDir dir;
    const VehicleSettings plain = load_vehicle(cartoon_with(dir, "", "plain.toml"));
    const VehicleSettings sim = load_vehicle(cartoon_with(dir, "preset = \"simulation\"\n", "sim.toml"));
    const VehicleSettings zeros = load_vehicle(cartoon_with(
        dir, "preset = \"arcade\"\nsteering_assist_speed_m_s = 0\ncounter_steer_gain = 0\n"
             "stability_assist_gain_s_per_rad = 0\ndrift_assist_torque_nm_per_rad = 0\n"
             "air_control_pitch_torque_nm = 0\nair_control_roll_torque_nm = 0\nself_righting_torque_nm = 0\n",
        "zeros.toml"));
    const VehicleSettings arcade = test::shipped_vehicle("cartoon");
    for (Model model : {Model::ode, Model::analytic}) {
        const auto reference = scripted_drive(plain, model);
        EXPECT_TRUE(scripted_drive(sim, model) == reference);
        EXPECT_TRUE(scripted_drive(zeros, model) == reference);
        EXPECT_FALSE(scripted_drive(arcade, model) == reference);
    }
}

// The inner front wheel steers command·s(v)·lock, s(v) = s_min + (1 − s_min)·v0²/(v0² + v²), plus
// k·(α_r − clamp(α_r, ±α_peak)) once the rear axle's slip angle α_r passes its tyres' peak (the law
// of core/steering_assist.hpp, written out here).
TEST(GameplayAssists, SteeringAssistRatioMatchesItsLaw) {
    const test::TempDir dir;
    const VehicleSettings v = load_vehicle(cartoon_with(
        dir, "steering_assist_speed_m_s = 18\nsteering_assist_min_scale = 0.3\ncounter_steer_gain = 0.6\n"));
    const double lock = 40.0 * std::numbers::pi / 180.0, v0 = 18.0, s_min = 0.3, k = 0.6;
    core::VehicleCore core(v, 0.002);
    for (double speed : {0.0, 5.0, 18.0, 40.0}) {
        core::BodySample body;
        body.forward_speed_m_s = speed;
        core.sense_body(body);
        core.steer({.steering = 0.5}, 0.002);
        const double s = s_min + (1 - s_min) * v0 * v0 / (v0 * v0 + speed * speed);
        EXPECT_NEAR(core.requests()[0].steer_rad, 0.5 * s * lock, 1e-12) << speed;
    }
    // Sliding at 20 m/s (past the assists' fade-in at 4 m/s), yawing left at 0.5 rad/s with the CG
    // moving 0.2 rad right of the heading: the rear axle, b = 0.95 m behind the CG, slides at
    // atan((−20·tan 0.2 − 0.95·0.5)/20) = −12.8°, past the tyres' 9° peak.
    core::BodySample slide;
    slide.forward_speed_m_s = 20.0;
    slide.lateral_speed_m_s = -20.0 * std::tan(0.2);
    slide.angular_velocity_rad_s.z = 0.5;
    core.sense_body(slide);
    core.steer({.steering = 0.0}, 0.002);
    const double rear = std::atan((-20.0 * std::tan(0.2) - 0.95 * 0.5) / 20.0), peak = 9.0 * std::numbers::pi / 180.0;
    // Counter-steer to the right: the right wheel is the inner one.
    EXPECT_NEAR(core.requests()[1].steer_rad, k * (rear + peak), 1e-12);
    EXPECT_LT(core.requests()[1].steer_rad, -0.02);
    // Within the peak (a corner, not a slide) nothing is added.
    slide.lateral_speed_m_s = -20.0 * std::tan(0.05);
    core.sense_body(slide);
    core.steer({.steering = 0.0}, 0.002);
    EXPECT_EQ(core.requests()[0].steer_rad, 0.0);
    // The ODE car's wheel follows the law within the steering stops' compliance.
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, 18.0);
    sim.set_inputs(id, {.steering = 0.5, .gear = 0});
    test::run_until(sim, 0.05);
    const VehicleState st = sim.state(id);
    const double s = s_min + (1 - s_min) * v0 * v0 / (v0 * v0 + st.forward_speed_m_s * st.forward_speed_m_s);
    EXPECT_NEAR(st.wheels[0].steer_rad, 0.5 * s * lock, 0.2 * std::numbers::pi / 180.0);
}

// In the air the pedals and the steering turn the body at torque / inertia, the inertia worked
// out from the file (airborne_inertia); on the ground air control changes nothing at all.
TEST(GameplayAssists, AirControlGivesTorqueOverInertiaAndNothingOnTheGround) {
    const test::TempDir dir;
    const VehicleSettings v =
        load_vehicle(cartoon_with(dir, "air_control_pitch_torque_nm = 2900\nair_control_roll_torque_nm = 1480\n"));
    const double pitch_closed = 2900.0 / airborne_inertia(v, false), roll_closed = -1480.0 / airborne_inertia(v, true);
    const double nose_up_closed = -2900.0 / airborne_inertia(v, false, true);
    const double pitch = airborne_accel(v, {.throttle = 1.0, .gear = 0}, false);
    const double nose_up = airborne_accel(v, {.brake = 1.0, .gear = 0}, false);
    const double roll = airborne_accel(v, {.steering = 1.0, .gear = 0}, true);
    std::printf("air control: pitch %.3f (closed %.3f), nose up %.3f (closed %.3f), roll %.3f (closed %.3f) rad/s²\n",
                pitch, pitch_closed, nose_up, nose_up_closed, roll, roll_closed);
    EXPECT_NEAR(pitch / pitch_closed, 1.0, 0.03);
    EXPECT_NEAR(nose_up / nose_up_closed, 1.0, 0.03);
    EXPECT_NEAR(roll / roll_closed, 1.0, 0.03);
    // Without it the body keeps the rate it had.
    const VehicleSettings off = load_vehicle(cartoon_with(dir, "", "off.toml"));
    EXPECT_NEAR(airborne_accel(off, {.throttle = 1.0, .gear = 0}, false), 0.0, 0.02 * pitch_closed);
    // On the ground: the same drive with and without it, bit for bit.
    EXPECT_TRUE(scripted_drive(v, Model::ode) == scripted_drive(off, Model::ode));
}

namespace {
struct Flip {
    double up_z = 0.0;       // the body's z on the world's up at the end
    int wheels_down = 0;     // wheels in contact at the end
    double speed_m_s = 0.0;  // at the end
    double min_up_z = 1.0;   // the most inverted the body was after landing
};

// Drops the cartoon from 4 m while air control rolls it onto its roof (a rate-limited turn to
// π, with a strong roll torque), lets it land and waits until t_end.
Flip land_on_roof(VehicleSettings v, double t_end) {
    v.gameplay.air_control_roll_torque_nm = 8000.0;
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 4.0}, 0});
    double last = 0.0;
    Flip f;
    bool landed = false;
    while (sim.time() < t_end) {
        const VehicleState s = sim.state(id);
        const Vec3 y = body_y(s.orientation), z = body_z(s.orientation);
        double a = std::atan2(y.z, z.z); // roll, unwrapped through ±π
        while (a - last > std::numbers::pi) a -= 2 * std::numbers::pi;
        while (a - last < -std::numbers::pi) a += 2 * std::numbers::pi;
        const double roll = last = a;
        const double p = dot(s.angular_velocity, body_x(s.orientation));
        // Positive roll torque is −steering; aim at π with a PD law while in the air.
        const double want = std::clamp(4.0 * (std::numbers::pi - roll) - 1.0 * p, -1.0, 1.0);
        if (s.position.z < 1.2) landed = true;
        sim.set_inputs(id, {.steering = landed ? 0.0 : -want, .gear = 0});
        sim.step();
        if (landed) f.min_up_z = std::min(f.min_up_z, z.z);
    }
    const VehicleState s = sim.state(id);
    f.up_z = body_z(s.orientation).z;
    for (const WheelState& w : s.wheels) f.wheels_down += w.in_contact ? 1 : 0;
    f.speed_m_s = std::sqrt(dot(s.velocity, s.velocity));
    return f;
}
} // namespace

// Self-righting puts the car back on its wheels from its roof; without it the car stays there.
TEST(GameplayAssists, SelfRightingPutsTheCartoonBackOnItsWheels) {
    VehicleSettings off = test::shipped_vehicle("cartoon");
    off.gameplay.self_righting_torque_nm = 0.0;
    const Flip stuck = land_on_roof(off, 6.0);
    std::printf("without self-righting: up_z %.3f, wheels down %d\n", stuck.up_z, stuck.wheels_down);
    EXPECT_LT(stuck.up_z, -0.9);
    EXPECT_EQ(stuck.wheels_down, 0);

    const VehicleSettings on = test::shipped_vehicle("cartoon");
    const Flip righted = land_on_roof(on, 6.0);
    std::printf("with self-righting: up_z %.3f (min %.3f), wheels down %d, speed %.3f m/s\n", righted.up_z,
                righted.min_up_z, righted.wheels_down, righted.speed_m_s);
    EXPECT_LT(righted.min_up_z, -0.9); // it did land on its roof
    EXPECT_GT(righted.up_z, 0.98);
    EXPECT_EQ(righted.wheels_down, 4);
    EXPECT_LT(righted.speed_m_s, 0.5);
}

namespace {
struct YawError {
    double integral_rad = 0.0; // ∫|r − r_ref| dt over the 3 s after the step, rad
    double overshoot_rad_s = 0.0; // max (r − r_ref): turning faster than the reference, rad/s
};

// A step steer at 20 m/s on a plane of low grip, against the linear bicycle model's steady yaw
// rate r_ref = v·δ/(L + K·v²), capped at μ·g/v, worked here from the file: the cartoon's axles
// carry equal loads on equal tyres, so K = m_f/C_f − m_r/C_r = 0, and μ is its tyres' lateral peak
// (1.35) times the plane's grip. δ: the front wheels' mean angle.
YawError yaw_error(const VehicleSettings& v, double grip) {
    WorldSettings world = test::plane_world();
    world.friction_scale = grip;
    Simulation sim(world);
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, 20.0);
    sim.set_inputs(id, {.throttle = 0.0, .gear = 4});
    test::run_until(sim, 0.5);
    sim.set_inputs(id, {.throttle = 0.5, .steering = 0.25, .gear = 4});
    const double L = 1.90, mu = 1.35 * grip;
    YawError e;
    while (sim.time() < 3.5) {
        sim.step();
        const VehicleState s = sim.state(id);
        const double speed = std::max(s.forward_speed_m_s, 1.0);
        const double delta = 0.5 * (s.wheels[0].steer_rad + s.wheels[1].steer_rad);
        const double cap = mu * g / speed;
        const double ref = std::clamp(speed * delta / L, -cap, cap);
        const double error = dot(s.angular_velocity, body_z(s.orientation)) - ref;
        e.integral_rad += std::abs(error) * sim.step_size();
        e.overshoot_rad_s = std::max(e.overshoot_rad_s, error);
    }
    return e;
}
} // namespace

// The car without the assist overshoots the reference (oversteer) and swings about it; with it the
// brakes damp the swing. Both settle about 0.03 rad/s under the cap (the tyres' grip in the turn is less than
// the point-mass μ·g), which the gentle brake share at that error does not change.
TEST(GameplayAssists, StabilityAssistCutsTheYawRateErrorOnLowGrip) {
    const test::TempDir dir;
    const VehicleSettings off = load_vehicle(cartoon_with(dir, "", "off.toml"));
    const VehicleSettings on = load_vehicle(cartoon_with(dir, "stability_assist_gain_s_per_rad = 4\n", "on.toml"));
    const YawError e_off = yaw_error(off, 0.35), e_on = yaw_error(on, 0.35);
    std::printf("yaw-rate error over the step steer: integral off %.4f rad, on %.4f rad; overshoot off %.4f rad/s, "
                "on %.4f rad/s\n", e_off.integral_rad, e_on.integral_rad, e_off.overshoot_rad_s, e_on.overshoot_rad_s);
    EXPECT_LT(e_on.integral_rad, 0.7 * e_off.integral_rad);
    EXPECT_LT(e_on.overshoot_rad_s, 0.5 * e_off.overshoot_rad_s);
}

// The drift assist's law (core/drift_assist.hpp) written out: past β_max a yaw torque k·(β − ±β_max)
// back towards the travel, nothing within it.
TEST(GameplayAssists, DriftAssistTorqueMatchesItsLaw) {
    const test::TempDir dir;
    const VehicleSettings v = load_vehicle(
        cartoon_with(dir, "drift_assist_max_slip_rad = 0.35\ndrift_assist_torque_nm_per_rad = 8000\n"));
    core::VehicleCore core(v, 0.002);
    std::vector<core::WheelSample> wheels(4);
    for (core::WheelSample& w : wheels) w.load_n = 1500.0;
    for (double beta : {-0.6, -0.2, 0.0, 0.3, 0.5}) {
        core::BodySample body;
        body.forward_speed_m_s = 20.0;
        body.lateral_speed_m_s = 20.0 * std::tan(beta);
        core.sense_body(body);
        core.steer({}, 0.002);
        core.update(0.002, {}, wheels, 0.0);
        const double excess = beta > 0.35 ? beta - 0.35 : beta < -0.35 ? beta + 0.35 : 0.0;
        EXPECT_NEAR(core.body_torque_nm().z, 8000.0 * excess, 1e-9) << beta;
        EXPECT_EQ(core.body_torque_nm().x, 0.0);
        EXPECT_EQ(core.body_torque_nm().y, 0.0);
    }
}

namespace {
// The largest body slip angle of a handbrake turn at 20 m/s on grip 0.5: full lock and the
// handbrake for 0.8 s, then straight ahead and off the brake, watched for 3 s, rad.
double handbrake_slide(const VehicleSettings& v) {
    WorldSettings world = test::plane_world();
    world.friction_scale = 0.5;
    Simulation sim(world);
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, 20.0);
    sim.set_inputs(id, {.steering = 1.0, .handbrake = 1.0, .gear = 0});
    double peak = 0.0;
    while (sim.time() < 3.0) {
        if (sim.time() >= 0.8) sim.set_inputs(id, {.gear = 0});
        sim.step();
        const VehicleState s = sim.state(id);
        const double vx = dot(s.velocity, body_x(s.orientation)), vy = dot(s.velocity, body_y(s.orientation));
        if (std::hypot(vx, vy) > 4.0) peak = std::max(peak, std::abs(std::atan2(vy, std::abs(vx))));
    }
    return peak;
}
} // namespace

// On the ODE car the plain cartoon spins round in a handbrake turn on grip 0.5 (its slip reaches
// 90°); with the drift assist (20,000 N·m/rad, 50 s⁻² on the file's yaw inertia) the torque past
// 0.35 rad turns the nose back and the slide peaks at well under half that.
TEST(GameplayAssists, DriftAssistCatchesAHandbrakeSpin) {
    const test::TempDir dir;
    const VehicleSettings off = load_vehicle(cartoon_with(dir, "", "off.toml"));
    const VehicleSettings on = load_vehicle(cartoon_with(
        dir, "drift_assist_max_slip_rad = 0.35\ndrift_assist_torque_nm_per_rad = 20000\n", "on.toml"));
    const double b_off = handbrake_slide(off), b_on = handbrake_slide(on);
    std::printf("handbrake turn: peak body slip off %.3f rad, with the drift assist %.3f rad (limit 0.35)\n", b_off,
                b_on);
    EXPECT_GT(b_off, 0.7);
    EXPECT_LT(b_on, 0.5 * b_off);
}
