// Road texture, jolts and the standstill spring in the force feedback (issue 14), through the
// recording HapticOutput: a rough surface adds a sine of the expected amplitude and frequency; a
// collision adds a push of the expected size that decays; at standstill the centring force is
// proportional to the wheel's angle. Also the car side (force_feedback_car): which surface and
// which hits the motor is given, and the mapping file's new keys.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "device_map.hpp"
#include "force_feedback.hpp"
#include "force_feedback_inputs.hpp"
#include "recording_haptic.hpp"
#include "vde/errors.hpp"

using namespace drive;
using namespace std::chrono_literals;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double rate_hz = 200.0, period_s = 1.0 / rate_hz;

ForceFeedbackSettings settings() {
    ForceFeedbackSettings s;
    s.gain = 0.6;
    s.full_scale_nm = 5.0;
    s.spring = 0.5;
    s.spring_fade_m_s = 4.0;
    s.smoothing_s = 0.02;
    s.texture_gain = 0.2;
    s.texture_full_speed_m_s = 10.0;
    s.texture_max_hz = 40.0;
    s.jolt_gain = 0.5;
    s.jolt_decay_s = 0.05;
    return s;
}

ForceFeedbackTarget on_gravel(double speed_m_s) {
    ForceFeedbackTarget t;
    t.speed_m_s = speed_m_s;
    const SurfaceFeel g = surface_feel(static_cast<int>(vde::SurfaceClass::gravel));
    t.texture_roughness = g.roughness;
    t.texture_wavelength_m = g.wavelength_m;
    return t;
}

// Waits until the loop has played at least n levels (it runs on wall-clock time on a loaded
// machine). With a loop and a target, gives it the target again every 10 ms, as the demo's frames
// do: a target older than ForceFeedbackLoop::stale_after_s is let go.
std::vector<RecordedLevel> wait_for(const std::shared_ptr<HapticRecord>& r, std::size_t n,
                                    ForceFeedbackLoop* loop = nullptr, const ForceFeedbackTarget* t = nullptr) {
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < end) {
        auto levels = r->copy();
        if (levels.size() >= n) return levels;
        std::this_thread::sleep_for(10ms);
        if (loop && t) loop->set_target(*t);
    }
    return r->copy();
}

} // namespace

TEST(ForceFeedbackTexture, TheModelPlaysTheClosedFormSine) {
    // Gravel (roughness 1, 0.5 m bumps) at 6 m/s: 12 Hz, amplitude 0.2 · 1 · 6/10 = 0.12.
    ForceFeedbackModel m(settings());
    const ForceFeedbackTarget t = on_gravel(6.0);
    for (int k = 1; k <= 400; ++k) {
        const double level = m.step(t, period_s);
        EXPECT_NEAR(level, 0.12 * std::sin(2.0 * pi * 12.0 * k * period_s), 1e-9) << k;
    }
    // Asphalt and ice: nothing; at standstill: nothing.
    ForceFeedbackTarget smooth = t;
    smooth.texture_roughness = surface_feel(static_cast<int>(vde::SurfaceClass::asphalt)).roughness;
    ForceFeedbackModel a(settings());
    for (int k = 0; k < 100; ++k) EXPECT_EQ(a.step(smooth, period_s), 0.0);
    ForceFeedbackModel z(settings());
    for (int k = 0; k < 100; ++k) EXPECT_EQ(z.step(on_gravel(0.0), period_s), 0.0);
}

TEST(ForceFeedbackTexture, ARoughSurfaceAddsTheExpectedAmplitudeAndFrequencyAtTheMotor) {
    std::cout << "force feedback checked against the recording HapticOutput"
              << (std::filesystem::exists("/dev/uinput") ? "" : " (/dev/uinput is absent here)") << "\n";
    auto record = std::make_shared<HapticRecord>();
    // Gravel at 30 m/s: 60 Hz wanted, held at texture_max_hz = 40 Hz; full amplitude 0.2 over a road
    // torque of 1 N·m (0.6 · 1/5 = 0.12, through the lag, settled long before the samples used).
    ForceFeedbackTarget t = on_gravel(30.0);
    t.steering_torque_nm = 1.0;
    ForceFeedbackLoop loop(std::make_unique<RecordingHaptic>(record), settings(), rate_hz);
    loop.set_target(t);
    const std::vector<RecordedLevel> levels = wait_for(record, 400, &loop, &t);
    ASSERT_GE(levels.size(), 400u);
    // The loop steps the nominal period, so sample k is exact whatever the wake-up jitter: the
    // last 200 (one second) against 0.12 + 0.2·sin.
    double lo = 1.0, hi = -1.0;
    int crossings = 0;
    for (std::size_t k = 200; k < 400; ++k) {
        const double x = levels[k].level - 0.12;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
        if (k > 200 && (levels[k - 1].level - 0.12 < 0.0) != (x < 0.0)) ++crossings;
    }
    const double hz = crossings / 2.0 / (199 * period_s);
    std::printf("[measured] gravel at 30 m/s: texture %.4f..%.4f (expected ±0.2 peak, sampled at 200 Hz), %.2f Hz (40)\n",
                lo, hi, hz);
    // 40 Hz at 200 Hz is 5 samples a cycle: the sampled peak is 0.2·sin(2π·2/5) = 0.190 at least.
    EXPECT_LE(hi, 0.2 + 1e-9);
    EXPECT_GE(hi, 0.2 * std::sin(2.0 * pi * 2.0 / 5.0) - 1e-9);
    EXPECT_GE(lo, -0.2 - 1e-9);
    EXPECT_LE(lo, -0.2 * std::sin(2.0 * pi * 2.0 / 5.0) + 1e-9);
    EXPECT_NEAR(hz, 40.0, 1.0 / (2.0 * 199 * period_s) + 1e-9) << "within one crossing of a second's count";
}

