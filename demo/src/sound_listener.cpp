#include "sound_listener.hpp"

#include <algorithm>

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

void SoundListener::follow_ai_cars() {
    const CarSession& session = app_->session();
    ai_.resize(std::min(ai_.size(), session.ai_count())); // removed cars fall silent
    for (std::size_t k = 0; k < session.ai_count(); ++k) {
        const vde::VehicleSettings& now = session.ai_car(k).settings;
        if (k < ai_.size() && same_engine(now, *ai_[k].settings)) continue;
        AiVoice v;
        v.settings = std::make_unique<vde::VehicleSettings>(now);
        v.audio = std::make_unique<vde::audio::VehicleAudio>(device_, *v.settings);
        if (k < ai_.size()) ai_[k] = std::move(v);
        else ai_.push_back(std::move(v));
    }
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
    follow_ai_cars();
    read_keys();
    // The listener rides with the car the camera follows (the cameras stay within a few metres
    // of it, inside the full-level distance), so the other cars are heard from where they are.
    const vde::VehicleState heard = app_->followed_snapshot().state;
    vde::audio::Listener l;
    l.position = heard.position;
    l.velocity = heard.velocity;
    l.forward = forward_of(heard.orientation);
    device_.set_listener(l);
    car_->update(state, inputs);
    for (std::size_t k = 0; k < ai_.size(); ++k)
        ai_[k].audio->update(app_->session().ai_car(k).current.state, app_->session().ai_car(k).inputs);
    for (const TimedCollision& c : app_->session().frame_collisions())
        if (const auto impact = impact_trigger_.consider(c.event, c.time_s)) impacts_.play(*impact);
}

} // namespace drive
