// The force-feedback model and its thread, against the recording HapticOutput: the level is
// gain × torque / full scale, clipped to ±1; the standstill spring centres the wheel; the loop
// keeps its rate while the caller stalls.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include <gtest/gtest.h>

#include "force_feedback.hpp"
#include "recording_haptic.hpp"

using namespace drive;
using namespace std::chrono_literals;

namespace {

ForceFeedbackSettings settings() {
    ForceFeedbackSettings s;
    s.gain = 0.6;
    s.full_scale_nm = 5.0;
    s.spring = 0.5;
    s.spring_fade_m_s = 4.0;
    s.smoothing_s = 0.02;
    return s;
}

ForceFeedbackTarget moving(double torque_nm) {
    ForceFeedbackTarget t;
    t.steering_torque_nm = torque_nm;
    t.speed_m_s = 25.0;
    t.wheel_angle_rad = 0.3; // ignored at speed: the spring has faded out
    return t;
}

} // namespace

TEST(ForceFeedbackModel, LevelIsGainTimesTorqueOverFullScaleClipped) {
    ForceFeedbackModel m(settings());
    EXPECT_DOUBLE_EQ(m.raw_level(moving(2.0)), 0.6 * 2.0 / 5.0);
    EXPECT_DOUBLE_EQ(m.raw_level(moving(-4.0)), -0.6 * 4.0 / 5.0);
    for (int i = 0; i < 500; ++i) m.step(moving(2.0), 0.005); // 2.5 s, 125 time constants
    EXPECT_NEAR(m.level(), 0.24, 1e-9);
    EXPECT_FALSE(m.clipping());
    for (int i = 0; i < 500; ++i) m.step(moving(-20.0), 0.005); // asks for -2.4
    EXPECT_DOUBLE_EQ(m.level(), -1.0);
    EXPECT_TRUE(m.clipping());
}

TEST(ForceFeedbackModel, SmoothingIsAFirstOrderLag) {
    ForceFeedbackModel m(settings());
    // One time constant (20 ms) after a step to 0.24: 1 - 1/e of the way.
    for (int i = 0; i < 4; ++i) m.step(moving(2.0), 0.005);
    EXPECT_NEAR(m.level(), 0.24 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(ForceFeedbackModel, SpringCentresTheWheelAtStandstillOnly) {
    ForceFeedbackModel m(settings());
    ForceFeedbackTarget t;
    t.half_range_rad = 7.85;
    t.wheel_angle_rad = 0.5 * 7.85; // half way to the left lock
    t.speed_m_s = 0.0;
    EXPECT_DOUBLE_EQ(m.raw_level(t), -0.5 * 0.5); // pushes right, towards the centre
    t.speed_m_s = 2.0; // half the fade speed: half the spring
    EXPECT_DOUBLE_EQ(m.raw_level(t), -0.5 * 0.5 * 0.5);
    t.speed_m_s = -6.0; // reversing faster than the fade speed: no spring
    EXPECT_DOUBLE_EQ(m.raw_level(t), 0.0);
    ForceFeedbackSettings inv = settings();
    inv.invert = true;
    EXPECT_DOUBLE_EQ(ForceFeedbackModel(inv).raw_level(moving(2.0)), -0.24);
}

TEST(ForceFeedbackLoop, PlaysAtItsRateThroughAStalledCaller) {
    std::cout << "force feedback checked against the recording HapticOutput"
              << (std::filesystem::exists("/dev/uinput") ? "" : " (/dev/uinput is absent here)") << "\n";
    auto record = std::make_shared<HapticRecord>();
    {
        ForceFeedbackLoop loop(std::make_unique<RecordingHaptic>(record), settings(), 200.0);
        loop.set_target(moving(2.0));
        // The caller stalls for 400 ms (a slow frame); the motor must not.
        std::this_thread::sleep_for(400ms);
        const std::vector<RecordedLevel> levels = record->copy();
        ASSERT_GE(levels.size(), 2u);
        const double span_s = std::chrono::duration<double>(levels.back().at - levels.front().at).count();
        const double rate_hz = double(levels.size() - 1) / span_s;
        std::cout << "force feedback loop: " << levels.size() << " levels in " << span_s * 1000.0 << " ms = "
                  << rate_hz << " Hz\n";
        EXPECT_GE(rate_hz, 100.0);
        double worst_gap_s = 0.0;
        for (std::size_t i = 1; i < levels.size(); ++i)
            worst_gap_s = std::max(worst_gap_s, std::chrono::duration<double>(levels[i].at - levels[i - 1].at).count());
        std::cout << "longest gap between levels: " << worst_gap_s * 1000.0 << " ms\n";
        EXPECT_LT(worst_gap_s, 0.05); // a shared 2-core machine may delay a wake-up, not stop the motor
        EXPECT_NEAR(levels.back().level, 0.24, 1e-6);
        EXPECT_NEAR(loop.level(), 0.24, 1e-6);
        EXPECT_FALSE(loop.clipping());

        loop.set_target(moving(50.0));
        std::this_thread::sleep_for(200ms);
        EXPECT_DOUBLE_EQ(record->copy().back().level, 1.0);
        EXPECT_TRUE(loop.clipping());

        // Paused: the force goes off, and no levels are played.
        loop.set_paused(true);
        std::this_thread::sleep_for(50ms);
        const std::size_t n = record->copy().size();
        std::this_thread::sleep_for(100ms);
        EXPECT_EQ(record->copy().size(), n);
        std::lock_guard lock(record->mutex);
        EXPECT_EQ(record->stops, 1);
    }
    // Destroyed: stopped once more, so no force is left on.
    std::lock_guard lock(record->mutex);
    EXPECT_EQ(record->stops, 2);
}

// The loop runs on its own thread at wall-clock rate: on a loaded machine it may be late, so the
// checks wait for the level (up to a few seconds) instead of sleeping a fixed time.
double level_within(const std::shared_ptr<HapticRecord>& record, double want, std::chrono::duration<double> limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    double level = -1.0;
    while (std::chrono::steady_clock::now() < end) {
        const auto r = record->copy();
        if (!r.empty()) level = r.back().level;
        if (std::abs(level - want) <= 1e-6) break;
        std::this_thread::sleep_for(10ms);
    }
    return level;
}

TEST(ForceFeedbackLoop, AStaleTargetIsLetGo) {
    // The program froze (no target for longer than stale_after_s): the force fades to nothing.
    auto record = std::make_shared<HapticRecord>();
    ForceFeedbackLoop loop(std::make_unique<RecordingHaptic>(record), settings(), 200.0);
    loop.set_target(moving(4.0)); // a level of 0.48
    EXPECT_NEAR(level_within(record, 0.48, 5s), 0.48, 1e-6);
    // Then no new target: once it is stale it is let go.
    EXPECT_NEAR(level_within(record, 0.0, 5s), 0.0, 1e-6);
    loop.set_target(moving(4.0)); // the program is back
    EXPECT_NEAR(level_within(record, 0.48, 5s), 0.48, 1e-6);
}