TEST(ForceFeedbackJolt, ACollisionAddsAPushOfTheExpectedSizeThatDecays) {
    auto record = std::make_shared<HapticRecord>();
    ForceFeedbackLoop loop(std::make_unique<RecordingHaptic>(record), settings(), rate_hz);
    ForceFeedbackTarget still; // on asphalt at standstill, centred: level 0
    still.speed_m_s = 0.0;
    loop.set_target(still);
    const std::size_t before = wait_for(record, 20).size();
    loop.jolt(1.2); // a hit worth 1.2 m/s: 0.5 · 1.2 = 0.6
    const std::vector<RecordedLevel> levels = wait_for(record, before + 300); // 0.6·e^-14 < 1e-6 by 140 periods on
    std::size_t peak = 0;
    for (std::size_t k = 0; k < levels.size(); ++k)
        if (std::abs(levels[k].level) > std::abs(levels[peak].level)) peak = k;
    ASSERT_LT(peak + 40, levels.size());
    std::printf("[measured] jolt of 1.2 m/s: peak %.6f (0.6), after 10 ms %.6f, after 100 ms %.6f (0.6·e^-2 = %.6f)\n",
                levels[peak].level, levels[peak + 2].level, levels[peak + 20].level, 0.6 * std::exp(-2.0));
    EXPECT_NEAR(levels[peak].level, 0.6, 1e-12);
    for (int k = 1; k <= 40; ++k)
        EXPECT_NEAR(levels[peak + k].level, 0.6 * std::exp(-k * period_s / 0.05), 1e-12) << k;
    EXPECT_NEAR(levels.back().level, 0.0, 1e-6) << "gone again";
    EXPECT_GT(levels.size(), before);
}

TEST(ForceFeedbackSpring, AtStandstillTheCentringForceIsProportionalToTheAngle) {
    auto record = std::make_shared<HapticRecord>();
    ForceFeedbackLoop loop(std::make_unique<RecordingHaptic>(record), settings(), rate_hz);
    for (double share : {0.1, 0.25, -0.6}) {
        ForceFeedbackTarget t;
        t.half_range_rad = 7.85;
        t.wheel_angle_rad = share * 7.85;
        t.speed_m_s = 0.0;
        loop.set_target(t);
        const std::size_t n = record->copy().size();
        // 100 periods = 25 smoothing time constants: settled to e^-25 of the step.
        const std::vector<RecordedLevel> levels = wait_for(record, n + 100);
        std::printf("[measured] standstill at %.2f of the half range: level %.6f (expected %.6f)\n", share,
                    levels.back().level, -0.5 * share);
        EXPECT_NEAR(levels.back().level, -0.5 * share, 1e-9);
    }
}

TEST(ForceFeedbackClipping, MaxLevelClipsAndIsReported) {
    ForceFeedbackSettings s = settings();
    s.max_level = 0.5;
    ForceFeedbackModel m(s);
    m.jolt(2.0); // asks for 1.0
    EXPECT_DOUBLE_EQ(m.step(ForceFeedbackTarget{}, period_s), 0.5);
    EXPECT_TRUE(m.clipping());
    for (int k = 0; k < 200; ++k) m.step(ForceFeedbackTarget{}, period_s);
    EXPECT_FALSE(m.clipping());
}

namespace {

vde::VehicleState car_on(vde::SurfaceClass left, vde::SurfaceClass right, double speed) {
    vde::VehicleState s;
    s.forward_speed_m_s = speed;
    s.steering_torque_nm = -1.5;
    s.orientation = {std::cos(pi / 4), 0.0, 0.0, std::sin(pi / 4)}; // heading +y: the car's x is the world's y
    s.position = {10.0, 20.0, 0.5};
    s.wheels.resize(4);
    for (int k = 0; k < 4; ++k) {
        s.wheels[k].axle = k / 2;
        s.wheels[k].in_contact = true;
        s.wheels[k].surface_class = vde::SurfaceClass::ice;
    }
    s.wheels[0].surface_class = left;
    s.wheels[1].surface_class = right;
    return s;
}

} // namespace

