#include "options.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#ifndef VDE_DRIVE_DATA_DIR
#define VDE_DRIVE_DATA_DIR "."
#endif

namespace drive {

std::string bundled_file(const std::string& relative) {
    std::error_code ec;
    if (std::filesystem::exists(relative, ec)) return relative;
    const std::filesystem::path p = std::filesystem::path(VDE_DRIVE_DATA_DIR) / relative;
    if (std::filesystem::exists(p, ec)) return p.string();
    return relative;
}

std::optional<int> parse_options(int argc, char** argv, Options& o) {
    CLI::App app{"vde-drive: drive a VDE car over a VDE world.\n"
                 "Keys: W/S throttle/brake, A/D steer, Up/Down shift, F1 for the full list."};
    std::string camera = "chase", units = "kmh", size;
    app.add_option("--vehicle", o.vehicle, "Vehicle file (default vehicles/corvette_c5.toml)");
    app.add_option("--world", o.world, "World file (default worlds/countryside.toml)");
    app.add_option("--frames", o.frames, "Stop after N frames")->check(CLI::NonNegativeNumber);
    app.add_flag("--autopilot", o.autopilot, "A scripted driver laps a course on the flat start area");
    app.add_option("--screenshot", o.screenshot,
                   "Write the last frame to this PNG. Headless: no window is shown, and each frame is 1/60 s "
                   "of simulated time; works without a display");
    app.add_option("--report", o.report, "Write facts about the last frame (speed, needle, camera) to this file");
    app.add_option("--size", size, "Window or screenshot size, WIDTHxHEIGHT (default 1280x720)");
    app.add_flag("--fullscreen", o.fullscreen, "Start full screen");
    app.add_option("--camera", camera, "chase, hood, wheel, side or orbit")
        ->check(CLI::IsMember({"chase", "hood", "wheel", "side", "orbit"}));
    app.add_option("--units", units, "kmh or mph")->check(CLI::IsMember({"kmh", "mph"}));
    app.add_flag("--debug-lines", o.debug_lines, "Show the heading, velocity and tyre force lines");
    app.add_flag("--collision-shapes", o.collision_shapes, "Show the physics' collision shapes");
    app.add_flag("--wireframe", o.wireframe, "Draw the scene as wireframe");
    app.add_flag("--tuning", o.tuning, "Open the tuning panel");
    app.add_flag("--keys", o.key_help, "Show the key list (F1)");
    app.add_option("--device-map", o.device_map,
                   "Mapping file for a wheel or pedals (TOML, docs/input.md); without it, a map from demo/devices/ "
                   "is picked by the device's name");
    app.add_flag("--no-devices", o.no_devices, "Keyboard only: ignore gamepads, wheels and pedals");
    app.add_option("--calibrate", o.calibrate,
                   "Calibrate the plugged-in wheel on the console (each axis's range and whether it is inverted) "
                   "and write its mapping file here; --device-map gives the map to start from (buttons, dead "
                   "zones, force feedback)");
    app.add_flag("--hide-car", o.hide_car, "Draw everything but the cars, the AI's too (to compare pictures with and without them)");
    app.add_option("--ai,--ai-cars", o.ai_cars, "AI cars driving the world's road (N adds one, Shift+N removes one)")
        ->check(CLI::Range(0, max_ai_cars));
    app.add_option("--race", o.race_laps,
                   "A race of LAPS laps on the world's first road (closed), against the --ai cars: a countdown, "
                   "laps, positions and a lap timer, and a finish table; --autopilot races your car too")
        ->check(CLI::Range(1, 100));
    app.add_option("--trailer", o.trailer,
                   "Trailer file hitched to the car at the start (the car needs a [tow_ball], e.g. "
                   "vehicles/skoda_octavia_combi.toml); T detaches and hitches it (default trailer: "
                   "vehicles/trailers/touring_caravan.toml)");
    app.add_option("--start-x", o.start_x_m, "Start position x, m (default 0)");
    app.add_option("--start-y", o.start_y_m, "Start position y, m (default 0)");
    app.add_option("--start-yaw", o.start_yaw_deg, "Start heading, degrees from east, anticlockwise (default 90: north)");
    app.footer("Headless (no display needed):\n"
               "  vde-drive --frames 600 --autopilot --screenshot out.png [--vehicle F] [--world F]\n"
               "Exit status: 0 success, 1 no display or a graphics failure, 2 bad file or arguments.");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (!size.empty()) {
        char x = 0;
        std::istringstream s(size);
        if (!(s >> o.width >> x >> o.height) || x != 'x' || o.width < 64 || o.height < 64 || o.width > 8192 ||
            o.height > 8192) {
            std::cerr << "vde-drive: --size: expected WIDTHxHEIGHT between 64x64 and 8192x8192, got '" << size << "'\n";
            return 2;
        }
    }
    parse_camera(camera.c_str(), o.camera);
    o.unit = units == "mph" ? SpeedUnit::mph : SpeedUnit::kmh;
    if (o.vehicle.empty()) o.vehicle = bundled_file("vehicles/corvette_c5.toml");
    if (o.world.empty()) o.world = bundled_file("worlds/countryside.toml");
    return std::nullopt;
}

std::string no_display_message(const std::string& why) {
    return "vde-drive: cannot open a window: " + why +
           ".\n"
           "vde-drive needs a display to drive interactively. Without one, run it headless: it drives\n"
           "a scripted lap and writes a screenshot, and needs no X server:\n"
           "  vde-drive --frames 600 --autopilot --screenshot out.png [--vehicle FILE] [--world FILE]\n"
           "(--report FILE also writes the final speed, gear and camera as text.)\n";
}

} // namespace drive
