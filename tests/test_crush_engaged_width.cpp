// The engaged width (issue 13): a crush zone's law is per unit width of its face, and a narrow
// object loads only the part of the face it meets (CRASH3's damaged width). A car that hits a
// pole square on crushes as a barrier of the pole's width would crush it, far deeper than a wall
// at the same speed. Closed form of the linear crush model: m·v²/2 = w·(A·c + B·c²/2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/fixtures.hpp"

namespace vde {
namespace {

double barrier_crush(const CrushZoneSettings& z, double w, double m, double v) {
    const double qa = 0.5 * w * z.b_n_per_m2, qb = w * z.a_n_per_m, e = 0.5 * m * v * v;
    return (-qb + std::sqrt(qb * qb + 4.0 * qa * e)) / (2.0 * qa);
}

// The Corvette rolling square into a fixed object whose near face is at x = 20 m.
double front_crush(WorldSettings world, double speed_m_s) {
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    Simulation sim(world);
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    test::run_until(sim, 0.5);
    const double nose = v.front_axle().position_x_m + v.body.front_overhang_m;
    sim.teleport(id, {{20.0 - 0.3 - nose, 0, 0}, 0.0}, speed_m_s);
    sim.set_inputs(id, {.gear = 0});
    test::run_until(sim, sim.time() + 1.5);
    return sim.state(id).crush[0].deepest_m;
}

TEST(CrushEngagedWidth, APoleSquareOnCrushesTheFrontAsABarrierOfThePolesWidth) {
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    const CrushZoneSettings& z = v.crush_zones[0];
    ASSERT_EQ(z.side, CrushSide::front);
    const double speed = 15.0 / 3.6, radius = 0.15;
    WorldSettings poles = test::plane_world();
    poles.materials.push_back({"steel", 0.6, 0.0});
    WorldObject pole;
    pole.shape = ObjectShape::cylinder;
    pole.x_m = 20.0 + radius;
    pole.radius_m = radius;
    pole.height_m = 3.0;
    pole.material = 0;
    poles.objects.push_back(pole);
    const double into_pole = front_crush(poles, speed);
    const double into_wall = front_crush(test::wall_world(20.0, 0.5), speed);
    // At 15 km/h in neutral the wheels' spin is a fair part of the energy, and they roll on into
    // the crush after the body has stopped: the mass that crushes the zone is m + ΣI/R².
    double m = v.body.curb_mass_kg;
    for (const AxleSettings& a : v.axles) m += a.wheel_count * a.wheel_inertia_kgm2 / (a.wheel_radius_m * a.wheel_radius_m);
    const double pole_form = barrier_crush(z, 2.0 * radius, m, speed);
    const double wall_form = barrier_crush(z, z.width_m, m, speed);
    std::printf("15 km/h: pole %.4f m (closed form %.4f m over %.2f m), wall %.4f m (%.4f m over %.3f m)\n",
                into_pole, pole_form, 2.0 * radius, into_wall, wall_form, z.width_m);
    ASSERT_LT(pole_form, z.max_crush_m);
    EXPECT_NEAR(into_pole / pole_form, 1.0, 0.05);
    EXPECT_NEAR(into_wall / wall_form, 1.0, 0.05);
}

} // namespace
} // namespace vde
