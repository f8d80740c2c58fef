// The world objects' meshes (issue 11), without a window: each generator's size and triangle
// count, the hulls the physics shares (the rock's icosahedron at its exact extents, the cone's
// 12 sides, the ramp's lip height), the colour rule, and the chunked batches of static objects.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "object_batches.hpp"
#include "object_meshes.hpp"
#include "object_renderer.hpp"
#include "object_style.hpp"

using namespace drive;

namespace {

constexpr V3 red{1, 0, 0}, blue{0, 0, 1};

std::size_t triangles(const MeshData& m) { return m.indices.size() / 3; }

bool indices_valid(const MeshData& m) {
    return m.indices.size() % 3 == 0 &&
           std::all_of(m.indices.begin(), m.indices.end(), [&](std::uint32_t i) { return i < m.vertices.size(); });
}

vde::WorldObject object(vde::ObjectShape shape) {
    vde::WorldObject o;
    o.shape = shape;
    o.size_x_m = 2.0, o.size_y_m = 1.0, o.size_z_m = 0.5;
    o.radius_m = 0.3, o.height_m = 3.0, o.crown_radius_m = 2.0;
    return o;
}

} // namespace

TEST(DemoObjectMeshes, TheRockIsTheIcosahedronAtExactlyItsSize) {
    const MeshData m = rock_mesh(3.0, 2.0, 1.2, red);
    EXPECT_EQ(triangles(m), 20u);
    EXPECT_TRUE(indices_valid(m));
    EXPECT_NEAR(m.size().x, 3.0, 1e-5);
    EXPECT_NEAR(m.size().y, 2.0, 1e-5);
    EXPECT_NEAR(m.size().z, 1.2, 1e-5);
    EXPECT_NEAR(m.min.z, 0.0, 1e-6); // standing on the ground
    EXPECT_NEAR(m.min.x + m.max.x, 0.0, 1e-6);
    // 12 distinct corners, as an icosahedron has.
    std::set<std::tuple<float, float, float>> corners;
    for (const MeshVertex& v : m.vertices) corners.insert({v.position.x, v.position.y, v.position.z});
    EXPECT_EQ(corners.size(), 12u);
    // Flat-shaded and convex: every face's normal points away from the centre.
    const V3 centre{0, 0, 0.6f};
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const MeshVertex& a = m.vertices[m.indices[t]];
        EXPECT_GT(dot(a.normal, a.position - centre), 0.0f);
    }
}

TEST(DemoObjectMeshes, TheRampRisesAlongXToItsLip) {
    const MeshData m = ramp_mesh(4.0, 3.0, 0.6, red, blue);
    EXPECT_TRUE(indices_valid(m));
    EXPECT_EQ(triangles(m), 4u * 2u + 2u); // underside, slope, its end, the lip, two sides
    EXPECT_NEAR(m.size().x, 4.0, 1e-6);
    EXPECT_NEAR(m.size().y, 3.0, 1e-6);
    EXPECT_NEAR(m.max.z, 0.6, 1e-6);
    EXPECT_NEAR(m.min.z, 0.0, 1e-6);
    // The top surface's height at each end: 0 at -x, the full height only at the +x lip.
    for (const MeshVertex& v : m.vertices) {
        if (v.position.x < -1.99f) {
            EXPECT_NEAR(v.position.z, 0.0f, 1e-6);
        }
        if (v.position.z > 0.59f) {
            EXPECT_NEAR(v.position.x, 2.0f, 1e-6);
        }
        // Every point is on or under the slope z = h (x + a) / length.
        EXPECT_LE(v.position.z, 0.6f * (v.position.x + 2.0f) / 4.0f + 1e-5f);
    }
    // The lip is in the accent colour: a driver sees where the ramp ends.
    const bool lip_marked = std::any_of(m.vertices.begin(), m.vertices.end(), [](const MeshVertex& v) {
        return v.position.x > 1.99f && v.position.z > 0.59f && v.colour.z == 1.0f;
    });
    EXPECT_TRUE(lip_marked);
}

TEST(DemoObjectMeshes, TheConeHasTwelveSidesAndItsSize) {
    const MeshData m = cone_object_mesh(0.18, 0.75, red, blue);
    EXPECT_TRUE(indices_valid(m));
    EXPECT_NEAR(m.max.z, 0.75, 1e-6);
    EXPECT_NEAR(m.min.z, 0.0, 1e-6);
    EXPECT_NEAR(m.max.x, 0.18, 1e-6); // a vertex at angle 0
    // Three stacked bands of 12 sides (the top one ends at the apex: one triangle a side), and
    // the 12-sided base.
    EXPECT_EQ(triangles(m), std::size_t(12 * 2 + 12 * 2 + 12 + 12));
    // Its side vertices lie on 12 directions only.
    std::set<int> angles;
    for (const MeshVertex& v : m.vertices)
        if (std::hypot(v.position.x, v.position.y) > 1e-4f)
            angles.insert(int(std::lround(std::atan2(v.position.y, v.position.x) * 180.0 / 3.14159265358979) + 360) % 360);
    EXPECT_EQ(angles.size(), std::size_t(cone_segments));
    // The band of the accent colour is the middle fifth of the height; the rest is the main colour.
    int band = 0;
    for (const MeshVertex& v : m.vertices) {
        if (v.colour.z == 1.0f) {
            ++band;
            EXPECT_GE(v.position.z, 0.40f * 0.75f - 1e-6f);
            EXPECT_LE(v.position.z, 0.60f * 0.75f + 1e-6f);
        } else {
            EXPECT_EQ(v.colour.x, 1.0f);
        }
    }
    EXPECT_EQ(band, 2 * (cone_segments + 1));
}

