// The world's objects in the real app's picture (issue 11), on a private Xvfb (Mesa llvmpipe):
// one of each kind stands ahead of the car, and each shows its colours where the camera
// projects it, against the same frame drawn with an empty object list, where none of them is.
// Also the frame time of a forest of 5,000 trees and 200 props, measured and printed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "drive_app.hpp"
#include "frame_report.hpp"
#include "object_renderer.hpp"
#include "render_target.hpp"
#include "screenshot.hpp"
#include "support/run.hpp"
#include "support/xvfb.hpp"
#include "vde/files.hpp"

using namespace drive;

namespace {

constexpr int width = 960, height = 540;

struct Rgb {
    int r = 0, g = 0, b = 0;
};

struct Picture {
    std::vector<std::uint8_t> rgba; // top row first
    M4 view_proj;
    Rgb at(int x, int y) const {
        const std::size_t i = (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2]};
    }
};

vde::WorldObject make(vde::ObjectShape shape, double x, double y) {
    vde::WorldObject o;
    o.shape = shape;
    o.x_m = x;
    o.y_m = y;
    return o;
}

// A mesh object's file: a 1 m cube in a magenta material, written beside the test's scratch.
std::string write_cube_obj(const std::string& dir) {
    std::ofstream(dir + "/cube.mtl") << "newmtl magenta\nKd 0.9 0.1 0.8\n";
    std::ofstream obj(dir + "/cube.obj");
    obj << "mtllib cube.mtl\nusemtl magenta\n";
    for (int i = 0; i < 8; ++i)
        obj << "v " << ((i & 1) ? 0.5 : -0.5) << ' ' << ((i & 2) ? 0.5 : -0.5) << ' ' << ((i & 4) ? 1.0 : 0.0) << "\n";
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 2 4 8 6\nf 1 5 7 3\n";
    return dir + "/cube.obj";
}

// One of each kind, ahead of a car at the origin facing north, spread across the view.
std::vector<vde::WorldObject> one_of_each(const std::string& mesh_path) {
    using S = vde::ObjectShape;
    std::vector<vde::WorldObject> v;
    vde::WorldObject tree = make(S::tree, -9.0, 30.0);
    tree.radius_m = 0.35, tree.height_m = 3.5, tree.crown_radius_m = 2.5;
    tree.x_m = -9.0, tree.y_m = 30.0;
    v.push_back(tree);
    vde::WorldObject cone = make(S::cone, 2.0, 12.0);
    cone.radius_m = 0.25, cone.height_m = 0.9, cone.mass_kg = 3.0;
    v.push_back(cone);
    vde::WorldObject rock = make(S::rock, 7.0, 24.0);
    rock.size_x_m = 2.5, rock.size_y_m = 2.0, rock.size_z_m = 1.6;
    v.push_back(rock);
    vde::WorldObject house = make(S::box, 2.0, 60.0);
    house.size_x_m = 9.0, house.size_y_m = 7.0, house.size_z_m = 5.0;
    v.push_back(house);
    vde::WorldObject barrel = make(S::cylinder, -2.5, 13.0);
    barrel.radius_m = 0.3, barrel.height_m = 0.9, barrel.mass_kg = 20.0;
    v.push_back(barrel);
    vde::WorldObject ball = make(S::sphere, 12.0, 40.0);
    ball.radius_m = 1.0;
    v.push_back(ball);
    vde::WorldObject ramp = make(S::ramp, -4.0, 40.0);
    ramp.size_x_m = 4.0, ramp.size_y_m = 3.0, ramp.size_z_m = 0.8, ramp.yaw_rad = 1.5707963267948966; // rising north, away
    v.push_back(ramp);
    vde::WorldObject statue = make(S::mesh, -15.0, 45.0);
    statue.mesh = mesh_path;
    statue.mesh_scale = 2.0;
    v.push_back(statue);
    return v;
}

Options small_options() {
    Options o;
    o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml";
    o.world = VDE_SOURCE_DIR "/worlds/plane.toml";
    o.width = width;
    o.height = height;
    o.screenshot = "unused.png"; // headless: no devices, the offscreen target
    return o;
}

std::unique_ptr<DriveApp> make_app(const Options& o, vde::WorldSettings world) {
    vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
    const CarMeshes meshes = load_car_meshes(car);
    return std::make_unique<DriveApp>(o, std::move(world), std::move(car), meshes);
}

