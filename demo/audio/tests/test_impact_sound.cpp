// Impact sounds (issue 11): which collision events sound and how loud (the trigger), the clip
// itself, and the whole chain through real OpenAL Soft's wave output: an impact is heard at its
// point, a resting contact reported every step stays silent, and a ten times harder impact
// plays about three times (sqrt 10) louder.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "audio/impact_sound.hpp"
#include "audio/impact_trigger.hpp"
#include "audio/sound_file.hpp"
#include "signal_checks.hpp"
#include "wave_capture.hpp"

using namespace vde;
using namespace vde::audio;

namespace {

CollisionEvent hit(double impulse_n_s, bool began, double speed_m_s, int other_id = 3) {
    CollisionEvent e;
    e.vehicle = 0;
    e.vehicle_part = -1;
    e.other = ContactOther::object;
    e.other_id = other_id;
    e.point_m = {2.0, 0.0, 0.5};
    e.impulse_n_s = impulse_n_s;
    e.began = began;
    e.relative_speed_m_s = speed_m_s;
    return e;
}

} // namespace

TEST(ImpactTrigger, AStrikeSoundsOnceAndThePairThenWaitsItsCooldown) {
    ImpactTrigger t;
    const auto first = t.consider(hit(300.0, true, 4.0), 1.000);
    ASSERT_TRUE(first.has_value());
    EXPECT_NEAR(first->gain, std::sqrt(300.0 / 3000.0), 1e-12);
    EXPECT_DOUBLE_EQ(first->point_m.x, 2.0);
    // The same pair again within 0.3 s: silent, however hard.
    EXPECT_FALSE(t.consider(hit(2000.0, true, 6.0), 1.100));
    // Another object at the same moment sounds.
    EXPECT_TRUE(t.consider(hit(300.0, true, 4.0, 4), 1.100));
    // After the cooldown, the first pair again.
    EXPECT_TRUE(t.consider(hit(300.0, true, 4.0), 1.301));
}

TEST(ImpactTrigger, RestingAndSoftContactsAreSilent) {
    ImpactTrigger t;
    // A car leaning on a wall: its weight's share every 2 ms step, never closing: never a sound.
    for (int step = 0; step < 1000; ++step) EXPECT_FALSE(t.consider(hit(30.0, false, 0.01), step * 0.002));
    // Resting on a second object whose contact flickers off and on: "began", but not closing.
    for (int step = 0; step < 1000; step += 3) EXPECT_FALSE(t.consider(hit(30.0, true, 0.05, 8), step * 0.002));
    // Too soft to hear, however fast.
    EXPECT_FALSE(t.consider(hit(1.0, true, 3.0, 9), 3.0));
    // Closing fast without a new contact (a second blow while still touching): it sounds.
    EXPECT_TRUE(t.consider(hit(500.0, false, 3.0), 3.0));
}

TEST(ImpactTrigger, GainGrowsWithTheImpulseUpToOne) {
    ImpactTrigger t;
    double last = 0.0;
    for (double j = 2.0; j < 3000.0; j *= 1.5) {
        const double g = t.gain_for(j);
        EXPECT_GT(g, last);
        EXPECT_LE(g, 1.0);
        last = g;
    }
    EXPECT_DOUBLE_EQ(t.gain_for(3000.0), 1.0);
    EXPECT_DOUBLE_EQ(t.gain_for(1e6), 1.0);
    EXPECT_GT(ImpactSounds::pitch_for(0.05), ImpactSounds::pitch_for(1.0)); // big ones sound lower
}

TEST(ImpactClip, StartsAndEndsSilentAndHasAThump) {
    for (unsigned v = 0; v < impact_variants; ++v) {
        const std::vector<float> c = impact_clip(48000.0, v);
        ASSERT_EQ(c.size(), std::size_t(impact_clip_s * 48000.0));
        EXPECT_EQ(c.front(), 0.0f);
        EXPECT_EQ(c.back(), 0.0f);
        EXPECT_NEAR(test::peak(c), 0.9, 0.01);
        // Loud at first, nearly gone by the end: a strike, not a tone.
        const std::vector<float> head(c.begin(), c.begin() + 4800), tail(c.end() - 4800, c.end());
        EXPECT_GT(test::rms(head), 20.0 * test::rms(tail));
        EXPECT_EQ(impact_clip(48000.0, v), c); // deterministic
    }
    EXPECT_NE(impact_clip(48000.0, 0), impact_clip(48000.0, 1));
}

