// Roads: the centre-line spline against closed forms, the network's distance queries, and the
// flattening of a road into the terrain (core/road_spline, core/road_network, core/road_flattening).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>
#include <vector>

#include "core/height_grid.hpp"
#include "core/road_flattening.hpp"
#include "core/road_network.hpp"
#include "core/road_spline.hpp"
#include "core/surface_lookup.hpp"
#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"

namespace {

using vde::Road;
using vde::core::RoadNetwork;
using vde::core::RoadSpline;
constexpr double pi = std::numbers::pi;

Road circle_road(double radius, int points, double cx = 0.0, double cy = 0.0) {
    Road r;
    r.name = "ring";
    r.closed = true;
    r.width_m = 8.0;
    r.shoulder_m = 4.0;
    for (int k = 0; k < points; ++k) {
        const double a = 2.0 * pi * k / points;
        r.x_m.push_back(cx + radius * std::cos(a));
        r.y_m.push_back(cy + radius * std::sin(a));
    }
    return r;
}

Road straight_road(double x0, double y0, double x1, double y1, double width, double shoulder) {
    Road r;
    r.name = "straight";
    r.x_m = {x0, x1};
    r.y_m = {y0, y1};
    r.width_m = width;
    r.shoulder_m = shoulder;
    return r;
}

} // namespace

TEST(RoadSpline, ACircleOfPointsHasCurvatureOneOverRadius) {
    // 36 points on a 50 m circle (10 degrees, 8.7 m apart), anticlockwise: the centripetal
    // Catmull-Rom loop through them stays within 0.01 % of the circle, and its curvature within
    // 5 % of 1/R = 0.02 1/m. (A Catmull-Rom spline is only C1: its curvature ripples between the
    // points, by about 5 % at 15 degrees spacing and 20 % at 30, falling as the square of the
    // spacing. Road authors should place points at most 15 degrees of turn apart.)
    const double radius = 50.0;
    const int points = 36;
    const RoadSpline s(circle_road(radius, points), 0.5);
    double worst = 0.0, worst_radius = 0.0;
    for (const auto& p : s.samples()) {
        worst = std::max(worst, std::abs(p.curvature_1_m * radius - 1.0));
        worst_radius = std::max(worst_radius, std::abs(std::hypot(p.x_m, p.y_m) - radius) / radius);
        // The tangent is at right angles to the radius, anticlockwise.
        EXPECT_NEAR(p.tangent_x * p.x_m + p.tangent_y * p.y_m, 0.0, 0.02 * radius);
        EXPECT_GT(p.tangent_y * p.x_m - p.tangent_x * p.y_m, 0.0);
    }
    std::printf("[measured] 36-point circle R = 50 m: curvature within %.2f %% of 1/R, radius within %.3f %%, length %.2f m (2 pi R = %.2f m)\n",
                100.0 * worst, 100.0 * worst_radius, s.length_m(), 2.0 * pi * radius);
    EXPECT_LT(worst, 0.05);
    EXPECT_NEAR(s.length_m(), 2.0 * pi * radius, 0.01 * 2.0 * pi * radius);
    // Clockwise, the curvature is negative.
    Road cw = circle_road(radius, points);
    std::reverse(cw.x_m.begin(), cw.x_m.end());
    std::reverse(cw.y_m.begin(), cw.y_m.end());
    const RoadSpline clockwise(cw, 0.5);
    for (const auto& p : clockwise.samples()) EXPECT_NEAR(p.curvature_1_m * radius, -1.0, 0.05);
}

TEST(RoadSpline, AStraightRoadIsEvenlySampledWithNoCurvature) {
    const RoadSpline s(straight_road(-30.0, 10.0, 30.0, 10.0, 7.0, 2.0), 0.5);
    EXPECT_NEAR(s.length_m(), 60.0, 1e-9);
    ASSERT_EQ(s.samples().size(), 121u);
    for (std::size_t k = 0; k < s.samples().size(); ++k) {
        const auto& p = s.samples()[k];
        EXPECT_NEAR(p.s_m, 0.5 * static_cast<double>(k), 1e-9);
        EXPECT_NEAR(p.x_m, -30.0 + 0.5 * static_cast<double>(k), 1e-6);
        EXPECT_NEAR(p.y_m, 10.0, 1e-9);
        EXPECT_NEAR(p.tangent_x, 1.0, 1e-9);
        EXPECT_NEAR(p.curvature_1_m, 0.0, 1e-9);
    }
    EXPECT_EQ(s.samples().back().x_m, 30.0);
}

TEST(RoadSpline, RefusesRoadsItCannotDraw) {
    Road r = straight_road(0, 0, 0, 0, 7, 2);
    EXPECT_THROW(RoadSpline(r, 0.5), std::invalid_argument); // coincident points
    r = straight_road(0, 0, 10, 0, 7, 2);
    r.closed = true;
    EXPECT_THROW(RoadSpline(r, 0.5), std::invalid_argument); // a loop of two points
}

