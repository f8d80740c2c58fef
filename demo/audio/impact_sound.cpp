#include "audio/impact_sound.hpp"

#include <AL/al.h>
#include <AL/alext.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "audio/dsp.hpp"

namespace vde::audio {

std::vector<float> impact_clip(double fs, unsigned variant) {
    const auto n = static_cast<std::size_t>(impact_clip_s * fs);
    std::vector<float> out(n);
    Noise noise(0x1234567u + variant * 0x9E3779B9u);
    // Each variant is a slightly other panel: its thump and crunch sit a few semitones apart.
    const double tune = std::pow(2.0, (static_cast<double>(variant % impact_variants) - 1.0) * 3.0 / 12.0);
    BandPass crunch, rattle;
    crunch.set(850.0 * tune, 1.1, fs);
    rattle.set(3200.0 * tune, 2.0, fs);
    Oscillator thump;
    std::vector<double> raw(n);
    double peak = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / fs;
        // 150 Hz falling to 55 Hz over the first 80 ms: the body panel's fundamental going slack.
        const double f = (55.0 + 95.0 * std::exp(-t / 0.08)) * tune;
        const double x = noise.next();
        const double v = 0.9 * thump.step(f, fs) * std::exp(-t / 0.07) +
                         0.8 * crunch.step(x) * BandPass::noise_gain(850.0 * tune, 1.1, fs) * std::exp(-t / 0.03) +
                         0.35 * rattle.step(x) * BandPass::noise_gain(3200.0 * tune, 2.0, fs) * std::exp(-t / 0.012);
        raw[i] = v;
        peak = std::max(peak, std::abs(v));
    }
    // 1.5 ms in and 40 ms out: the clip starts and ends at zero however it is cut.
    const double attack = 0.0015 * fs, release = 0.04 * fs;
    for (std::size_t i = 0; i < n; ++i) {
        const double from_end = static_cast<double>(n - 1 - i);
        const double env = std::min({1.0, static_cast<double>(i) / attack, from_end / release});
        out[i] = static_cast<float>(0.9 * raw[i] / peak * env);
    }
    return out;
}

double ImpactSounds::pitch_for(double gain) { return 1.15 - 0.3 * std::clamp(gain, 0.0, 1.0); }

ImpactSounds::ImpactSounds(AudioDevice& device, int voices) {
    if (!device.available() || voices <= 0) return;
    alGetError();
    buffers_.resize(impact_variants);
    alGenBuffers(static_cast<ALsizei>(buffers_.size()), buffers_.data());
    if (alGetError() != AL_NO_ERROR) {
        buffers_.clear();
        return;
    }
    const bool float_format = alIsExtensionPresent("AL_EXT_FLOAT32") == AL_TRUE;
    for (unsigned v = 0; v < impact_variants; ++v) {
        const std::vector<float> clip = impact_clip(device.sample_rate(), v);
        if (float_format) {
            alBufferData(buffers_[v], AL_FORMAT_MONO_FLOAT32, clip.data(), static_cast<ALsizei>(clip.size() * sizeof(float)),
                         device.sample_rate());
        } else {
            std::vector<std::int16_t> pcm(clip.size());
            for (std::size_t i = 0; i < clip.size(); ++i) pcm[i] = static_cast<std::int16_t>(std::lround(clip[i] * 32767.0f));
            alBufferData(buffers_[v], AL_FORMAT_MONO16, pcm.data(), static_cast<ALsizei>(pcm.size() * sizeof(std::int16_t)),
                         device.sample_rate());
        }
    }
    sources_.resize(static_cast<std::size_t>(voices));
    alGenSources(static_cast<ALsizei>(sources_.size()), sources_.data());
    if (alGetError() != AL_NO_ERROR) {
        sources_.clear();
        alDeleteBuffers(static_cast<ALsizei>(buffers_.size()), buffers_.data());
        buffers_.clear();
        return;
    }
    for (unsigned s : sources_) {
        alSourcef(s, AL_REFERENCE_DISTANCE, static_cast<ALfloat>(AudioDevice::reference_distance_m));
        alSourcef(s, AL_ROLLOFF_FACTOR, 1.0f);
        alSourcef(s, AL_MAX_DISTANCE, 2000.0f);
    }
}

ImpactSounds::~ImpactSounds() {
    if (sources_.empty()) return;
    for (unsigned s : sources_) {
        alSourceStop(s);
        alSourcei(s, AL_BUFFER, 0);
    }
    alDeleteSources(static_cast<ALsizei>(sources_.size()), sources_.data());
    alDeleteBuffers(static_cast<ALsizei>(buffers_.size()), buffers_.data());
}

void ImpactSounds::play(const Impact& i) {
    if (sources_.empty()) return;
    const unsigned s = sources_[next_];
    next_ = (next_ + 1) % sources_.size();
    alSourceStop(s);
    alSourcei(s, AL_BUFFER, static_cast<ALint>(buffers_[i.variant % buffers_.size()]));
    alSource3f(s, AL_POSITION, static_cast<ALfloat>(i.point_m.x), static_cast<ALfloat>(i.point_m.y),
               static_cast<ALfloat>(i.point_m.z));
    alSourcef(s, AL_GAIN, static_cast<ALfloat>(std::clamp(i.gain, 0.0, 1.0)));
    alSourcef(s, AL_PITCH, static_cast<ALfloat>(pitch_for(i.gain)));
    alSourcePlay(s);
    ++played_;
}

} // namespace vde::audio
