// The gameplay assists together (vde::GameplaySettings, docs/vehicle-format.md#gameplay), as the
// vehicle core runs them: each acts as a driver's input (steering assist), a brake request
// (stability assist) or a torque on the body (drift assist, air control, self-righting) that the
// model applies. Every one off leaves the core's requests bit for bit what they were without them.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/air_control.hpp"
#include "core/body_sample.hpp"
#include "core/brakes.hpp"
#include "core/drift_assist.hpp"
#include "core/self_righting.hpp"
#include "core/stability_assist.hpp"
#include "core/steering_assist.hpp"
#include "core/tyre_model.hpp"
#include "core/wheel_list.hpp"
#include "vde/driver_inputs.hpp"

namespace vde::core {

class Assists {
public:
    Assists(const VehicleSettings& settings, const std::vector<WheelInfo>& wheels,
            const std::vector<std::unique_ptr<TyreModel>>& tyres);

    void sense(const BodySample& body) { body_ = body; }
    const BodySample& body() const { return body_; }
    const SteeringAssist& steering() const { return steering_; }
    const StabilityAssist& stability() const { return stability_; }

    bool steering_active() const { return steering_.active(); }
    bool stability_active() const { return stability_.active(); }
    bool torque_active() const { return drift_.active() || air_.active() || righting_.active(); }
    double steer_command(double command) const { return steering_.command(command, body_); }
    double intended_command(double command) const { return steering_.scaled_command(command, body_); }
    // grip: each wheel's surface scale. delta_rad: the driver's (assisted, before counter-steer)
    // mean front road-wheel angle. Returns the reference yaw rate, rad/s.
    double add_brakes(double delta_rad, std::span<const double> grip, const Brakes& brakes, std::span<double> brake_nm) const {
        return stability_.add_brakes(body_, delta_rad, grip, brakes, brake_nm);
    }
    // One step of the drift assist, air control and self-righting: their body-frame torque, N·m.
    Vec3 body_torque_nm(double dt_s, const DriverInputs& inputs, std::span<const double> wheel_load_n);

private:
    BodySample body_;
    SteeringAssist steering_;
    StabilityAssist stability_;
    DriftAssist drift_;
    AirControl air_;
    SelfRighting righting_;
};

} // namespace vde::core
