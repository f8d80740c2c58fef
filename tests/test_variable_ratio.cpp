// Variable-ratio steering ([steering.column] ratio_on_centre, ratio_transition): the road-wheel
// angle against the closed form of the ratio function, the steering-feedback torque through the
// local ratio (virtual work), both car models steering alike, and the file's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "core/steering.hpp"
#include "core/steering_feedback.hpp"
#include "core/wheel_list.hpp"
#include "support/file_errors.hpp"
#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"
#include "vde/files.hpp"
#include "vde/simulation.hpp"

namespace {

constexpr double deg = std::numbers::pi / 180.0;
using vde::Model;

// The Corvette (35° lock, 560° steering-wheel lock: 16:1 overall) with a slower centre, 20:1,
// blending to its at-lock ratio by 180° of steering wheel.
vde::VehicleSettings variable_corvette(double ackermann = -1.0) {
    vde::VehicleSettings v = vde::test::shipped_vehicle("corvette_c5");
    v.steering.column->ratio_on_centre = 20.0;
    v.steering.column->ratio_transition_rad = 180.0 * deg;
    if (ackermann >= 0.0) v.steering.ackermann = ackermann;
    return v;
}

// The closed form, written out again: gain dδ/dθ from 1/R_c linearly to g_l at θ_t, where
// δ(θ_L) = θ_t·(1/R_c + g_l)/2 + (θ_L − θ_t)·g_l = δ_L.
struct Ratio {
    double theta_l, theta_t, delta_l, g_c, g_l;
    explicit Ratio(const vde::VehicleSettings& v)
        : theta_l(v.steering.column->steering_wheel_lock_rad), theta_t(v.steering.column->ratio_transition_rad),
          delta_l(v.steering.lock_angle_rad), g_c(1.0 / v.steering.column->ratio_on_centre),
          g_l((delta_l - 0.5 * theta_t * g_c) / (theta_l - 0.5 * theta_t)) {}
    double gain(double theta) const {
        return theta < theta_t ? g_c + (g_l - g_c) * theta / theta_t : g_l;
    }
    double road(double theta) const {
        if (theta < theta_t) return g_c * theta + 0.5 * (g_l - g_c) * theta * theta / theta_t;
        return 0.5 * theta_t * (g_c + g_l) + g_l * (theta - theta_t);
    }
};

TEST(VariableRatio, TheInnerRoadWheelFollowsTheClosedForm) {
    const vde::VehicleSettings v = variable_corvette();
    const Ratio r(v);
    // At lock the ratio is the one that keeps the turning circle: 1/g_l.
    std::printf("[measured] corvette 20:1 on centre over 180°: %.3f:1 at lock (overall %.3f:1)\n", 1.0 / r.g_l,
                r.theta_l / r.delta_l);
    EXPECT_GT(1.0 / r.g_l, 1.0);
    EXPECT_LT(1.0 / r.g_l, r.theta_l / r.delta_l) << "a slow centre means a quicker lock";
    const vde::core::Steering steering(v);
    ASSERT_TRUE(steering.variable_ratio());
    std::vector<double> a(vde::core::wheel_list(v).size());
    for (double theta_deg : {0.0, 5.0, 30.0, 90.0, 179.0, 181.0, 300.0, 559.0, 560.0}) {
        const double theta = theta_deg * deg;
        const double command = theta / r.theta_l;
        steering.angles(command, a);
        // Front axle ratio 1: the inner (left, in a left turn) wheel is δ(θ); the right one mirrors it.
        EXPECT_NEAR(a[0], r.road(theta), 1e-12) << theta_deg << "°";
        steering.angles(-command, a);
        EXPECT_NEAR(a[1], -r.road(theta), 1e-12) << theta_deg << "°";
        EXPECT_NEAR(steering.ratio_shape_slope(command), r.gain(theta) * r.theta_l / r.delta_l, 1e-12);
    }
    steering.angles(1.0, a);
    EXPECT_NEAR(a[0], v.steering.lock_angle_rad, 1e-12) << "full lock is unchanged";
}

TEST(VariableRatio, WithoutTheKeysTheRatioIsConstantBitForBit) {
    const vde::VehicleSettings v = vde::test::shipped_vehicle("corvette_c5");
    const vde::core::Steering steering(v);
    EXPECT_FALSE(steering.variable_ratio());
    std::vector<double> a(vde::core::wheel_list(v).size());
    for (double c : {0.0, 0.013, 0.25, 0.7, 1.0}) {
        steering.angles(c, a);
        EXPECT_EQ(a[0], c * v.steering.lock_angle_rad);
        EXPECT_EQ(steering.ratio_shape(c), c);
    }
}

// Virtual work: with parallel steer every front wheel turns δ(θ), so the torque at the steering
// wheel is (1 − assist)·Σ M_i·g(θ) with M_i = Mz − F_y·t_m − F_z·d·sin λ·sin δ: the local gain,
// not the overall one.
TEST(VariableRatio, TheFeedbackTorqueUsesTheLocalRatio) {
    const vde::VehicleSettings v = variable_corvette(0.0);
    const vde::SteeringColumnSettings& col = *v.steering.column;
    const Ratio r(v);
    const vde::core::Steering steering(v);
    const auto wheels = vde::core::wheel_list(v);
    vde::core::SteeringFeedback feedback(v, wheels, steering);
    std::vector<vde::core::FeedbackSample> samples(wheels.size());
    samples[0] = {-30.0, 3000.0, 4500.0};
    samples[1] = {-20.0, 2500.0, 3500.0};
    for (double theta_deg : {20.0, 60.0, 120.0, 300.0}) { // clear of the kink at 180°
        const double theta = theta_deg * deg;
        const double delta = r.road(theta);
        double sum = 0.0;
        for (int i = 0; i < 2; ++i)
            sum += samples[i].aligning_nm - samples[i].lateral_force_n * col.mechanical_trail_m -
                   samples[i].load_n * col.scrub_radius_m * std::sin(col.kingpin_inclination_rad) * std::sin(delta);
        const double expected = (1.0 - col.assist) * sum * r.gain(theta);
        const double got = feedback.torque(theta / r.theta_l, samples);
        EXPECT_NEAR(got / expected, 1.0, 1e-6) << theta_deg << "°: " << got << " against " << expected;
        const double overall = (1.0 - col.assist) * sum * r.delta_l / r.theta_l;
        std::printf("[measured] %5.0f° : torque %.4f N·m, closed form (local ratio %.2f:1) %.4f, overall ratio %.4f\n",
                    theta_deg, got, 1.0 / r.gain(theta), expected, overall);
    }
}

// Brush aligning moment magnitude, as tests/test_steering_feel.cpp writes it out for its closed form.
double brush_moment(const vde::TyreSettings& t, double alpha, double fz) {
    const double mu = t.lateral_peak_friction * (1.0 - t.load_sensitivity * (fz / t.reference_load_n - 1.0));
    const double c = t.cornering_stiffness_per_load * fz * (1.0 - t.load_sensitivity * (fz / t.reference_load_n - 1.0));
    const double theta = c * std::tan(std::abs(alpha)) / (3.0 * mu * fz);
    if (theta >= 1.0) return 0.0;
    return mu * fz * 3.0 * t.pneumatic_trail_m * theta * std::pow(1.0 - theta, 3);
}

// Both car models take their road-wheel angles from the same core::Steering, so a steady turn on
// the variable ratio steers both to δ(θ), and both report the torque through the local ratio:
// −(1 − assist)·Σ(|Mz| + F_y·t_m + F_z·d·sin λ·sin δ)·g(θ) (parallel steer, so every front
// wheel's dδ/dθ is g(θ) exactly), against SteeringTorque.*'s 5 % for the brush moment rebuilt
// from the state.
class VariableRatioTurn : public ::testing::TestWithParam<Model> {};

TEST_P(VariableRatioTurn, BothModelsSteerTheClosedFormAngleAndFeelTheLocalRatio) {
    const vde::VehicleSettings v = variable_corvette(0.0);
    const vde::SteeringColumnSettings& col = *v.steering.column;
    const Ratio r(v);
    const double command = 0.06, theta = command * r.theta_l;
    vde::SimulationConfig cfg;
    cfg.model = GetParam();
    vde::Simulation sim(vde::test::plane_world(), cfg);
    const vde::VehicleId id = sim.add_vehicle(v, {});
    sim.set_velocity(id, 20.0);
    double torque = 0.0, expected = 0.0, steer = 0.0, ay = 0.0;
    int n = 0;
    while (sim.time() < 6.0) {
        const vde::VehicleState s = sim.state(id);
        vde::DriverInputs in;
        in.gear = 3;
        in.steering = command;
        in.throttle = std::clamp(0.3 + 0.5 * (20.0 - s.forward_speed_m_s), 0.0, 1.0);
        sim.set_inputs(id, in);
        sim.step();
        if (sim.time() < 4.0) continue;
        const vde::VehicleState a = sim.state(id);
        double sum = 0.0;
        for (int w = 0; w < 2; ++w) {
            const vde::WheelState& ws = a.wheels[w];
            sum += brush_moment(v.axles[0].tyre, ws.slip_angle_rad, ws.normal_load_n) +
                   ws.lateral_force_n * col.mechanical_trail_m +
                   ws.normal_load_n * col.scrub_radius_m * std::sin(col.kingpin_inclination_rad) * std::sin(ws.steer_rad);
        }
        expected += -(1.0 - col.assist) * sum * r.gain(theta);
        torque += a.steering_torque_nm;
        steer += a.wheels[0].steer_rad;
        ay += a.lateral_accel_m_s2;
        ++n;
    }
    torque /= n;
    expected /= n;
    steer /= n;
    ay /= n;
    // The analytic car reports the angle it was asked for; the ODE car its hinge's measured angle,
    // which drifts under load by up to 0.14° at a 2 ms step (the ODE facts of docs/physics.md) —
    // still a third of the 0.37° between δ(θ) and the constant ratio's angle here.
    const double tolerance = GetParam() == Model::analytic ? 1e-12 : 0.14 * deg;
    EXPECT_NEAR(steer, r.road(theta), tolerance) << "inner wheel against δ(θ)";
    EXPECT_GT(std::abs(command * r.delta_l - r.road(theta)), 2.0 * 0.14 * deg) << "the ratios differ enough to tell";
    ASSERT_GT(ay, 2.0) << "not a turn";
    EXPECT_LT(torque, 0.0) << "self-centring";
    EXPECT_NEAR(torque / expected, 1.0, 0.05) << torque << " N·m against " << expected;
    std::printf("[measured] %s: inner wheel %.5f rad (closed form %.5f, constant ratio %.5f), ay %.2f m/s², "
                "torque %.3f N·m, closed form with the local ratio %.2f:1 %.3f N·m, with the overall %.3f N·m\n",
                GetParam() == Model::ode ? "ode" : "analytic", steer, r.road(theta), command * r.delta_l, ay, torque,
                1.0 / r.gain(theta), expected, expected / r.gain(theta) * r.delta_l / r.theta_l);
}

INSTANTIATE_TEST_SUITE_P(BothModels, VariableRatioTurn, ::testing::Values(Model::ode, Model::analytic),
                         [](const auto& info) { return info.param == Model::ode ? "ode" : "analytic"; });

std::string corvette_with(const vde::test::TempDir& dir, const std::string& keys) {
    std::ifstream in(vde::test::repo_path("vehicles/corvette_c5.toml"));
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::string anchor = "[steering.column]\n";
    const std::size_t at = text.find(anchor);
    text.insert(at + anchor.size(), keys);
    return dir.write("v.toml", text);
}

TEST(VariableRatio, TheFileReadsTheKeys) {
    const vde::test::TempDir dir;
    const vde::VehicleSettings v =
        vde::load_vehicle(corvette_with(dir, "ratio_on_centre = 18\nratio_transition_deg = 90\n"));
    EXPECT_EQ(v.steering.column->ratio_on_centre, 18.0);
    EXPECT_NEAR(v.steering.column->ratio_transition_rad, 90.0 * deg, 1e-15);
}

TEST(VariableRatio, BadValuesAreClearErrors) {
    const auto bad = [](const std::string& keys, const std::string& key, const std::string& part) {
        const vde::test::TempDir dir;
        vde::test::expect_vehicle_file_error(corvette_with(dir, keys), key, part);
    };
    const std::string p = "steering.column.";
    bad("ratio_on_centre = 18\n", p + "ratio_on_centre", "needs both keys");
    bad("ratio_transition_deg = 90\n", p + "ratio_transition_deg", "needs both keys");
    bad("ratio_on_centre = 0.5\nratio_transition_deg = 90\n", p + "ratio_on_centre", "in [1, 50]");
    bad("ratio_on_centre = 18\nratio_transition_deg = 600\n", p + "ratio_transition_deg", "at most steering_wheel_lock");
    bad("ratio_on_centre = 18\nratio_transition_rad = -1\n", p + "ratio_transition_rad", "in radians");
    bad("ratio_on_centre = 18\nratio_transition_deg = 90\nratio_transition_rad = 1.5\n", p + "ratio_transition_rad",
        "given twice");
    bad("ratio_on_centre = \"fast\"\nratio_transition_deg = 90\n", p + "ratio_on_centre", "expected");
    // 4:1 on centre over the whole lock: the centre alone turns the wheels past 35°.
    bad("ratio_on_centre = 4\nratio_transition_deg = 560\n", p + "ratio_on_centre", "ratio at lock of none");
    // 9:1 on centre over the whole lock leaves 72:1 at lock to land on 35°.
    bad("ratio_on_centre = 9\nratio_transition_deg = 560\n", p + "ratio_on_centre", "expected the at-lock ratio in [1, 50]");
    bad("ratio_centre = 18\n", p + "ratio_centre", "unknown");
}

} // namespace
