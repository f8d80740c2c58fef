// A wheel in the real app loop (a window on a private Xvfb): plugging it in is announced, its
// pedals drive the car, and pulling it out mid-drive leaves the keyboard driving, with a message.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iostream>
#include <numbers>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "drive_app.hpp"
#include "recording_haptic.hpp"
#include "render_target.hpp"
#include "support/xvfb.hpp"
#include "vde/files.hpp"

using namespace drive;

TEST(DemoDeviceDrive, UnpluggingMidDriveFallsBackToTheKeyboardWithAMessage) {
    demo_test::Xvfb xvfb;
    Options o;
    o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml";
    o.world = VDE_SOURCE_DIR "/worlds/plane.toml";
    o.width = 320;
    o.height = 180;
    vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
    const CarMeshes meshes = load_car_meshes(car);
    auto app = std::make_unique<DriveApp>(o, vde::load_world(o.world), std::move(car), meshes);
    ASSERT_NE(app->devices(), nullptr);
    auto pump = [&] {
        SDL_Event e;
        SDL_PumpEvents();
        while (SDL_PollEvent(&e)) app->handle_event(e);
    };

    SDL_VirtualJoystickDesc d{};
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = SDL_JOYSTICK_TYPE_WHEEL;
    d.naxes = 4;
    d.nbuttons = 16;
    d.name = "Logitech G29 Driving Force Racing Wheel";
    const int index = SDL_JoystickAttachVirtualEx(&d);
    ASSERT_GE(index, 0) << SDL_GetError();
    pump();
    EXPECT_NE(app->message().find("G29"), std::string::npos) << app->message();
    SDL_Joystick* j = SDL_JoystickOpen(index);
    ASSERT_NE(j, nullptr);
    SDL_JoystickSetVirtualAxis(j, 0, 0);
    SDL_JoystickSetVirtualAxis(j, 1, 32767);     // clutch released
    SDL_JoystickSetVirtualAxis(j, 2, -32768);    // throttle floored
    SDL_JoystickSetVirtualAxis(j, 3, 32767);     // brake released
    pump();
    for (int i = 0; i < 30; ++i) app->advance(1.0 / 60.0);
    EXPECT_DOUBLE_EQ(app->inputs().throttle, 1.0);
    EXPECT_GT(app->session().current().state.forward_speed_m_s, 0.5); // half a second of full throttle

    SDL_JoystickClose(j);
    ASSERT_EQ(SDL_JoystickDetachVirtual(index), 0) << SDL_GetError();
    pump();
    EXPECT_EQ(app->message(), "Logitech G29 Driving Force Racing Wheel unplugged: back to the keyboard");
    app->advance(1.0 / 60.0);
    EXPECT_DOUBLE_EQ(app->inputs().throttle, 0.0); // the pedal's last value is not left stuck on

    // S on the keyboard brakes, ramped as ever.
    SDL_Event k{};
    k.type = SDL_KEYDOWN;
    k.key.state = SDL_PRESSED;
    k.key.keysym.scancode = SDL_SCANCODE_S;
    k.key.windowID = SDL_GetWindowID(app->window().sdl());
    ASSERT_EQ(SDL_PushEvent(&k), 1);
    pump();
    app->advance(0.1);
    EXPECT_NEAR(app->inputs().brake, RampRates{}.pedal_press * 0.1, 1e-9);
    app.reset();
}

