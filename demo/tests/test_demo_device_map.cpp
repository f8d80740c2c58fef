// Device mapping files: the shipped ones load and pick themselves by device name; every kind of
// mistake is a vde::FileError naming the file, the line and the key.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "device_map.hpp"
#include "support/run.hpp"
#include "vde/errors.hpp"

using namespace drive;

namespace {

const std::string devices_dir = VDE_SOURCE_DIR "/demo/devices";

std::string write_map(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "vde_device_map_tests";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
}

const char* good = R"([device]
name = "Test wheel"
match = "Test"
range_deg = 540

[axes.steering]
index = 0

[axes.throttle]
index = 1
invert = true
dead_zone = 0.1
curve = 2

[buttons]
shift_up = 4
shift_down = 5
handbrake = 6
)";

// Loads text that must fail; returns the error for its file, line and key to be checked.
vde::FileError error_of(const std::string& name, const std::string& text) {
    const std::string path = write_map(name, text);
    try {
        (void)load_device_map(path);
    } catch (const vde::FileError& e) {
        EXPECT_EQ(e.file(), path);
        return e;
    }
    ADD_FAILURE() << name << " loaded without an error";
    return vde::FileError(path, -1, "", "");
}

} // namespace

TEST(DeviceMapFile, AGoodMapLoadsEveryField) {
    const DeviceMap m = load_device_map(write_map("good.toml", good));
    EXPECT_EQ(m.name, "Test wheel");
    ASSERT_EQ(m.match.size(), 1u);
    EXPECT_TRUE(m.matches("my TEST wheel v2"));
    EXPECT_FALSE(m.matches("Logitech G29"));
    EXPECT_DOUBLE_EQ(m.range_deg, 540.0);
    EXPECT_EQ(m.steering.index, 0);
    EXPECT_EQ(m.throttle.index, 1);
    EXPECT_TRUE(m.throttle.invert);
    EXPECT_DOUBLE_EQ(m.throttle.dead_zone, 0.1);
    EXPECT_DOUBLE_EQ(m.throttle.curve, 2.0);
    EXPECT_FALSE(m.brake.mapped());
    EXPECT_EQ(m.handbrake_button, 6);
    ASSERT_EQ(m.buttons.size(), 2u);
    EXPECT_FALSE(m.force_feedback.has_value());
}

TEST(DeviceMapFile, EveryDemoKeyButTheCarNumbersCanBeAButton) {
    const char* names[] = {"shift_up", "shift_down", "toggle_gearbox", "reset_car", "pause", "next_vehicle", "help",
                           "camera_chase", "camera_hood", "camera_wheel", "camera_side", "camera_orbit",
                           "toggle_wireframe", "toggle_collision", "toggle_debug_lines", "toggle_tuning",
                           "toggle_units", "toggle_fullscreen", "screenshot", "quit", "previous_vehicle",
                           "toggle_preset", "repair_car"};
    std::string text = "[device]\n[axes.steering]\nindex = 0\n[buttons]\n";
    int b = 0;
    for (const char* n : names) text += std::string(n) + " = " + std::to_string(b++) + "\n";
    const DeviceMap m = load_device_map(write_map("all_buttons.toml", text));
    ASSERT_EQ(m.buttons.size(), std::size(names));
    EXPECT_EQ(m.buttons[12].action, Action::toggle_wireframe); // in the file's order
    EXPECT_EQ(m.buttons[17].action, Action::toggle_fullscreen);
    EXPECT_EQ(m.name, "all_buttons"); // no name: the file's
    EXPECT_TRUE(m.matches("anything at all")); // no match rule: any device
}

TEST(DeviceMapFile, ShippedMapsLoadAndPickThemselvesByName) {
    const std::vector<DeviceMap> maps = shipped_device_maps(devices_dir);
    ASSERT_EQ(maps.size(), 4u);
    const std::pair<const char*, const char*> names[] = {
        {"Logitech G29 Driving Force Racing Wheel", "Logitech G29"},
        {"Logitech G920 Driving Force Racing Wheel for Xbox One", "Logitech G920"},
        {"Thrustmaster T300RS Racing wheel", "Thrustmaster T300 RS"},
        {"FANATEC CSL Elite Wheel Base", "Fanatec CSL"},
    };
    for (const auto& [device, map] : names) {
        const DeviceMap* m = pick_device_map(maps, device);
        ASSERT_NE(m, nullptr) << device;
        EXPECT_EQ(m->name, map);
        EXPECT_TRUE(m->steering.mapped());
        EXPECT_TRUE(m->force_feedback.has_value()) << map;
    }
    EXPECT_EQ(pick_device_map(maps, "Xbox Wireless Controller"), nullptr);
}

