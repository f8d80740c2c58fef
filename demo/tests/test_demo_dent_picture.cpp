// The dent in the picture (issue 13): the Corvette driven into a concrete wall at about 35 km/h in
// the real app loop, on a private Xvfb (Mesa llvmpipe), seen from the side camera. The frame drawn
// dented and the same frame after K (repair) differ where the front crush zone's dent is, by about
// the crush depth along the car, and nowhere else; after K the body is the mesh as loaded again.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "body_deformation.hpp"
#include "car_pose.hpp"
#include "car_renderable.hpp"
#include "drive_app.hpp"
#include "frame_report.hpp"
#include "render_target.hpp"
#include "screenshot.hpp"
#include "support/key_events.hpp"
#include "support/xvfb.hpp"
#include "vde/files.hpp"

using namespace drive;

namespace {

constexpr int width = 960, height = 540;
constexpr double wall_face_y_m = 14.0; // the car starts at the origin facing north (+y)
constexpr double release_at_m_s = 9.5; // W is let go here: the car meets the wall at 30-40 km/h

vde::WorldSettings wall_world() {
    vde::WorldSettings w = vde::load_world(VDE_SOURCE_DIR "/worlds/plane.toml");
    w.materials.push_back({"concrete", 0.8, 0.0});
    vde::WorldObject wall;
    wall.shape = vde::ObjectShape::box;
    wall.x_m = 0.0;
    wall.y_m = wall_face_y_m + 0.25;
    wall.size_x_m = 4.0;
    wall.size_y_m = 0.5;
    wall.size_z_m = 1.5;
    wall.material = static_cast<int>(w.materials.size()) - 1;
    w.objects.push_back(wall);
    return w;
}

class DemoDentPicture : public ::testing::Test {
protected:
    void SetUp() override {
        xvfb_ = std::make_unique<demo_test::Xvfb>();
        Options o;
        o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml";
        o.world = VDE_SOURCE_DIR "/worlds/plane.toml";
        o.width = width;
        o.height = height;
        o.camera = CameraMode::side;
        o.screenshot = "unused.png"; // headless: the offscreen target, no devices
        vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
        const CarMeshes meshes = load_car_meshes(car);
        app_ = std::make_unique<DriveApp>(o, wall_world(), std::move(car), meshes);
    }
    void TearDown() override {
        app_.reset();
        xvfb_.reset();
    }
    void key(SDL_Scancode sc, bool down) { demo_test::send_key(*app_, sc, down); }
    void tap(SDL_Scancode sc) {
        key(sc, true);
        key(sc, false);
    }
    std::vector<std::uint8_t> picture(const char* name) {
        RenderTarget target(width, height);
        app_->render_frame(target);
        std::vector<std::uint8_t> px = target.read_pixels();
        if (const char* dump = std::getenv("VDE_DEMO_TEST_DUMP")) // to look at: a folder for the pictures
            write_png(std::string(dump) + "/dent_" + name + ".png", width, height, px);
        return px;
    }
    std::unique_ptr<demo_test::Xvfb> xvfb_;
    std::unique_ptr<DriveApp> app_;
};

} // namespace