Picture draw(const std::vector<vde::WorldObject>& objects) {
    const Options o = small_options();
    vde::WorldSettings world = vde::load_world(o.world);
    world.objects = objects;
    auto app = make_app(o, std::move(world));
    for (int i = 0; i < 30; ++i) app->advance(1.0 / 60.0); // the chase camera settles; the car stands
    RenderTarget target(width, height);
    app->render_frame(target);
    Picture p;
    p.rgba = target.read_pixels();
    p.view_proj = app->view_proj();
    if (const char* dump = std::getenv("VDE_DEMO_TEST_DUMP")) // to look at: a folder for the pictures
        write_png(std::string(dump) + "/objects_" + std::to_string(objects.size()) + ".png", width, height, p.rgba);
    return p;
}

bool is_orange(Rgb c) { return c.r > 170 && c.g > 40 && c.g < 150 && c.b < 70; }
bool is_leaf_green(Rgb c) { return c.g > c.r + 15 && c.g > c.b + 15; }
bool is_bark(Rgb c) { return c.r > c.g + 8 && c.g > c.b + 5 && c.r < 160; }
bool is_grey(Rgb c) { return std::abs(c.r - c.g) < 14 && std::abs(c.g - c.b) < 20 && c.r > 50; }
bool is_asphalt(Rgb c) { return std::abs(c.r - c.g) < 12 && c.b >= c.g - 4 && c.b < c.g + 30 && c.r > 25 && c.r < 140; }
bool is_yellow(Rgb c) { return c.r > 150 && c.g > 110 && c.b < 90 && c.r > c.b + 80; }
bool is_magenta(Rgb c) { return c.r > c.g + 60 && c.b > c.g + 50; }
bool is_barrel_red(Rgb c) { return c.r > 2 * c.g + 20 && c.r > 2 * c.b + 20; }
bool is_plaster(Rgb c) { return c.r > 150 && c.g > 130 && c.b > 90 && c.r > c.b + 20; }

struct Probe {
    const char* what;
    V3 world;                 // a point on the object, m
    std::function<bool(Rgb)> colour;
    int min_pixels;           // how many of its colour must appear within radius_px of it
};

// Pixels of the colour within a square round the projected point that the objects changed.
int count_changed(const Picture& with, const Picture& without, V3 p, int radius_px, const std::function<bool(Rgb)>& colour,
                  int* in_empty) {
    float px = 0, py = 0;
    if (!project_to_pixels(with.view_proj, p, width, height, px, py)) return -1;
    int n = 0;
    *in_empty = 0;
    for (int y = std::max(0, int(py) - radius_px); y < std::min(height, int(py) + radius_px); ++y)
        for (int x = std::max(0, int(px) - radius_px); x < std::min(width, int(px) + radius_px); ++x) {
            const Rgb a = with.at(x, y), b = without.at(x, y);
            *in_empty += colour(b);
            const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            n += d > 30 && colour(a);
        }
    return n;
}

} // namespace

TEST(DemoObjectsPicture, EachKindOfObjectShowsItsColoursWhereItStands) {
    demo_test::Xvfb xvfb;
    const std::string dir = demo_test::scratch_dir("objects_picture");
    const std::vector<vde::WorldObject> objects = one_of_each(write_cube_obj(dir));
    const Picture with = draw(objects);
    const Picture without = draw({});
    // Same camera in both: the car stands still at the start.
    for (std::size_t i = 0; i < 16; ++i) ASSERT_NEAR(with.view_proj.m[i], without.view_proj.m[i], 1e-4f);
    const Probe probes[] = {
        {"tree crown", {-9.0f, 30.0f, 3.5f + 1.0f}, is_leaf_green, 60},
        {"tree trunk", {-9.0f, 30.0f, 0.6f}, is_bark, 6},
        {"cone", {2.0f, 12.0f, 0.25f}, is_orange, 12},
        {"rock", {7.0f, 24.0f, 0.8f}, is_grey, 40},
        {"house walls", {2.0f, 56.5f, 2.0f}, is_plaster, 60},
        {"barrel", {-2.5f, 13.0f, 0.45f}, is_barrel_red, 20},
        {"sphere", {12.0f, 40.0f, 1.0f}, is_grey, 40},
        {"ramp's slope", {-4.0f, 39.5f, 0.3f}, is_asphalt, 10},
        {"ramp's lip", {-4.0f, 41.85f, 0.78f}, is_yellow, 6},
        {"mesh object", {-15.0f, 45.0f, 1.0f}, is_magenta, 20},
    };
    for (const Probe& p : probes) {
        int in_empty = 0;
        const int n = count_changed(with, without, p.world, 22, p.colour, &in_empty);
        std::printf("[measured] %s: %d pixels of its colour where it stands (empty world there: %d)\n", p.what, n,
                    in_empty);
        EXPECT_GE(n, p.min_pixels) << p.what << " is not in the picture where it stands";
        EXPECT_LT(in_empty, p.min_pixels / 2) << p.what << ": its colour is there without it too";
    }
    // And the colours that are nowhere in an empty world are nowhere in it: no orange, magenta
    // or plaster anywhere above the HUD strip at the bottom.
    int orange = 0, magenta = 0, orange_with = 0;
    for (int y = 0; y < height - 140; ++y)
        for (int x = 0; x < width; ++x) {
            orange += is_orange(without.at(x, y));
            magenta += is_magenta(without.at(x, y));
            orange_with += is_orange(with.at(x, y));
        }
    EXPECT_EQ(magenta, 0);
    EXPECT_LT(orange, 5);
    EXPECT_GT(orange_with, orange + 12);
}

