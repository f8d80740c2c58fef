// Crush zones (issue 13): a full-width barrier impact against the closed forms of the linear
// crush model the zones implement. Loading along F = w·(A + B·x) at dynamic crush x, unloading
// elastically along w·B_r: a mass m at speed v0 crushes to x_m with ½·m·v0² = w·(A·x_m + B·x_m²/2),
// reaches the peak force F_m = w·(A + B·x_m), springs back F_m/(w·B_r) to the residual crush, and
// leaves at F_m/sqrt(w·B_r·m). The loading phase is a mass on a linear spring with a force offset:
// x(t) = (A/B)(cos ωt − 1) + (v0/ω) sin ωt, ω = sqrt(w·B/m), deepest at tan ωt = v0·B/(A·ω); the
// unloading a quarter period of the rebound spring, (π/2)/sqrt(w·B_r/m).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/fixtures.hpp"
#include "vde/simulation.hpp"

namespace vde {
namespace {

struct Crash {
    double max_crush = 0.0, residual = 0.0, pulse_s = 0.0, peak_force = 0.0, rebound_speed = 0.0;
    double ke_lost = 0.0, events_impulse = 0.0, momentum_change = 0.0;
    bool wheel_hit = false;
};

Crash barrier(const VehicleSettings& v, double speed_m_s) {
    Simulation sim(test::wall_world(30.0, 2.0));
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    test::run_until(sim, 0.5);
    // Start with the nose 1 m from the wall, so the speed the test sets is the speed it hits at.
    const double nose = v.front_axle().position_x_m + v.body.front_overhang_m - v.body.cg_position_m.x;
    sim.teleport(car, {{30.0 - 1.0 - (v.front_axle().position_x_m + v.body.front_overhang_m), 0.0, 0.0}, 0.0},
                 speed_m_s);
    (void)nose;
    sim.set_inputs(car, {.gear = 0});
    Crash c;
    const double m = v.body.curb_mass_kg;
    double v_before = 0.0, t_first = -1.0, t_last = -1.0;
    for (int i = 0; i < 3000; ++i) {
        const VehicleState before = sim.state(car);
        sim.step();
        bool crushing = false;
        for (const CollisionEvent& e : sim.collision_events()) {
            if (e.other != ContactOther::object) continue;
            if (e.vehicle_part >= 0) c.wheel_hit = true;
            c.events_impulse += e.impulse_vector_n_s.x;
            if (e.crush_zone >= 0 && e.impulse_n_s > 0.0) {
                crushing = true;
                c.peak_force = std::max(c.peak_force, e.impulse_n_s / sim.step_size());
            }
        }
        if (crushing) {
            if (t_first < 0.0) {
                t_first = sim.time() - sim.step_size();
                v_before = before.velocity.x;
            }
            t_last = sim.time();
        }
        if (t_first >= 0.0 && !crushing && sim.time() > t_last + 0.05) break;
    }
    const VehicleState s = sim.state(car);
    c.pulse_s = t_last - t_first;
    c.rebound_speed = -s.velocity.x;
    c.ke_lost = 0.5 * m * (v_before * v_before - s.velocity.x * s.velocity.x);
    c.momentum_change = m * (s.velocity.x - v_before);
    if (!s.crush.empty()) {
        c.max_crush = s.crush[0].deepest_m;
        c.residual = s.crush[0].residual_m;
    }
    return c;
}

// The Corvette's front zone as its file gives it.
const CrushZoneSettings& front_zone(const VehicleSettings& v) {
    for (const CrushZoneSettings& z : v.crush_zones)
        if (z.side == CrushSide::front) return z;
    throw std::runtime_error("no front zone");
}

TEST(CrushZones, A56KmhBarrierImpactMatchesTheLinearCrushModel) {
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    const CrushZoneSettings& z = front_zone(v);
    const double m = v.body.curb_mass_kg, v0 = 56.0 / 3.6, w = z.width_m, A = z.a_n_per_m, B = z.b_n_per_m2,
                 Br = z.rebound_b_n_per_m2;
    // The closed forms, from the file's numbers.
    const double x_m = (-A + std::sqrt(A * A + B * m * v0 * v0 / w)) / B;
    const double f_m = w * (A + B * x_m);
    const double residual = x_m - f_m / (w * Br);
    const double omega = std::sqrt(w * B / m), omega_u = std::sqrt(w * Br / m);
    const double t_load = std::atan(v0 * B / (A * omega)) / omega;
    const double pulse = t_load + 0.5 * std::numbers::pi / omega_u;
    const double rebound = f_m / std::sqrt(w * Br * m);
    const double absorbed = w * (A * x_m + 0.5 * B * x_m * x_m) - f_m * f_m / (2.0 * w * Br);

    const Crash c = barrier(v, v0);
    std::printf("barrier 56 km/h: max crush %.3f vs %.3f m; residual %.3f vs %.3f m; pulse %.4f vs %.4f s; "
                "peak %.1f vs %.1f g; rebound %.2f vs %.2f km/h; energy lost %.0f vs absorbed %.0f J\n",
                c.max_crush, x_m, c.residual, residual, c.pulse_s, pulse, c.peak_force / (m * 9.81),
                f_m / (m * 9.81), 3.6 * c.rebound_speed, 3.6 * rebound, c.ke_lost, absorbed);
    EXPECT_FALSE(c.wheel_hit) << "the front wheels stay clear of the wall";
    EXPECT_NEAR(c.max_crush, x_m, 0.05 * x_m);
    EXPECT_NEAR(c.residual, residual, 0.05 * residual);
    EXPECT_NEAR(c.pulse_s, pulse, 0.05 * pulse);
    EXPECT_NEAR(c.peak_force, f_m, 0.05 * f_m);
    EXPECT_NEAR(c.ke_lost, absorbed, 0.05 * absorbed);
    // The wall's impulse, as the events report it, is the free mass's m·(v0 + rebound). (Not the
    // car's momentum change: its wheels, still spinning at 56 km/h when the body has stopped,
    // drive it forward on the road with some 1 kN·s while they spin down.)
    EXPECT_NEAR(-c.events_impulse, m * (v0 + rebound), 0.05 * m * (v0 + rebound));
}

TEST(CrushZones, ABodyWithoutZonesStaysRigidAndRepairUndoesTheCrush) {
    VehicleSettings rigid = test::shipped_vehicle("corvette_c5");
    rigid.crush_zones.clear();
    const Crash r = barrier(rigid, 30.0 / 3.6);
    EXPECT_EQ(r.max_crush, 0.0);
    EXPECT_GT(-r.events_impulse, 0.0);

    Simulation sim(test::wall_world(30.0, 2.0));
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    const VehicleId car = sim.add_vehicle(v, {{20.0, 0, 0}, 0.0});
    test::run_until(sim, 0.3);
    sim.set_velocity(car, 40.0 / 3.6);
    sim.set_inputs(car, {.brake = 0.0, .gear = 0});
    test::run_until(sim, 2.0);
    ASSERT_FALSE(sim.state(car).crush.empty());
    EXPECT_GT(sim.state(car).crush[0].residual_m, 0.05);
    sim.repair(car);
    EXPECT_EQ(sim.state(car).crush[0].residual_m, 0.0);
    EXPECT_EQ(sim.state(car).crush[0].deepest_m, 0.0);
}

// At 150 km/h the front zone gives its whole depth, then the structure is rigid: the nose goes no
// further into the wall than the zone's depth (and the contacts' few centimetres), never through.
TEST(CrushZones, PastItsDepthTheZoneIsRigidAndNothingTunnels) {
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    const CrushZoneSettings& z = front_zone(v);
    Simulation sim(test::wall_world(30.0, 2.0));
    const double nose_x = v.front_axle().position_x_m + v.body.front_overhang_m;
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    test::run_until(sim, 0.5);
    sim.teleport(car, {{30.0 - 1.0 - nose_x, 0.0, 0.0}, 0.0}, 150.0 / 3.6);
    sim.set_inputs(car, {.gear = 0});
    double deepest_nose = -1e9;
    for (int i = 0; i < 1000; ++i) {
        sim.step();
        const VehicleState s = sim.state(car);
        deepest_nose = std::max(deepest_nose, s.position.x + nose_x - v.body.cg_position_m.x);
    }
    const VehicleState s = sim.state(car);
    // Bottomed out: the last depth the zone took is within a step's travel (8 cm) of its limit.
    EXPECT_GT(s.crush[0].deepest_m, z.max_crush_m - 0.08);
    EXPECT_LE(s.crush[0].deepest_m, z.max_crush_m);
    EXPECT_LT(deepest_nose, 30.0 + z.max_crush_m + 0.1);
    EXPECT_LT(s.position.x, 30.0);
}

} // namespace
} // namespace vde
