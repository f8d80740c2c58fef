// The rollover maneuvers on every shipped vehicle: the tilt table lifts each one, and below the
// rigid closed form (springs only ever lower it); the J-turn tells a bus that lifts a wheel from a
// car whose tyres slide long before it could.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "vde/maneuvers.hpp"

using namespace vde;

namespace {
std::vector<std::string> shipped_vehicles() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(test::repo_path("vehicles")))
        if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

class EveryVehicle : public ::testing::TestWithParam<std::string> {};
} // namespace

TEST_P(EveryVehicle, TiltTableLiftsItJustBelowTheRigidClosedForm) {
    const VehicleSettings v = test::shipped_vehicle(GetParam());
    const ManeuverResult r = run_maneuver(ManeuverKind::tilttable, v);
    const double lift = *r.metric("tilt_lift_angle_deg"), rigid = *r.metric("tilt_rigid_closed_form_deg");
    std::printf("[measured] %s: lifts at %.2f deg, rigid closed form %.2f deg\n", GetParam().c_str(), lift, rigid);
    ASSERT_TRUE(std::isfinite(lift)) << "the uphill wheels never lifted";
    // The springs' heave and roll move the CG out and up: never a higher angle than the rigid one,
    // and for every shipped suspension within 10 % of it (the laden bus, the softest, is 8 % below).
    EXPECT_LT(lift, rigid);
    EXPECT_GT(lift, 0.9 * rigid);
    // The rigid form is atan(t/2h) from the file: a two-axle vehicle's half track at the CG.
    if (v.axles.size() == 2 && v.axles[0].track_m == v.axles[1].track_m) {
        EXPECT_NEAR(rigid, std::atan(0.5 * v.axles[0].track_m / v.body.cg_position_m.z) * 180.0 / std::numbers::pi, 1e-9);
    }
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryVehicle, ::testing::ValuesIn(shipped_vehicles()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(JTurn, TheBusLiftsAWheelAndTheCorvetteSlides) {
    const ManeuverResult bus = run_maneuver(ManeuverKind::jturn, test::shipped_vehicle("mercedes_citaro_laden"));
    const VehicleSettings car = test::shipped_vehicle("corvette_c5");
    const ManeuverResult corvette = run_maneuver(ManeuverKind::jturn, car);
    std::printf("[measured] j-turn: bus %.3f g, roll %.2f deg, lift %g; corvette %.3f g, roll %.2f deg, lift %g\n",
                *bus.metric("jturn_peak_lateral_accel_g"), *bus.metric("jturn_peak_roll_deg"),
                *bus.metric("jturn_wheel_lift"), *corvette.metric("jturn_peak_lateral_accel_g"),
                *corvette.metric("jturn_peak_roll_deg"), *corvette.metric("jturn_wheel_lift"));
    // The laden bus's static rollover threshold, tan of its tilt-table angle (about 0.69 g), is below
    // its tyres' 0.80: the step lifts its inner wheels. It does not roll over at 80 km/h.
    EXPECT_EQ(*bus.metric("jturn_wheel_lift"), 1.0);
    EXPECT_EQ(*bus.metric("jturn_rollover"), 0.0);
    // The Corvette's threshold (t/2h = 1.75) is far above what its tyres hold: it slides, no lift,
    // and its peak lateral acceleration stays near the tyres' lateral peak.
    EXPECT_EQ(*corvette.metric("jturn_wheel_lift"), 0.0);
    const double mu = std::max(car.axles[0].tyre.lateral_peak_friction, car.axles[1].tyre.lateral_peak_friction);
    EXPECT_LT(*corvette.metric("jturn_peak_lateral_accel_g") * 9.80665, 1.1 * mu * 9.81);
    EXPECT_GT(*bus.metric("jturn_peak_roll_deg"), 2.0 * *corvette.metric("jturn_peak_roll_deg"));
}