TEST(RoadNetwork, DistanceToRoadAndOnRoad) {
    // A 7 m road along x from -100 to 100 at y = 0.
    const RoadNetwork n({straight_road(-100.0, 0.0, 100.0, 0.0, 7.0, 3.0)});
    EXPECT_NEAR(n.distance_to_road(0.0, 0.0), -3.5, 1e-9);
    EXPECT_NEAR(n.distance_to_road(20.0, 10.0), 10.0 - 3.5, 1e-9);
    EXPECT_NEAR(n.distance_to_road(110.0, 0.0), 10.0 - 3.5, 1e-9); // past the end: round cap
    EXPECT_TRUE(n.on_road(5.0, 3.4));
    EXPECT_FALSE(n.on_road(5.0, 3.6));
    EXPECT_TRUE(n.on_road(5.0, 5.0, 2.0)); // within a 2 m margin
    EXPECT_TRUE(std::isinf(RoadNetwork().distance_to_road(0.0, 0.0)));
    // The bucket grid's answer is the brute-force one.
    const auto hit = n.covering(12.3, -2.0);
    ASSERT_EQ(hit.road, 0);
    EXPECT_NEAR(hit.point.distance_m, 2.0, 1e-9);
    EXPECT_NEAR(hit.point.s_m, 112.3, 1e-6);
    EXPECT_EQ(n.covering(12.3, -3.6).road, -1);
    // Of two overlapping roads, the later one covers the crossing.
    const RoadNetwork x({straight_road(-50, 0, 50, 0, 7, 2), straight_road(0, -50, 0, 50, 7, 2)});
    EXPECT_EQ(x.covering(0.5, 0.5).road, 1);
    EXPECT_EQ(x.covering(20.0, 0.5).road, 0);
}

TEST(RoadFlattening, FlatAcrossTheRoadAndUntouchedBeyondTheShoulder) {
    // A flat trimesh tilted at 5 % along +x; a road runs north along x = 10, so across its 8 m
    // the untouched ground would rise 0.4 m.
    vde::WorldSettings w = vde::test::flat_trimesh_world(200.0, 200.0, 1.0);
    w.slope_grade = 0.05;
    Road road = straight_road(10.0, -80.0, 10.0, 80.0, 8.0, 4.0);
    road.height_smoothing_m = 20.0;
    w.roads.push_back(road);
    const vde::core::HeightGrid before = vde::core::HeightGrid::terrain_of(w);
    const vde::core::HeightGrid after = vde::core::HeightGrid::from_world(w);
    const double centre = before.height(10.0, 0.0); // 0.5 m: the terrain under the centre line
    double worst_across = 0.0;
    for (double y = -60.0; y <= 60.0; y += 2.5)
        for (double x = 10.0 - 3.0; x <= 10.0 + 3.0; x += 0.25) // the paved width less a grid cell on each side
            worst_across = std::max(worst_across, std::abs(after.height(x, y) - centre));
    std::printf("[measured] road across a 5 %% slope: paved surface within %.2e m of the centre-line height %.3f m\n",
                worst_across, centre);
    EXPECT_LT(worst_across, 1e-5); // float rounding of the vertices only
    // Beyond the shoulder (which starts a cell diagonal past the paved edge), bit for bit the
    // terrain the file describes.
    const double untouched = 4.0 + std::hypot(1.0, 1.0) + 4.0 + 1e-6;
    for (int k = 0; k < after.ny(); ++k)
        for (int i = 0; i < after.nx(); ++i) {
            if (std::abs(after.vertex_x(i) - 10.0) > untouched || std::abs(after.vertex_y(k)) > 80.0 + untouched) {
                ASSERT_EQ(after.vertex_height(i, k), before.vertex_height(i, k)) << i << " " << k;
            }
        }
    // Over the shoulder the ground lies between the road and the terrain, rising smoothly.
    const double mid = after.height(10.0 + 6.0, 0.0); // half way across the east shoulder
    EXPECT_GT(mid, centre);
    EXPECT_LT(mid, before.height(16.0, 0.0));
    // The same grid for ODE, the analytic ground and the demo: from_world always presses roads.
    EXPECT_EQ(vde::core::HeightGrid::from_world(w).vertex_height(100, 100), after.vertex_height(100, 100));
}

