// The ODE-free vehicle: everything about a car that is not its body dynamics. Each step it takes
// the driver's inputs and what the wheels report (spin, slip, load, suspension travel) and
// returns, per wheel, what the model must apply: drive torque, brake and rolling-resistance
// torque, steer angle, anti-roll force and the linkage's force. The ODE car and the analytic car only map these
// requests onto their bodies; neither re-implements a physical part.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/aero_loads.hpp"
#include "core/anti_roll_bars.hpp"
#include "core/assists.hpp"
#include "core/body_sample.hpp"
#include "core/brakes.hpp"
#include "core/damage.hpp"
#include "core/driver_aids.hpp"
#include "core/powertrain.hpp"
#include "core/steering.hpp"
#include "core/steering_column.hpp"
#include "core/steering_feedback.hpp"
#include "core/suspension_linkage.hpp"
#include "core/tyre_model.hpp"
#include "core/wheel_list.hpp"
#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

// What a model measured at one wheel after the last step.
struct WheelSample {
    double spin_rad_s = 0.0;  // rotation relative to the hub, positive rolling forward, rad/s
    double slip_ratio = 0.0;  // 0 for a wheel off the ground
    double load_n = 0.0;      // normal load, 0 off the ground, N
    double travel_m = 0.0;    // suspension compression from design ride height, m
    double ground_fx_n = 0.0; // tyre force on the wheel along the body's x (forward), 0 off the ground, N
    double ground_fy_n = 0.0; // tyre force on the wheel along the body's y (left), 0 off the ground, N
    double slip_angle_rad = 0.0;  // 0 off the ground, rad
    double lateral_force_n = 0.0; // tyre force across the wheel's heading, positive left, 0 off the ground, N
    // The surface under the wheel (core/surface_lookup.hpp). The model scales the tyre's friction
    // limits by grip_scale; the core adds rolling_resistance to the tyre's own coefficient.
    double grip_scale = 1.0;          // dimensionless
    double rolling_resistance = 0.0;  // extra Crr, force / load, dimensionless
};

// What the model must apply at one wheel this step.
struct WheelRequest {
    double drive_nm = 0.0;     // drive torque about the axle, positive forward, N·m
    double resist_nm = 0.0;    // brake plus rolling resistance, a magnitude opposing the spin, N·m
    double steer_rad = 0.0;    // road-wheel angle, positive left, rad
    double anti_roll_n = 0.0;  // along the suspension axis, positive pushing the wheel down, N
    double linkage_n = 0.0;    // the linkage's share of the tyre forces (suspension_linkage.hpp), same axis and sign, N
};

class VehicleCore {
public:
    // settings must outlive the core. step_s: the fixed step the model runs at.
    VehicleCore(const VehicleSettings& settings, double step_s);

    const std::vector<WheelInfo>& wheels() const { return wheels_; }
    int wheel_count() const { return static_cast<int>(wheels_.size()); }
    const AxleSettings& axle_of(int wheel) const { return settings_->axles[wheels_[wheel].axle]; }
    const TyreModel& tyre(int wheel) const { return *tyres_[wheel]; }
    const Steering& steering() const { return steering_; }
    Powertrain& powertrain() { return *powertrain_; }
    const Powertrain& powertrain() const { return *powertrain_; }

    // What the body did in the last step, for the gameplay assists (core/assists.hpp); before
    // steer(). A model that never calls it leaves the assists seeing a car at rest, upright.
    void sense_body(const BodySample& body) { assists_->sense(body); }
    const Assists& assists() const { return *assists_; }
    // The settings' gameplay assists changed (the owner wrote them): rebuilt from them, keeping
    // what the body did in the last step. Their torque restarts from none, as a car's first step's.
    void assists_changed();
    // The assists' torque on the body from the last update, body frame (x roll, y pitch, z yaw),
    // N·m; zero with them off. The model applies it to the body alone.
    const Vec3& body_torque_nm() const { return body_torque_nm_; }

    // Steer angles, first each step: a model needs them before it measures its wheels' slips. By
    // angle the driver's command sets them; by torque (inputs.steer_by_torque, which needs a
    // [steering.column]) the column turns under the driver's torque and the road's torque of the
    // last step.
    void steer(const DriverInputs& inputs, double dt_s);
    // The road's torque at the steering wheel from the last update (N·m, positive turning it left;
    // 0 without a [steering.column]) and the steering wheel's angle (rad, positive left).
    double steering_torque_nm() const { return road_torque_nm_; }
    double steering_wheel_angle_rad() const;
    // Then one step of the powertrain, aids and brakes; returns every wheel's request (the array is
    // the core's own and holds until the next call). car_accel_m_s2: longitudinal acceleration,
    // which the automatic gearbox reads the road load from.
    const std::vector<WheelRequest>& update(double dt_s, const DriverInputs& inputs,
                                            std::span<const WheelSample> wheels, double car_accel_m_s2);
    const std::vector<WheelRequest>& requests() const { return requests_; }

    // Drag (opposing the velocity through still air, in the velocity's frame) and each axle's
    // downforce (axle_downforce_n(), N, positive down) for a body velocity, m/s.
    AeroForces aero(double air_density_kg_m3, const Vec3& velocity_m_s);
    const std::vector<double>& axle_downforce_n() const { return downforce_n_; }

    // Crash damage (core/damage.hpp): the model reports the wheels' hits and the front crush; the
    // core then steers, drives and rolls the damaged car. The model applies grip_scale and
    // radius_loss_m at its tyre contacts.
    Damage& damage() { return damage_; }
    const Damage& damage() const { return damage_; }

private:
    const VehicleSettings* settings_;
    std::vector<WheelInfo> wheels_;
    std::vector<std::unique_ptr<TyreModel>> tyres_;
    Steering steering_;
    std::optional<SteeringColumn> column_;
    SteeringFeedback feedback_;
    double command_ = 0.0;        // steering command the wheels were set to, −1..1
    double road_torque_nm_ = 0.0;
    std::vector<FeedbackSample> feedback_samples_;
    Brakes brakes_;
    AntiRollBars bars_;
    SuspensionLinkage linkage_;
    DriverAids aids_;
    // A trailer has no engine: its powertrain is built over a placeholder (vehicle_core.cpp) so
    // the car models can read one, and is never stepped.
    std::unique_ptr<const VehicleSettings> trailer_placeholder_;
    std::unique_ptr<Powertrain> powertrain_;
    Damage damage_;
    std::vector<WheelRequest> requests_;
    // Scratch arrays for the per-step calls, sized once.
    WheelArray omega_, slip_, travel_, scratch_, brake_, fx_, fy_, linkage_n_;
    WheelArray no_drive_; // a trailer's drive torques: all 0
    std::vector<double> downforce_area_m2_, downforce_n_;
    std::optional<Assists> assists_; // after the tyres, which the stability assist reads
    double intended_steer_rad_ = 0.0; // the driver's front road-wheel angle before counter-steer help, rad
    Vec3 body_torque_nm_;
    WheelArray load_, grip_;
};

} // namespace vde::core
