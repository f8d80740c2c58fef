// The AI's path geometry, speed plan and car-following model against closed forms computed here.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/ai_lateral_limit.hpp"
#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"
#include "vde/ai.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;

std::vector<vde::PlanePoint> circle_points(double radius, int n) {
    std::vector<vde::PlanePoint> p;
    for (int i = 0; i < n; ++i) p.push_back({radius * std::cos(2 * pi * i / n), radius * std::sin(2 * pi * i / n)});
    return p;
}

TEST(AiPath, CircleHasItsLengthCurvatureAndOffsets) {
    const double r = 50.0;
    const vde::DrivePath path(circle_points(r, 72), 10.0, true);
    EXPECT_NEAR(path.length_m(), 2 * pi * r, 0.002 * 2 * pi * r);
    for (double s = 0.0; s < path.length_m(); s += 13.7) EXPECT_NEAR(path.curvature_at(s), 1.0 / r, 0.01 / r) << s;
    // A point 2 m inside (left of the anticlockwise direction) and 3 m outside.
    const vde::PathLocation in = path.locate({0.0, r - 2.0});
    EXPECT_NEAR(in.offset_m, 2.0, 0.02);
    EXPECT_NEAR(in.station_m, 0.25 * 2 * pi * r, 0.5);
    EXPECT_NEAR(std::remainder(in.heading_rad - pi, 2 * pi), 0.0, 0.01); // at the top, travelling -x
    EXPECT_NEAR(path.locate({-(r + 3.0), 0.0}).offset_m, -3.0, 0.02);
    // A lane 1.5 m to the left is a circle 1.5 m smaller.
    EXPECT_NEAR(path.offset(1.5).length_m(), 2 * pi * (r - 1.5), 0.003 * 2 * pi * r);
}

TEST(AiPath, BadPathsAreRefused) {
    EXPECT_THROW(vde::DrivePath({{0, 0}, {1, 0}}, 5.0, true), std::invalid_argument);
    EXPECT_THROW(vde::DrivePath({{0, 0}, {0, 0}}, 5.0, false), std::invalid_argument);
    EXPECT_THROW(vde::DrivePath({{0, 0}, {10, 0}}, 0.0, false), std::invalid_argument);
    EXPECT_THROW(vde::DrivePath({{0, 0}, {std::nan(""), 0}}, 5.0, false), std::invalid_argument);
}

TEST(AiPath, SpeedPlanIsTheGripLimitWithBrakingPoints) {
    // A 40 m radius circle: v = sqrt(f a_lim R) all round, a_lim the Corvette's own lateral limit
    // worked from its file (tests/support/ai_lateral_limit.hpp); the mu·g is a_lim here.
    const vde::VehicleSettings car = vde::test::shipped_vehicle("corvette_c5");
    const vde::WorldSettings world = vde::test::plane_world();
    const double mu = vde::test::closed_form_lateral_limit("corvette_c5").limit_m_s2 / 9.81;
    const vde::VehicleLimits limits = vde::vehicle_limits(car, world);
    vde::SpeedProfileSettings s;
    s.limit_fraction = 0.7;
    const vde::DrivePath ring(circle_points(40.0, 60), 10.0, true);
    const vde::SpeedProfile ring_plan(ring, limits, s);
    for (double st = 0.0; st < ring.length_m(); st += 10.0)
        EXPECT_NEAR(ring_plan.speed_at(st), std::sqrt(0.7 * mu * 9.81 * 40.0), 0.01 * std::sqrt(0.7 * mu * 9.81 * 40.0));
    // An open straight ends at rest: v(s) = sqrt(2 b (L - s)), b = braking_fraction a_lim.
    const vde::DrivePath straight({{0, 0}, {500, 0}}, 10.0, false);
    const vde::SpeedProfile plan(straight, limits, s);
    for (double d : {5.0, 20.0, 80.0}) {
        const double want = std::sqrt(2.0 * s.braking_fraction * mu * 9.81 * d);
        EXPECT_NEAR(plan.speed_at(500.0 - d), want, 0.02 * want) << d;
    }
}

