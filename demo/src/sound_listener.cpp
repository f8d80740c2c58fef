#include "sound_listener.hpp"

#include <SDL2/SDL.h>

#include "car_session.hpp"
#include "drive_app.hpp"

namespace drive {

namespace {
// A new sound when the engine is another one; tuning that leaves the engine alone keeps it.
bool same_engine(const vde::VehicleSettings& a, const vde::VehicleSettings& b) {
    return a.name == b.name && a.engine.cylinders == b.engine.cylinders && a.engine.redline_rpm == b.engine.redline_rpm &&
           a.engine.sound == b.engine.sound && a.source_path == b.source_path;
}

// The car's heading: its x axis in the world frame, from the orientation quaternion.
vde::Vec3 forward_of(const vde::Quat& q) {
    return {1.0 - 2.0 * (q.y * q.y + q.z * q.z), 2.0 * (q.x * q.y + q.w * q.z), 2.0 * (q.x * q.z - q.w * q.y)};
}
} // namespace

SoundListener::SoundListener(const DriveApp& app) : app_(&app) { follow_car_changes(); }

SoundListener::~SoundListener() = default;

void SoundListener::follow_car_changes() {
    const vde::VehicleSettings& now = app_->session().vehicle();
    if (car_ && same_engine(now, settings_)) {
        settings_ = now; // tuning: the mapping reads the new values, the voice stays
        return;
    }
    car_.reset();
    settings_ = now;
    car_ = std::make_unique<vde::audio::VehicleAudio>(device_, settings_);
}

void SoundListener::read_keys() {
    const Uint8* keys = SDL_GetKeyboardState(nullptr);
    car_->horn(keys[SDL_SCANCODE_H] != 0);
    auto pressed = [&](bool down, bool& held) {
        const bool edge = down && !held;
        held = down;
        return edge;
    };
    if (pressed(keys[SDL_SCANCODE_M] != 0, mute_held_)) device_.toggle_mute();
    if (pressed(keys[SDL_SCANCODE_EQUALS] || keys[SDL_SCANCODE_KP_PLUS], up_held_)) device_.volume_up();
    if (pressed(keys[SDL_SCANCODE_MINUS] || keys[SDL_SCANCODE_KP_MINUS], down_held_)) device_.volume_down();
}

void SoundListener::update(const vde::VehicleState& state, const vde::DriverInputs& inputs, double /*dt_s*/) {
    follow_car_changes();
    read_keys();
    // The listener rides with the car: the demo has one car and its cameras stay within a few
    // metres of it, inside the full-level distance, so only other cars would hear a difference.
    // When DriveApp passes its CameraView to listeners, set the listener from the camera eye.
    vde::audio::Listener l;
    l.position = state.position;
    l.velocity = state.velocity;
    l.forward = forward_of(state.orientation);
    device_.set_listener(l);
    car_->update(state, inputs);
    for (const TimedCollision& c : app_->session().frame_collisions())
        if (const auto impact = impact_trigger_.consider(c.event, c.time_s)) impacts_.play(*impact);
}

} // namespace drive
