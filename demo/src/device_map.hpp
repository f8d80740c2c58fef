// A device mapping file (TOML): which axis and button of a joystick-API device (a wheel, pedals)
// does what, how each axis is calibrated, and which devices the file is for. The format is in
// docs/input.md; demo/devices/ ships maps for common wheels. Every problem is a vde::FileError
// naming the file, the line and the key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "axis_map.hpp"
#include "force_feedback.hpp"
#include "keyboard.hpp"

namespace drive {

struct ButtonBinding {
    int button = -1;
    Action action = Action::shift_up;
};

struct DeviceMap {
    std::string file;                // where it was read from, for messages
    std::string name;                // what the HUD calls the device
    std::vector<std::string> match;  // substrings of SDL's device name, any case; empty = any device
    double range_deg = 900.0;        // steering wheel's rotation lock to lock, degrees
    AxisSpec steering;               // required
    AxisSpec throttle, brake, clutch, handbrake; // separate pedal axes
    AxisSpec pedals;                 // or one combined throttle/brake axis
    int handbrake_button = -1;       // held: full handbrake while pressed
    int clutch_button = -1;          // held: clutch pedal down while pressed
    std::vector<ButtonBinding> buttons; // one-shot: shift up/down and the demo's keys
    std::optional<ForceFeedbackSettings> force_feedback; // absent: no force feedback

    // Whether this map is for a device of this name (case-insensitive substring of any rule).
    bool matches(const std::string& device_name) const;
};

// Reads and checks a mapping file. Throws vde::FileError.
DeviceMap load_device_map(const std::string& path);
// The map as a mapping file's text, every field written (load_device_map reads it back to the
// same map): what the calibration writes.
std::string device_map_toml(const DeviceMap& map);

// The maps shipped in demo/devices/ (every *.toml, sorted by name), for picking one by device
// name. A broken shipped map throws: it is a bug of the tree, not of the user.
std::vector<DeviceMap> shipped_device_maps(const std::string& dir);
std::string shipped_device_map_dir();

// The first map whose match rule fits the device's name.
const DeviceMap* pick_device_map(const std::vector<DeviceMap>& maps, const std::string& device_name);

} // namespace drive
