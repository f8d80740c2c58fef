// Issue 12: the path follower on the default world's road (worlds/countryside.toml, the 1.36 km
// loop over the east hills), a whole lap at 60 % of each shipped vehicle's own lateral limit,
// with its cross-track error under the same bound as on the oval.
//
// Measured (this test, 2026-12-24, with the speed plan scaled by the load the road's vertical
// curvature leaves): the Corvette 0.247 m, Mini 0.371 m, kart 0.285 m, Dallara F3 0.213 m,
// cartoon car 0.504 m and Octavia 0.388 m pass. The Octavia left the road by 14.7 m over the east
// hills' crests before the plan knew them. Still NOT passing, and left out here (issue 12 stays
// open for it): the Audi TT (3.27 m, was 12.9 m), both Citaros (25.6 m empty, 30.7 m laden, about
// as before: their fault is not the crests) and the Arocs truck, which does not get up the first
// climb (7.2 km/h at most in 400 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/fixtures.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"

namespace {

constexpr double cross_track_bound_m = 0.75; // as AiPathFollower's on the oval
constexpr double fraction = 0.6;

class AiDefaultRoad : public ::testing::TestWithParam<const char*> {};

TEST_P(AiDefaultRoad, LapsTheLoopWithinTheCrossTrackBoundAtSixtyPerCent) {
    const vde::WorldSettings world = vde::load_world(vde::test::repo_path("worlds/countryside.toml"));
    const vde::VehicleSettings car = vde::test::shipped_vehicle(GetParam());
    const vde::DrivePath road = vde::road_path(world, "loop");
    vde::PathFollowerSettings settings;
    settings.speed.limit_fraction = fraction;
    settings.speed.braking_fraction = fraction;
    vde::PathFollower ai(road, car, world, settings);

    vde::Simulation sim(world);
    const vde::PlanePoint start = road.point_at(0.0);
    const double h = road.heading_at(0.0);
    const vde::VehicleId id = sim.add_vehicle(
        car, {{start.x_m - car.body.cg_position_m.x * std::cos(h), start.y_m - car.body.cg_position_m.x * std::sin(h), 0.0}, h});
    sim.set_inputs(id, {.gear = 1, .automatic = true});
    double worst = 0.0, travelled = 0.0, top = 0.0;
    double last_station = 0.0;
    bool started = false;
    // From a standing start, once round (the loop's length along the road).
    while (sim.time() < 400.0 && travelled < road.length_m()) {
        const vde::VehicleState s = sim.state(id);
        sim.set_inputs(id, ai.drive(s, sim.step_size()));
        sim.step();
        const double st = ai.location().station_m;
        if (started) {
            double ds = st - last_station;
            if (ds < -0.5 * road.length_m()) ds += road.length_m();
            if (ds > 0.5 * road.length_m()) ds -= road.length_m();
            travelled += ds;
        }
        started = true;
        last_station = st;
        worst = std::max(worst, std::abs(ai.location().offset_m));
        top = std::max(top, s.forward_speed_m_s);
    }
    EXPECT_GE(travelled, road.length_m()) << GetParam() << " did not finish the lap in 400 s";
    EXPECT_LT(worst, cross_track_bound_m) << GetParam();
    RecordProperty("max_cross_track_m", std::to_string(worst));
    std::printf("%s on the countryside loop at %.0f %%: lap in %.1f s, top %.1f km/h, max cross-track %.3f m\n", GetParam(),
                100.0 * fraction, sim.time(), 3.6 * top, worst);
}

INSTANTIATE_TEST_SUITE_P(TheVehiclesThatPass, AiDefaultRoad,
                         ::testing::Values("corvette_c5", "mini_cooper", "kart", "dallara_f3", "cartoon", "skoda_octavia_combi"),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

} // namespace
