// vde-drive's sound (issue 6): the driven car's engine, tyres, brakes and horn through
// demo/audio's VehicleAudio, fed every frame as a FrameListener, and the impacts of the frame's
// collisions (issue 11) where they happened. Its keys are read straight from
// SDL's keyboard state, so the demo's key handling needs nothing for them:
//   H horn (while held), M mute on/off, + / - volume up / down (3 dB a press).
// Without an audio device it says so once on stderr and the demo runs on silently.
#pragma once

#include <memory>
#include <vector>

#include "audio/audio_device.hpp"
#include "audio/impact_sound.hpp"
#include "audio/impact_trigger.hpp"
#include "audio/vehicle_audio.hpp"
#include "frame_listener.hpp"
#include "vde/vehicle_settings.hpp"

namespace drive {

class DriveApp;

class SoundListener final : public FrameListener {
public:
    // Follows app.session()'s car, including car changes (V, 1-9) and tuning.
    explicit SoundListener(const DriveApp& app);
    ~SoundListener() override;

    void update(const vde::VehicleState& state, const vde::DriverInputs& inputs, double dt_s) override;

    vde::audio::AudioDevice& device() { return device_; }
    // The AI cars' engines (issue 12), one voice per car, in the session's order.
    std::size_t ai_voices() const { return ai_.size(); }
    const vde::audio::VehicleAudio& ai_voice(std::size_t k) const { return *ai_[k].audio; }

private:
    void follow_car_changes();
    void follow_ai_cars();
    void read_keys();

    const DriveApp* app_;
    vde::audio::AudioDevice device_;
    vde::VehicleSettings settings_; // a copy: VehicleAudio keeps a reference to its settings
    std::unique_ptr<vde::audio::VehicleAudio> car_;
    struct AiVoice {
        std::unique_ptr<vde::VehicleSettings> settings; // held apart: VehicleAudio keeps a reference
        std::unique_ptr<vde::audio::VehicleAudio> audio;
    };
    std::vector<AiVoice> ai_;
    vde::audio::ImpactTrigger impact_trigger_;
    vde::audio::ImpactSounds impacts_{device_};
    bool mute_held_ = false, up_held_ = false, down_held_ = false; // for press edges
};

} // namespace drive
