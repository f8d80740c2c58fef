// Air control (a gameplay assist, vde::GameplaySettings): once no wheel has touched the ground
// for air_control_delay_s, the driver's pedals pitch the body and the steering rolls it, by
// torques on the body the model applies. On the ground it does nothing; the delay keeps it out of
// a bounce over a bump, and out of a model's first step, before any wheel has measured its load.
#pragma once

#include <span>

#include "core/body_sample.hpp"
#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

inline constexpr double air_control_delay_s = 0.05;

class AirControl {
public:
    explicit AirControl(const GameplaySettings& gameplay)
        : pitch_nm_(gameplay.air_control_pitch_torque_nm), roll_nm_(gameplay.air_control_roll_torque_nm) {}

    bool active() const { return pitch_nm_ > 0.0 || roll_nm_ > 0.0; }
    // One step: the time since a wheel last carried load grows by dt_s, or restarts.
    void update(double dt_s, std::span<const double> wheel_load_n);
    bool airborne() const { return airborne_s_ >= air_control_delay_s; }
    // Body-frame torque, N·m, while airborne(): about y T_pitch·(throttle − brake) (ISO: positive
    // is nose down), about x −T_roll·steering (a left command lowers the left side); else zero.
    Vec3 torque_nm(const DriverInputs& inputs) const;

private:
    double pitch_nm_, roll_nm_;
    double airborne_s_ = 0.0;
};

} // namespace vde::core
