// Stability assist (a gameplay assist, vde::GameplaySettings): yaw control by braking single
// wheels, as an ESC does. The reference is the linear bicycle model's steady yaw rate for the
// driver's steer angle, capped by what the tyres' peak grip can hold; a yaw rate above it
// (oversteer) brakes the outer front wheel, one below it (understeer) the inner rear, by a
// share of that wheel's full-pedal torque proportional to the error.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/body_sample.hpp"
#include "core/brakes.hpp"
#include "core/tyre_model.hpp"
#include "core/wheel_list.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

// The gravity the reference's axle masses and grip cap are taken at, m/s²: the assist's model is
// a reference, not the world.
inline constexpr double reference_gravity_m_s2 = 9.80665;

class StabilityAssist {
public:
    StabilityAssist(const VehicleSettings& settings, const std::vector<WheelInfo>& wheels,
                    const std::vector<std::unique_ptr<TyreModel>>& tyres);

    bool active() const { return gain_ > 0.0; }
    // K = m_f/C_f − m_r/C_r of the outermost axles at their static loads, rad/(m/s²): positive
    // understeers.
    double understeer_gradient() const { return k_us_; }
    // The tyres' mean pure-slip lateral peak at their static loads, dimensionless.
    double peak_friction() const { return mu_; }
    // r = v·δ / (L + K·v²), with |r| at most μ·g/|v|, rad/s; delta_rad: the front axle's mean
    // road-wheel angle, grip: the surface's scale of the tyres' friction.
    double reference_yaw_rate(double speed_m_s, double delta_rad, double grip) const;
    // Adds each wheel's brake request (N·m) to brake_nm for a yaw rate away from the reference;
    // grip: each wheel's surface scale (the cap follows their mean). Returns the reference.
    double add_brakes(const BodySample& body, double delta_rad, std::span<const double> grip, const Brakes& brakes,
                      std::span<double> brake_nm) const;

private:
    const std::vector<WheelInfo>* wheels_;
    double gain_;
    double wheelbase_m_;
    double k_us_ = 0.0;
    double mu_ = 0.0;
    int front_axle_ = 0, rear_axle_ = 0;
};

} // namespace vde::core
