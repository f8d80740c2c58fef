// [[materials]], [[objects]] and [[scatter]] in world files: what they load into, and a clear
// error (file, line, key, what was expected) for every kind of mistake.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/temp_dir.hpp"
#include "vde/files.hpp"

namespace vde {
namespace {

const std::string head = R"(name = "objects"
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
name = "concrete"
friction = 0.8
restitution = 0.1

[[materials]]
name = "plastic"
friction = 0.4
restitution = 0.3
)";

struct Loaded {
    WorldSettings world;
    std::string error_key;
    int error_line = -1;
    std::string error;
};

Loaded load(const std::string& body) {
    test::TempDir dir;
    const std::string file = dir.write("w.toml", head + body);
    Loaded r;
    try {
        r.world = load_world(file);
    } catch (const FileError& e) {
        r.error_key = e.key();
        r.error_line = e.line();
        r.error = e.what();
        EXPECT_EQ(e.file(), file);
    }
    return r;
}

int line_of_last_body_line(const std::string& body) {
    int lines = 0;
    for (char c : head + body) lines += c == '\n';
    return lines; // the body ends with a newline, so this is the last line's number
}

TEST(WorldObjectsFile, LoadsEveryShapeWithItsMaterial) {
    const Loaded r = load(R"(
[[objects]]
shape = "box"
name = "barn"
x_m = 10.0
y_m = -5.0
yaw_deg = 90.0
size_x_m = 8.0
size_y_m = 6.0
size_z_m = 4.0
material = "concrete"

[[objects]]
shape = "cone"
x_m = 3.0
y_m = 1.0
radius_m = 0.15
height_m = 0.7
mass_kg = 4.5
material = "plastic"

[[objects]]
shape = "tree"
x_m = 30.0
y_m = 30.0
radius_m = 0.3
height_m = 6.0
crown_radius_m = 2.5
material = "concrete"

[[objects]]
shape = "ramp"
x_m = 50.0
y_m = 0.0
z_m = 0.0
size_x_m = 6.0
size_y_m = 4.0
size_z_m = 1.0
material = "concrete"
)");
    ASSERT_TRUE(r.error.empty()) << r.error;
    ASSERT_EQ(r.world.materials.size(), 2u);
    EXPECT_EQ(r.world.materials[1].name, "plastic");
    EXPECT_EQ(r.world.materials[1].restitution, 0.3);
    ASSERT_EQ(r.world.objects.size(), 4u);
    const WorldObject& barn = r.world.objects[0];
    EXPECT_EQ(barn.shape, ObjectShape::box);
    EXPECT_EQ(barn.name, "barn");
    EXPECT_NEAR(barn.yaw_rad, std::acos(-1.0) / 2.0, 1e-12);
    EXPECT_EQ(barn.size_z_m, 4.0);
    EXPECT_EQ(barn.material, 0);
    EXPECT_EQ(barn.mass_kg, 0.0); // static
    EXPECT_EQ(r.world.objects[1].mass_kg, 4.5);
    EXPECT_EQ(r.world.objects[1].material, 1);
    EXPECT_EQ(r.world.objects[2].crown_radius_m, 2.5);
    EXPECT_EQ(r.world.objects[3].shape, ObjectShape::ramp);
    EXPECT_NO_THROW(validate_world(r.world));
}

const std::string wood = R"(
[[scatter]]
shape = "tree"
radius_m = 0.3
height_m = 6.0
crown_radius_m = 2.5
material = "concrete"
region_m = [-200.0, -200.0, 200.0, 200.0]
density_per_ha = 10.0
size_jitter = 0.2
keep_out_m = 40.0
seed = 7
)";

TEST(WorldObjectsFile, ScatterIsDeterministicKeepsOutOfTheStartAndFollowsItsDensity) {
    const Loaded a = load(wood), b = load(wood);
    ASSERT_TRUE(a.error.empty()) << a.error;
    // 16 ha at 10 per hectare: 160 candidates, of which those within 40 m (+ crown) of the start
    // go: the expected share is the keep-out circle's area over the region's.
    const double expected = 160.0 * (1.0 - std::acos(-1.0) * 42.5 * 42.5 / (400.0 * 400.0));
    EXPECT_NEAR(static_cast<double>(a.world.objects.size()), expected, 0.1 * expected);
    ASSERT_EQ(a.world.objects.size(), b.world.objects.size());
    for (std::size_t k = 0; k < a.world.objects.size(); ++k) {
        const WorldObject& o = a.world.objects[k];
        EXPECT_EQ(o.x_m, b.world.objects[k].x_m);
        EXPECT_EQ(o.radius_m, b.world.objects[k].radius_m);
        EXPECT_GE(std::hypot(o.x_m, o.y_m), 40.0 + o.crown_radius_m);
        EXPECT_GE(o.x_m, -200.0);
        EXPECT_LE(o.x_m, 200.0);
        EXPECT_GE(o.crown_radius_m, 2.5 * 0.8 - 1e-12);
        EXPECT_LE(o.crown_radius_m, 2.5 * 1.2 + 1e-12);
    }
    std::string other = wood;
    other.replace(other.find("seed = 7"), 8, "seed = 8");
    const Loaded c = load(other);
    EXPECT_NE(c.world.objects.front().x_m, a.world.objects.front().x_m);
}

struct BadCase {
    const char* what;
    std::string body;
    const char* key;
    const char* says;
};

