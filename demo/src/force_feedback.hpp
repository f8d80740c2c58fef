// Force feedback: from the road's torque at the steering wheel to the constant-force level a
// wheel's motor plays. The model is pure (ForceFeedbackModel); HapticOutput is the device side;
// ForceFeedbackLoop runs the model on its own thread at a fixed rate, so a slow frame (a car
// switch, a screenshot) does not stall the motor or leave the last force stuck on.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace drive {

struct ForceFeedbackSettings {
    double gain = 0.7;           // share of the motor's full force at full_scale_nm, 0..1
    double full_scale_nm = 8.0;  // steering-wheel torque played as full force (before gain), N·m
    // Centring spring at standstill, where the road's torque fades: level per unit of the wheel's
    // angle over its half range, faded out between 0 and spring_fade_m_s
    double spring = 0.4;
    double spring_fade_m_s = 3.0;
    double smoothing_s = 0.01;   // first-order lag on the level: hides the physics' 2 ms steps from the motor, s
    bool invert = false;         // a wheel whose motor pushes the other way
    // Road texture: a vibration at the surface's wavelength (surface_feel() below); this is its
    // level (peak, share of full force) on the roughest surface at texture_full_speed_m_s and above
    double texture_gain = 0.15;
    double texture_full_speed_m_s = 10.0; // the texture grows linearly from standstill to this speed, m/s
    // Its frequency, speed / wavelength, stops here: a wheel's motor passes little above ~50 Hz,
    // and the 200 Hz loop needs a few samples per cycle, Hz
    double texture_max_hz = 40.0;
    // Jolts (a collision, a kerb strike): a push that decays exponentially, level per m/s of the
    // velocity change J/m the hit gives the car (J its impulse, N·s; m the car's mass, kg)
    double jolt_gain = 0.5;
    double jolt_decay_s = 0.06;  // the push's time constant, s
    double max_level = 1.0;      // the level is clipped here (and shown as clipping beyond it), 0..1
};

// What the surface under a front wheel feels like through the rim: how rough (0 smooth .. 1 the
// roughest, times texture_gain) and the wavelength of its bumps along the road (m), so the
// vibration's frequency is speed / wavelength. Estimates, per SurfaceClass as vde/surfaces.hpp
// numbers them (asphalt, concrete, gravel, grass, sand, mud, snow, ice); others read as asphalt.
struct SurfaceFeel {
    double roughness = 0.0;    // 0..1, dimensionless
    double wavelength_m = 1.0; // m
};
SurfaceFeel surface_feel(int surface_class);

// What the loop needs from the car, once per frame.
struct ForceFeedbackTarget {
    double steering_torque_nm = 0.0;  // VehicleState::steering_torque_nm, positive turning the wheel left
    double wheel_angle_rad = 0.0;     // the device's own angle, positive left
    double half_range_rad = 7.85;     // the device's half lock-to-lock, rad (900 degrees)
    double speed_m_s = 0.0;           // forward speed, for the standstill spring and the texture
    // The front wheels' surface: mean roughness of those on the ground (0..1) and the roughest
    // one's wavelength, m (surface_feel()).
    double texture_roughness = 0.0;
    double texture_wavelength_m = 1.0;
};

class ForceFeedbackModel {
public:
    explicit ForceFeedbackModel(ForceFeedbackSettings s = {}) : s_(s) {}
    // The level wanted before smoothing and clipping: gain × torque / full scale, plus the spring.
    double raw_level(const ForceFeedbackTarget& t) const;
    // Advances the smoothing by dt and returns the level to play, clipped to ±max_level: the
    // smoothed road torque and spring, plus the texture and the jolts, which are made here at the
    // loop's own rate and so need no smoothing (the lag would only blunt them).
    double step(const ForceFeedbackTarget& t, double dt_s);
    // A hit: a push of the car's velocity change dv_m_s (signed: positive pushes the rim left)
    // times jolt_gain, decaying with jolt_decay_s; added to any push still decaying.
    void jolt(double dv_m_s);
    // The texture's level now (before invert): texture_gain · roughness · min(1, v/v_full) · sin(phase),
    // the phase advancing 2π·min(v/wavelength, texture_max_hz) per second.
    double texture_level() const { return texture_; }
    double jolt_level() const { return jolt_; }
    bool clipping() const { return clipping_; } // the last step's wanted level was beyond ±max_level
    double level() const { return level_; }
    const ForceFeedbackSettings& settings() const { return s_; }

private:
    ForceFeedbackSettings s_;
    double smoothed_ = 0.0, level_ = 0.0;
    double phase_ = 0.0;   // texture phase, rad
    double texture_ = 0.0; // the last step's texture level
    double jolt_ = 0.0;    // the decaying push's level now
    bool clipping_ = false;
};

// A motor that plays a constant force: -1..1, positive turning the wheel left. Called from the
// force-feedback thread only.
class HapticOutput {
public:
    virtual ~HapticOutput() = default;
    virtual void set_level(double level) = 0;
    virtual void stop() = 0; // the force off, e.g. on pause or when the device goes
};

class ForceFeedbackLoop {
public:
    // Starts the thread; it calls out.set_level every period until destroyed.
    ForceFeedbackLoop(std::unique_ptr<HapticOutput> out, ForceFeedbackSettings s, double rate_hz = 200.0);
    // A target older than this is let go (the force fades through the smoothing): a frozen
    // program must not hold a strong force on someone's hands. Longer than any slow frame, s.
    static constexpr double stale_after_s = 1.0;
    ~ForceFeedbackLoop();
    ForceFeedbackLoop(const ForceFeedbackLoop&) = delete;
    ForceFeedbackLoop& operator=(const ForceFeedbackLoop&) = delete;

    void set_target(const ForceFeedbackTarget& t);
    // A hit (ForceFeedbackModel::jolt), played from the loop's next period.
    void jolt(double dv_m_s);
    void set_paused(bool paused);
    bool clipping() const { return clipping_.load(); }
    double level() const { return level_.load(); }

private:
    void run();

    std::unique_ptr<HapticOutput> out_;
    ForceFeedbackModel model_;
    double period_s_;
    std::mutex mutex_;
    std::condition_variable wake_;
    ForceFeedbackTarget target_;
    double pending_jolt_m_s_ = 0.0; // jolts since the loop last looked, m/s
    std::chrono::steady_clock::time_point target_at_;
    bool paused_ = false, stop_ = false;
    std::atomic<bool> clipping_{false};
    std::atomic<double> level_{0.0};
    std::thread thread_;
};

} // namespace drive
