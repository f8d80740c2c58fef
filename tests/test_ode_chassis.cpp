// Suspension limits, anti-roll bars, steering geometry and the drivetrain's modes on the ODE car.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/fixtures.hpp"

using namespace vde;

namespace {
double roll_of(const Quat& q) { return std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y)); }
} // namespace

TEST(OdeChassis, BumpStopsHoldWhenTheCarIsDropped) {
    // Dropped from 0.6 m the suspension reaches its bump stops. Past the stop, the travel can be no
    // more than a stop of that rate needs to absorb the whole fall of a quarter of the car, even
    // if neither spring nor damper took any of it.
    const double drop = 0.6;
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, drop}, 0});
    double worst = 0.0;
    while (sim.time() < 3.0) {
        sim.step();
        worst = std::max(worst, sim.state(id).wheels[front_left].suspension_travel_m - v.front_axle().bump_travel_m);
    }
    const double quarter_fall = 0.25 * v.body.curb_mass_kg * 9.81 * (drop + v.front_axle().bump_travel_m + worst);
    const double bound = std::sqrt(2.0 * quarter_fall / v.front_axle().bump_stop_rate_n_per_m);
    std::printf("[measured] drop from %.1f m: %.4f m past the bump stop (energy bound %.4f m)\n", drop, worst, bound);
    EXPECT_GT(worst, 0.0);
    EXPECT_LT(worst, bound);
}

TEST(OdeChassis, BumpStopKeepsItsRateAtAnyClosingSpeed) {
    // ODE caps a contact's push-out at the world's max correcting velocity (1 m/s by default). A
    // stop modelled as a contact must not be capped, or a fast hit sinks past what its rate allows:
    // dropped from 0.3 m the front went 35.8 mm into the stop with the cap against 28.9 mm with it
    // raised. So the depth reached must not depend on the cap at all.
    auto depth_past_stop = [](double cap_m_s) {
        const VehicleSettings v = test::shipped_vehicle("corvette_c5");
        SimulationConfig config;
        config.contact_max_correcting_vel_m_s = cap_m_s;
        Simulation sim(test::plane_world(), config);
        const VehicleId id = sim.add_vehicle(v, {{0, 0, 0.3}, 0});
        double worst = 0.0;
        while (sim.time() < 1.5) {
            sim.step();
            worst = std::max(worst, sim.state(id).wheels[front_left].suspension_travel_m - v.front_axle().bump_travel_m);
        }
        return worst;
    };
    const double capped = depth_past_stop(1.0), uncapped = depth_past_stop(1000.0);
    std::printf("[measured] 0.3 m drop, front past the bump stop: %.2f mm at a 1 m/s cap, %.2f mm at 1000 m/s\n",
                capped * 1e3, uncapped * 1e3);
    ASSERT_GT(uncapped, 0.0);
    EXPECT_NEAR(capped, uncapped, 0.01 * uncapped);
}

TEST(OdeChassis, WheelsHangAtTheDroopStopInTheAir) {
    const VehicleSettings v = test::shipped_vehicle("audi_tt");
    WorldSettings w = test::plane_world();
    w.gravity_m_s2 = 9.81;
    Simulation sim(w);
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 30.0}, 0}); // high enough to stay airborne for 1 s
    test::run_until(sim, 1.0);
    const VehicleState s = sim.state(id);
    ASSERT_FALSE(s.wheels[0].in_contact);
    // In free fall the springs push the wheels out until the droop stops take over; the stop's
    // compliance carries the spring force k·(sag − droop) at that point.
    for (int i = 0; i < 4; ++i) {
        const AxleSettings& a = i < 2 ? v.front_axle() : v.rear_axle();
        EXPECT_NEAR(s.wheels[static_cast<std::size_t>(i)].suspension_travel_m, -a.droop_travel_m, 0.01) << i;
    }
}

