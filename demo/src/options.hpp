// vde-drive's command line.
#pragma once

#include <optional>
#include <string>

#include "cameras.hpp"
#include "hud.hpp"

namespace drive {

struct Options {
    std::string vehicle;  // vehicle file; default vehicles/corvette_c5.toml
    std::string world;    // world file; default worlds/hills.toml
    int frames = 0;       // stop after this many frames (0: run until quit)
    bool autopilot = false;
    std::string screenshot; // write the last frame here (PNG); makes the run headless
    std::string report;     // write facts about the last frame here (key = value lines)
    int width = 1280, height = 720;
    bool fullscreen = false;
    CameraMode camera = CameraMode::chase;
    SpeedUnit unit = SpeedUnit::kmh;
    bool hide_car = false; // draw the world without the cars, AI cars too (tests compare the two pictures)
    bool debug_lines = false, collision_shapes = false, wireframe = false, tuning = false, key_help = false;
    std::string device_map; // --device-map: a wheel's mapping file (docs/input.md); else shipped maps by name
    bool no_devices = false; // --no-devices: keyboard only (headless runs never read devices)
    std::string calibrate;   // --calibrate OUT: record a wheel's axes and write its mapping file (no window)
    double start_x_m = 0.0, start_y_m = 0.0, start_yaw_deg = 90.0; // the origin, facing north
    int ai_cars = 0; // --ai-cars: AI cars on the world's first road (issue 12)
    int race_laps = 0;   // --race LAPS: a race of the player and the --ai cars on the world's closed road (issue 12)
    std::string trailer; // --trailer: hitched at the start; T hitches this one (default the touring caravan)

    bool headless() const { return !screenshot.empty(); }
};

// The fixed frame time of a headless run: every frame is 1/60 s of simulated time, whatever
// the machine's speed, so a run's picture is the same on every machine.
inline constexpr double headless_frame_s = 1.0 / 60.0;

// The trailer T hitches when --trailer names none.
inline constexpr const char* default_trailer = "vehicles/trailers/touring_caravan.toml";

// The most AI cars the demo puts on the road: past it the frame time on a modest machine suffers.
inline constexpr int max_ai_cars = 16;

// Parses argv. Returns the exit code to stop with (0 after --help, 2 for bad arguments), or
// nothing to go on. Relative default paths are looked up in the working directory and then in
// the source tree the program was built from.
std::optional<int> parse_options(int argc, char** argv, Options& out);

// A bundled file (relative to the source tree): from the working directory when run in the
// source tree, else from the tree the binary was built from, so `build/vde-drive` works from anywhere.
std::string bundled_file(const std::string& relative);

// The text printed when there is no display: what happened and how to run without one.
std::string no_display_message(const std::string& why);

} // namespace drive
