// The gameplay preset in vde-drive (issue 10): X switches the car between the arcade and the
// simulation preset as it drives, without rebuilding it, and the HUD lists the assists that are
// on and those the state shows acting. The app runs on a private Xvfb (Mesa llvmpipe).
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "assist_text.hpp"
#include "drive_app.hpp"
#include "render_target.hpp"
#include "support/key_events.hpp"
#include "support/xvfb.hpp"
#include "vde/files.hpp"

using namespace drive;

namespace {

vde::VehicleSettings shipped(const std::string& name) {
    return vde::load_vehicle(VDE_SOURCE_DIR "/vehicles/" + name + ".toml");
}

// A car state with four wheels, each in contact or not, moving at v (world frame), turned by q.
vde::VehicleState state_with(bool wheels_down, vde::Vec3 v, vde::Quat q = {}) {
    vde::VehicleState s;
    s.wheels.resize(4);
    for (vde::WheelState& w : s.wheels) w.in_contact = wheels_down;
    s.velocity = v;
    s.orientation = q;
    s.forward_speed_m_s = v.x;
    return s;
}

bool acting(const std::vector<AssistStatus>& list, const std::string& name) {
    for (const AssistStatus& a : list)
        if (a.name == name) return a.acting;
    ADD_FAILURE() << name << " is not on";
    return false;
}

} // namespace

TEST(DemoAssists, TheHudListsThePresetAndTheAssistsThatAreOn) {
    const vde::VehicleState rest = state_with(true, {});
    EXPECT_EQ(assist_text(shipped("corvette_c5").gameplay, rest, {}), "SIMULATION (X)   no assists");
    EXPECT_EQ(assist_text(shipped("mercedes_citaro_empty").gameplay, rest, {}), "SIMULATION (X)   on: limiter 100 km/h");
    EXPECT_EQ(assist_text(shipped("cartoon").gameplay, rest, {}),
              "ARCADE (X)   on: steering, counter-steer, stability, drift, air control, self-righting");
    EXPECT_EQ(preset_name(0.5), "preset 0.50");
}

TEST(DemoAssists, EachAssistShowsActingWhenTheStateMeetsItsRule) {
    const vde::GameplaySettings g = shipped("cartoon").gameplay;
    // Standing still, nothing acts.
    for (const AssistStatus& a : assist_status(g, state_with(true, {}), {})) EXPECT_FALSE(a.acting) << a.name;
    // Sliding at 30° of body slip at 15 m/s: past the drift assist's 20°.
    const double b = 30.0 * std::numbers::pi / 180.0;
    const auto slide = assist_status(g, state_with(true, {15.0 * std::cos(b), 15.0 * std::sin(b), 0.0}), {});
    EXPECT_TRUE(acting(slide, "drift"));
    // A full stick at 30 m/s: the steering assist scales it down.
    EXPECT_TRUE(acting(assist_status(g, state_with(true, {30.0, 0.0, 0.0}), {.steering = 1.0}), "steering"));
    EXPECT_FALSE(acting(assist_status(g, state_with(true, {30.0, 0.0, 0.0}), {}), "steering"));
    // In the air with the throttle down: air control; on the ground with it down: not.
    EXPECT_TRUE(acting(assist_status(g, state_with(false, {20.0, 0.0, 2.0}), {.throttle = 1.0}), "air control"));
    EXPECT_FALSE(acting(assist_status(g, state_with(true, {20.0, 0.0, 0.0}), {.throttle = 1.0}), "air control"));
    // On its roof (half a turn about x), wheels in the air, at rest: self-righting.
    const vde::Quat roof{0.0, 1.0, 0.0, 0.0};
    EXPECT_TRUE(acting(assist_status(g, state_with(false, {}, roof), {}), "self-righting"));
    EXPECT_FALSE(acting(assist_status(g, state_with(false, {0.0, 0.0, -5.0}, roof), {}), "self-righting")); // falling fast
    // The bus flat out at its governed 100 km/h: the limiter.
    const vde::GameplaySettings bus = shipped("mercedes_citaro_empty").gameplay;
    EXPECT_TRUE(acting(assist_status(bus, state_with(true, {27.6, 0.0, 0.0}), {.throttle = 1.0}), "limiter 100 km/h"));
    EXPECT_FALSE(acting(assist_status(bus, state_with(true, {20.0, 0.0, 0.0}), {.throttle = 1.0}), "limiter 100 km/h"));
}