TEST(WorldObjectsFile, EveryMistakeNamesTheFileTheLineAndTheKey) {
    const std::string cone = "\n[[objects]]\nshape = \"cone\"\nx_m = 1.0\ny_m = 1.0\nradius_m = 0.15\nheight_m = 0.7\n";
    const BadCase cases[] = {
        {"unknown shape", "\n[[objects]]\nshape = \"pyramid\"\n", "objects[1].shape", "expected one of"},
        {"unknown material", cone + "material = \"glass\"\n", "objects[1].material", "concrete"},
        {"another shape's key", cone + "size_x_m = 1.0\nmaterial = \"plastic\"\n", "objects[1].size_x_m", "other shapes"},
        {"a moving tree", wood.substr(0, 0) + "\n[[objects]]\nshape = \"tree\"\nx_m = 1.0\ny_m = 1.0\nradius_m = 0.3\n"
                                               "height_m = 6.0\ncrown_radius_m = 2.0\nmaterial = \"concrete\"\nmass_kg = 100.0\n",
         "objects[1].mass_kg", "always static"},
        {"a negative radius", "\n[[objects]]\nshape = \"cone\"\nx_m = 1.0\ny_m = 1.0\nradius_m = -0.15\n",
         "objects[1].radius_m", "out of range"},
        {"a typo", cone + "material = \"plastic\"\nmas_kg = 4.0\n", "objects[1].mas_kg", "unknown key"},
        {"a restitution above 1", "\n[[materials]]\nname = \"rubber\"\nfriction = 1.0\nrestitution = 1.5\n",
         "materials[3].restitution", "out of range"},
        {"a material twice", "\n[[materials]]\nname = \"plastic\"\nfriction = 1.0\nrestitution = 0.5\n",
         "materials[3].name", "twice"},
        {"a missing mesh", "\n[[objects]]\nshape = \"mesh\"\nx_m = 1.0\ny_m = 1.0\nmesh = \"nowhere.obj\"\n",
         "objects[1].mesh", "cannot find"},
        {"a scattered position", "\n[[scatter]]\nshape = \"cone\"\nx_m = 3.0\n", "scatter[1].x_m", "region_m"},
        {"an empty region", "\n[[scatter]]\nshape = \"cone\"\nradius_m = 0.1\nheight_m = 0.5\nmaterial = \"plastic\"\n"
                            "region_m = [10.0, 0.0, 0.0, 10.0]\n",
         "scatter[1].region_m", "x_max > x_min"},
        {"too many objects", "\n[[scatter]]\nshape = \"cone\"\nradius_m = 0.1\nheight_m = 0.5\nmaterial = \"plastic\"\n"
                             "region_m = [-10000.0, -10000.0, 10000.0, 10000.0]\ndensity_per_ha = 100.0\n"
                             "size_jitter = 0.0\nkeep_out_m = 0.0\nseed = 1\n",
         "scatter[1].density_per_ha", "at most 100000"},
    };
    for (const BadCase& c : cases) {
        const Loaded r = load(c.body);
        EXPECT_EQ(r.error_key, c.key) << c.what << ": " << r.error;
        EXPECT_NE(r.error.find(c.says), std::string::npos) << c.what << ": " << r.error;
        EXPECT_GT(r.error_line, 0) << c.what;
        EXPECT_LE(r.error_line, line_of_last_body_line(c.body)) << c.what;
    }
}

// A 2 m cube as an OBJ, z up, its base on z = 0.
const char* cube_obj = R"(v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
v -1 -1 2
v 1 -1 2
v 1 1 2
v -1 1 2
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
)";

TEST(WorldObjectsFile, AMeshObjectIsReadAndABrokenOneIsAClearError) {
    test::TempDir dir;
    dir.write("meshes/cube.obj", cube_obj);
    dir.write("meshes/broken.obj", "this is not a mesh\n");
    const std::string mesh = "\n[[objects]]\nshape = \"mesh\"\nx_m = 10.0\ny_m = 0.0\nmesh_scale = 2.0\nmaterial = \"concrete\"\n";
    const std::string good = dir.write("good.toml", head + mesh + "mesh = \"meshes/cube.obj\"\n");
    const WorldSettings w = load_world(good);
    ASSERT_EQ(w.objects.size(), 1u);
    EXPECT_EQ(w.objects[0].mesh, (dir.path() / "meshes/cube.obj").lexically_normal().string());
    EXPECT_EQ(w.objects[0].mesh_scale, 2.0);
    const std::string bad = dir.write("bad.toml", head + mesh + "mesh = \"meshes/broken.obj\"\n");
    try {
        load_world(bad);
        ADD_FAILURE() << "a broken mesh was accepted";
    } catch (const FileError& e) {
        EXPECT_EQ(e.key(), "objects[1].mesh");
        EXPECT_NE(std::string(e.what()).find("cannot read the mesh"), std::string::npos) << e.what();
        EXPECT_GT(e.line(), 0);
    }
}

TEST(WorldObjectsFile, SettingsBuiltInCodeMeetTheSameRules) {
    Loaded r = load("");
    ASSERT_TRUE(r.error.empty());
    WorldSettings w = r.world;
    WorldObject o;
    o.shape = ObjectShape::tree;
    o.radius_m = 0.3;
    o.height_m = 5.0;
    o.crown_radius_m = 2.0;
    o.mass_kg = 10.0;
    w.objects.push_back(o);
    try {
        validate_world(w);
        ADD_FAILURE() << "a moving tree was accepted";
    } catch (const FileError& e) {
        EXPECT_EQ(e.key(), "objects[1].mass_kg");
    }
    w.objects.back().mass_kg = 0.0;
    w.objects.back().material = 5;
    try {
        validate_world(w);
        ADD_FAILURE() << "a material index past the list was accepted";
    } catch (const FileError& e) {
        EXPECT_EQ(e.key(), "objects[1].material");
    }
}

} // namespace
} // namespace vde
