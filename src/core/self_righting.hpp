// Self-righting (a gameplay assist, vde::GameplaySettings): a car lying on its roof or side at
// low speed gets a roll torque on its body that turns it back onto its wheels, as a player would
// otherwise need a reset for. It acts only while the body is tilted past righting_tilt_rad, at
// fewer than half its wheels carry load and it moves slower than the file's limit, and it pushes only
// up to a roll rate of righting_rate_rad_s so the car falls onto its wheels instead of over them.
#pragma once

#include <numbers>
#include <span>

#include "core/body_sample.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

inline constexpr double righting_tilt_rad = std::numbers::pi / 6.0; // 30°: well inside any car's tip angle
inline constexpr double righting_rate_rad_s = 2.0;

class SelfRighting {
public:
    explicit SelfRighting(const GameplaySettings& gameplay)
        : torque_nm_(gameplay.self_righting_torque_nm), max_speed_m_s_(gameplay.self_righting_max_speed_m_s) {}

    bool active() const { return torque_nm_ > 0.0; }
    // The roll torque about the body's x, N·m: its sign turns the body's up axis towards the world's
    // (on the roof exactly, positive).
    double roll_torque_nm(const BodySample& body, std::span<const double> wheel_load_n) const;

private:
    double torque_nm_, max_speed_m_s_;
};

} // namespace vde::core
