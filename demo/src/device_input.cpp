#include "device_input.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sdl_haptic.hpp"

namespace drive {

namespace {

// A gamepad's stick and triggers, calibrated once here: SDL_GameController already normalises
// every pad to the same ranges.
const AxisSpec pad_stick{0, -32768, 32767, false, 0.12, 1.6}; // dead zone: a thumb's rest wobble; curve: finer near centre
const AxisSpec pad_trigger{0, 0, 32767, false, 0.04, 1.0};

} // namespace

struct DeviceInput::Device {
    SDL_JoystickID id = -1;
    SDL_Joystick* joystick = nullptr;    // a mapped wheel or pedals
    SDL_GameController* pad = nullptr;   // or a gamepad
    std::optional<DeviceMap> map;
    std::string name;
    std::unique_ptr<ForceFeedbackLoop> ffb;
    int axes = 0; // the device's own count: a map's axis beyond it stays at rest

    ~Device() {
        ffb.reset(); // the motor's thread stops before its joystick closes
        if (pad) SDL_GameControllerClose(pad);
        if (joystick) SDL_JoystickClose(joystick);
    }
    int axis(const AxisSpec& s) const { return SDL_JoystickGetAxis(joystick, s.index); }
    bool has(const AxisSpec& s) const { return s.mapped() && s.index < axes; }
};

HapticFactory sdl_haptic_factory() {
    return [](SDL_Joystick* j, std::string* why) -> std::unique_ptr<HapticOutput> { return SdlHaptic::open(j, why); };
}

DeviceInput::DeviceInput(std::optional<DeviceMap> user_map, std::vector<DeviceMap> shipped, HapticFactory haptics)
    : user_map_(std::move(user_map)), shipped_(std::move(shipped)), haptics_(std::move(haptics)) {
    // Pads and wheels are read while the window is in the background too: a driver's hands are
    // on the wheel, not on the mouse that would give the window focus.
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    started_ = SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER) == 0;
    if (!started_) note(std::string("no gamepads or wheels: ") + SDL_GetError() + " (the keyboard works)");
}

DeviceInput::~DeviceInput() {
    devices_.clear();
    if (started_) SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER);
}

void DeviceInput::note(std::string m) { message_ = std::move(m); }

std::string DeviceInput::take_message() {
    std::string m;
    m.swap(message_);
    return m;
}

std::vector<std::string> DeviceInput::device_names() const {
    std::vector<std::string> names;
    for (const auto& d : devices_) names.push_back(d->name);
    return names;
}

DeviceInput::Device* DeviceInput::find(SDL_JoystickID id) {
    for (auto& d : devices_)
        if (d->id == id) return d.get();
    return nullptr;
}

void DeviceInput::add(int index) {
    const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(index);
    if (id < 0 || find(id)) return; // gone already, or announced twice (at start-up)
    const char* raw_name = SDL_JoystickNameForIndex(index);
    const std::string name = raw_name ? raw_name : "unnamed joystick";
    auto d = std::make_unique<Device>();
    d->id = id;
    d->name = name;
    // A mapping beats SDL's gamepad guess: some wheels are listed as gamepads, with the wheel
    // as a stick and the pedals as triggers.
    const DeviceMap* map = nullptr;
    if (user_map_ && user_map_->matches(name)) map = &*user_map_;
    else map = pick_device_map(shipped_, name);
    if (map) {
        d->joystick = SDL_JoystickOpen(index);
        if (!d->joystick) return note("cannot open " + name + ": " + SDL_GetError());
        d->map = *map;
        const int axes = d->axes = SDL_JoystickNumAxes(d->joystick);
        std::string text = name + " connected (" + map->file + ")";
        for (const AxisSpec* s : {&map->steering, &map->throttle, &map->brake, &map->clutch, &map->handbrake, &map->pedals})
            if (s->mapped() && s->index >= axes) {
                text = name + ": " + map->file + " uses axis " + std::to_string(s->index) + " but the device has " +
                       std::to_string(axes) + "; that input stays at rest";
                break;
            }
        if (map->force_feedback && haptics_) {
            std::string why;
            if (auto out = haptics_(d->joystick, &why))
                d->ffb = std::make_unique<ForceFeedbackLoop>(std::move(out), *map->force_feedback);
            else text += "; no force feedback: " + why;
        }
        note(text);
    } else if (SDL_IsGameController(index)) {
        d->pad = SDL_GameControllerOpen(index);
        if (!d->pad) return note("cannot open " + name + ": " + SDL_GetError());
        note(name + " connected (gamepad: left stick steers, triggers throttle/brake, shoulders shift)");
    } else {
        return note(name + " has no mapping: start with --device-map FILE (see docs/input.md)");
    }
    devices_.push_back(std::move(d));
}

void DeviceInput::remove(SDL_JoystickID id) {
    const auto it = std::find_if(devices_.begin(), devices_.end(), [id](const auto& d) { return d->id == id; });
    if (it == devices_.end()) return;
    const std::string name = (*it)->name;
    devices_.erase(it);
    note(devices_.empty() ? name + " unplugged: back to the keyboard" : name + " unplugged");
}

std::optional<Action> DeviceInput::button(SDL_JoystickID id, int b, bool down) {
    const Device* d = find(id);
    if (!d || !d->map || !down) return std::nullopt;
    for (const ButtonBinding& bb : d->map->buttons)
        if (bb.button == b) return bb.action;
    return std::nullopt;
}