TEST(ImpactSoundWave, AnImpactIsHeardRestingContactsAreNotAndHarderIsLouder) {
    test::use_wave_output();
    const std::filesystem::path wav =
        std::filesystem::path(VDE_AUDIO_TEST_OUT) / ("capture-" + std::to_string(::getpid()) + ".wav");
    constexpr double rate = test::capture_rate_hz;
    using clock = std::chrono::steady_clock;
    double soft_at_s = 0, hard_at_s = 0; // file time of each play call, s
    int played = 0;
    {
        std::ostringstream log;
        AudioDevice device({}, &log);
        ASSERT_TRUE(device.available()) << log.str();
        const auto opened = clock::now();
        auto since_open = [&] { return std::chrono::duration<double>(clock::now() - opened).count(); };
        ImpactSounds sounds(device);
        ASSERT_TRUE(sounds.audible());
        Listener l; // at the origin, looking along +x: the impacts are 2 m ahead
        device.set_listener(l);
        ImpactTrigger trigger;
        double sim_s = 0.0;
        auto feed = [&](const CollisionEvent& e) {
            sim_s += 0.002;
            if (const auto i = trigger.consider(e, sim_s)) {
                sounds.play(*i);
                return true;
            }
            return false;
        };
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        soft_at_s = since_open();
        EXPECT_TRUE(feed(hit(300.0, true, 4.0)));
        std::this_thread::sleep_for(std::chrono::milliseconds(600));
        // 0.8 s of a resting contact, one event every 2 ms step, and a second object touching
        // and letting go every few steps (began, but not closing): none of it may sound.
        const auto rest_end = clock::now() + std::chrono::milliseconds(800);
        int n = 0;
        while (clock::now() < rest_end) {
            EXPECT_FALSE(feed(hit(30.0, false, 0.0)));
            if (++n % 4 == 0) {
                EXPECT_FALSE(feed(hit(40.0, true, 0.05, 8)));
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        hard_at_s = since_open();
        EXPECT_TRUE(feed(hit(3000.0, true, 10.0, 5)));
        std::this_thread::sleep_for(std::chrono::milliseconds(700));
        played = sounds.played();
    } // closing the device completes the file
    EXPECT_EQ(played, 2);
    SoundClip clip = load_sound(wav.string());
    std::error_code ec;
    std::filesystem::rename(wav, std::filesystem::path(VDE_AUDIO_TEST_OUT) / "impacts.wav", ec);
    const auto& x = clip.samples;
    auto segment = [&](double from_s, double to_s) {
        const auto a = std::min(x.size(), static_cast<std::size_t>(std::max(0.0, from_s) * rate));
        const auto b = std::min(x.size(), static_cast<std::size_t>(std::max(0.0, to_s) * rate));
        return std::vector<float>(x.begin() + static_cast<long>(a), x.begin() + static_cast<long>(std::max(a, b)));
    };
    // The play calls' times are known to a few ms (OpenAL mixes ahead by its periods, 32 ms).
    const auto before = segment(0.0, soft_at_s - 0.05);
    const auto soft = segment(soft_at_s - 0.05, soft_at_s + 0.45);
    const auto resting = segment(soft_at_s + 0.55, hard_at_s - 0.05);
    const auto hard = segment(hard_at_s - 0.05, hard_at_s + 0.5);
    std::printf("[measured] OpenAL wave: peak before %.2e, soft impact (300 N s) %.3f, resting contact %.2e, "
                "hard impact (3000 N s) %.3f, ratio %.2f (sqrt 10 = 3.16)\n",
                test::peak(before), test::peak(soft), test::peak(resting), test::peak(hard),
                test::peak(hard) / std::max(test::peak(soft), 1e-9));
    EXPECT_LT(test::peak(before), 1e-4);
    EXPECT_GT(test::peak(soft), 0.05);
    EXPECT_LT(test::peak(resting), 1e-4) << "a resting contact made a sound";
    EXPECT_GT(test::peak(hard), 2.0 * test::peak(soft));
    EXPECT_LT(test::peak(hard), 4.5 * test::peak(soft));
}