TEST(DemoObjectMeshes, TreesHaveATrunkAndACrownOfTheirSize) {
    const V3 bark{0.4f, 0.2f, 0.1f}, leaves{0.1f, 0.5f, 0.1f};
    const MeshData round = tree_mesh(0.25, 4.0, 2.5, false, bark, leaves);
    EXPECT_TRUE(indices_valid(round));
    EXPECT_EQ(triangles(round), std::size_t(2 * trunk_segments + 80)); // tube + icosphere of one subdivision
    EXPECT_NEAR(round.max.z, 4.0 + 2.5, 1e-5);                        // the crown centred on the trunk's top
    EXPECT_NEAR(round.size().x, 5.0, 0.02);                           // the crown is the widest part
    float trunk_top = 0, crown_bottom = 100;
    for (const MeshVertex& v : round.vertices) {
        if (v.colour.x == bark.x) trunk_top = std::max(trunk_top, v.position.z);
        if (v.colour.y == leaves.y) crown_bottom = std::min(crown_bottom, v.position.z);
    }
    EXPECT_NEAR(trunk_top, 4.0, 1e-6);
    EXPECT_NEAR(crown_bottom, 1.5, 1e-5);
    const MeshData conifer = tree_mesh(0.25, 4.0, 2.5, true, bark, leaves);
    EXPECT_TRUE(indices_valid(conifer));
    EXPECT_NEAR(conifer.max.z, 6.5, 1e-5); // no taller than the round one: inside the same sphere
    EXPECT_NEAR(conifer.size().x, 5.0, 0.02);
    EXPECT_EQ(triangles(conifer), std::size_t(2 * trunk_segments + 2 * (10 + 10)));
    // Far away: a quarter of the crown, inside the same sphere (the icosahedron's top vertices
    // are 85 % of the way to its pole).
    const MeshData far = tree_mesh(0.25, 4.0, 2.5, false, bark, leaves, Detail::coarse);
    EXPECT_EQ(triangles(far), std::size_t(2 * 4 + 20));
    EXPECT_LE(far.max.z, round.max.z + 1e-5);
    EXPECT_GT(far.max.z, 4.0 + 0.85 * 2.5);
    EXPECT_NEAR(far.min.z, 0.0, 1e-6);
}

TEST(DemoObjectMeshes, EveryShapeIsItsSizeStandingOnItsBase) {
    using S = vde::ObjectShape;
    for (S shape : {S::box, S::cylinder, S::sphere, S::cone, S::tree, S::rock, S::ramp}) {
        SCOPED_TRACE(static_cast<int>(shape));
        const vde::WorldObject o = object(shape);
        const MeshData m = object_mesh(o, object_colours(o, {}));
        ASSERT_FALSE(m.indices.empty());
        EXPECT_TRUE(indices_valid(m));
        EXPECT_NEAR(m.min.z, 0.0, 1e-5);
        const double height = shape == S::box || shape == S::rock || shape == S::ramp ? o.size_z_m
                              : shape == S::sphere                                   ? 2 * o.radius_m
                              : shape == S::tree                                     ? o.height_m + o.crown_radius_m
                                                                                     : o.height_m;
        EXPECT_NEAR(m.max.z, height, 1e-3 * height + 1e-5);
    }
    const MeshData sphere = object_mesh(object(S::sphere), {red, red});
    EXPECT_EQ(triangles(sphere), 320u);
    EXPECT_NEAR(sphere.size().x, 0.6, 0.01);
}