TEST(ForceFeedbackCarInputs, TheFrontWheelsSurfaceAndTheHitsOfThisCar) {
    const vde::VehicleState s = car_on(vde::SurfaceClass::gravel, vde::SurfaceClass::asphalt, 12.0);
    ForceFeedbackCar c = force_feedback_car(s, {}, 0, 1000.0, 0.03, 0.04);
    EXPECT_EQ(c.steering_torque_nm, -1.5);
    EXPECT_EQ(c.speed_m_s, 12.0);
    EXPECT_DOUBLE_EQ(c.texture_roughness, 0.5 * (1.0 + 0.0)) << "the mean of the two front wheels";
    EXPECT_EQ(c.texture_wavelength_m, surface_feel(int(vde::SurfaceClass::gravel)).wavelength_m);
    EXPECT_EQ(c.jolt_dv_m_s, 0.0);

    // The left front wheel strikes a kerb: a backward blow of 400 N·s (world −y, the car's −x)
    // turns it left through the scrub radius: 0.04·400 / (hypot(0.03, 0.04)·1000) = 0.32 m/s.
    std::vector<vde::CollisionEvent> hits(3);
    hits[0].vehicle = 0;
    hits[0].vehicle_part = 0;
    hits[0].impulse_vector_n_s = {0.0, -400.0, 0.0};
    // Another car's hit does not count; a hit on a rear wheel does not either.
    hits[1] = hits[0];
    hits[1].vehicle = 1;
    hits[2] = hits[0];
    hits[2].vehicle_part = 2;
    c = force_feedback_car(s, hits, 0, 1000.0, 0.03, 0.04);
    EXPECT_NEAR(c.jolt_dv_m_s, 0.32, 1e-12);
    // The same blow on the right front wheel turns it right.
    hits[0].vehicle_part = 1;
    EXPECT_NEAR(force_feedback_car(s, hits, 0, 1000.0, 0.03, 0.04).jolt_dv_m_s, -0.32, 1e-12);
    // A body hit ahead of the CG pushing the nose right (world +x is the car's −y): the trailing
    // front wheels follow it, the rim turns right by J/m; one behind the CG is not felt.
    hits[0].vehicle_part = -1;
    hits[0].impulse_vector_n_s = {500.0, 0.0, 0.0};
    hits[0].point_m = {10.0, 22.0, 0.5}; // 2 m ahead
    EXPECT_NEAR(force_feedback_car(s, hits, 0, 1000.0, 0.03, 0.04).jolt_dv_m_s, -0.5, 1e-12);
    hits[0].point_m = {10.0, 18.0, 0.5};
    EXPECT_EQ(force_feedback_car(s, hits, 0, 1000.0, 0.03, 0.04).jolt_dv_m_s, 0.0);
}

TEST(ForceFeedbackCarInputs, TheMapFileSetsTheEffectsAndRefusesBadValues) {
    const auto dir = std::filesystem::temp_directory_path() / "vde_ffb_effects_tests";
    std::filesystem::create_directories(dir);
    const std::string head = "[device]\nrange_deg = 900\n[axes.steering]\nindex = 0\n[force_feedback]\n";
    const std::string path = (dir / "good.toml").string();
    std::ofstream(path) << head
                        << "texture_gain = 0.3\ntexture_full_speed_m_s = 8\ntexture_max_hz = 30\njolt_gain = 1.5\n"
                           "jolt_decay_s = 0.1\nmax_level = 0.9\n";
    const DeviceMap m = load_device_map(path);
    ASSERT_TRUE(m.force_feedback.has_value());
    EXPECT_EQ(m.force_feedback->texture_gain, 0.3);
    EXPECT_EQ(m.force_feedback->texture_full_speed_m_s, 8.0);
    EXPECT_EQ(m.force_feedback->texture_max_hz, 30.0);
    EXPECT_EQ(m.force_feedback->jolt_gain, 1.5);
    EXPECT_EQ(m.force_feedback->jolt_decay_s, 0.1);
    EXPECT_EQ(m.force_feedback->max_level, 0.9);
    const std::string bad = (dir / "bad.toml").string();
    std::ofstream(bad) << head << "texture_gain = 2\n"; // line 6
    try {
        (void)load_device_map(bad);
        ADD_FAILURE() << "no error";
    } catch (const vde::FileError& e) {
        EXPECT_EQ(e.file(), bad);
        EXPECT_EQ(e.line(), 6);
        EXPECT_EQ(e.key(), "force_feedback.texture_gain");
        EXPECT_NE(e.problem().find("between 0 and 1"), std::string::npos) << e.what();
    }
}
