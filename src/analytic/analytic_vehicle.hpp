// The report's analytic car (chapter 5) on the same vehicle file, powertrain, tyre curve, driver
// aids and terrain surface as the ODE car. Only the body dynamics differ: the car is one rigid
// body moving in the ground's tangent plane (forward speed u, lateral speed v, yaw rate r), with
// wheel loads from the weight-transfer formulas, four spinning wheels, and a mass–spring–damper per
// corner for heave, pitch and roll. See docs/analytic-model.md for the equations and integrators.
#pragma once

#include <array>
#include <memory>

#include "analytic/car_geometry.hpp"
#include "analytic/ground.hpp"
#include "analytic/suspension.hpp"
#include "core/compliance_steer.hpp"
#include "core/vehicle_core.hpp"
#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"
#include "vde/world_settings.hpp"

namespace vde::analytic {

// Forward speeds between which turning blends from the report's geometric model (below) into the
// two-track model (above), m/s. Below a few m/s a slip angle is ill-defined (it divides by the
// speed), and the report's argument that the wheels roll where they point holds.
inline constexpr double geometric_turning_below_m_s = 3.0;
inline constexpr double two_track_turning_above_m_s = 6.0;

class AnalyticVehicle {
public:
    // The ground and world must outlive the car. pose as for vde::Simulation::add_vehicle: its z
    // lifts the body above its design ride height (a drop test); the wheels stay on the ground.
    AnalyticVehicle(const VehicleSettings& settings, const Ground& ground, const WorldSettings& world, double step_s,
                    const Pose& pose);
    AnalyticVehicle(const AnalyticVehicle&) = delete;
    AnalyticVehicle& operator=(const AnalyticVehicle&) = delete;

    void set_inputs(const DriverInputs& inputs) { inputs_ = inputs; }
    void set_forward_speed(double speed_m_s);
    // For a car rebuilt at a new place (teleport, reset): continue the old one's clock, path
    // length and inputs.
    void continue_from(const AnalyticVehicle& old);
    void step();
    // New gameplay assists from the next step on (vde::Simulation::set_gameplay_preset).
    void set_gameplay(const GameplaySettings& gameplay) {
        settings_.gameplay = gameplay;
        core_->assists_changed();
    }

    const VehicleState& state() const { return state_; }
    const VehicleSettings& settings() const { return settings_; }

private:
    // The plane through the ground points below the four wheels (as the ODE car is placed).
    struct GroundPlane {
        std::array<double, 4> wheel_height_m{};
        double pitch_rad = 0.0; // nose up positive
        double roll_rad = 0.0;  // left side up positive
        Vec3 forward, left, normal; // unit tangent along the heading, across it, and the normal
        std::array<int, 4> surface{-1, -1, -1, -1}; // under each wheel (core/surface_lookup.hpp)
    };
    GroundPlane ground_plane(double x, double y, double yaw) const;
    void update_state(double ax_m_s2, double ay_m_s2, double blend);

    VehicleSettings settings_;
    const Ground* ground_;
    double gravity_, h_;
    double air_density_; // kg/m³
    CarGeometry geo_;
    std::unique_ptr<core::VehicleCore> core_;
    std::array<core::WheelSample, 4> samples_{};
    // Compliance and roll steer from the file (core/compliance_steer.hpp), added to the linkage's angles.
    core::ComplianceSteer compliance_{settings_};
    Suspension suspension_;
    DriverInputs inputs_;

    // The planar state: CG position over the ground, heading, and body-frame velocities.
    double x_ = 0.0, y_ = 0.0, yaw_ = 0.0; // m, m, rad
    double u_ = 0.0, v_ = 0.0, r_ = 0.0;   // m/s forward, m/s left, rad/s
    GroundPlane plane_;
    std::array<double, 4> omega_{}, fx_{}, fy_{}, load_{}, slip_ratio_{}, slip_angle_{}, steer_{};
    double ground_fx_ = 0.0, ground_fy_ = 0.0; // tyre forces on the car last step, body axes, N
    double time_ = 0.0, distance_ = 0.0;
    VehicleState state_;
};

} // namespace vde::analytic
