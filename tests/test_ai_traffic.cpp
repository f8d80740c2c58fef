// Traffic: ten cars driven by the IDM on a straight lane behind a leader, then a stopped car.
// The gaps settle at the model's equilibrium (s0 + v T) / sqrt(1 - (v/v0)^4) (Treiber, Hennecke &
// Helbing 2000, computed here from its parameters), and the queue stops with no collision.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "support/fixtures.hpp"
#include "vde/ai.hpp"

namespace {

TEST(AiTraffic, QueueOfTenSettlesAtTheEquilibriumGapAndStopsBehindAStoppedCar) {
    const vde::WorldSettings world = vde::load_world(vde::test::repo_path("worlds/plane.toml"));
    const vde::VehicleSettings car = vde::test::shipped_vehicle("mini_cooper");
    const vde::DrivePath lane({{-600.0, 0.0}, {1400.0, 0.0}}, 3.5, false);
    const double leader_v0 = 14.0;      // the first car's own desired speed, m/s
    const double stopped_x = 600.0;     // the stopped car's CG, m
    const int cars = 10;

    vde::Simulation sim(world);
    // The queue: the first car at x = 0, the others behind at about the equilibrium spacing.
    const double front = car.front_axle().position_x_m + car.body.front_overhang_m - car.body.cg_position_m.x;
    const double rear = car.body.cg_position_m.x - (car.front_axle().position_x_m + car.body.front_overhang_m - car.body.length_m);
    std::vector<vde::VehicleId> ids;
    std::vector<vde::TrafficDriver> drivers;
    for (int i = 0; i <= cars; ++i) {
        // Car 0 is the stopped one; 1..10 drive.
        const double x = i == 0 ? stopped_x : -(i - 1) * (24.0 + front + rear);
        ids.push_back(sim.add_vehicle(car, {{x - car.body.cg_position_m.x, 0.0, 0.0}, 0.0}));
        vde::TrafficDriverSettings s;
        if (i == 1) s.idm.desired_speed_m_s = leader_v0;
        drivers.emplace_back(lane, car, world, s);
    }
    for (int i = 1; i <= cars; ++i) sim.set_inputs(ids[i], {.gear = 1, .automatic = true});
    sim.set_inputs(ids[0], {.brake = 1.0});
    sim.step();
    for (int i = 1; i <= cars; ++i) sim.set_velocity(ids[i], leader_v0);

    std::vector<vde::PathObstacle> all(cars + 1);
    std::vector<vde::VehicleState> states(cars + 1);
    const vde::IdmSettings idm; // the followers' parameters: Table I of the paper
    double worst_cruise_error = 0.0;
    bool measured_cruise = false;
    int contacts = 0;
    double min_gap = 1e9;
    double still_since = -1.0; // when the whole queue last came to rest, s
    while (sim.time() < 90.0) {
        for (int i = 0; i <= cars; ++i) {
            states[i] = sim.state(ids[i]);
            all[i] = {{states[i].position.x, states[i].position.y}, states[i].forward_speed_m_s, 0.0, rear, 0.5 * car.body.width_m};
        }
        // While the queue cruises, before the first car reacts to the stopped one (about 150 m
        // out): every follower's gap at the equilibrium for the speed of the car ahead.
        if (!measured_cruise && states[1].position.x > stopped_x - 320.0) {
            measured_cruise = true;
            for (int i = 2; i <= cars; ++i) {
                const double v = states[i - 1].forward_speed_m_s;
                const double want = (idm.min_gap_m + v * idm.time_gap_s) / std::sqrt(1.0 - std::pow(v / idm.desired_speed_m_s, 4.0));
                const double gap = states[i - 1].position.x - rear - (states[i].position.x + front);
                worst_cruise_error = std::max(worst_cruise_error, std::abs(gap / want - 1.0));
                std::printf("car %d at %.2f m/s: gap %.2f m, equilibrium %.2f m\n", i, states[i].forward_speed_m_s, gap, want);
            }
        }
        for (int i = 1; i <= cars; ++i) {
            std::vector<vde::PathObstacle> others;
            for (int k = 0; k <= cars; ++k)
                if (k != i) others.push_back(all[k]);
            sim.set_inputs(ids[i], drivers[i].drive(states[i], sim.step_size(), others));
        }
        sim.step();
        for (const vde::CollisionEvent& e : sim.collision_events()) contacts += e.other == vde::ContactOther::vehicle ? 1 : 0;
        bool still = true;
        for (int i = 1; i <= cars; ++i) {
            min_gap = std::min(min_gap, states[i - 1].position.x - rear - (states[i].position.x + front));
            still = still && std::abs(states[i].forward_speed_m_s) < 0.01;
        }
        if (!still) still_since = -1.0;
        else if (still_since < 0.0) still_since = sim.time();
        else if (sim.time() - still_since > 2.0) break;
    }
    ASSERT_TRUE(measured_cruise);
    EXPECT_LT(worst_cruise_error, 0.05);
    EXPECT_EQ(contacts, 0);
    EXPECT_GT(min_gap, 0.5);
    // Stopped, each at the jam distance s0 behind the car ahead.
    for (int i = 1; i <= cars; ++i) {
        const vde::VehicleState s = sim.state(ids[i]);
        const double gap = sim.state(ids[i - 1]).position.x - rear - (s.position.x + front);
        EXPECT_LT(std::abs(s.forward_speed_m_s), 0.05) << i;
        EXPECT_NEAR(gap, idm.min_gap_m, 0.5) << i;
        std::printf("stopped car %d: gap %.3f m (s0 %.1f m)\n", i, gap, idm.min_gap_m);
    }
}

} // namespace
