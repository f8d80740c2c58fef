// A car body on the terrain (issue 13): a roof that lands in a rollover, or a side that slams
// down, crushes its zone. The contact with the ground stays rigid, so the car can rest on its
// roof, and the energy that contact takes out of the landing is what the zone absorbs along its
// loading line. Closed form (Campbell's linear crush model): a landing at v onto a zone of width
// w stops the body's mass m after a crush c with w·(A·c + B·c²/2) = m·v²/2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/fixtures.hpp"

namespace vde {
namespace {

int zone_index(const VehicleSettings& v, CrushSide side) {
    for (std::size_t k = 0; k < v.crush_zones.size(); ++k)
        if (v.crush_zones[k].side == side) return static_cast<int>(k);
    return -1;
}

// A falling body of mass m that lands at v on a zone of width w crushes it to the depth c where
// the loading line has absorbed the kinetic energy and the weight's work over the crush:
// w·(A·c + B·c²/2) = m·v²/2 + m·g·c.
double drop_crush(const CrushZoneSettings& z, double m, double g, double v) {
    const double qa = 0.5 * z.width_m * z.b_n_per_m2, qb = z.width_m * z.a_n_per_m - m * g, e = 0.5 * m * v * v;
    return (-qb + std::sqrt(qb * qb + 4.0 * qa * e)) / (2.0 * qa);
}

// The Corvette with wheels of 1 kg: the landing then stops one body. With real wheels part of
// the energy goes into the suspension instead (the wheels fall on through their springs and
// dampers after the body has stopped), which no closed form of the roof alone describes.
VehicleSettings light_wheeled_corvette() {
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    for (AxleSettings& a : v.axles) {
        a.wheel_mass_kg = 1.0;
        a.wheel_inertia_kgm2 = 0.05;
    }
    return v;
}

struct Landing {
    double speed_m_s = 0.0;     // the car's fall speed the step before the roof touched, m/s
    CrushState roof;
    double rest_z_m = 0.0;      // the CG's height once at rest on the roof, m
    double later_residual_m = 0.0;
    bool event_named_roof = false;
};

// The car upside down with its roof about `drop_m` above the flat ground. Gravity is all but off
// for the first 2 s (the least Simulation takes, 0.1 m/s², and along the ground), so that the springs give up the preload they were built with (the car is made for
// its wheels, and upside down they push the body down as they extend) and the car hangs still;
// then it falls, as one body.
// fall_g_m_s2: the gravity it falls in (full gravity from 1 s after it touched).
Landing land_on_roof(const VehicleSettings& v, double drop_m, double fall_g_m_s2 = 9.81) {
    WorldSettings world = test::plane_world();
    Simulation sim(world, SimulationConfig{.collision_event_impulse_n_s = 0.0});
    const VehicleId id = sim.add_vehicle(v, {{0, 0, v.body.height_m + drop_m}, 0.0, std::numbers::pi});
    sim.set_inputs(id, {.gear = 0});
    sim.set_gravity({0.1, 0, 0});
    test::run_until(sim, 2.0);
    sim.set_gravity({0, 0, -fall_g_m_s2});
    double touched_at = -1.0;
    const int roof = zone_index(v, CrushSide::roof);
    Landing out;
    bool touched = false;
    while (sim.time() < 5.0) {
        if (touched && sim.time() > touched_at + 1.0) sim.set_gravity({0, 0, -world.gravity_m_s2});
        const double vz = sim.state(id).velocity.z;
        sim.step();
        for (const CollisionEvent& e : sim.collision_events())
            if (e.vehicle_part == -1 && e.other == ContactOther::terrain) {
                if (!touched) {
                    out.speed_m_s = -vz;
                    touched_at = sim.time();
                }
                touched = true;
                if (roof >= 0 && e.crush_zone == roof) out.event_named_roof = true;
            }
    }
    out.rest_z_m = sim.state(id).position.z;
    if (roof >= 0) out.roof = sim.state(id).crush[static_cast<std::size_t>(roof)];
    test::run_until(sim, 10.0);
    if (roof >= 0) out.later_residual_m = sim.state(id).crush[static_cast<std::size_t>(roof)].residual_m;
    return out;
}

TEST(RoofCrush, ARoofLandingCrushesTheRoofByTheEnergyItTook) {
    const VehicleSettings v = light_wheeled_corvette();
    const int k = zone_index(v, CrushSide::roof);
    ASSERT_GE(k, 0);
    const CrushZoneSettings& z = v.crush_zones[static_cast<std::size_t>(k)];
    const double drop = 0.12, g = 9.81;
    const Landing l = land_on_roof(v, drop);
    // It fell about the drop (the springs' extension moves the body a few millimetres).
    EXPECT_NEAR(l.speed_m_s / std::sqrt(2.0 * g * drop), 1.0, 0.05);
    const double expected = drop_crush(z, v.body.curb_mass_kg, g, l.speed_m_s);
    ASSERT_LT(expected, z.max_crush_m); // the case is inside the structure's depth
    std::printf("roof landing at %.3f m/s: crush %.4f m (residual %.4f m), closed form %.4f m\n", l.speed_m_s,
                l.roof.deepest_m, l.roof.residual_m, expected);
    EXPECT_NEAR(l.roof.deepest_m / expected, 1.0, 0.05);
    // The unloading line from the deepest point: the residual is what is left once the
    // force w·(A + B·c) has been given back along w·B_r.
    const double back = (z.a_n_per_m + z.b_n_per_m2 * l.roof.deepest_m) / z.rebound_b_n_per_m2;
    EXPECT_NEAR(l.roof.residual_m, l.roof.deepest_m - back, 1e-9);
    EXPECT_TRUE(l.event_named_roof);
}

TEST(RoofCrush, ACarRestingOnItsDentedRoofSitsLowerByTheDentAndCrushesNoFurther) {
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    VehicleSettings rigid = v;
    rigid.crush_zones.clear();
    const Landing dented = land_on_roof(v, 0.12);
    const Landing intact = land_on_roof(rigid, 0.12);
    std::printf("resting on the roof: CG %.4f m with a %.4f m dent, %.4f m rigid\n", dented.rest_z_m,
                dented.roof.residual_m, intact.rest_z_m);
    ASSERT_GT(dented.roof.residual_m, 0.02);
    EXPECT_NEAR(intact.rest_z_m - dented.rest_z_m, dented.roof.residual_m, 0.002);
    // Five more seconds at rest: the settling contact does no work against an approach.
    EXPECT_EQ(dented.later_residual_m, dented.roof.residual_m);
}

TEST(RoofCrush, ARoofLoweredOntoTheGroundBelowTheRestingSpeedLeavesNoDent) {
    // 3 cm in a gravity of 0.1 m/s²: it touches at 0.08 m/s, under the 0.1 m/s below which a
    // contact is a body resting, not an impact; then full gravity presses it on.
    const Landing l = land_on_roof(test::shipped_vehicle("corvette_c5"), 0.03, 0.1);
    EXPECT_LT(l.speed_m_s, 0.1);
    EXPECT_GT(l.speed_m_s, 0.0);
    // Pressed on, the roof may flex within its elastic range, but keeps no dent.
    EXPECT_LT(l.roof.deepest_m, 0.001);
    EXPECT_EQ(l.roof.residual_m, 0.0);
}

TEST(RoofCrush, ACarWithNoRoofZoneLandsRigidly) {
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    v.crush_zones.clear();
    const Landing l = land_on_roof(v, 0.12);
    EXPECT_FALSE(l.event_named_roof);
    EXPECT_GT(l.rest_z_m, 0.0); // on its roof above the ground, not through it
}

} // namespace
} // namespace vde