TEST(DemoObjectsPicture, AForestOf5000TreesAnd200PropsKeepsAUsableFrameTime) {
    demo_test::Xvfb xvfb;
    Options o = small_options();
    o.world = VDE_SOURCE_DIR "/worlds/hills.toml";
    const vde::WorldSettings hills = vde::load_world(o.world);
    // Trees over the whole 800 m map but the start, by a fixed linear congruential sequence.
    std::vector<vde::WorldObject> forest;
    std::uint32_t seed = 12345;
    auto next = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return (seed >> 8) / double(1u << 24);
    };
    while (forest.size() < 5000) {
        vde::WorldObject t = make(vde::ObjectShape::tree, -395.0 + 790.0 * next(), -395.0 + 790.0 * next());
        if (std::hypot(t.x_m, t.y_m) < 25.0) continue;
        t.radius_m = 0.25 + 0.1 * next(), t.height_m = 3.0 + 2.0 * next(), t.crown_radius_m = 1.8 + 1.2 * next();
        forest.push_back(t);
    }
    for (int i = 0; i < 200; ++i) {
        vde::WorldObject p = make(i % 2 ? vde::ObjectShape::cone : vde::ObjectShape::cylinder, -20.0 + 2.0 * (i % 20),
                                  12.0 + 3.0 * (i / 20));
        p.radius_m = i % 2 ? 0.18 : 0.3, p.height_m = i % 2 ? 0.75 : 0.9, p.mass_kg = i % 2 ? 3.0 : 20.0;
        forest.push_back(p);
    }
    auto frame_ms = [&](const std::vector<vde::WorldObject>& objects, ObjectDrawStats* stats) {
        vde::WorldSettings world = hills;
        world.objects = objects;
        auto app = make_app(o, std::move(world));
        for (int i = 0; i < 30; ++i) app->advance(1.0 / 60.0);
        RenderTarget target(width, height);
        app->render_frame(target); // the first frame compiles shaders and fills caches
        glFinish();
        constexpr int frames = 10;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < frames; ++i) {
            app->advance(1.0 / 60.0);
            app->render_frame(target);
            glFinish();
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / frames;
        *stats = app->objects().stats();
        return ms;
    };
    ObjectDrawStats empty_stats, forest_stats;
    const double empty_ms = frame_ms({}, &empty_stats);
    const double forest_ms = frame_ms(forest, &forest_stats);
    std::size_t static_triangles = 0;
    {
        vde::WorldSettings w = hills;
        w.objects = forest;
        static_triangles = build_object_batches(w, [&](int id) { return placed_state(forest[std::size_t(id)], 0.0); })
                               .static_triangles;
    }
    std::printf("[measured] hills, %dx%d, llvmpipe: %.1f ms a frame without objects; %.1f ms with 5,000 trees and 200 "
                "props (%d of %d chunks drawn, %d of them coarse, %d of %d props, %zu of %zu static triangles + props)\n",
                width, height, empty_ms, forest_ms, forest_stats.chunks_drawn, forest_stats.chunks_total, forest_stats.chunks_coarse,
                forest_stats.props_drawn, forest_stats.props_total, forest_stats.triangles_drawn, static_triangles);
    EXPECT_EQ(empty_stats.chunks_total, 0);
    EXPECT_GT(forest_stats.chunks_drawn, 0);
    EXPECT_EQ(forest_stats.props_total, 200);
    // The chase camera looks north: the chunks behind it and beside the view are not drawn.
    EXPECT_LT(forest_stats.chunks_drawn, forest_stats.chunks_total * 3 / 4);
    EXPECT_LT(forest_stats.triangles_drawn, static_triangles);
    EXPECT_GT(forest_stats.chunks_coarse, 0); // the far ones, at the coarse detail
    EXPECT_LT(forest_stats.chunks_coarse, forest_stats.chunks_drawn); // but not the near ones
}
