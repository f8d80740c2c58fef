// Steering assist (a gameplay assist, vde::GameplaySettings): the driver's steering command as
// the wheels get it. A speed-sensitive ratio shrinks the command as speed rises, so a full
// stick at speed asks for less lock; counter-steer help adds opposite lock once the rear axle
// slides past its tyres' peak slip angle (in an ordinary corner it does nothing). Both only
// change the driver's input.
#pragma once

#include "core/body_sample.hpp"
#include "core/tyre_model.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

// Below this speed a body slip angle means nothing (a car turning on the spot has any), so the
// assists that read it fade in linearly over the next assist_fade_m_s.
inline constexpr double assist_min_speed_m_s = 2.0;
inline constexpr double assist_fade_m_s = 2.0;
double assist_fade(double speed_m_s);
// The body slip angle β = atan(v_y / |v_x|), positive when the car travels to the left of where it
// points, rad; 0 at rest.
double body_slip_angle_rad(const BodySample& body);

class SteeringAssist {
public:
    // rear_tyre: the rearmost axle's, whose peak slip angle marks a slide.
    SteeringAssist(const VehicleSettings& settings, const TyreModel& rear_tyre);

    bool active() const { return speed_m_s_ > 0.0 || gain_ > 0.0; }
    // The command's scale at a forward speed: s_min + (1 − s_min)·v0²/(v0² + v²), 1 at rest and
    // (1 + s_min)/2 at v0; 1 with the ratio off.
    double ratio_scale(double speed_m_s) const;
    // The driver's command with the speed-sensitive ratio, before counter-steer help, −1..1.
    double scaled_command(double command, const BodySample& body) const;
    // The rear axle's slip angle, atan((v_y − b·r)/|v_x|) with b the CG's distance ahead of it, rad.
    double rear_slip_angle_rad(const BodySample& body) const;
    // What the wheels get: scaled_command plus gain·(α_r − clamp(α_r, ±α_peak)) / lock (in
    // command units), clamped to −1..1.
    double command(double command, const BodySample& body) const;

private:
    double speed_m_s_, min_scale_, gain_, lock_rad_;
    double cg_to_rear_m_, rear_peak_slip_rad_;
};

} // namespace vde::core