namespace {

class DemoPresetKey : public ::testing::Test {
protected:
    static constexpr int width = 640, height = 360;
    void SetUp() override {
        xvfb_ = std::make_unique<demo_test::Xvfb>();
        Options o;
        o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml";
        o.world = VDE_SOURCE_DIR "/worlds/plane.toml";
        o.width = width;
        o.height = height;
        o.screenshot = "unused.png"; // headless: the offscreen target, no devices
        vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
        const CarMeshes meshes = load_car_meshes(car);
        app_ = std::make_unique<DriveApp>(o, vde::load_world(o.world), std::move(car), meshes);
    }
    void TearDown() override {
        app_.reset();
        xvfb_.reset();
    }
    void tap(SDL_Scancode sc) { demo_test::tap_key(*app_, sc); }
    std::vector<std::uint8_t> picture() {
        RenderTarget target(width, height);
        app_->render_frame(target);
        return target.read_pixels();
    }
    std::unique_ptr<demo_test::Xvfb> xvfb_;
    std::unique_ptr<DriveApp> app_;
};

} // namespace

TEST_F(DemoPresetKey, XSwitchesArcadeAndSimulationWhileTheCarDrivesOn) {
    for (int i = 0; i < 60; ++i) app_->advance(1.0 / 60.0);
    ASSERT_EQ(app_->session().vehicle().gameplay.preset_blend, 0.0);
    EXPECT_EQ(app_->hud_inputs().assists, "SIMULATION (X)   no assists");
    const vde::VehicleState before = app_->session().current().state;
    tap(SDL_SCANCODE_X);
    // The same car, not a rebuilt one: same place and clock, the assists on.
    const vde::VehicleState after = app_->session().current().state;
    EXPECT_EQ(after.time_s, before.time_s);
    EXPECT_EQ(after.position.x, before.position.x);
    EXPECT_EQ(app_->session().vehicle().gameplay.preset_blend, 1.0);
    EXPECT_GT(app_->session().vehicle().gameplay.stability_assist_gain_s_per_rad, 0.0);
    EXPECT_EQ(app_->message(), "gameplay preset: arcade");
    EXPECT_EQ(app_->hud_inputs().assists.rfind("ARCADE (X)   on: steering, counter-steer, stability, drift, air control, "
                                               "self-righting", 0),
              0u)
        << app_->hud_inputs().assists;
    // A reset onto the wheels rebuilds the car: it keeps the preset.
    tap(SDL_SCANCODE_R);
    EXPECT_EQ(app_->session().vehicle().gameplay.preset_blend, 1.0);
    tap(SDL_SCANCODE_X);
    EXPECT_EQ(app_->session().vehicle().gameplay.preset_blend, 0.0);
    EXPECT_EQ(app_->session().vehicle().gameplay.self_righting_torque_nm, 0.0);
    EXPECT_EQ(app_->hud_inputs().assists, "SIMULATION (X)   no assists");
}

// In the picture, the switch changes the assists line of the HUD's top-left strip and nothing of
// the scene (paused, so nothing moves between the two frames).
TEST_F(DemoPresetKey, TheAssistsLineIsDrawnInTheHudStrip) {
    for (int i = 0; i < 30; ++i) app_->advance(1.0 / 60.0);
    tap(SDL_SCANCODE_P);
    app_->advance(1.0 / 60.0);
    const std::vector<std::uint8_t> sim = picture();
    tap(SDL_SCANCODE_X);
    app_->advance(1.0 / 60.0);
    const std::vector<std::uint8_t> arcade = picture();
    // The strip's third line (frame time, car and camera above it) holds the assists; the fourth the message.
    int line = 0, scene = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
            const bool differs = sim[i] != arcade[i] || sim[i + 1] != arcade[i + 1] || sim[i + 2] != arcade[i + 2];
            if (y >= 50 && y < 72) line += differs;
            if (y >= 120) scene += differs;
        }
    std::printf("[measured] X: %d pixels of the assists line changed, %d of the scene below the strip\n", line, scene);
    EXPECT_GT(line, 300);
    EXPECT_EQ(scene, 0);
}
