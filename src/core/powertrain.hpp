// Engine, clutch, gearbox and differentials as one unit. It turns the driver's inputs and the
// driven wheels' spin into drive torques on the wheels. It knows nothing about ODE, so the ODE
// car and the analytic model share it.
#pragma once

#include <span>
#include <vector>

#include "core/clutch.hpp"
#include "core/driveline.hpp"
#include "core/engine.hpp"
#include "core/gearbox.hpp"
#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

// One value per wheel, in the order of wheel_list() (axle by axle from the front, left first).
using WheelArray = std::vector<double>;

class Powertrain {
public:
    // wheel_inertia: spin inertia of each wheel, kg·m². step_s: the fixed step the caller uses.
    Powertrain(const VehicleSettings& settings, const WheelArray& wheel_inertia, double step_s);

    int wheel_count() const { return static_cast<int>(inertia_.size()); }

    // Advances the engine by dt_s and returns each wheel's drive torque (N·m, positive forward)
    // for wheel spin rates omega (rad/s, positive rolling forward). car_accel_m_s2 is the car's
    // longitudinal acceleration, which the automatic gearbox uses to judge the road load.
    // The returned array is the powertrain's own and holds until the next step. inputs.throttle
    // is what reaches the engine (after traction control, governors, damage); pedal is the
    // driver's own accelerator position, 0..1, which the automatic box reads as a real gearbox
    // controller reads the pedal sensor: a traction-control cut is not the driver lifting.
    const WheelArray& step(double dt_s, const DriverInputs& inputs, const WheelArray& omega, double car_accel_m_s2,
                           double pedal);
    const WheelArray& step(double dt_s, const DriverInputs& inputs, const WheelArray& omega, double car_accel_m_s2 = 0.0) {
        return step(dt_s, inputs, omega, car_accel_m_s2, inputs.throttle);
    }

    // Puts the engine at the speed the wheels imply in the current gear (at least idle), as for a
    // car that was already rolling with the clutch closed.
    void match_engine_to_wheels(const WheelArray& omega);

    double engine_omega() const { return engine_omega_; }
    double engine_torque() const { return engine_torque_; }
    double clutch_torque() const { return clutch_torque_; }
    double clutch_engagement() const { return engagement_; }
    int gear() const { return gearbox_.gear(); }
    const Engine& engine() const { return engine_; }
    const Gearbox& gearbox() const { return gearbox_; }
    // A seized engine (crash damage) stops at once and the starter cannot turn it; unseizing
    // (repair) lets the starter restart it.
    void set_seized(bool seized) { seized_ = seized; }
    bool seized() const { return seized_; }
    // Share of the propeller-shaft torque that reaches each wheel when all turn alike.
    const WheelArray& torque_share() const { return driveline_.share(); }

private:
    double propshaft_omega(const WheelArray& omega) const;
    double input_inertia(double ratio) const;

    const VehicleSettings* settings_;
    Engine engine_;
    Gearbox gearbox_;
    Clutch clutch_;
    WheelArray inertia_;
    Driveline driveline_;
    WheelArray torque_;
    double drive_radius_m_; // wheel radius of the axle that takes most of the drive, m
    double road_load_nm() const;
    double engine_omega_;
    bool seized_ = false;
    double accel_filtered_ = 0.0; // car's longitudinal acceleration, filtered, m/s²
    double last_wheel_torque_ = 0.0; // sum over the wheels, N·m
    double wheel_torque_filtered_ = 0.0; // N·m
    double engine_torque_ = 0.0;
    double clutch_torque_ = 0.0;
    double engagement_ = 0.0;
};

} // namespace vde::core
