// Towing (issue 10; docs/vehicles.md#towing): the Octavia Combi coupled to the touring caravan by
// a ball joint. At rest the hitch carries the caravan's static moment balance; the snaking
// maneuver's critical speed agrees with the linear single-track car-trailer model and rises with
// the tongue load in both; coupling is refused apart or moving; runs repeat bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/car_trailer_stability.hpp"
#include "support/fixtures.hpp"
#include "vde/maneuvers.hpp"

namespace vde {
namespace {

VehicleSettings octavia() { return test::shipped_vehicle("skoda_octavia_combi"); }
VehicleSettings caravan() { return test::shipped_vehicle("trailers/touring_caravan"); }

// The caravan's nose weight by its static moment balance about the axle, from the file's numbers
// in the trailer frame: T = m·g·(x_axle − x_cg)/(x_axle − x_hitch).
double moment_balance_tongue_n(const VehicleSettings& t, double g) {
    const double x_axle = t.axles.front().position_x_m, x_cg = t.body.cg_position_m.x;
    const double x_hitch = t.hitch->position_m.x;
    return t.body.curb_mass_kg * g * (x_axle - x_cg) / (x_axle - x_hitch);
}

TEST(Towing, AtRestTheTongueLoadIsTheTrailersStaticMomentBalance) {
    const WorldSettings world = test::plane_world();
    Simulation sim(world);
    const VehicleId car = sim.add_vehicle(octavia(), {{0, 0, 0}, 0.3});
    const VehicleId van = sim.add_trailer(car, caravan());
    EXPECT_EQ(sim.tow_of(van), car);
    EXPECT_EQ(sim.trailer_of(car), van);
    test::run_until(sim, 4.0);
    const Simulation::HitchForce f = sim.hitch_force(van);
    const double expected = moment_balance_tongue_n(sim.settings(van), world.gravity_m_s2);
    RecordProperty("tongue_load_n", std::to_string(f.tongue_load_n));
    RecordProperty("moment_balance_n", std::to_string(expected));
    std::printf("[measured] tongue load %.1f N, moment balance %.1f N (%+.2f %%); longitudinal %.1f N, lateral %.1f N\n",
                f.tongue_load_n, expected, 100.0 * (f.tongue_load_n / expected - 1.0), f.longitudinal_n, f.lateral_n);
    EXPECT_NEAR(f.tongue_load_n, expected, 0.02 * expected);
    // What is left is the longitudinal force the tyres' static friction and rolling resistance
    // lock in as the car sinks under the nose weight (its tyres hold it like a light brake): at
    // the ball's height z_h it moves the balance about the axle's contact by F_x·z_h/x_h. With
    // it, the balance holds to 0.3 %.
    const VehicleSettings& van_file = sim.settings(van);
    const double weight = van_file.body.curb_mass_kg * world.gravity_m_s2;
    EXPECT_LT(std::abs(f.longitudinal_n), 0.02 * weight);
    const double with_fx = (weight * van_file.body.cg_position_m.x + van_file.hitch->position_m.z * f.longitudinal_n) /
                           van_file.hitch->position_m.x;
    EXPECT_NEAR(f.tongue_load_n, with_fx, 0.003 * expected);
    // Nothing pushes it sideways.
    EXPECT_LT(std::abs(f.lateral_n), 0.01 * expected);
    // Both stay standing: the pair is at rest on its wheels.
    EXPECT_LT(std::hypot(sim.state(van).velocity.x, sim.state(van).velocity.y), 0.01);
    for (const WheelState& w : sim.state(van).wheels) EXPECT_GT(w.normal_load_n, 1000.0);
}

TEST(Towing, DetachAndReattachAtRestWorkButApartOrMovingIsRefused) {
    Simulation sim(test::plane_world());
    const VehicleId car = sim.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    const VehicleId van = sim.add_trailer(car, caravan());
    test::run_until(sim, 2.0);
    EXPECT_THROW(sim.attach_trailer(car, van), std::invalid_argument); // already coupled
    sim.detach_trailer(van);
    EXPECT_EQ(sim.tow_of(van), -1);
    EXPECT_THROW(sim.hitch_force(van), std::invalid_argument);
    EXPECT_THROW(sim.detach_trailer(van), std::invalid_argument);
    // Straight away the coupling head is still on the ball, and both are at rest.
    sim.attach_trailer(car, van);
    EXPECT_EQ(sim.tow_of(van), car);
    test::run_until(sim, 4.0);
    const double expected = moment_balance_tongue_n(sim.settings(van), 9.81);
    EXPECT_NEAR(sim.hitch_force(van).tongue_load_n, expected, 0.02 * expected);

    // Apart: the car drives 5 m away from the uncoupled trailer.
    sim.detach_trailer(van);
    DriverInputs in;
    in.gear = 1;
    in.automatic = true;
    in.throttle = 0.3;
    sim.set_inputs(car, in);
    while (sim.state(car).position.x < 1.0 && sim.time() < 20.0) sim.step();
    ASSERT_GE(sim.state(car).position.x, 1.0);
    try {
        sim.attach_trailer(car, van);
        ADD_FAILURE() << "coupled while apart";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("expected them within"), std::string::npos) << e.what();
    }
    // Moving: a car rolling with its ball over the coupling head.
    Simulation moving(test::plane_world());
    const VehicleId c2 = moving.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    const VehicleId v2 = moving.add_vehicle(caravan(), moving.coupled_trailer_pose(c2, caravan()));
    moving.set_velocity(c2, 2.0);
    try {
        moving.attach_trailer(c2, v2);
        ADD_FAILURE() << "coupled while moving";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("is moving"), std::string::npos) << e.what();
    }
    // Roles: a car is not a trailer, a trailer has no tow ball.
    EXPECT_THROW(moving.attach_trailer(v2, c2), std::invalid_argument);
    // Removing the tow car removes the hitch with it.
    Simulation pair(test::plane_world());
    const VehicleId c4 = pair.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    const VehicleId v4 = pair.add_trailer(c4, caravan());
    pair.remove_vehicle(c4);
    EXPECT_EQ(pair.tow_of(v4), -1);
    pair.step();
    // And removing the trailer frees the tow ball.
    Simulation again(test::plane_world());
    const VehicleId c5 = again.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    again.remove_vehicle(again.add_trailer(c5, caravan()));
    EXPECT_EQ(again.trailer_of(c5), -1);
    again.add_trailer(c5, caravan());
    again.step();
}