TEST(RoadFlattening, TheRoadFollowsTheTerrainAveragedAlongItsLength) {
    // Terrain z = A sin(2 pi y / lambda) from an image; a road north along x = 0 averaging its
    // height over exactly one wavelength: a moving average of a sine over its period is 0, so
    // the road runs level through the bumps, while one that does not average copies them.
    const int n = 201;
    const double size = 200.0, amplitude = 1.0, lambda = 20.0;
    vde::core::GreyImage img;
    img.width = img.height = n;
    img.bits = 16;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double y = size / 2 - r * size / (n - 1);
            img.values.push_back(0.5 + 0.5 * std::sin(2.0 * pi * y / lambda));
        }
    vde::core::HeightGrid grid = vde::core::HeightGrid::from_image(img, size, size, 2.0 * amplitude, -amplitude);
    Road averaged = straight_road(0.0, -60.0, 0.0, 60.0, 6.0, 3.0);
    averaged.height_smoothing_m = lambda;
    Road raw = averaged;
    raw.height_smoothing_m = 0.0;
    const RoadSpline a(averaged, 0.5), b(raw, 0.5);
    const std::vector<double> ha = vde::core::road_centre_heights(a, grid), hb = vde::core::road_centre_heights(b, grid);
    double worst_avg = 0.0, worst_raw = 0.0;
    for (std::size_t k = 0; k < ha.size(); ++k) {
        const double y = a.samples()[k].y_m;
        if (std::abs(y) > 60.0 - lambda / 2) continue; // the ends average what they have
        worst_avg = std::max(worst_avg, std::abs(ha[k]));
        worst_raw = std::max(worst_raw, std::abs(hb[k] - amplitude * std::sin(2.0 * pi * y / lambda)));
    }
    std::printf("[measured] 1 m bumps of 20 m wavelength: road averaged over 20 m stays within %.3f m of level\n", worst_avg);
    EXPECT_LT(worst_avg, 0.05 * amplitude);
    EXPECT_LT(worst_raw, 0.02 * amplitude); // the unaveraged road is the terrain (triangulated)
    RoadNetwork net({averaged}, std::hypot(grid.dx(), grid.dy()));
    vde::core::flatten_roads(grid, net);
    RoadNetwork narrow({averaged}); // no reach for the pad: refused rather than flattened short
    EXPECT_THROW(vde::core::flatten_roads(grid, narrow), std::invalid_argument);
    EXPECT_NEAR(grid.height(0.0, 5.0), net.road(0).height_at(65.0), 1e-5); // s = 65 m is y = 5 m
    EXPECT_LT(std::abs(grid.height(2.0, 5.0)), 0.05 * amplitude);
}

TEST(RoadSurface, ThePavementHasTheRoadsSurface) {
    vde::WorldSettings w = vde::test::plane_world();
    w.surfaces.push_back({"concrete", 1.0, 0.0, vde::SurfaceClass::concrete});
    w.surfaces.push_back({"grass", 0.5, 0.07, vde::SurfaceClass::grass});
    w.base_surface = 1;
    w.friction_scale = 0.5;
    Road r = circle_road(60.0, 16);
    r.surface = 0;
    w.roads.push_back(r);
    const vde::core::SurfaceLookup look(w);
    EXPECT_EQ(look.surface_at(60.0, 0.0), 0);  // on the centre line
    EXPECT_EQ(look.surface_at(63.4, 0.0), 0);  // inside the 8 m width
    EXPECT_EQ(look.surface_at(65.0, 0.0), 1);  // on the shoulder: the ground's own surface
    EXPECT_EQ(look.surface_at(0.0, 0.0), 1);   // the infield
    EXPECT_EQ(look.surface_class(look.surface_at(0.0, -60.0)), vde::SurfaceClass::concrete);
    EXPECT_TRUE(look.roads().on_road(0.0, 60.0));
}

