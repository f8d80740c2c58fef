// Steering assist (a gameplay assist, vde::GameplaySettings): the driver's steering command as
// the wheels get it. A speed-sensitive ratio shrinks the command as speed rises, so a full
// stick at speed asks for less lock; counter-steer help adds a road-wheel angle towards the
// direction of travel when the body slides. Both only change the driver's input.
#pragma once

#include "core/body_sample.hpp"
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
    // lock_rad: the road-wheel angle a full command gives the front axle.
    SteeringAssist(const GameplaySettings& gameplay, double lock_rad);

    bool active() const { return speed_m_s_ > 0.0 || gain_ > 0.0; }
    // The command's scale at a forward speed: s_min + (1 − s_min)·v0²/(v0² + v²), 1 at rest and
    // (1 + s_min)/2 at v0; 1 with the ratio off.
    double ratio_scale(double speed_m_s) const;
    // The driver's command with the speed-sensitive ratio, before counter-steer help, −1..1.
    double scaled_command(double command, const BodySample& body) const;
    // What the wheels get: scaled_command plus gain·β / lock (in command units), clamped to −1..1.
    double command(double command, const BodySample& body) const;

private:
    double speed_m_s_, min_scale_, gain_, lock_rad_;
};

} // namespace vde::core
