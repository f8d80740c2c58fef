// gearspeeds (issue 15): the speed the car itself reaches at the rev limiter in each forward gear,
// against v = ω_redline · R_e / (gear ratio · final drive) from the file's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/fixtures.hpp"
#include "vde/maneuvers.hpp"

using namespace vde;

namespace {
void check_car(const char* name, int at_least_reached) {
    const VehicleSettings v = test::shipped_vehicle(name);
    const ManeuverResult r = run_maneuver(ManeuverKind::gearspeeds, v);
    const auto reached = r.metric_array("gear_speeds_kmh");
    const auto theory = r.metric_array("gear_speeds_theory_kmh");
    ASSERT_TRUE(reached && theory);
    ASSERT_EQ(reached->size(), v.transmission.gear_ratios.size());
    ASSERT_EQ(theory->size(), v.transmission.gear_ratios.size());
    double radius = 0.0;
    for (const AxleSettings& a : v.axles)
        if (a.driven && radius == 0.0) radius = a.wheel_radius_m;
    int count = 0;
    for (std::size_t i = 0; i < reached->size(); ++i) {
        // The closed form, by hand: rev/min → rad/s, over the overall ratio, times the radius.
        const double own = v.engine.redline_rpm * 2.0 * std::numbers::pi / 60.0 /
                           (v.transmission.gear_ratios[i] * v.transmission.final_drive_ratio) * radius * 3.6;
        EXPECT_NEAR((*theory)[i], own, 1e-9 * own) << name << " gear " << i + 1;
        std::printf("[measured] %s gear %zu: %.1f km/h at the limiter, theory %.1f km/h\n", name, i + 1, (*reached)[i],
                    own);
        if (std::isnan((*reached)[i])) continue;
        ++count;
        EXPECT_NEAR((*reached)[i], own, 0.05 * own) << name << " gear " << i + 1;
    }
    EXPECT_GE(count, at_least_reached) << name;
}
} // namespace

TEST(GearSpeeds, CorvetteReachesItsRatioSpeedsInTheLowerGears) { check_car("corvette_c5", 4); }

TEST(GearSpeeds, MiniReachesItsRatioSpeedsInTheLowerGears) { check_car("mini_cooper", 3); }