TEST(AiPath, SpeedPlanLosesGripOverACrestAndGainsItInADip) {
    // A 40 m ring whose ground rises and falls as z = A·cos(2πs/λ): at s = 0 a crest of vertical
    // curvature −A(2π/λ)², at s = λ/2 a dip of the opposite sign, level there. The bend limit is
    // v² = f·a·cos θ / (1/R − f·a·κv/g), and over the crest v² <= f·g·cos θ/|κv| as well.
    const vde::VehicleSettings car = vde::test::shipped_vehicle("corvette_c5");
    const vde::VehicleLimits limits = vde::vehicle_limits(car, vde::test::plane_world());
    const double a = limits.lateral_limit_m_s2, g = limits.gravity_m_s2, f = 0.7, radius = 40.0;
    vde::SpeedProfileSettings s;
    s.limit_fraction = f;
    vde::DrivePath ring(circle_points(radius, 60), 10.0, true);
    const double wave = ring.length_m() / 2.0, amplitude = 1.5;
    std::vector<double> z;
    for (std::size_t k = 0; k < ring.samples().size(); ++k)
        z.push_back(amplitude * std::cos(2 * pi * ring.sample_station_m(k) / wave));
    ring.set_heights(z);
    const vde::SpeedProfile plan(ring, limits, s);
    // The path takes the second difference over ±w/2 (w = vertical_window_m): for a cosine that is
    // −2A·(1 − cos(2π(w/2)/λ))/(w/2)², 0.2 % under A·(2π/λ)² here.
    const double w = vde::DrivePath::vertical_window_m;
    const double kv = -amplitude * 2.0 * (1.0 - std::cos(2 * pi * (w / 2) / wave)) / ((w / 2) * (w / 2));
    EXPECT_NEAR(ring.vertical_curvature_at(0.0), kv, 0.02 * std::abs(kv));
    EXPECT_NEAR(ring.vertical_curvature_at(wave / 2.0), -kv, 0.02 * std::abs(kv));
    const double crest = std::min(std::sqrt(f * a / (1.0 / radius - f * a * kv / g)), std::sqrt(f * g / -kv));
    const double dip = std::sqrt(f * a / (1.0 / radius + f * a * kv / g));
    const double level = std::sqrt(f * a * radius);
    std::printf("[measured] bend limit: crest %.3f m/s (closed %.3f), dip %.3f (closed %.3f), level %.3f\n",
                plan.corner_speed_at(0.0), crest, plan.corner_speed_at(wave / 2.0), dip, level);
    EXPECT_NEAR(plan.corner_speed_at(0.0), crest, 0.02 * crest);
    EXPECT_NEAR(plan.corner_speed_at(wave / 2.0), dip, 0.02 * dip);
    EXPECT_LT(crest, level);
    EXPECT_GT(dip, level);
    // Heights for the wrong number of samples are refused.
    EXPECT_THROW(ring.set_heights({0.0, 1.0}), std::invalid_argument);
}

TEST(AiIdm, EquilibriumGapIsWhereTheModelStopsAccelerating) {
    const vde::IdmSettings idm; // Treiber, Hennecke & Helbing (2000), Table I
    for (double v : {0.0, 5.0, 15.0, 25.0}) {
        // (s0 + v T) / sqrt(1 - (v/v0)^4), from the paper's parameters
        const double gap = (2.0 + v * 1.6) / std::sqrt(1.0 - std::pow(v / (120.0 / 3.6), 4.0));
        EXPECT_NEAR(vde::idm_equilibrium_gap(idm, v), gap, 1e-9 * gap);
        EXPECT_NEAR(vde::idm_acceleration(idm, v, gap, 0.0), 0.0, 1e-9);
        EXPECT_LT(vde::idm_acceleration(idm, v, 0.9 * gap, 0.0), 0.0);
        EXPECT_GT(vde::idm_acceleration(idm, v, 1.1 * gap, 0.0), 0.0);
    }
    // Free road from rest: a = 0.73 m/s².
    EXPECT_DOUBLE_EQ(vde::idm_acceleration(idm, 0.0, std::numeric_limits<double>::infinity(), 0.0), 0.73);
}

TEST(AiTrackFile, OvalAndPointsLoadAndBadKeysNameTheLine) {
    const vde::DrivePath oval = vde::load_track(vde::test::repo_path("worlds/tracks/oval.toml"));
    EXPECT_TRUE(oval.closed());
    EXPECT_NEAR(oval.length_m(), 2 * 200.0 + 2 * pi * 60.0, 0.5);
    EXPECT_NEAR(oval.curvature_at(oval.length_m() / 4.0), 1.0 / 60.0, 0.01 / 60.0); // the first bend's apex
    vde::test::TempDir dir;
    const std::string bad = dir.write("bad.toml", "width_m = 10\nclosed = true\npoints_m = [[0, 0], [10, 0], [\"x\", 5]]\n");
    try {
        vde::load_track(bad);
        FAIL() << "a bad point loaded";
    } catch (const vde::FileError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.key(), "points_m[2]");
    }
    const std::string typo = dir.write("typo.toml", "width_m = 10\nclosed = true\nwidht = 3\n[oval]\nstraight_m = 10\nradius_m = 20\n");
    EXPECT_THROW(vde::load_track(typo), vde::FileError);
}

} // namespace
