// The dented body (issue 13): the shipped Corvette mesh, deformed by the crush a state reports,
// moves in by the crush at the zone's face, is untouched past the fall-off, never folds over
// itself, and an undamaged car's mesh stays exactly as loaded. The HUD names the damage.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "body_deformation.hpp"
#include "car_meshes.hpp"
#include "damage_text.hpp"
#include "vde/files.hpp"

using namespace drive;

namespace {

vde::VehicleSettings corvette() { return vde::load_vehicle(VDE_SOURCE_DIR "/vehicles/corvette_c5.toml"); }

vde::VehicleState crushed(const vde::VehicleSettings& car, vde::CrushSide side, double depth) {
    vde::VehicleState s;
    s.crush.resize(car.crush_zones.size());
    for (std::size_t k = 0; k < car.crush_zones.size(); ++k)
        if (car.crush_zones[k].side == side) s.crush[k] = {depth, depth};
    return s;
}

TEST(DemoDeformation, TheFrontFaceMovesInByTheCrushAndFadesOutBehindIt) {
    const vde::VehicleSettings car = corvette();
    const CarMeshes meshes = load_car_meshes(car);
    const double c = 0.30;
    MeshData dented;
    deform_body(meshes.body, car, body_dents(car, crushed(car, vde::CrushSide::front, c)), dented);
    ASSERT_EQ(dented.vertices.size(), meshes.body.vertices.size());
    const double face = car.front_axle().position_x_m + car.body.front_overhang_m;
    const double fall = dent_falloff_m(c);
    int far = 0;
    for (std::size_t i = 0; i < dented.vertices.size(); ++i) {
        const V3 a = meshes.body.vertices[i].position, b = dented.vertices[i].position;
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.z, b.z);
        const double u = face - a.x; // how far behind the undamaged face
        if (u <= 0.0) {
            EXPECT_NEAR(a.x - b.x, c, 1e-5);
        } else if (u >= fall) {
            EXPECT_EQ(a.x, b.x);
            ++far;
        } else {
            EXPECT_GT(a.x - b.x, 0.0);
            EXPECT_LT(a.x - b.x, c);
        }
    }
    // The mesh reaches the file's front (docs/meshes.md), and most of it lies behind the dent.
    EXPECT_GT(far, static_cast<int>(dented.vertices.size() / 2));
    EXPECT_NEAR(dented.max.x, meshes.body.max.x - c, 0.02);
}

TEST(DemoDeformation, TheMapNeverFoldsAVertexPastTheOneBehindIt) {
    const vde::VehicleSettings car = corvette();
    // A dense line of points along x through the front: order along x must survive any depth up
    // to the zone's limit.
    MeshData line;
    for (int i = 0; i <= 2000; ++i) line.vertices.push_back({{float(-1.0 + 2.0 * i / 2000.0), 0, 0.5f}, {}, {}});
    for (double c : {0.01, 0.1, 0.3, 0.6}) {
        MeshData out;
        deform_body(line, car, {{vde::CrushSide::front, c}}, out);
        for (std::size_t i = 1; i < out.vertices.size(); ++i)
            ASSERT_GT(out.vertices[i].position.x, out.vertices[i - 1].position.x) << "depth " << c << " at " << i;
    }
}

TEST(DemoDeformation, AnUndamagedOrZonelessCarKeepsItsMeshAndTheHudSaysNothing) {
    vde::VehicleSettings car = corvette();
    const CarMeshes meshes = load_car_meshes(car);
    MeshData out;
    deform_body(meshes.body, car, body_dents(car, crushed(car, vde::CrushSide::front, 0.0)), out);
    for (std::size_t i = 0; i < out.vertices.size(); ++i)
        ASSERT_EQ(out.vertices[i].position.x, meshes.body.vertices[i].position.x);
    // A drop-in car with no crush zones in its file: a state without crush gives no dent.
    car.crush_zones.clear();
    vde::VehicleState s;
    EXPECT_TRUE(body_dents(car, s).empty());
    EXPECT_EQ(damage_text(car, s), "");
}

TEST(DemoDeformation, TheHudNamesEachDamage) {
    const vde::VehicleSettings car = corvette();
    vde::VehicleState s = crushed(car, vde::CrushSide::front, 0.21);
    s.wheels.resize(4);
    for (int i = 0; i < 4; ++i) s.wheels[static_cast<std::size_t>(i)].axle = i / 2;
    s.wheels[0].toe_offset_rad = 1.5 * 3.14159265358979 / 180.0;
    s.wheels[1].tyre_flat = true;
    s.wheels[0].steering_broken = true;
    s.engine_limp = true;
    const std::string t = damage_text(car, s);
    EXPECT_NE(t.find("front dented 0.21 m"), std::string::npos) << t;
    EXPECT_NE(t.find("FL bent: toe +1.5"), std::string::npos) << t;
    EXPECT_NE(t.find("FR flat tyre"), std::string::npos) << t;
    EXPECT_NE(t.find("FL steering broken"), std::string::npos) << t;
    EXPECT_NE(t.find("engine in limp mode"), std::string::npos) << t;
    EXPECT_NE(t.find("K repairs"), std::string::npos) << t;
}

} // namespace
