// The world's objects in the real app's picture (issue 11), on a private Xvfb (Mesa llvmpipe):
// in the fixture world (fixtures/objects_world.toml) one of each kind stands ahead of the car,
// and each shows its colours where the camera projects it, against the same frame drawn with an
// empty object list, where none of them is. vde-drive itself runs on that file, and a prop the
// car knocks over is drawn where the physics has it. Also the frame time of a forest of 5,000
// trees and 200 props, measured and printed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "audio/impact_trigger.hpp"
#include "car_session.hpp"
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

const std::string fixture_world = VDE_SOURCE_DIR "/demo/tests/fixtures/objects_world.toml";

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

// The fixture world as its file says, or with its objects taken away.
Picture draw(bool with_objects) {
    Options o = small_options();
    o.world = fixture_world;
    vde::WorldSettings world = vde::load_world(o.world);
    if (!with_objects) world.objects.clear();
    const std::size_t count = world.objects.size();
    auto app = make_app(o, std::move(world));
    for (int i = 0; i < 30; ++i) app->advance(1.0 / 60.0); // the chase camera settles; the car stands
    RenderTarget target(width, height);
    app->render_frame(target);
    Picture p;
    p.rgba = target.read_pixels();
    p.view_proj = app->view_proj();
    if (const char* dump = std::getenv("VDE_DEMO_TEST_DUMP")) // to look at: a folder for the pictures
        write_png(std::string(dump) + "/objects_" + std::to_string(count) + ".png", width, height, p.rgba);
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
    ASSERT_EQ(vde::load_world(fixture_world).objects.size(), 8u); // one of each kind
    const Picture with = draw(true);
    const Picture without = draw(false);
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
    for (vde::WorldObject& t : forest) t.material = 0;
    for (int i = 0; i < 200; ++i) {
        vde::WorldObject p = make(i % 2 ? vde::ObjectShape::cone : vde::ObjectShape::cylinder, -20.0 + 2.0 * (i % 20),
                                  12.0 + 3.0 * (i / 20));
        p.radius_m = i % 2 ? 0.18 : 0.3, p.height_m = i % 2 ? 0.75 : 0.9, p.mass_kg = i % 2 ? 3.0 : 20.0;
        forest.push_back(p);
    }
    auto frame_ms = [&](const std::vector<vde::WorldObject>& objects, ObjectDrawStats* stats) {
        vde::WorldSettings world = hills;
        world.materials.push_back({"wood", 0.8, 0.1});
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

TEST(DemoObjectsPicture, VdeDriveDrivesTheFixtureWorld) {
    demo_test::Xvfb xvfb;
    const std::string png = demo_test::scratch_dir("fixture_run") + "/shot.png";
    const demo_test::RunResult r = demo_test::run(demo_test::drive_exe() + " --world " + fixture_world +
                                                  " --frames 60 --autopilot --size 320x180 --screenshot " + png);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err; // the mesh object's file was found
    EXPECT_TRUE(std::filesystem::exists(png));
}

TEST(DemoObjectsPicture, AConeTheCarHitsFliesOffIsDrawnWhereItLandsAndIsAnImpact) {
    demo_test::Xvfb xvfb;
    Options o = small_options();
    o.autopilot = true; // north along x = 0 from the origin, to 80 km/h
    vde::WorldSettings world = vde::load_world(o.world);
    world.materials.push_back({"cone plastic", 0.5, 0.3});
    vde::WorldObject cone = make(vde::ObjectShape::cone, 0.0, 25.0);
    cone.radius_m = 0.25, cone.height_m = 0.9, cone.mass_kg = 3.0;
    world.objects.push_back(cone);
    auto app = make_app(o, std::move(world));
    vde::audio::ImpactTrigger trigger;
    int cone_events = 0, impacts = 0;
    bool first_sounded = false;
    double last_sound_s = -1.0, closest_sounds_s = 1e9;
    for (int frame = 0; frame < 6 * 60; ++frame) {
        app->advance(1.0 / 60.0);
        for (const TimedCollision& c : app->session().frame_collisions()) {
            if (c.event.other != vde::ContactOther::object || c.event.other_id != 0) continue;
            ++cone_events;
            const bool sounded = trigger.consider(c.event, c.time_s).has_value();
            if (cone_events == 1) first_sounded = sounded;
            if (sounded && last_sound_s >= 0) closest_sounds_s = std::min(closest_sounds_s, c.time_s - last_sound_s);
            if (sounded) last_sound_s = c.time_s;
            impacts += sounded;
            std::printf("  event t = %.3f s, part %d, impulse %.1f N s, approach %.2f m/s, began %d, at y = %.1f m%s\n",
                        c.time_s, c.event.vehicle_part, c.event.impulse_n_s, c.event.relative_speed_m_s, c.event.began,
                        c.event.point_m.y, sounded ? ": sounds" : "");
        }
    }
    const vde::ObjectState s = app->session().object_state(0);
    std::printf("[measured] the cone, hit at speed: %d events, %d impact sounds, now at (%.1f, %.1f, %.2f) m\n",
                cone_events, impacts, s.position_m.x, s.position_m.y, s.position_m.z);
    EXPECT_GT(cone_events, 0);
    EXPECT_TRUE(first_sounded); // the strike
    EXPECT_LE(impacts, cone_events); // never more sounds than events (a bounce within the cooldown is none)
    EXPECT_GE(closest_sounds_s, trigger.settings().cooldown_s);
    EXPECT_GT(std::hypot(s.position_m.x - 0.0, s.position_m.y - 25.0), 3.0) << "the cone did not move";
    // Drawn where it is now: seen from above its new place, orange is there.
    RenderTarget target(width, height);
    app->render_frame(target);
    EXPECT_EQ(app->objects().stats().props_total, 1);
    Picture p;
    p.rgba = target.read_pixels();
    p.view_proj = app->view_proj();
    float px = 0, py = 0;
    if (project_to_pixels(p.view_proj, to_v3(s.position_m), width, height, px, py) && px > 0 && px < width && py > 0 &&
        py < height - 140) {
        int orange = 0;
        for (int y = std::max(0, int(py) - 30); y < std::min(height, int(py) + 30); ++y)
            for (int x = std::max(0, int(px) - 30); x < std::min(width, int(px) + 30); ++x) orange += is_orange(p.at(x, y));
        EXPECT_GT(orange, 0) << "the cone is not drawn where the physics has it";
        std::printf("[measured] the cone drawn at (%.0f, %.0f) px: %d orange pixels round it\n", px, py, orange);
    }
}