TEST(DemoObjectStyle, MaterialsAndShapesChooseTheColours) {
    V3 c;
    EXPECT_TRUE(material_colour("Old_Brick", c));
    EXPECT_GT(c.x, c.y + 0.2f); // brick red
    EXPECT_FALSE(material_colour("unobtainium", c));
    vde::WorldObject house = object(vde::ObjectShape::box);
    house.size_x_m = 8, house.size_y_m = 6, house.size_z_m = 5;
    EXPECT_TRUE(is_building(house));
    const ObjectColours h = object_colours(house, {});
    EXPECT_NE(h.main.x, h.accent.x); // a roof of its own colour
    vde::WorldObject crate = object(vde::ObjectShape::box);
    crate.mass_kg = 20;
    EXPECT_FALSE(is_building(crate));
    const std::vector<vde::Material> stone{{"granite_stone", 0.8, 0.1}};
    vde::WorldObject wall = object(vde::ObjectShape::box);
    EXPECT_TRUE(material_colour("granite_stone", c));
    EXPECT_EQ(object_colours(wall, stone).main.x, c.x);
    // A traffic cone is orange whatever its material says.
    vde::WorldObject cone = object(vde::ObjectShape::cone);
    EXPECT_GT(object_colours(cone, stone).main.x, 0.9f);
    // About a third of a forest are conifers, the same ones every time.
    int conifers = 0;
    for (int i = 0; i < 3000; ++i) {
        vde::WorldObject t = object(vde::ObjectShape::tree);
        t.x_m = 0.37 * i, t.y_m = -1.3 * i;
        conifers += is_conifer(t);
        EXPECT_EQ(is_conifer(t), is_conifer(t));
    }
    EXPECT_NEAR(conifers, 1000, 120);
}

TEST(DemoObjectBatches, StaticObjectsAreMergedByChunkAndPropsKeptApart) {
    vde::WorldSettings world;
    for (int i = 0; i < 100; ++i) {
        vde::WorldObject t = object(vde::ObjectShape::tree);
        t.x_m = -150.0 + 3.0 * i; // across five 64 m chunks
        t.y_m = 10.0;
        world.objects.push_back(t);
    }
    vde::WorldObject cone = object(vde::ObjectShape::cone);
    cone.mass_kg = 3.0;
    cone.x_m = 5.0;
    world.objects.push_back(cone);
    vde::WorldObject missing = object(vde::ObjectShape::mesh);
    missing.mesh = "/nonexistent/statue.obj";
    world.objects.push_back(missing);
    const auto ground = [&](int id) { return placed_state(world.objects[static_cast<std::size_t>(id)], 2.0); };
    const ObjectBatches b = build_object_batches(world, ground, 64.0);
    ASSERT_EQ(b.chunks.size(), 6u); // x from -150 to 147 m: cells -3 .. 2 of 64 m, all in one row
    ASSERT_EQ(b.props.size(), 1u);
    EXPECT_EQ(b.props[0].object_id, 100);
    EXPECT_NEAR(b.props[0].bound_radius_m, 3.0, 1e-5); // the apex is the farthest point
    ASSERT_EQ(b.warnings.size(), 1u);
    EXPECT_NE(b.warnings[0].find("statue.obj"), std::string::npos);
    std::size_t tris = 0;
    for (const StaticChunk& c : b.chunks) {
        tris += triangles(c.mesh);
        EXPECT_GE(c.mesh.min.z, 2.0f - 1e-5f); // placed on the ground the pose gives
        EXPECT_LE(c.mesh.max.x - c.mesh.min.x, 64.0f + 5.0f); // one cell and a crown's overhang
    }
    EXPECT_EQ(tris, b.static_triangles);
    std::size_t expected = 0;
    for (int i = 0; i < 100; ++i) {
        const vde::WorldObject& t = world.objects[static_cast<std::size_t>(i)];
        expected += triangles(object_mesh(t, object_colours(t, {})));
    }
    EXPECT_EQ(tris, expected);
}

TEST(DemoObjectBatches, PlacementTurnsByYawAboutTheBaseCentre) {
    vde::WorldObject o = object(vde::ObjectShape::box);
    o.x_m = 10, o.y_m = -4, o.z_m = 0.5, o.yaw_rad = 1.5707963267948966;
    const vde::ObjectState s = placed_state(o, 3.0);
    EXPECT_DOUBLE_EQ(s.position_m.z, 3.5);
    const V3 x_axis = transform_point(object_transform(s), {1, 0, 0});
    EXPECT_NEAR(x_axis.x, 10.0f, 1e-5);
    EXPECT_NEAR(x_axis.y, -3.0f, 1e-5); // +x of the object points north after a quarter turn
    EXPECT_NEAR(x_axis.z, 3.5f, 1e-5);
    EXPECT_FALSE(s.dynamic);
}

TEST(DemoObjectCulling, ABoxBehindTheCameraOrBesideTheViewIsCulled) {
    const M4 vp = perspective(1.0f, 1.5f, 0.1f, 1000.0f) * look_at({0, 0, 2}, {0, 10, 2}, {0, 0, 1});
    EXPECT_TRUE(box_in_view(vp, {-1, 20, 0}, {1, 22, 3}));    // ahead
    EXPECT_FALSE(box_in_view(vp, {-1, -22, 0}, {1, -20, 3})); // behind
    EXPECT_FALSE(box_in_view(vp, {200, 20, 0}, {202, 22, 3})); // far to the right of a 1 rad view
    EXPECT_TRUE(box_in_view(vp, {-50, -5, -1}, {50, 5, 5}));   // around the eye
}