TEST(OdeChassis, AntiRollBarsReduceRollInTheRatioOfRollStiffness) {
    // Same car, same steady turn, with and without bars: the roll moment per g is the same, so roll
    // per g must scale with the inverse of the net roll stiffness: the suspension's sum over axles
    // of (k/2 + k_arb)·track², less the sprung weight's own overturning m·g·h per radian. Hinge2
    // axis 1 is a slider that also holds camber, so the tyre's side force reaches the body at the
    // ground: the roll axis is on the ground and h is the sprung CG's height.
    auto roll_per_g = [](VehicleSettings v) {
        Simulation sim(test::plane_world());
        const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
        sim.set_velocity(id, 15.0);
        DriverInputs in;
        in.gear = 2;
        in.throttle = 0.2;
        in.steering = 0.07; // about 4 m/s²: well inside the travel, so no stop takes part
        sim.set_inputs(id, in);
        test::run_until(sim, 12.0);
        const VehicleState s = sim.state(id);
        return roll_of(s.orientation) / s.lateral_accel_m_s2;
    };
    const VehicleSettings with = test::shipped_vehicle("corvette_c5");
    VehicleSettings without = with;
    without.anti_roll_bars.clear();
    auto stiffness = [](const VehicleSettings& v) {
        double k = 0.0;
        for (const AxleSettings* a : {&v.front_axle(), &v.rear_axle()})
            k += (0.5 * a->spring_rate_n_per_m + v.anti_roll_rate_n_per_m(a->name)) * a->track_m * a->track_m;
        const double wheels = 2.0 * (v.front_axle().wheel_mass_kg + v.rear_axle().wheel_mass_kg);
        const double sprung = v.body.curb_mass_kg - wheels;
        const double h = (v.body.curb_mass_kg * v.body.cg_position_m.z -
                          2.0 * (v.front_axle().wheel_mass_kg * v.front_axle().wheel_radius_m + v.rear_axle().wheel_mass_kg * v.rear_axle().wheel_radius_m)) /
                         sprung;
        return k - sprung * 9.81 * h;
    };
    const double measured = roll_per_g(with) / roll_per_g(without);
    const double theory = stiffness(without) / stiffness(with);
    std::printf("[measured] roll with/without anti-roll bars: %.4f vs stiffness ratio %.4f\n", measured, theory);
    EXPECT_NEAR(measured, theory, 0.05 * theory);
}

TEST(OdeChassis, FullLockGivesTheAckermannAngles) {
    const VehicleSettings v = test::shipped_vehicle("mini_cooper");
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    DriverInputs in;
    in.steering = 1.0; // full left
    sim.set_inputs(id, in);
    test::run_until(sim, 0.5);
    const VehicleState s = sim.state(id);
    const double inner = v.steering.lock_angle_rad;
    const double outer = std::atan(1.0 / (1.0 / std::tan(inner) + v.steering.ackermann * v.front_axle().track_m / v.wheelbase_m()));
    EXPECT_NEAR(s.wheels[front_left].steer_rad, inner, 0.1 * std::numbers::pi / 180.0);
    EXPECT_NEAR(s.wheels[front_right].steer_rad, outer, 0.1 * std::numbers::pi / 180.0);
    EXPECT_NEAR(s.wheels[rear_left].steer_rad, 0.0, 0.01 * std::numbers::pi / 180.0);
    // And right lock mirrors it.
    in.steering = -1.0;
    sim.set_inputs(id, in);
    test::run_until(sim, 1.0);
    EXPECT_NEAR(sim.state(id).wheels[front_right].steer_rad, -inner, 0.1 * std::numbers::pi / 180.0);
    EXPECT_NEAR(sim.state(id).wheels[front_left].steer_rad, -outer, 0.1 * std::numbers::pi / 180.0);
}

TEST(OdeChassis, PullsAwayInFirstWithoutStallingAndReverseGoesBackwards) {
    const VehicleSettings v = test::shipped_vehicle("mini_cooper");
    for (int gear : {1, -1}) {
        Simulation sim(test::plane_world());
        const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
        DriverInputs in;
        in.gear = gear;
        in.throttle = 0.3;
        sim.set_inputs(id, in);
        double lowest_rpm = 1e9;
        while (sim.time() < 6.0) {
            sim.step();
            if (sim.time() > 0.1) lowest_rpm = std::min(lowest_rpm, sim.state(id).engine_rpm);
        }
        EXPECT_GE(lowest_rpm, v.engine.idle_rpm - 1.0) << gear;
        if (gear > 0) EXPECT_GT(sim.state(id).forward_speed_m_s, 3.0);
        else EXPECT_LT(sim.state(id).forward_speed_m_s, -2.0);
    }
}

TEST(OdeChassis, HandbrakeBrakesOnlyTheRearWheels) {
    const VehicleSettings v = test::shipped_vehicle("audi_tt");
    Simulation sim(test::plane_world());
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, 10.0);
    DriverInputs in;
    in.handbrake = 1.0;
    sim.set_inputs(id, in);
    test::run_until(sim, 0.3);
    const VehicleState s = sim.state(id);
    // The rears are dragged far below rolling speed (locked, if the lever beats their grip); the
    // fronts roll on.
    const double rear_rolling = s.forward_speed_m_s / v.rear_axle().wheel_radius_m;
    EXPECT_LT(s.wheels[rear_left].spin_rad_s, 0.3 * rear_rolling);
    EXPECT_LT(s.wheels[rear_right].spin_rad_s, 0.3 * rear_rolling);
    EXPECT_LT(s.wheels[rear_left].slip_ratio, -0.5);
    EXPECT_GT(s.wheels[front_left].spin_rad_s, 0.97 * s.forward_speed_m_s / v.front_axle().wheel_radius_m);
}
