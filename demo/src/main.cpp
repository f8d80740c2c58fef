// vde-drive: drive a car of vehicles/*.toml over a world of worlds/*.toml (issue 5).
//
//   vde-drive [--vehicle FILE] [--world FILE]                      # interactive, F1 lists the keys
//   vde-drive --frames 600 --autopilot --screenshot out.png        # headless, no display needed
//
// Files are loaded and checked before any window opens, so a bad file is reported (exit 2) on
// any machine; a missing display is reported with the headless command (exit 1).
#include <iostream>
#include <optional>

#include "calibration.hpp"
#include "car_meshes.hpp"
#include "device_map.hpp"
#include "drive_app.hpp"
#include "options.hpp"
#include "sound_listener.hpp"
#include "vde/files.hpp"
#include "window.hpp"

int main(int argc, char** argv) {
    drive::Options options;
    if (const auto code = drive::parse_options(argc, argv, options)) return *code;
    if (!options.calibrate.empty()) return drive::run_calibration(options.calibrate, options.device_map);

    vde::WorldSettings world;
    vde::VehicleSettings car;
    drive::CarMeshes meshes;
    try {
        world = vde::load_world(options.world);
        car = vde::load_vehicle(options.vehicle);
        meshes = drive::load_car_meshes(car);
        if (!options.device_map.empty()) (void)drive::load_device_map(options.device_map); // checked before any window
        if (options.race_laps > 0 && (world.roads.empty() || !world.roads.front().closed)) {
            std::cerr << "vde-drive: --race: " << options.world
                      << " has no closed road to race on (its first [[roads]] must have closed = true)\n";
            return 2;
        }
        if (!options.trailer.empty()) {
            const vde::VehicleSettings trailer = vde::load_vehicle(options.trailer);
            (void)drive::load_car_meshes(trailer);
            if (!trailer.is_trailer()) {
                std::cerr << "vde-drive: --trailer " << options.trailer << ": " << trailer.name
                          << " is not a trailer (its file has no [hitch])\n";
                return 2;
            }
            if (!car.tow_ball) {
                std::cerr << "vde-drive: --trailer: " << car.name << " (" << options.vehicle
                          << ") has no [tow_ball] to tow it; vehicles/skoda_octavia_combi.toml has one\n";
                return 2;
            }
        }
    } catch (const vde::FileError& e) {
        std::cerr << "vde-drive: " << e.what() << "\n";
        return 2;
    } catch (const drive::CarMeshError& e) {
        std::cerr << "vde-drive: " << e.what() << "\n";
        return 2;
    }
    for (const std::string& w : meshes.warnings) std::cerr << "vde-drive: warning: " << w << "\n";

    std::string why;
    if (!options.headless() && !drive::display_available(&why)) {
        std::cerr << drive::no_display_message(why);
        return 1;
    }
    try {
        drive::DriveApp app(options, std::move(world), std::move(car), meshes);
        // Sound (demo/audio, issue 6): interactive runs only, so headless runs make no sound.
        std::optional<drive::SoundListener> sound;
        if (!options.headless()) app.add_listener(&sound.emplace(app));
        return app.run();
    } catch (const drive::DisplayError& e) {
        std::cerr << drive::no_display_message(e.what());
        return 1;
    } catch (const vde::FileError& e) {
        std::cerr << "vde-drive: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "vde-drive: " << e.what() << "\n";
        return 1;
    }
}