TEST_F(DemoDentPicture, TheCrashedFrontIsDentedInThePictureAndKRestoresIt) {
    const vde::VehicleSettings& car = app_->session().vehicle();
    std::size_t front = car.crush_zones.size();
    for (std::size_t k = 0; k < car.crush_zones.size(); ++k)
        if (car.crush_zones[k].side == vde::CrushSide::front) front = k;
    ASSERT_LT(front, car.crush_zones.size()) << "the Corvette's file has no front crush zone";

    // Full throttle, let go at 34 km/h, brake once the body has met the wall.
    key(SDL_SCANCODE_W, true);
    double impact_kmh = 0.0;
    bool hit = false;
    for (int frame = 0; frame < 8 * 60; ++frame) {
        const double v_before = app_->session().current().state.forward_speed_m_s;
        app_->advance(1.0 / 60.0);
        if (v_before >= release_at_m_s) key(SDL_SCANCODE_W, false);
        for (const TimedCollision& c : app_->session().frame_collisions())
            if (!hit && c.event.other == vde::ContactOther::object && c.event.vehicle_part == -1) {
                hit = true;
                impact_kmh = v_before * 3.6;
                key(SDL_SCANCODE_S, true);
            }
        if (hit && frame > 0 && std::abs(app_->session().current().state.forward_speed_m_s) < 0.02) break;
    }
    ASSERT_TRUE(hit) << "the car never reached the wall";
    for (int i = 0; i < 60; ++i) app_->advance(1.0 / 60.0); // standing, braked
    const double crush = app_->session().current().state.crush[front].residual_m;
    std::printf("[measured] the Corvette met the wall at %.1f km/h; front residual crush %.3f m\n", impact_kmh, crush);
    EXPECT_GT(impact_kmh, 30.0);
    EXPECT_LT(impact_kmh, 40.0);
    ASSERT_GT(crush, 0.03);
    EXPECT_NE(app_->hud_inputs().damage.find("front dented"), std::string::npos) << app_->hud_inputs().damage;

    // Paused, the camera settles and nothing moves; the dented frame, then K, then the same frame.
    tap(SDL_SCANCODE_P);
    for (int i = 0; i < 60; ++i) app_->advance(1.0 / 60.0);
    const std::vector<std::uint8_t> dented = picture("dented");
    const M4 vp = app_->view_proj();
    const CarPose pose = car_pose(car, app_->session().current());
    tap(SDL_SCANCODE_K);
    app_->advance(1.0 / 60.0);
    const std::vector<std::uint8_t> repaired = picture("repaired");
    for (std::size_t i = 0; i < 16; ++i) ASSERT_NEAR(app_->view_proj().m[i], vp.m[i], 1e-5f) << "the camera moved";
    EXPECT_EQ(app_->session().current().state.crush[front].residual_m, 0.0);
    EXPECT_EQ(app_->hud_inputs().damage, "");
    // The body drawn is the mesh as loaded again, vertex for vertex.
    const MeshData& shown = app_->car_graphics().shown_body();
    const MeshData& intact = app_->car_graphics().intact_body();
    ASSERT_EQ(shown.vertices.size(), intact.vertices.size());
    for (std::size_t i = 0; i < shown.vertices.size(); ++i) {
        ASSERT_EQ(shown.vertices[i].position.x, intact.vertices[i].position.x);
        ASSERT_EQ(shown.vertices[i].position.z, intact.vertices[i].position.z);
    }

    // Where the dent can be: the front zone's face back to its fall-off, the whole body's width
    // and height, projected, plus a few pixels of rasterisation.
    const vde::BodySettings& b = car.body;
    const double face = car.front_axle().position_x_m + b.front_overhang_m, fall = dent_falloff_m(crush);
    float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
    for (double x : {face - fall - 0.02, face + 0.02})
        for (double y : {-0.5 * b.width_m, 0.5 * b.width_m})
            for (double z : {0.0, b.height_m}) {
                float px = 0, py = 0;
                ASSERT_TRUE(project_to_pixels(vp, transform_point(pose.body, {float(x), float(y), float(z)}), width,
                                              height, px, py));
                x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
            }
    x0 -= 4, y0 -= 4, x1 += 4, y1 += 4;
    // The HUD's top-left strip (damage and message lines) changes too: the scene below it only.
    constexpr int hud_strip_px = 125;
    int inside = 0, outside = 0;
    int dx0 = width, dx1 = -1;
    for (int y = hud_strip_px; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
            const int d = std::max({std::abs(dented[i] - repaired[i]), std::abs(dented[i + 1] - repaired[i + 1]),
                                    std::abs(dented[i + 2] - repaired[i + 2])});
            if (d < 12) continue;
            const bool in = x >= x0 && x <= x1 && y >= y0 && y <= y1;
            (in ? inside : outside)++;
            if (in) dx0 = std::min(dx0, x), dx1 = std::max(dx1, x);
        }
    // The crush depth along the car's side, in pixels at the face.
    float fx = 0, fy = 0, cx = 0, cy = 0;
    const float side_y = float(-0.5 * b.width_m); // the side camera looks at the right flank
    project_to_pixels(vp, transform_point(pose.body, {float(face), side_y, 0.5f}), width, height, fx, fy);
    project_to_pixels(vp, transform_point(pose.body, {float(face - crush), side_y, 0.5f}), width, height, cx, cy);
    const double crush_px = std::hypot(fx - cx, fy - cy);
    std::printf("[measured] dented vs repaired: %d pixels differ in the dent's box (%.0f..%.0f, %.0f..%.0f px), %d "
                "elsewhere; they span %d px along the car, the crush is %.1f px there\n",
                inside, x0, x1, y0, y1, outside, dx1 - dx0 + 1, crush_px);
    EXPECT_GT(inside, 0.5 * crush_px * (y1 - y0) * 0.3) << "too few pixels changed for the dent";
    EXPECT_EQ(outside, 0) << "the repair changed the picture away from the dent";
    EXPECT_GE(dx1 - dx0 + 1, 0.8 * crush_px);
}
