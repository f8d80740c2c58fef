// A world road as the AI's path: the default world's loop, an ellipse of semi-axes 250 m and
// 180 m through 24 control points, against Ramanujan's perimeter of that ellipse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "support/fixtures.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"

namespace vde {
namespace {

TEST(AiRoadPath, TheDefaultWorldsLoopIsAClosedPathOfTheEllipsesLength) {
    const WorldSettings w = load_world(test::repo_path("worlds/countryside.toml"));
    const DrivePath p = road_path(w, "loop");
    EXPECT_TRUE(p.closed());
    EXPECT_EQ(p.width_m(), 8.0);
    const double a = 250.0, b = 180.0;
    const double ramanujan = std::numbers::pi * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
    EXPECT_NEAR(p.length_m(), ramanujan, 0.05 * ramanujan);
    // It passes through the start, (0, 0), where the demo puts the car.
    const PathLocation at = p.locate({0.0, 0.0});
    EXPECT_LT(std::abs(at.offset_m), 0.5);
}

TEST(AiRoadPath, AnUnknownRoadNamesTheOnesThereAre) {
    const WorldSettings w = load_world(test::repo_path("worlds/countryside.toml"));
    try {
        (void)road_path(w, "ring");
        ADD_FAILURE() << "an unknown road was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("\"loop\""), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace vde
