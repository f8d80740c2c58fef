#include "force_feedback.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <numbers>

namespace drive {

double ForceFeedbackModel::raw_level(const ForceFeedbackTarget& t) const {
    const double road = s_.full_scale_nm > 0.0 ? s_.gain * t.steering_torque_nm / s_.full_scale_nm : 0.0;
    // The road's torque fades as the car stops (no slip, no aligning moment); a real rack still
    // resists and centres through the tyres' scrub, so the spring stands in for it.
    const double fade = s_.spring_fade_m_s > 0.0 ? std::max(0.0, 1.0 - std::abs(t.speed_m_s) / s_.spring_fade_m_s) : 0.0;
    const double spring = t.half_range_rad > 0.0 ? -s_.spring * fade * t.wheel_angle_rad / t.half_range_rad : 0.0;
    const double level = road + spring;
    return s_.invert ? -level : level;
}

SurfaceFeel surface_feel(int surface_class) {
    // asphalt, concrete, gravel, grass, sand, mud, snow, ice. Estimates: gravel's stones the
    // roughest, grass's ruts and clods longer; packed snow and ice nearly smooth; concrete's slab
    // joints every few metres.
    static constexpr SurfaceFeel table[] = {{0.0, 1.0}, {0.1, 4.0}, {1.0, 0.5}, {0.5, 1.0},
                                               {0.3, 0.8}, {0.4, 1.2}, {0.15, 1.0}, {0.0, 1.0}};
    if (surface_class < 0 || surface_class >= static_cast<int>(std::size(table))) return table[0];
    return table[surface_class];
}

double ForceFeedbackModel::step(const ForceFeedbackTarget& t, double dt_s) {
    const double want = raw_level(t);
    const double a = s_.smoothing_s > 0.0 ? 1.0 - std::exp(-dt_s / s_.smoothing_s) : 1.0;
    smoothed_ += a * (want - smoothed_);
    const double v = std::abs(t.speed_m_s);
    if (t.texture_wavelength_m > 0.0) {
        const double hz = std::min(v / t.texture_wavelength_m, s_.texture_max_hz);
        phase_ = std::fmod(phase_ + 2.0 * std::numbers::pi * hz * dt_s, 2.0 * std::numbers::pi);
    }
    const double fade = s_.texture_full_speed_m_s > 0.0 ? std::min(1.0, v / s_.texture_full_speed_m_s) : 1.0;
    texture_ = s_.texture_gain * std::clamp(t.texture_roughness, 0.0, 1.0) * fade * std::sin(phase_);
    // The push decays before it is added, so a jolt given just before this step plays at its full size now.
    const double total = smoothed_ + (s_.invert ? -(texture_ + jolt_) : texture_ + jolt_);
    jolt_ *= s_.jolt_decay_s > 0.0 ? std::exp(-dt_s / s_.jolt_decay_s) : 0.0;
    clipping_ = std::abs(total) > s_.max_level;
    level_ = std::clamp(total, -s_.max_level, s_.max_level);
    return level_;
}

void ForceFeedbackModel::jolt(double dv_m_s) { jolt_ += s_.jolt_gain * dv_m_s; }

ForceFeedbackLoop::ForceFeedbackLoop(std::unique_ptr<HapticOutput> out, ForceFeedbackSettings s, double rate_hz)
    : out_(std::move(out)), model_(s), period_s_(1.0 / rate_hz), target_at_(std::chrono::steady_clock::now()) {
    thread_ = std::thread([this] { run(); });
}

ForceFeedbackLoop::~ForceFeedbackLoop() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    out_->stop(); // no force left on after the demo ends
}

void ForceFeedbackLoop::set_target(const ForceFeedbackTarget& t) {
    std::lock_guard lock(mutex_);
    target_ = t;
    target_at_ = std::chrono::steady_clock::now();
}

void ForceFeedbackLoop::jolt(double dv_m_s) {
    std::lock_guard lock(mutex_);
    pending_jolt_m_s_ += dv_m_s;
}

void ForceFeedbackLoop::set_paused(bool paused) {
    std::lock_guard lock(mutex_);
    paused_ = paused;
}

void ForceFeedbackLoop::run() {
    using clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(period_s_));
    auto next = clock::now();
    bool was_paused = false;
    std::unique_lock lock(mutex_);
    while (!stop_) {
        ForceFeedbackTarget t = target_;
        const double jolt = pending_jolt_m_s_;
        pending_jolt_m_s_ = 0.0;
        const bool paused = paused_;
        const bool stale = std::chrono::duration<double>(clock::now() - target_at_).count() > stale_after_s;
        lock.unlock();
        if (stale) t = ForceFeedbackTarget{};
        if (paused) {
            if (!was_paused) out_->stop();
        } else {
            if (jolt != 0.0) model_.jolt(jolt);
            // The step uses the nominal period: a late wake-up must not make the smoothing jump.
            const double level = model_.step(t, period_s_);
            out_->set_level(level);
            level_.store(level);
            clipping_.store(model_.clipping());
        }
        was_paused = paused;
        next += period;
        const auto now = clock::now();
        if (next < now) next = now; // after a stall, go on at the rate instead of catching up in a burst
        lock.lock();
        wake_.wait_until(lock, next, [this] { return stop_; });
    }
}

} // namespace drive
