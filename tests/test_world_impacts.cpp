// Cars meeting world objects: a wall stops a car without letting it through, and the impulse
// the collision events report is the momentum the car lost (docs/world-format.md, "Objects").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"
#include "vde/simulation.hpp"

namespace vde {
namespace {

struct Impact {
    double momentum_lost_n_s = 0.0; // M·(v_before − v_after) along x, from the CG velocity
    double event_impulse_x_n_s = 0.0; // Σ of the events' impulse vectors along x on the car
    double deepest_nose_x_m = -1e9;   // furthest the front of the body reached
    double v_after_m_s = 0.0;
    int events = 0;
};

Impact drive_into_wall(double speed_kmh) {
    const double x_face = 20.0;
    SimulationConfig cfg;
    cfg.collision_event_impulse_n_s = 0.0; // every contact, so the sum is the whole impulse
    Simulation sim(test::wall_world(x_face, 0.5), cfg);
    // The rigid body: these tests are about the rigid contact (tests/test_crush_zones.cpp has the
    // crushing one).
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    v.crush_zones.clear();
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    test::run_until(sim, 0.5); // settle on the springs
    sim.set_velocity(car, speed_kmh / 3.6);
    sim.set_inputs(car, {.gear = 0});
    const double front = v.front_axle().position_x_m + v.body.front_overhang_m; // nose, vehicle frame
    Impact r;
    double v_before = 0.0;
    bool touched = false;
    for (int i = 0; i < 4000; ++i) {
        const VehicleState before = sim.state(car);
        sim.step();
        const VehicleState s = sim.state(car);
        double step_impulse = 0.0;
        for (const CollisionEvent& e : sim.collision_events())
            if (e.other == ContactOther::object) {
                step_impulse += e.impulse_vector_n_s.x;
                ++r.events;
            }
        if (step_impulse != 0.0 && !touched) {
            touched = true;
            v_before = before.velocity.x;
        }
        r.event_impulse_x_n_s += step_impulse;
        // The nose point in the world, from the CG pose (yaw and pitch stay small here).
        const double nose = s.position.x + (front - v.body.cg_position_m.x);
        r.deepest_nose_x_m = std::max(r.deepest_nose_x_m, nose);
        if (touched && step_impulse == 0.0 && std::abs(s.velocity.x) < 3.0 && s.velocity.x <= 0.0) {
            r.v_after_m_s = s.velocity.x;
            break;
        }
        r.v_after_m_s = s.velocity.x;
    }
    r.momentum_lost_n_s = v.body.curb_mass_kg * (v_before - r.v_after_m_s);
    return r;
}

TEST(WorldImpacts, WallStopsACarAt30KmhAndTheEventsCarryItsMomentum) {
    const Impact r = drive_into_wall(30.0);
    ASSERT_GT(r.events, 0);
    EXPECT_LE(r.v_after_m_s, 0.1); // stopped or bounced back
    EXPECT_LT(r.deepest_nose_x_m, 20.0 + 0.1);
    EXPECT_NEAR(-r.event_impulse_x_n_s, r.momentum_lost_n_s, 0.05 * r.momentum_lost_n_s)
        << "momentum lost " << r.momentum_lost_n_s << " N·s";
    std::printf("30 km/h: momentum lost %.1f N·s, events %.1f N·s, nose %.3f m, v_after %.3f m/s\n",
                r.momentum_lost_n_s, -r.event_impulse_x_n_s, r.deepest_nose_x_m, r.v_after_m_s);
}

TEST(WorldImpacts, NoTunnellingAt150Kmh) {
    const Impact r = drive_into_wall(150.0);
    ASSERT_GT(r.events, 0);
    EXPECT_LE(r.v_after_m_s, 0.1);
    // The body's nose may press into the wall's face by the contacts' few centimetres of overlap,
    // never through the wall's 0.5 m.
    EXPECT_LT(r.deepest_nose_x_m, 20.0 + 0.1);
    EXPECT_NEAR(-r.event_impulse_x_n_s, r.momentum_lost_n_s, 0.05 * r.momentum_lost_n_s);
}

// An OBJ wall (4 m thick, z up) is as solid as a box: the mesh goes through assimp into a trimesh.
TEST(WorldImpacts, AMeshObjectStopsACarLikeABox) {
    test::TempDir dir;
    const std::string obj = dir.write("wall.obj", "v 0 -10 0\nv 4 -10 0\nv 4 10 0\nv 0 10 0\n"
                                                  "v 0 -10 2\nv 4 -10 2\nv 4 10 2\nv 0 10 2\n"
                                                  "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    WorldSettings w = test::plane_world();
    w.materials.push_back({"concrete", 0.8, 0.0});
    WorldObject wall;
    wall.shape = ObjectShape::mesh;
    wall.mesh = obj;
    wall.x_m = 20.0; // the mesh's x = 0 face
    wall.material = 0;
    w.objects.push_back(wall);
    Simulation sim(w);
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    v.crush_zones.clear(); // rigid, like the box case
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    test::run_until(sim, 0.5);
    sim.set_velocity(car, 50.0 / 3.6);
    sim.set_inputs(car, {.gear = 0});
    bool hit = false;
    double nose = -1e9;
    const double front = v.front_axle().position_x_m + v.body.front_overhang_m - v.body.cg_position_m.x;
    for (int i = 0; i < 2000; ++i) {
        sim.step();
        for (const CollisionEvent& e : sim.collision_events()) hit = hit || (e.other == ContactOther::object && e.other_id == 0);
        nose = std::max(nose, sim.state(car).position.x + front);
    }
    EXPECT_TRUE(hit);
    EXPECT_LT(nose, 20.1);
    EXPECT_LT(sim.state(car).position.x, 20.0);
}

} // namespace
} // namespace vde