TEST(RoadFlattening, ARoadOverTheHillsIsLevelAcrossAndTheCarSitsLevelOnIt) {
    // worlds/hills.toml's rolling hills east of x = 160 m (grades up to about 30 %), with a road
    // laid over them in code: across its width the road is level, and an ODE car parked on it
    // stands with no roll, every wheel on the ground.
    vde::WorldSettings w = vde::load_world(vde::test::repo_path("worlds/hills.toml"));
    Road r;
    r.name = "hill road";
    r.x_m = {170.0, 230.0, 290.0, 350.0};
    r.y_m = {-150.0, -80.0, -120.0, -40.0};
    r.width_m = 8.0;
    r.shoulder_m = 5.0;
    r.height_smoothing_m = 40.0;
    w.roads.push_back(r);
    vde::validate_world(w);
    const vde::core::HeightGrid before = vde::core::HeightGrid::terrain_of(w);
    const vde::core::HeightGrid grid = vde::core::HeightGrid::from_world(w);
    const RoadNetwork net({r});
    double worst_cross = 0.0, worst_terrain_cross = 0.0;
    for (const auto& p : net.road(0).samples()) {
        if (p.s_m < 10.0 || p.s_m > net.road(0).length_m() - 10.0) continue;
        // 3.9 m either side of the centre, across the tangent: just inside the paved edges.
        const double nx = -p.tangent_y, ny = p.tangent_x;
        const double e = 3.9;
        worst_cross = std::max(worst_cross, std::abs(grid.height(p.x_m + e * nx, p.y_m + e * ny) -
                                                     grid.height(p.x_m - e * nx, p.y_m - e * ny)));
        worst_terrain_cross = std::max(worst_terrain_cross, std::abs(before.height(p.x_m + e * nx, p.y_m + e * ny) -
                                                                     before.height(p.x_m - e * nx, p.y_m - e * ny)));
    }
    std::printf("[measured] hill road: height difference across 7.8 m of pavement at most %.4f m (the hills there: %.3f m)\n",
                worst_cross, worst_terrain_cross);
    // A straight road is exactly level across (the slope test above); on these bends the grid's
    // triangles interpolate the road's grade between vertices a few metres apart along it, which
    // leaves a crossfall well under 1 % (a real road is built with about 2 % for drainage).
    EXPECT_LT(worst_cross / 7.8, 0.01);
    EXPECT_GT(worst_terrain_cross, 0.3); // the test means something: the hills do slope across the road

    // Parked on the road half way along, heading along it.
    const auto& mid = net.road(0).samples()[net.road(0).samples().size() / 2];
    vde::Simulation sim(w);
    const double yaw = std::atan2(mid.tangent_y, mid.tangent_x);
    const vde::VehicleId id = sim.add_vehicle(vde::test::shipped_vehicle("corvette_c5"),
                                              {{mid.x_m, mid.y_m, grid.height(mid.x_m, mid.y_m)}, yaw});
    sim.set_inputs(id, {.brake = 1.0, .gear = 0});
    vde::test::run_until(sim, 2.0);
    const vde::VehicleState st = sim.state(id);
    for (const vde::WheelState& ws : st.wheels) EXPECT_TRUE(ws.in_contact);
    // Roll from the quaternion: the body's left axis has no vertical part on a level cross-section.
    const vde::Quat q = st.orientation;
    const double left_z = 2.0 * (q.y * q.z + q.w * q.x);
    std::printf("[measured] car parked on the hill road: roll %.3f deg\n", std::asin(left_z) * 180.0 / pi);
    EXPECT_LT(std::abs(std::asin(left_z)), 0.5 * pi / 180.0);
}

TEST(RoadScatter, ScatteredObjectsKeepOffThePavement) {
    // A wood scattered over a road: no tree's footprint reaches the pavement, and the same file
    // scattered without the road has trees there (so the road really removed them).
    vde::test::TempDir dir;
    const std::string base = R"(name = "wood and road"
[terrain]
kind = "plane"
base_height_m = 0.0
slope_grade = 0.0
[environment]
gravity_m_s2 = 9.81
air_density_kg_m3 = 1.225
friction_scale = 1.0
body_friction = 0.5
[[materials]]
name = "wood"
friction = 0.6
restitution = 0.1
[[scatter]]
shape = "tree"
radius_m = 0.3
height_m = 6.0
crown_radius_m = 2.5
material = "wood"
region_m = [-100.0, -100.0, 100.0, 100.0]
density_per_ha = 40.0
size_jitter = 0.0
keep_out_m = 0.0
seed = 3
)";
    const std::string road = R"([[surfaces]]
name = "dry_asphalt"
grip_scale = 1.0
rolling_resistance = 0.0
class = "asphalt"
[[roads]]
name = "through the wood"
closed = false
points = [[-120.0, -30.0], [0.0, 10.0], [120.0, -30.0]]
width_m = 8.0
shoulder_m = 2.0
height_smoothing_m = 0.0
surface = "dry_asphalt"
)";
    const vde::WorldSettings with = vde::load_world(dir.write("with.toml", base + road));
    const vde::WorldSettings without = vde::load_world(dir.write("without.toml", base));
    const RoadNetwork net(with.roads);
    int on_pavement_without = 0;
    for (const vde::WorldObject& o : without.objects) on_pavement_without += net.on_road(o.x_m, o.y_m, o.radius_m);
    for (const vde::WorldObject& o : with.objects) EXPECT_GT(net.distance_to_road(o.x_m, o.y_m), o.radius_m);
    std::printf("[measured] scatter over a road: %zu trees with it, %zu without (%d of those on the pavement)\n",
                with.objects.size(), without.objects.size(), on_pavement_without);
    EXPECT_GT(on_pavement_without, 0);
    // Dropped, not redrawn: at least those, and no more than the trees whose footprint (the
    // scatter's, a crown's radius for a tree) reaches the pavement.
    EXPECT_LE(with.objects.size() + static_cast<std::size_t>(on_pavement_without), without.objects.size());
    EXPECT_GT(with.objects.size(), without.objects.size() * 8 / 10);
}
