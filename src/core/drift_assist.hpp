// Drift assist (a gameplay assist, vde::GameplaySettings): lets the car slide up to a body slip
// angle and catches it beyond: a yaw torque on the body proportional to the slip past the limit,
// turning the nose back towards the direction of travel. Below the limit it does nothing, so a
// drift is the tyres' own.
#pragma once

#include "core/body_sample.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

class DriftAssist {
public:
    explicit DriftAssist(const GameplaySettings& gameplay)
        : max_slip_rad_(gameplay.drift_assist_max_slip_rad), torque_nm_per_rad_(gameplay.drift_assist_torque_nm_per_rad) {}

    bool active() const { return torque_nm_per_rad_ > 0.0; }
    // The yaw torque about the body's z, N·m: k·(β − clamp(β, −β_max, β_max)), faded in with speed.
    double yaw_torque_nm(const BodySample& body) const;

private:
    double max_slip_rad_, torque_nm_per_rad_;
};

} // namespace vde::core