std::optional<Action> DeviceInput::handle(const SDL_Event& e) {
    if (!started_) return std::nullopt;
    switch (e.type) {
    case SDL_JOYDEVICEADDED: add(e.jdevice.which); return std::nullopt;
    case SDL_JOYDEVICEREMOVED: remove(e.jdevice.which); return std::nullopt;
    case SDL_JOYBUTTONDOWN: return button(e.jbutton.which, e.jbutton.button, true);
    case SDL_CONTROLLERBUTTONDOWN: {
        const Device* d = find(e.cbutton.which);
        if (!d || !d->pad) return std::nullopt;
        switch (e.cbutton.button) {
        case SDL_CONTROLLER_BUTTON_RIGHTSHOULDER: return Action::shift_up;
        case SDL_CONTROLLER_BUTTON_LEFTSHOULDER: return Action::shift_down;
        case SDL_CONTROLLER_BUTTON_Y: return Action::toggle_gearbox;
        case SDL_CONTROLLER_BUTTON_BACK: return Action::reset_car;
        case SDL_CONTROLLER_BUTTON_START: return Action::pause;
        case SDL_CONTROLLER_BUTTON_DPAD_RIGHT: return Action::next_vehicle;
        default: return std::nullopt;
        }
    }
    default: return std::nullopt;
    }
}

DeviceChannels DeviceInput::read(double car_lock_rad) const {
    DeviceChannels c;
    for (const auto& d : devices_) {
        double throttle = 0, brake = 0, clutch = 0, handbrake = 0, steering = 0;
        if (d->pad) {
            SDL_GameController* p = d->pad;
            // SDL's stick reads negative to the left; VDE steers positive to the left.
            steering = -centred_value(SDL_GameControllerGetAxis(p, SDL_CONTROLLER_AXIS_LEFTX), pad_stick);
            throttle = pedal_value(SDL_GameControllerGetAxis(p, SDL_CONTROLLER_AXIS_TRIGGERRIGHT), pad_trigger);
            brake = pedal_value(SDL_GameControllerGetAxis(p, SDL_CONTROLLER_AXIS_TRIGGERLEFT), pad_trigger);
            handbrake = SDL_GameControllerGetButton(p, SDL_CONTROLLER_BUTTON_A) ? 1.0 : 0.0;
            clutch = SDL_GameControllerGetButton(p, SDL_CONTROLLER_BUTTON_X) ? 1.0 : 0.0;
        } else {
            const DeviceMap& m = *d->map;
            const double angle =
                d->has(m.steering) ? wheel_angle_rad(centred_value(d->axis(m.steering), m.steering), m.range_deg) : 0.0;
            steering = steering_from_wheel(angle, m.range_deg, car_lock_rad);
            if (!c.has_wheel) {
                c.has_wheel = true;
                c.wheel_angle_rad = angle;
                c.half_range_rad = 0.5 * m.range_deg * std::numbers::pi / 180.0;
            }
            if (d->has(m.pedals)) {
                const PedalPair pp = combined_pedals(d->axis(m.pedals), m.pedals);
                throttle = pp.throttle;
                brake = pp.brake;
            }
            if (d->has(m.throttle)) throttle = pedal_value(d->axis(m.throttle), m.throttle);
            if (d->has(m.brake)) brake = pedal_value(d->axis(m.brake), m.brake);
            if (d->has(m.clutch)) clutch = pedal_value(d->axis(m.clutch), m.clutch);
            if (d->has(m.handbrake)) handbrake = pedal_value(d->axis(m.handbrake), m.handbrake);
            if (m.handbrake_button >= 0 && SDL_JoystickGetButton(d->joystick, m.handbrake_button)) handbrake = 1.0;
            if (m.clutch_button >= 0 && SDL_JoystickGetButton(d->joystick, m.clutch_button)) clutch = 1.0;
        }
        c.active = true;
        c.throttle = std::max(c.throttle, throttle);
        c.brake = std::max(c.brake, brake);
        c.clutch = std::max(c.clutch, clutch);
        c.handbrake = std::max(c.handbrake, handbrake);
        if (std::abs(steering) > std::abs(c.steering)) c.steering = steering;
    }
    return c;
}

void DeviceInput::feed_force(double torque_nm, double speed_m_s, bool paused) {
    ForceFeedbackCar car;
    car.steering_torque_nm = torque_nm;
    car.speed_m_s = speed_m_s;
    feed_force(car, paused);
}

void DeviceInput::feed_force(const ForceFeedbackCar& car, bool paused) {
    // Joystick state (the wheel's angle) is read here on the main thread; the motor's thread gets
    // plain numbers only.
    for (const auto& d : devices_) {
        if (!d->ffb) continue;
        const DeviceMap& m = *d->map;
        ForceFeedbackTarget t;
        t.steering_torque_nm = car.steering_torque_nm;
        t.speed_m_s = car.speed_m_s;
        t.texture_roughness = car.texture_roughness;
        t.texture_wavelength_m = car.texture_wavelength_m;
        if (car.jolt_dv_m_s != 0.0 && !paused) d->ffb->jolt(car.jolt_dv_m_s);
        t.wheel_angle_rad =
            d->has(m.steering) ? wheel_angle_rad(centred_value(d->axis(m.steering), m.steering), m.range_deg) : 0.0;
        t.half_range_rad = 0.5 * m.range_deg * std::numbers::pi / 180.0;
        d->ffb->set_target(t);
        d->ffb->set_paused(paused);
    }
}

bool DeviceInput::force_clipping() const {
    for (const auto& d : devices_)
        if (d->ffb && d->ffb->clipping()) return true;
    return false;
}

bool DeviceInput::has_force_feedback() const {
    for (const auto& d : devices_)
        if (d->ffb) return true;
    return false;
}

} // namespace drive
