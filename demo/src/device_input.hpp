// Gamepads, wheels and pedals through SDL, beside the keyboard (which always works). A gamepad
// SDL knows is read through SDL_GameController: left stick steers, triggers are throttle and
// brake, shoulder buttons shift. Any other joystick (a wheel, pedals) needs a DeviceMap: the one
// given with --device-map if its match rule fits, else a shipped one picked by the device's name.
// Devices come and go while driving (SDL_JOYDEVICEADDED/REMOVED); each change is a message.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <SDL2/SDL.h>

#include "device_map.hpp"
#include "force_feedback.hpp"
#include "force_feedback_inputs.hpp"
#include "keyboard.hpp"

namespace drive {

// What the devices ask for right now. Pedals 0..1, steering -1 (full right) .. +1 (full left).
struct DeviceChannels {
    bool active = false;  // some device is connected and read
    double throttle = 0.0, brake = 0.0, clutch = 0.0, handbrake = 0.0, steering = 0.0;
    bool has_wheel = false;        // a mapped wheel: its angle below is real
    double wheel_angle_rad = 0.0;  // positive left
    double half_range_rad = 0.0;   // the wheel's half lock to lock
};

// Builds the motor for a joystick; nothing if it has none. Tests pass one that records.
using HapticFactory = std::function<std::unique_ptr<HapticOutput>(SDL_Joystick*, std::string* why)>;
HapticFactory sdl_haptic_factory();

class DeviceInput {
public:
    // Starts SDL's joystick and game-controller subsystems (a failure leaves only the keyboard,
    // with a message). Devices already plugged in arrive as events like any later one.
    DeviceInput(std::optional<DeviceMap> user_map, std::vector<DeviceMap> shipped,
                HapticFactory haptics = sdl_haptic_factory());
    ~DeviceInput();
    DeviceInput(const DeviceInput&) = delete;
    DeviceInput& operator=(const DeviceInput&) = delete;

    // Feeds one SDL event: plugging, unplugging and buttons. Returns the action a button asks for.
    std::optional<Action> handle(const SDL_Event& event);
    // The current axes and held buttons. car_lock_rad: the car's steering-wheel half lock (0 if
    // it has none), so a wheel turns the car's steering wheel 1:1.
    DeviceChannels read(double car_lock_rad) const;
    // Tells the force feedback what the car does (no-op without a force-feedback wheel).
    void feed_force(double steering_torque_nm, double speed_m_s, bool paused);
    // The same with the road texture and this frame's jolts (force_feedback_inputs.hpp).
    void feed_force(const ForceFeedbackCar& car, bool paused);
    bool force_clipping() const;
    bool has_force_feedback() const;
    // For devices plugged in from now on (tests put a recording motor here).
    void set_haptic_factory(HapticFactory h) { haptics_ = std::move(h); }

    // The newest message (a device came or went), once; empty if none since the last call.
    std::string take_message();
    std::vector<std::string> device_names() const;

private:
    struct Device;
    void add(int device_index);
    void remove(SDL_JoystickID id);
    Device* find(SDL_JoystickID id);
    std::optional<Action> button(SDL_JoystickID id, int button, bool down);
    void note(std::string m);

    std::optional<DeviceMap> user_map_;
    std::vector<DeviceMap> shipped_;
    HapticFactory haptics_;
    std::vector<std::unique_ptr<Device>> devices_;
    std::string message_;
    bool started_ = false;
};

} // namespace drive
