// A sleeping prop woken in the middle of a car's collision pass: its geom gets a body there, and
// the car's next part tested against it must not meet a stale bounding box (ODE asserted
// "GEOM_AABB_BAD" and the step threw; found by vde-drive's cone test).
#include <gtest/gtest.h>

#include <cmath>

#include "support/fixtures.hpp"
#include "vde/simulation.hpp"

namespace vde {
namespace {

TEST(WorldPropWake, ACarAtSpeedIntoASleepingConeWakesItWithoutAnOdeError) {
    for (const double settle_s : {1.0, 0.01}) { // asleep when hit, and still awake
        SCOPED_TRACE(settle_s);
        WorldSettings w = test::plane_world();
        w.materials.push_back({"plastic", 0.5, 0.3});
        WorldObject cone;
        cone.shape = ObjectShape::cone;
        cone.x_m = 25.0;
        cone.radius_m = 0.25;
        cone.height_m = 0.9;
        cone.mass_kg = 3.0;
        w.objects.push_back(cone);
        auto sim = std::make_unique<Simulation>(w);
        const VehicleId car = sim->add_vehicle(test::shipped_vehicle("corvette_c5"), {{0, 0, 0}, 0.0});
        test::run_until(*sim, settle_s);
        EXPECT_EQ(sim->object_state(0).asleep, settle_s > 0.5);
        sim->set_velocity(car, 20.0);
        ASSERT_NO_THROW(test::run_until(*sim, settle_s + 3.0));
        EXPECT_GT(sim->object_state(0).position_m.x, 30.0) << "the cone was not knocked on";
        ASSERT_NO_THROW(sim.reset()); // and the world comes apart cleanly
    }
}

} // namespace
} // namespace vde
