// Car-to-car crashes (issue 13): the two cars' crush zones carry one force in series. Two equal
// cars meeting head-on each crush as into a rigid barrier at their own speed; in a side impact
// both zones absorb the energy the crash takes, their forces balance at the peak, and momentum
// is conserved. Closed forms of the linear crush model (Campbell): a zone crushed to x along
// F = w·(A + B·x) has taken w·(A·x + B·x²/2) and gives back F²/(2·w·B_r) as it unloads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/fixtures.hpp"

namespace vde {
namespace {

const CrushZoneSettings& zone(const VehicleSettings& v, CrushSide side) {
    for (const CrushZoneSettings& z : v.crush_zones)
        if (z.side == side) return z;
    throw std::runtime_error("no such zone");
}
int zone_index(const VehicleSettings& v, CrushSide side) {
    for (std::size_t k = 0; k < v.crush_zones.size(); ++k)
        if (v.crush_zones[k].side == side) return static_cast<int>(k);
    return -1;
}

// w: the width over which the face met the other car, m.
double loading_work(const CrushZoneSettings& z, double x, double w) { return w * (z.a_n_per_m * x + 0.5 * z.b_n_per_m2 * x * x); }
double peak_force(const CrushZoneSettings& z, double x, double w) { return w * (z.a_n_per_m + z.b_n_per_m2 * x); }
double returned(const CrushZoneSettings& z, double x, double w) {
    const double f = peak_force(z, x, w);
    return f * f / (2.0 * w * z.rebound_b_n_per_m2);
}

double kinetic(const VehicleState& s, double m) {
    return 0.5 * m * (s.velocity.x * s.velocity.x + s.velocity.y * s.velocity.y + s.velocity.z * s.velocity.z);
}

TEST(CarCrush, TwoEqualCarsHeadOnEachCrushAsIntoABarrierAtTheirOwnSpeed) {
    const VehicleSettings v = test::shipped_vehicle("corvette_c5");
    const CrushZoneSettings& front = zone(v, CrushSide::front);
    const double speed = 28.0 / 3.6, nose = v.front_axle().position_x_m + v.body.front_overhang_m;
    Simulation sim(test::plane_world());
    const VehicleId a = sim.add_vehicle(v, {{-20, 0, 0}, 0.0});
    const VehicleId b = sim.add_vehicle(v, {{20, 0, 0}, std::numbers::pi});
    test::run_until(sim, 0.5);
    sim.teleport(a, {{-1.0 - nose, 0, 0}, 0.0}, speed);
    sim.teleport(b, {{1.0 + nose, 0, 0}, std::numbers::pi}, speed);
    sim.set_inputs(a, {.gear = 0});
    sim.set_inputs(b, {.gear = 0});
    test::run_until(sim, sim.time() + 1.0);
    // ½·m·v² = w·(A·x + B·x²/2) for each car.
    const double m = v.body.curb_mass_kg, e = 0.5 * m * speed * speed;
    const double qa = 0.5 * front.width_m * front.b_n_per_m2, qb = front.width_m * front.a_n_per_m;
    const double x = (-qb + std::sqrt(qb * qb + 4.0 * qa * e)) / (2.0 * qa);
    const int k = zone_index(v, CrushSide::front);
    const double xa = sim.state(a).crush[k].deepest_m, xb = sim.state(b).crush[k].deepest_m;
    std::printf("head-on at 2 x 28 km/h: crush %.4f m and %.4f m, barrier closed form %.4f m\n", xa, xb, x);
    EXPECT_NEAR(xa / x, 1.0, 0.05);
    EXPECT_NEAR(xb / x, 1.0, 0.05);
}

TEST(CarCrush, ASideImpactLosesTheEnergyBothZonesAbsorbAndConservesMomentum) {
    // The Mini's front into the Corvette's left side midway between its axles (its bumper then
    // clears both of the Corvette's wheels), on ice (friction scale 0.05), so the road takes
    // almost nothing from the two cars' momentum while they touch.
    const VehicleSettings striker = test::shipped_vehicle("mini_cooper");
    const VehicleSettings struck = test::shipped_vehicle("corvette_c5");
    WorldSettings w = test::plane_world();
    w.friction_scale = 0.05;
    Simulation sim(w, SimulationConfig{.collision_event_impulse_n_s = 0.0});
    const double middle = 0.5 * struck.wheelbase_m(); // behind its front axle
    const VehicleId b = sim.add_vehicle(struck, {{20.0, middle, 0}, 0.5 * std::numbers::pi});
    const VehicleId a = sim.add_vehicle(striker, {{-30, 0, 0}, 0.0});
    test::run_until(sim, 0.5);
    const double face = 20.0 - 0.5 * struck.body.width_m;
    const double nose = striker.front_axle().position_x_m + striker.body.front_overhang_m;
    const double speed = 30.0 / 3.6;
    sim.teleport(a, {{face - 0.5 - nose, 0, 0}, 0.0}, speed);
    sim.set_inputs(a, {.gear = 0});
    sim.set_inputs(b, {.gear = 0});
    const double ma = striker.body.curb_mass_kg, mb = struck.body.curb_mass_kg;
    const VehicleState a0 = sim.state(a), b0 = sim.state(b);
    const double p0 = ma * a0.velocity.x + mb * b0.velocity.x;
    const double ke0 = kinetic(a0, ma) + kinetic(b0, mb);
    bool touched = false;
    int quiet = 0;
    for (int i = 0; i < 2000 && quiet < 25; ++i) {
        sim.step();
        bool now = false;
        for (const CollisionEvent& e : sim.collision_events()) {
            // Body on body only: a wheel would be a rigid contact the zones do not see.
            if (e.other == ContactOther::vehicle) {
                EXPECT_TRUE(e.vehicle_part < 0 && e.other_part < 0);
            }
            if (e.other == ContactOther::vehicle && e.vehicle_part < 0 && e.other_part < 0) {
                now = true;
                EXPECT_EQ(e.vehicle, b); // the lower id names a car-to-car event
                EXPECT_EQ(e.other_id, a);
            }
        }
        touched = touched || now;
        quiet = touched && !now ? quiet + 1 : 0;
    }
    ASSERT_TRUE(touched);
    const VehicleState a1 = sim.state(a), b1 = sim.state(b);
    const double p1 = ma * a1.velocity.x + mb * b1.velocity.x;
    std::printf("side impact: momentum %.0f -> %.0f N·s\n", p0, p1);
    EXPECT_NEAR(p1 / p0, 1.0, 0.05);

    const CrushZoneSettings& front = zone(striker, CrushSide::front);
    const CrushZoneSettings& side = zone(struck, CrushSide::left);
    const double xa = a1.crush[static_cast<std::size_t>(zone_index(striker, CrushSide::front))].deepest_m;
    const double xb = b1.crush[static_cast<std::size_t>(zone_index(struck, CrushSide::left))].deepest_m;
    std::printf("side impact: striker front crush %.3f m, struck side crush %.3f m\n", xa, xb);
    ASSERT_GT(xa, 0.02);
    ASSERT_GT(xb, 0.02);
    // The two faces meet over the striker's nose, which lies within the struck car's side (the
    // side's face is the wheelbase about its middle): that is the width both zones crush over
    // (CRASH3's damaged width), not the side's whole length.
    const double engaged = std::min(front.width_m, side.width_m);
    // In series, one force: at the deepest point the two laws give the same force.
    EXPECT_NEAR(peak_force(front, xa, engaged) / peak_force(side, xb, engaged), 1.0, 0.05);
    // What the crash took is what the two zones kept: their loading work less what they gave back.
    const double absorbed =
        loading_work(front, xa, engaged) - returned(front, xa, engaged) + loading_work(side, xb, engaged) -
        returned(side, xb, engaged);
    const double lost = ke0 - kinetic(a1, ma) - kinetic(b1, mb);
    std::printf("side impact: kinetic energy lost %.0f J, zones absorbed %.0f J\n", lost, absorbed);
    EXPECT_NEAR(lost / absorbed, 1.0, 0.05);
}


TEST(CarCrush, ACarPushedFromBehindMovesOffWithTheMomentumItWasGiven) {
    // A Corvette rolls at 10 km/h into the back of a Mini standing in neutral on dry asphalt. The
    // Corvette's front and the Mini's rear zones crush in series over the Mini's narrower tail;
    // the tyres roll free, so the road takes little from the pair during the short push.
    const VehicleSettings pusher = test::shipped_vehicle("corvette_c5");
    const VehicleSettings pushed = test::shipped_vehicle("mini_cooper");
    Simulation sim(test::plane_world(), SimulationConfig{.collision_event_impulse_n_s = 0.0});
    const VehicleId a = sim.add_vehicle(pusher, {{-30, 0, 0}, 0.0});
    const double mini_rear = pushed.front_axle().position_x_m + pushed.body.front_overhang_m - pushed.body.length_m;
    const VehicleId b = sim.add_vehicle(pushed, {{20.0 - mini_rear, 0, 0}, 0.0}); // its rear face at x = 20
    test::run_until(sim, 0.5);
    const double nose = pusher.front_axle().position_x_m + pusher.body.front_overhang_m;
    sim.teleport(a, {{20.0 - 0.3 - nose, 0, 0}, 0.0}, 10.0 / 3.6);
    sim.set_inputs(a, {.gear = 0});
    sim.set_inputs(b, {.gear = 0});
    const double ma = pusher.body.curb_mass_kg, mb = pushed.body.curb_mass_kg;
    const double p0 = ma * sim.state(a).velocity.x + mb * sim.state(b).velocity.x;
    bool touched = false;
    int quiet = 0;
    for (int i = 0; i < 2000 && quiet < 25; ++i) {
        sim.step();
        bool now = false;
        for (const CollisionEvent& e : sim.collision_events())
            now = now || (e.other == ContactOther::vehicle && e.vehicle_part < 0 && e.other_part < 0);
        touched = touched || now;
        quiet = touched && !now ? quiet + 1 : 0;
    }
    ASSERT_TRUE(touched);
    const double vb = sim.state(b).velocity.x, p1 = ma * sim.state(a).velocity.x + mb * vb;
    std::printf("push from behind: momentum %.0f -> %.0f N·s, the Mini moves off at %.2f m/s\n", p0, p1, vb);
    EXPECT_NEAR(p1 / p0, 1.0, 0.05);
    EXPECT_GT(vb, 1.0);
    EXPECT_GT(sim.state(a).crush[0].deepest_m, 0.0);
}

} // namespace
} // namespace vde
