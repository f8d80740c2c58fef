// The vehicle's steering: the file's steered axles, ratios, lock angle and Ackermann share put
// into core/steering_geometry.hpp's terms once, so each step only evaluates the angles.
#pragma once

#include <span>
#include <vector>

#include "core/steering_geometry.hpp"
#include "core/wheel_list.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

// The variable ratio's road-wheel gain dδ/dθ at lock (rad per rad) that reaches the road-wheel lock
// lock_rad at the steering-wheel lock wheel_lock_rad, the gain blending linearly from
// 1/ratio_on_centre at the centre over the steering-wheel angle transition_rad (all angles rad).
// Not positive when the centre alone already turns the wheels past the lock.
double variable_ratio_gain_at_lock(double lock_rad, double wheel_lock_rad, double ratio_on_centre,
                                   double transition_rad);

class Steering {
public:
    explicit Steering(const VehicleSettings& settings);

    // command: the driver's steering in [-1, 1], positive left (the steering-wheel angle over its
    // lock). Writes each wheel's road-wheel angle (rad, positive left) into angle_rad, in
    // wheel_list() order. With a variable ratio the command first goes through ratio_shape().
    void angles(double command, std::span<double> angle_rad) const;

    // The share of the road-wheel lock the steering-wheel command turns the wheels to, −1..1:
    // the command itself for a constant ratio; with [steering.column]'s variable ratio, δ(θ)/δ_lock
    // with δ(θ) = ∫ dθ/ratio(θ) (closed form in steering.cpp).
    double ratio_shape(double command) const;
    // d(ratio_shape)/d(command): 1 for a constant ratio; the local gain over the mean gain.
    double ratio_shape_slope(double command) const;
    bool variable_ratio() const { return variable_; }

    // The x of the line the wheels' axes meet on in a slow turn (vehicle frame, m).
    double turn_centre_x_m() const { return turn_centre_x_; }
    // Geometric turning radius to the vehicle centre line at turn_centre_x_m() for a command, m.
    double turning_radius_m(double command) const;

private:
    SteeringInput input() const { return {lock_rad_, turn_centre_x_, axles_}; }
    std::vector<SteeringAxle> axles_;
    double lock_rad_;
    double turn_centre_x_ = 0.0;
    // Variable ratio, in steering-wheel angle θ (rad) and road-wheel angle δ (rad): gain dδ/dθ
    // from gain_centre_ at θ = 0 linearly to gain_lock_ at transition_rad_, constant beyond.
    bool variable_ = false;
    double wheel_lock_rad_ = 0.0, transition_rad_ = 0.0, gain_centre_ = 0.0, gain_lock_ = 0.0;
};

} // namespace vde::core