// Towed straight at a steady 80 km/h, the ball pulls the caravan with what the air and its tyres
// take: ½·ρ·Cd·A·v² + Crr·(1 + v/v_2)·(m·g − T), from the caravan's file and the world's air.
TEST(Towing, AtSteadySpeedTheBallPullsTheTrailersDragAndRollingResistance) {
    const WorldSettings world = test::plane_world();
    Simulation sim(world);
    const VehicleId car = sim.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    const VehicleId van = sim.add_trailer(car, caravan());
    test::run_until(sim, 1.0);
    const double v = 80.0 / 3.6;
    sim.set_velocity(car, v);
    sim.set_velocity(van, v);
    DriverInputs in;
    in.gear = 4;
    double throttle = 0.3, pull = 0.0, speed = 0.0;
    int samples = 0;
    while (sim.time() < 12.0) {
        // A plain PI hold on the car's speed; the caravan's pull is what is measured.
        const double error = v - sim.state(car).forward_speed_m_s;
        throttle = std::clamp(throttle + 0.5 * error * sim.step_size(), 0.0, 1.0);
        in.throttle = std::clamp(throttle + 0.3 * error, 0.0, 1.0);
        sim.set_inputs(car, in);
        sim.step();
        if (sim.time() < 8.0) continue;
        pull += sim.hitch_force(van).longitudinal_n;
        speed += sim.state(van).forward_speed_m_s;
        ++samples;
    }
    pull /= samples;
    speed /= samples;
    const VehicleSettings& t = sim.settings(van);
    const TyreSettings& tyre = t.axles.front().tyre;
    const double drag = 0.5 * world.air_density_kg_m3 * t.aero.drag_coefficient * t.aero.frontal_area_m2 * speed * speed;
    const double axle_load = t.body.curb_mass_kg * world.gravity_m_s2 - moment_balance_tongue_n(t, world.gravity_m_s2);
    const double rolling = tyre.rolling_resistance * (1.0 + speed / tyre.rolling_resistance_doubling_speed_m_s) * axle_load;
    std::printf("[measured] pull at %.2f m/s: %.1f N; drag %.1f N + rolling resistance %.1f N = %.1f N\n", speed, pull,
                drag, rolling, drag + rolling);
    EXPECT_NEAR(speed, v, 0.3);
    EXPECT_NEAR(pull, drag + rolling, 0.03 * (drag + rolling));
}

TEST(Towing, TeleportUncouplesTheVehicleItMoves) {
    Simulation sim(test::plane_world());
    const VehicleId car = sim.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    const VehicleId van = sim.add_trailer(car, caravan());
    sim.step();
    sim.teleport(car, {{50, 0, 0}, 0.0});
    EXPECT_EQ(sim.tow_of(van), -1);
    // Placed behind it again, the caravan couples.
    sim.teleport(van, sim.coupled_trailer_pose(car, caravan()));
    sim.attach_trailer(car, van);
    EXPECT_EQ(sim.tow_of(van), car);
}

TEST(Towing, TheAnalyticModelRefusesToTow) {
    SimulationConfig config;
    config.model = Model::analytic;
    Simulation sim(test::plane_world(), config);
    const VehicleId car = sim.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
    EXPECT_THROW(sim.coupled_trailer_pose(car, caravan()), std::invalid_argument);
}

