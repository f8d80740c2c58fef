// The sound of a car hitting something: a short clip made in code (a low thump that drops in
// pitch as the panel rings down, and a crunch of band-passed noise), played from a small pool of
// OpenAL sources at the point of contact, so distance and direction come from OpenAL like the
// engine's. Bigger impacts play louder and a little lower. On an AudioDevice without a device
// every call does nothing.
#pragma once

#include <cstddef>
#include <vector>

#include "audio/audio_device.hpp"
#include "audio/impact_trigger.hpp"

namespace vde::audio {

inline constexpr double impact_clip_s = 0.35; // the clip's length, s
inline constexpr unsigned impact_variants = 3; // clips with other noise and pitch, so repeats differ

// The clip, peak 0.9, starting and ending at exact zero (no click). Deterministic.
std::vector<float> impact_clip(double sample_rate_hz, unsigned variant);

class ImpactSounds {
public:
    // voices: impacts that can sound at once; a new one takes the voice that started first.
    explicit ImpactSounds(AudioDevice& device, int voices = 8);
    ~ImpactSounds();
    ImpactSounds(const ImpactSounds&) = delete;
    ImpactSounds& operator=(const ImpactSounds&) = delete;

    void play(const Impact& impact);
    int played() const { return played_; } // impacts started so far
    bool audible() const { return !sources_.empty(); }

    // Pitch factor for an impulse: 1.15 for the softest, 0.85 at full gain and above.
    static double pitch_for(double gain);

private:
    std::vector<unsigned> sources_, buffers_;
    std::size_t next_ = 0;
    int played_ = 0;
};

} // namespace vde::audio
