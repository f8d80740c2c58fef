// Service brake and handbrake: each braked axle takes its brake_share of the full-pedal torque,
// split evenly over its wheels; the handbrake torque is split evenly over every handbrake wheel.
#pragma once

#include <span>
#include <vector>

#include "core/wheel_list.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

class Brakes {
public:
    Brakes(const VehicleSettings& settings, const std::vector<WheelInfo>& wheels);

    // pedal, handbrake in [0, 1]; abs_scale: the share of the pedal each wheel keeps (driver aids).
    // Writes each wheel's brake torque (N·m, a magnitude resisting its spin) into torque_nm.
    void torques(double pedal, double handbrake, std::span<const double> abs_scale, std::span<double> torque_nm) const;
    // A wheel's torque at full pedal, N·m (what the stability assist's requests are shares of).
    double full_pedal_nm(int wheel) const { return pedal_nm_[static_cast<std::size_t>(wheel)]; }

private:
    std::vector<double> pedal_nm_; // each wheel's torque at full pedal, N·m
    std::vector<double> hand_nm_;  // each wheel's torque at full handbrake, N·m
};

} // namespace vde::core
