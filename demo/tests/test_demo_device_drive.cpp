// A wheel in the real app loop (a window on a private Xvfb): plugging it in is announced, its
// pedals drive the car, and pulling it out mid-drive leaves the keyboard driving, with a message.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iostream>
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