// The combination at 80 km/h with a small steering pulse, twice: every state bit for bit.
TEST(Towing, TwoIdenticalRunsWithATrailerAreBitIdentical) {
    auto run = [] {
        Simulation sim(test::plane_world());
        const VehicleId car = sim.add_vehicle(octavia(), {{0, 0, 0}, 0.0});
        const VehicleId van = sim.add_trailer(car, caravan());
        test::run_until(sim, 0.5);
        sim.set_velocity(car, 22.0);
        sim.set_velocity(van, 22.0);
        DriverInputs in;
        in.gear = 4;
        in.throttle = 0.4;
        for (int i = 0; i < 1500; ++i) {
            in.steering = i > 200 && i < 400 ? 0.02 : 0.0;
            sim.set_inputs(car, in);
            sim.step();
        }
        return std::make_pair(sim.state(van), sim.hitch_force(van));
    };
    const auto a = run(), b = run();
    EXPECT_EQ(a.first.position.x, b.first.position.x);
    EXPECT_EQ(a.first.position.y, b.first.position.y);
    EXPECT_EQ(a.first.orientation.z, b.first.orientation.z);
    EXPECT_EQ(a.first.angular_velocity.z, b.first.angular_velocity.z);
    EXPECT_EQ(a.second.tongue_load_n, b.second.tongue_load_n);
    EXPECT_EQ(a.second.lateral_n, b.second.lateral_n);
    EXPECT_GT(std::abs(a.first.position.y), 1e-3); // the pulse moved it: the runs are not trivially equal
}

ManeuverResult snaking(const VehicleSettings& trailer) {
    ManeuverOptions o;
    o.trailer = trailer;
    return run_maneuver(ManeuverKind::snaking, octavia(), o);
}

TEST(Towing, SnakingCriticalSpeedAgreesWithTheLinearCarTrailerModel) {
    const ManeuverResult r = snaking(caravan());
    const double sim_kmh = *r.metric("critical_speed_kmh");
    const double linear_kmh = *r.metric("linear_model_critical_speed_kmh");
    RecordProperty("critical_speed_kmh", std::to_string(sim_kmh));
    RecordProperty("linear_model_critical_speed_kmh", std::to_string(linear_kmh));
    for (const ManeuverRun& run : r.runs) std::printf("  %.1f km/h: %s\n", run.speed_kmh, run.detail.c_str());
    std::printf("critical speed: simulation %.1f km/h, linear model %.1f km/h\n", sim_kmh, linear_kmh);
    ASSERT_TRUE(std::isfinite(sim_kmh));
    ASSERT_TRUE(std::isfinite(linear_kmh));
    EXPECT_NEAR(sim_kmh, linear_kmh, 0.15 * linear_kmh);
    // The ladder passed through stable speeds before it (the swing decayed there).
    ASSERT_GE(r.runs.size(), 2u);
    EXPECT_TRUE(r.runs.front().passed);
}

TEST(Towing, AHeavierTongueLoadRaisesTheCriticalSpeedInBothModels) {
    VehicleSettings heavy_nose = caravan();
    heavy_nose.body.cg_position_m.x = 0.26; // 89 kg on the ball (6.7 %) instead of 70 kg (5.3 %)
    const ManeuverResult light = snaking(caravan()), heavy = snaking(heavy_nose);
    const double sim_light = *light.metric("critical_speed_kmh"), sim_heavy = *heavy.metric("critical_speed_kmh");
    const double lin_light = *light.metric("linear_model_critical_speed_kmh");
    const double lin_heavy = *heavy.metric("linear_model_critical_speed_kmh");
    std::printf("70 kg nose: %.1f / %.1f km/h; 89 kg nose: %.1f / %.1f km/h (simulation / linear)\n", sim_light,
                lin_light, sim_heavy, lin_heavy);
    EXPECT_GT(*heavy.metric("tongue_load_n"), *light.metric("tongue_load_n"));
    EXPECT_GT(lin_heavy, lin_light);
    ASSERT_TRUE(std::isfinite(sim_light));
    ASSERT_TRUE(std::isfinite(sim_heavy));
    EXPECT_GT(sim_heavy, sim_light);
}

// The linear model alone: stable slowly, unstable fast, and its matrix's θ row is θ̇.
TEST(Towing, TheLinearModelIsStableBelowItsCriticalSpeedAndNotAbove) {
    const core::CarTrailerParameters p = core::car_trailer_parameters(octavia(), caravan(), 9.81);
    const double u = core::car_trailer_critical_speed(p);
    ASSERT_TRUE(std::isfinite(u));
    EXPECT_TRUE(core::car_trailer_stable(p, 0.9 * u));
    EXPECT_FALSE(core::car_trailer_stable(p, 1.1 * u));
    EXPECT_EQ(core::car_trailer_matrix(p, 20.0)[3][2], 1.0);
}

} // namespace
} // namespace vde
