// Props a car knocks: the momentum the car gives is the momentum the prop takes, and the prop
// settles and falls asleep; ramps launch cars on ballistic flights.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/fixtures.hpp"
#include "vde/simulation.hpp"

namespace vde {
namespace {

constexpr double g = 9.81;

TEST(WorldProps, AKnockedCrateTakesTheCarsMomentumThenSleeps) {
    WorldSettings w = test::plane_world();
    w.materials.push_back({"wood", 0.5, 0.0});
    WorldObject crate;
    crate.shape = ObjectShape::box;
    crate.x_m = 25.0;
    crate.size_x_m = crate.size_y_m = crate.size_z_m = 0.8;
    crate.mass_kg = 40.0;
    crate.material = 0;
    w.objects.push_back(crate);
    SimulationConfig cfg;
    cfg.collision_event_impulse_n_s = 0.0;
    Simulation sim(w, cfg);
    const VehicleId car = sim.add_vehicle(test::shipped_vehicle("corvette_c5"), {{0, 0, 0}, 0.0});
    test::run_until(sim, 1.0);
    ASSERT_TRUE(sim.object_state(0).asleep) << "a crate standing still for a second sleeps";
    sim.set_velocity(car, 10.0);
    sim.set_inputs(car, {.gear = 0});
    double impulse_on_car = 0.0; // x, N·s
    bool touched = false;
    int quiet_steps = 0;
    for (int i = 0; i < 5000 && quiet_steps < 5; ++i) {
        sim.step();
        double step_impulse = 0.0;
        for (const CollisionEvent& e : sim.collision_events())
            if (e.other == ContactOther::object) step_impulse += e.impulse_vector_n_s.x;
        if (step_impulse != 0.0) touched = true, quiet_steps = 0;
        else if (touched) ++quiet_steps;
        impulse_on_car += step_impulse;
    }
    ASSERT_TRUE(touched);
    const ObjectState s = sim.object_state(0);
    EXPECT_FALSE(s.asleep);
    // Newton's third law through the contacts: what the crate took is what the car gave. The
    // crate slides on the ground meanwhile (mu·m·g over the few hundredths of a second), hence 5 %.
    const double prop_momentum = crate.mass_kg * s.velocity_m_s.x;
    std::printf("crate: momentum %.1f N·s, impulse on the car %.1f N·s, crate speed %.2f m/s\n", prop_momentum,
                -impulse_on_car, s.velocity_m_s.x);
    EXPECT_NEAR(prop_momentum, -impulse_on_car, 0.05 * prop_momentum);
    EXPECT_GT(s.velocity_m_s.x, 5.0); // it was pushed at about the car's speed
    // The car brakes; the crate slides to rest and sleeps.
    sim.set_inputs(car, {.brake = 1.0, .gear = 0});
    test::run_until(sim, sim.time() + 10.0);
    const ObjectState rest = sim.object_state(0);
    EXPECT_TRUE(rest.asleep);
    EXPECT_LT(std::hypot(rest.velocity_m_s.x, rest.velocity_m_s.y), 0.05);
    EXPECT_GT(rest.position_m.x, 25.0 + 3.0); // it went somewhere
}

TEST(WorldProps, ADroppedConeLandsOnItsBaseAndSleepsOnTheTerrainMesh) {
    WorldSettings w = test::flat_trimesh_world(200.0, 200.0, 4.0);
    w.materials.push_back({"pvc", 0.6, 0.2});
    WorldObject cone;
    cone.shape = ObjectShape::cone;
    cone.x_m = 0.0;
    cone.y_m = 10.0;
    cone.z_m = 0.3; // dropped
    cone.radius_m = 0.18;
    cone.height_m = 0.7;
    cone.mass_kg = 4.0;
    cone.material = 0;
    w.objects.push_back(cone);
    Simulation sim(w);
    test::run_until(sim, 3.0);
    const ObjectState s = sim.object_state(0);
    EXPECT_TRUE(s.asleep);
    EXPECT_NEAR(s.position_m.z, 0.0, 0.02); // standing on its base, which the drop did not tip
    EXPECT_NEAR(s.position_m.y, 10.0, 0.05);
}

// The ramp: 8 m long, rising 1 m (7.1°), lip at x = 44 m; flat ground beyond it.
struct Flight {
    bool flew = false;
    double lip_speed = 0.0, vx0 = 0.0, vz0 = 0.0, z0 = 0.0; // CG at take-off
    double apex_z = -1e9, landing_x = 0.0, landing_z = 0.0, x0 = 0.0;
    double energy_at_takeoff = 0.0, max_energy_after = -1e300;
};

double energy(const VehicleState& s, const VehicleSettings& v) {
    // Translational and potential energy of the whole car. The springs' and the bodies' rotation
    // hold well under 0.5 % of it here (a few hundred J against some 300 kJ).
    const double m = v.body.curb_mass_kg;
    const Vec3& u = s.velocity;
    return 0.5 * m * (u.x * u.x + u.y * u.y + u.z * u.z) + m * g * s.position.z;
}

TEST(WorldProps, ARampJumpFliesTheBallisticArcAndNeverGainsEnergy) {
    WorldSettings w = test::plane_world();
    w.materials.push_back({"concrete", 0.8, 0.0});
    WorldObject ramp;
    ramp.shape = ObjectShape::ramp;
    ramp.x_m = 40.0;
    ramp.size_x_m = 8.0;
    ramp.size_y_m = 4.0;
    ramp.size_z_m = 1.0;
    ramp.material = 0;
    w.objects.push_back(ramp);
    Simulation sim(w);
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    test::run_until(sim, 0.5);
    sim.set_velocity(car, 20.0);
    sim.set_inputs(car, {.gear = 0});
    Flight f;
    bool on_ramp = false, airborne = false, landed = false;
    const double theta = std::atan2(1.0, 8.0);
    for (int i = 0; i < 20000; ++i) {
        sim.step();
        const VehicleState s = sim.state(car);
        bool any = false;
        for (const WheelState& ws : s.wheels) any = any || ws.in_contact;
        if (s.position.x > 36.5) on_ramp = true;
        if (on_ramp && !airborne && !any) {
            airborne = true;
            f.flew = true;
            f.vx0 = s.velocity.x;
            f.vz0 = s.velocity.z;
            f.lip_speed = std::hypot(s.velocity.x, s.velocity.z);
            f.z0 = s.position.z;
            f.x0 = s.position.x;
            f.energy_at_takeoff = energy(s, v);
        }
        if (airborne && !landed) {
            f.apex_z = std::max(f.apex_z, s.position.z);
            if (any) {
                landed = true;
                f.landing_x = s.position.x;
                f.landing_z = s.position.z;
                sim.set_inputs(car, {.brake = 1.0, .gear = 0});
            }
        }
        if (airborne) f.max_energy_after = std::max(f.max_energy_after, energy(s, v));
        if (landed && std::hypot(s.velocity.x, s.velocity.y) < 0.01) break;
    }
    ASSERT_TRUE(f.flew);
    ASSERT_TRUE(landed);
    // Once no wheel touches, the CG flies the point-mass arc from its take-off velocity: the
    // apex vz0²/2g above the take-off height, landing after t = (vz0 + sqrt(vz0² + 2·g·drop))/g.
    const double apex_rise = f.vz0 * f.vz0 / (2.0 * g);
    const double drop = f.z0 - f.landing_z; // how far the CG ends below where it left
    const double t = (f.vz0 + std::sqrt(f.vz0 * f.vz0 + 2.0 * g * drop)) / g;
    const double range = f.vx0 * t;
    // The CG leaves flatter than the ramp (a point mass would leave at its angle): the front
    // wheels pass the lip first and the nose drops while the rear wheels still climb.
    const double launch = std::atan2(f.vz0, f.vx0);
    std::printf("ramp: lip %.2f m/s, CG launch %.2f deg (ramp %.2f deg); apex rise %.3f vs %.3f m; "
                "range %.2f vs %.2f m; energy %.0f J at take-off, at most %.0f J after\n",
                f.lip_speed, launch * 180.0 / std::acos(-1.0), theta * 180.0 / std::acos(-1.0), f.apex_z - f.z0,
                apex_rise, f.landing_x - f.x0, range, f.energy_at_takeoff, f.max_energy_after);
    EXPECT_GT(launch, 0.0);
    EXPECT_LT(launch, theta);
    EXPECT_NEAR(f.apex_z - f.z0, apex_rise, 0.05 * apex_rise);
    EXPECT_NEAR(f.landing_x - f.x0, range, 0.05 * range);
    EXPECT_LE(f.max_energy_after, 1.005 * f.energy_at_takeoff);
}

} // namespace
} // namespace vde
