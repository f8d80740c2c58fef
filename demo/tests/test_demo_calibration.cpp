// The wheel calibration (vde-drive --calibrate) through SDL's virtual joystick: each step's axis,
// its range and its inversion are recorded, and the mapping file written reads back to the same
// map, whose axes then read 0 at rest and 1 floored.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "calibration.hpp"
#include "device_map.hpp"

using namespace drive;

namespace {

class DemoCalibration : public ::testing::Test {
protected:
    void SetUp() override {
        setenv("SDL_VIDEODRIVER", "dummy", 1);
        setenv("SDL_AUDIODRIVER", "dummy", 1);
        ASSERT_EQ(SDL_Init(SDL_INIT_JOYSTICK), 0) << SDL_GetError();
        SDL_VirtualJoystickDesc d{};
        d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
        d.type = SDL_JOYSTICK_TYPE_WHEEL;
        d.naxes = 4;
        d.nbuttons = 8;
        d.name = "Test Racing Wheel";
        const int index = SDL_JoystickAttachVirtualEx(&d);
        ASSERT_GE(index, 0) << SDL_GetError();
        j_ = SDL_JoystickOpen(index);
        ASSERT_NE(j_, nullptr) << SDL_GetError();
    }
    void TearDown() override {
        if (j_) SDL_JoystickClose(j_);
        SDL_Quit();
    }
    void set(int axis, int v) { ASSERT_EQ(SDL_JoystickSetVirtualAxis(j_, axis, Sint16(v)), 0) << SDL_GetError(); }

    // Plays a person following the prompts: rest readings, the steering's locks, then each pedal
    // pressed half way through its step. left/right: the steering axis at the two locks.
    CalibrationPrompt person(int left, int right, bool clutch) {
        return [this, left, right, clutch](CalibrationStep step, double share) {
            set(0, 500);     // steering centre
            set(1, 32767);   // throttle released: reads high (an inverted pedal)
            set(2, -32000);  // brake released
            set(3, 32767);   // clutch released: high, like the throttle
            const bool pressed = share > 0.3 && share < 0.7;
            switch (step) {
            case CalibrationStep::rest: break;
            case CalibrationStep::steering:
                if (share > 0.2 && share <= 0.5) set(0, left);
                else if (share > 0.5 && share < 0.9) set(0, right);
                break;
            case CalibrationStep::throttle:
                if (pressed) set(1, -32768);
                break;
            case CalibrationStep::brake:
                if (pressed) set(2, 20000);
                break;
            case CalibrationStep::clutch:
                if (pressed && clutch) set(3, -30000);
                break;
            }
        };
    }

    SDL_Joystick* j_ = nullptr;
};

std::string temp(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "vde_calibration_tests";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

} // namespace

TEST_F(DemoCalibration, RecordsEachAxisRangeAndInversionAndWritesAMapThatReadsBack) {
    const DeviceMap m = calibrate_joystick(j_, DeviceMap{}, person(-30000, 31000, true), 20, 0);
    EXPECT_EQ(m.name, "Test Racing Wheel");
    ASSERT_EQ(m.match.size(), 1u);
    EXPECT_EQ(m.match[0], "Test Racing Wheel");
    EXPECT_EQ(m.steering.index, 0);
    EXPECT_EQ(m.steering.raw_min, -30000);
    EXPECT_EQ(m.steering.raw_max, 31000);
    EXPECT_FALSE(m.steering.invert) << "the left lock read low";
    EXPECT_EQ(m.throttle.index, 1);
    EXPECT_EQ(m.throttle.raw_min, -32768);
    EXPECT_EQ(m.throttle.raw_max, 32767);
    EXPECT_TRUE(m.throttle.invert) << "released reads high";
    EXPECT_EQ(m.brake.index, 2);
    EXPECT_EQ(m.brake.raw_min, -32000);
    EXPECT_EQ(m.brake.raw_max, 20000);
    EXPECT_FALSE(m.brake.invert);
    EXPECT_EQ(m.clutch.index, 3);
    EXPECT_EQ(m.clutch.raw_min, -30000);
    EXPECT_EQ(m.clutch.raw_max, 32767);
    EXPECT_TRUE(m.clutch.invert);

    // The file it writes loads back to the same map, and its axes read as calibrated.
    const std::string path = temp("calibrated.toml");
    std::ofstream(path) << device_map_toml(m);
    const DeviceMap back = load_device_map(path);
    EXPECT_EQ(device_map_toml(back), device_map_toml(m));
    EXPECT_DOUBLE_EQ(pedal_value(32767, back.throttle), 0.0);
    EXPECT_DOUBLE_EQ(pedal_value(-32768, back.throttle), 1.0);
    EXPECT_DOUBLE_EQ(pedal_value(-32000, back.brake), 0.0);
    EXPECT_DOUBLE_EQ(pedal_value(20000, back.brake), 1.0);
    EXPECT_DOUBLE_EQ(centred_value(-30000, back.steering), -1.0) << "left lock: SDL's -1 end";
    EXPECT_DOUBLE_EQ(centred_value(31000, back.steering), 1.0);
}

TEST_F(DemoCalibration, AnInvertedWheelAndAMissingClutchKeepTheBaseMapsOtherFields) {
    // A base map: its name, dead zones, buttons and force feedback are kept; its axes recalibrated.
    const std::string base_path = temp("base.toml");
    std::ofstream(base_path) << "[device]\nname = \"My wheel\"\nmatch = [\"Racing\"]\nrange_deg = 540\n"
                                "[axes.steering]\nindex = 3\ndead_zone = 0.05\n[axes.clutch]\nindex = 2\n"
                                "[buttons]\nshift_up = 4\nhandbrake = 6\n[force_feedback]\ngain = 0.5\n";
    const DeviceMap base = load_device_map(base_path);
    const DeviceMap m = calibrate_joystick(j_, base, person(32000, -31000, false), 20, 0);
    EXPECT_EQ(m.name, "My wheel");
    EXPECT_EQ(m.match, std::vector<std::string>{"Racing"});
    EXPECT_EQ(m.range_deg, 540.0);
    EXPECT_EQ(m.steering.index, 0);
    EXPECT_EQ(m.steering.raw_min, -31000);
    EXPECT_EQ(m.steering.raw_max, 32000);
    EXPECT_TRUE(m.steering.invert) << "the left lock read high";
    EXPECT_EQ(m.steering.dead_zone, 0.0) << "the base's steering was another axis";
    EXPECT_FALSE(m.clutch.mapped()) << "no axis moved in the clutch step";
    EXPECT_EQ(m.handbrake_button, 6);
    ASSERT_EQ(m.buttons.size(), 1u);
    EXPECT_EQ(m.buttons[0].button, 4);
    ASSERT_TRUE(m.force_feedback.has_value());
    EXPECT_EQ(m.force_feedback->gain, 0.5);
    const std::string path = temp("inverted.toml");
    std::ofstream(path) << device_map_toml(m);
    const DeviceMap back = load_device_map(path);
    EXPECT_EQ(device_map_toml(back), device_map_toml(m));
    EXPECT_DOUBLE_EQ(centred_value(32000, back.steering), -1.0) << "left lock, read through the inversion";
}

TEST_F(DemoCalibration, NoSteeringMovementIsAClearError) {
    const auto still = [this](CalibrationStep, double) { set(0, 0); };
    try {
        (void)calibrate_joystick(j_, DeviceMap{}, still, 5, 0);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no axis moved while steering"), std::string::npos) << e.what();
    }
    EXPECT_EQ(run_calibration(temp("never.toml"), temp("no_such_base.toml")), 2) << "a bad base map";
}