TEST(DeviceMapFile, UnknownKeyNamesItsLineAndKey) {
    std::string text = good;
    text += "\n[axes.brake]\nindex = 2\ndeadzone = 0.1\n"; // line 22: misspelt dead_zone
    const vde::FileError e = error_of("unknown.toml", text);
    EXPECT_EQ(e.line(), 22);
    EXPECT_EQ(e.key(), "axes.brake.deadzone");
    EXPECT_NE(e.problem().find("unknown key"), std::string::npos) << e.what();
}

TEST(DeviceMapFile, WrongTypeNamesItsLineAndKey) {
    std::string text = good;
    text.replace(text.find("invert = true"), 13, "invert = \"yes\""); // line 11
    const vde::FileError e = error_of("type.toml", text);
    EXPECT_EQ(e.line(), 11);
    EXPECT_EQ(e.key(), "axes.throttle.invert");
    EXPECT_NE(e.problem().find("a string"), std::string::npos) << e.what();
}

TEST(DeviceMapFile, DuplicateAxisIsRefused) {
    std::string text = good;
    text += "\n[axes.brake]\nindex = 1\n"; // line 21: axis 1 is the throttle already
    const vde::FileError e = error_of("dup_axis.toml", text);
    EXPECT_EQ(e.line(), 21);
    EXPECT_EQ(e.key(), "axes.brake.index");
    EXPECT_NE(e.problem().find("axes.throttle"), std::string::npos) << e.what();
}

TEST(DeviceMapFile, DuplicateButtonIsRefused) {
    std::string text = good;
    text += "pause = 5\n"; // line 19: button 5 shifts down
    const vde::FileError e = error_of("dup_button.toml", text);
    EXPECT_EQ(e.line(), 19);
    EXPECT_EQ(e.key(), "buttons.pause");
    EXPECT_NE(e.problem().find("buttons.shift_down"), std::string::npos) << e.what();
}

TEST(DeviceMapFile, BadAxesAreRefused) {
    std::string text = good;
    text.replace(text.find("index = 1"), 9, "index = -1"); // line 10
    vde::FileError e = error_of("bad_index.toml", text);
    EXPECT_EQ(e.line(), 10);
    EXPECT_EQ(e.key(), "axes.throttle.index");

    text = good;
    text.replace(text.find("dead_zone = 0.1"), 15, "dead_zone = 1.5"); // line 12
    e = error_of("bad_dead_zone.toml", text);
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.key(), "axes.throttle.dead_zone");

    text = good;
    text.replace(text.find("index = 0"), 9, "index = 0\nraw_min = 100\nraw_max = 100"); // lines 7-9
    e = error_of("no_travel.toml", text);
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(e.key(), "axes.steering.raw_max");

    text = good;
    text.replace(text.find("[axes.steering]\nindex = 0\n"), 26, ""); // a wheel map without steering
    e = error_of("no_steering.toml", text);
    EXPECT_EQ(e.key(), "axes.steering");
}

TEST(DeviceMapFile, UnknownButtonActionAndSyntaxErrors) {
    std::string text = good;
    text += "launch_rocket = 9\n"; // line 19
    vde::FileError e = error_of("bad_action.toml", text);
    EXPECT_EQ(e.line(), 19);
    EXPECT_EQ(e.key(), "buttons.launch_rocket");

    e = error_of("syntax.toml", "[device]\nname = \"x\"\nrange_deg = = 3\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.problem().find("TOML syntax"), std::string::npos) << e.what();

    try {
        (void)load_device_map("/nonexistent/wheel.toml");
        ADD_FAILURE() << "a missing file loaded";
    } catch (const vde::FileError& x) {
        EXPECT_EQ(x.file(), "/nonexistent/wheel.toml");
        EXPECT_EQ(x.line(), 0);
    }
}

TEST(DeviceMapFile, VdeDriveStopsOnABadMapBeforeAnyWindowNamingFileLineAndKey) {
    const std::string path = write_map("cli_bad.toml", "[device]\nname = \"x\"\n[axes.steering]\nindex = 0\ncurv = 2\n");
    // No display on purpose: the map is checked before vde-drive looks for one.
    const demo_test::RunResult r =
        demo_test::run("env -u DISPLAY -u WAYLAND_DISPLAY " + demo_test::drive_exe() + " --device-map " + path);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(path + ":5: key 'axes.steering.curv': unknown key"), std::string::npos) << r.err;
}