TEST(DemoDeviceDrive, TheRoadsTorqueReachesTheMotorAndTheHudShowsItClipping) {
    // A map whose full scale (0.5 N·m) a brisk turn exceeds, so the force must clip.
    // A directory of this process's own: parallel test runs must not share the file.
    const auto dir = std::filesystem::temp_directory_path() / ("vde_clip_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto map = dir / "vde_clip_wheel.toml";
    std::ofstream(map) << "[device]\nmatch = \"G29\"\nrange_deg = 900\n[axes.steering]\nindex = 0\n"
                          "[axes.throttle]\nindex = 2\ninvert = true\n"
                          "[force_feedback]\ngain = 1.0\nfull_scale_nm = 0.5\nspring = 0\n";
    demo_test::Xvfb xvfb;
    Options o;
    o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml"; // has a [steering.column]
    o.world = VDE_SOURCE_DIR "/worlds/plane.toml";
    o.width = 640;
    o.height = 360;
    o.device_map = map.string();
    vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
    const CarMeshes meshes = load_car_meshes(car);
    auto app = std::make_unique<DriveApp>(o, vde::load_world(o.world), std::move(car), meshes);
    std::cout << "force feedback checked against the recording HapticOutput"
              << (std::filesystem::exists("/dev/uinput") ? "" : " (/dev/uinput is absent here)") << "\n";
    auto record = std::make_shared<HapticRecord>();
    app->devices()->set_haptic_factory([record](SDL_Joystick*, std::string*) -> std::unique_ptr<HapticOutput> {
        return std::make_unique<RecordingHaptic>(record);
    });
    auto pump = [&] {
        SDL_Event e;
        SDL_PumpEvents();
        while (SDL_PollEvent(&e)) app->handle_event(e);
    };
    SDL_VirtualJoystickDesc d{};
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = SDL_JOYSTICK_TYPE_WHEEL;
    d.naxes = 3;
    d.nbuttons = 8;
    d.name = "Logitech G29 Driving Force Racing Wheel";
    const int index = SDL_JoystickAttachVirtualEx(&d);
    ASSERT_GE(index, 0) << SDL_GetError();
    pump();
    EXPECT_NE(app->message().find("vde_clip_wheel.toml"), std::string::npos) << app->message();
    SDL_Joystick* j = SDL_JoystickOpen(index);
    ASSERT_NE(j, nullptr);
    SDL_JoystickSetVirtualAxis(j, 0, 0);
    SDL_JoystickSetVirtualAxis(j, 2, -32768); // throttle floored
    pump();
    for (int i = 0; i < 120; ++i) app->advance(1.0 / 60.0); // 2 s straight
    // The rim 45 degrees left: -0.1 of the wheel's centred range (450 degrees each way).
    SDL_JoystickSetVirtualAxis(j, 0, Sint16(-32768 + 0.45 * 65535.0));
    SDL_JoystickSetVirtualAxis(j, 2, 32767);
    pump();
    for (int i = 0; i < 60; ++i) app->advance(1.0 / 60.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100)); // ten smoothing time constants
    const vde::VehicleState& s = app->session().current().state;
    std::cout << "turning at " << s.forward_speed_m_s << " m/s, steering " << app->inputs().steering
              << ", road torque " << s.steering_torque_nm << " N·m at the steering wheel\n";
    EXPECT_NEAR(app->inputs().steering, (45.0 / 560.0), 2e-3); // 1:1 with the Corvette's 560 degree lock
    EXPECT_LT(s.steering_torque_nm, -0.5); // turning left, the road turns the wheel back: past full scale
    const std::vector<RecordedLevel> levels = record->copy();
    ASSERT_FALSE(levels.empty());
    EXPECT_DOUBLE_EQ(levels.back().level, -1.0);
    const HudInputs hi = app->hud_inputs();
    EXPECT_TRUE(hi.force_feedback);
    EXPECT_TRUE(hi.force_clipping);
    EXPECT_NE(hi.devices.find("G29"), std::string::npos);
    // And it is drawn: the red label, where the HUD says it put it.
    int w = 0, h = 0;
    app->window().drawable_size(w, h);
    RenderTarget target; // the window's own framebuffer, as the interactive loop draws
    target.resize(w, h);
    app->render_frame(target);
    const HudLayout& hud = app->hud_layout();
    ASSERT_GT(hud.clip_w, 20.0f);
    const std::vector<std::uint8_t> px = target.read_pixels();
    int red = 0, total = 0;
    for (int y = int(hud.clip_y) + 1; y < int(hud.clip_y + hud.clip_h) - 1; ++y)
        for (int x = int(hud.clip_x) + 1; x < int(hud.clip_x + hud.clip_w) - 1; ++x, ++total) {
            const std::uint8_t* p = &px[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
            if (p[0] > 200 && p[1] < 60 && p[2] < 60) ++red;
        }
    std::cout << "FORCE CLIPPING label: " << red << " of " << total << " pixels red\n";
    EXPECT_GT(red, total / 2); // the rest is the white text
    SDL_JoystickClose(j);
    app.reset();
}

// The app feeds the road texture: the Corvette on the countryside's gravel patch (x 40..130 m,
// y -130..-70 m), a map that plays the texture only (gain 0, no spring). After the drive the
// last target stands, so the motor's last 50 levels are the sine of that state:
// texture_gain · roughness · min(1, v / 10 m/s) at min(v / 0.5 m, 40 Hz).
TEST(DemoDeviceDrive, TheGravelUnderTheFrontWheelsReachesTheMotorAsTexture) {
    const auto dir = std::filesystem::temp_directory_path() / ("vde_texture_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto map = dir / "vde_texture_wheel.toml";
    std::ofstream(map) << "[device]\nmatch = \"G29\"\nrange_deg = 900\n[axes.steering]\nindex = 0\n"
                          "[axes.throttle]\nindex = 2\ninvert = true\n"
                          "[force_feedback]\ngain = 0\nspring = 0\ntexture_gain = 0.3\ntexture_full_speed_m_s = 10\n"
                          "texture_max_hz = 40\n";
    demo_test::Xvfb xvfb;
    Options o;
    o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml";
    o.world = VDE_SOURCE_DIR "/worlds/countryside.toml";
    o.start_x_m = 85.0;
    o.start_y_m = -125.0;
    o.start_yaw_deg = 90.0; // north, along the patch
    o.width = 320;
    o.height = 180;
    o.device_map = map.string();
    vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
    const CarMeshes meshes = load_car_meshes(car);
    auto app = std::make_unique<DriveApp>(o, vde::load_world(o.world), std::move(car), meshes);
    auto record = std::make_shared<HapticRecord>();
    app->devices()->set_haptic_factory([record](SDL_Joystick*, std::string*) -> std::unique_ptr<HapticOutput> {
        return std::make_unique<RecordingHaptic>(record);
    });
    auto pump = [&] {
        SDL_Event e;
        SDL_PumpEvents();
        while (SDL_PollEvent(&e)) app->handle_event(e);
    };
    SDL_VirtualJoystickDesc d{};
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = SDL_JOYSTICK_TYPE_WHEEL;
    d.naxes = 3;
    d.nbuttons = 8;
    d.name = "Logitech G29 Driving Force Racing Wheel";
    const int index = SDL_JoystickAttachVirtualEx(&d);
    ASSERT_GE(index, 0) << SDL_GetError();
    pump();
    SDL_Joystick* j = SDL_JoystickOpen(index);
    ASSERT_NE(j, nullptr);
    SDL_JoystickSetVirtualAxis(j, 0, 0);
    SDL_JoystickSetVirtualAxis(j, 2, -32768); // throttle floored
    pump();
    for (int i = 0; i < 120; ++i) app->advance(1.0 / 60.0); // 2 s
    std::this_thread::sleep_for(std::chrono::milliseconds(400)); // 80 levels of the last target
    const vde::VehicleState& s = app->session().current().state;
    const vde::VehicleState& p = app->session().previous().state;
    ASSERT_EQ(s.wheels[0].surface_class, vde::SurfaceClass::gravel);
    ASSERT_EQ(s.wheels[1].surface_class, vde::SurfaceClass::gravel);
    ASSERT_TRUE(s.wheels[0].in_contact && s.wheels[1].in_contact);
    // The frame showed a state between the last two steps: bounds from both.
    const double v_lo = std::min(p.forward_speed_m_s, s.forward_speed_m_s);
    const double v_hi = std::max(p.forward_speed_m_s, s.forward_speed_m_s);
    const double amp_lo = 0.3 * std::min(1.0, v_lo / 10.0), amp_hi = 0.3 * std::min(1.0, v_hi / 10.0);
    const double hz = std::min(0.5 * (v_lo + v_hi) / 0.5, 40.0);
    const std::vector<RecordedLevel> levels = record->copy();
    ASSERT_GE(levels.size(), 60u);
    double peak = 0.0;
    int crossings = 0;
    const std::size_t first = levels.size() - 50;
    for (std::size_t k = first; k < levels.size(); ++k) {
        peak = std::max(peak, std::abs(levels[k].level));
        if (k > first && (levels[k - 1].level < 0.0) != (levels[k].level < 0.0)) ++crossings;
    }
    const double measured_hz = crossings / 2.0 / (49 * 0.005);
    std::cout << "[measured] on gravel at " << s.forward_speed_m_s << " m/s: peak " << peak << " (amplitude " << amp_lo
              << ".." << amp_hi << "), " << measured_hz << " Hz (" << hz << ")\n";
    // At most 40 Hz, a 200 Hz loop has 5 samples a cycle: the largest lies within 36° of a peak.
    EXPECT_LE(peak, amp_hi + 1e-9);
    EXPECT_GE(peak, std::cos(std::numbers::pi / 5.0) * amp_lo - 1e-9);
    EXPECT_NEAR(measured_hz, hz, 1.0 / (2.0 * 49 * 0.005) + 1e-9) << "within one crossing";
    SDL_JoystickClose(j);
    app.reset();
}
