#include "sim/argument_checks.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vde::sim {

namespace {

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// Written so that NaN, which fails every comparison, is out of range too.
void in_range(const char* call, const char* argument, double v, double lo, double hi, const char* unit) {
    if (v >= lo && v <= hi) return;
    throw std::invalid_argument(std::string("vde::Simulation::") + call + ": " + argument + " = " + num(v) +
                                " is out of range: expected [" + num(lo) + ", " + num(hi) + "]" + unit);
}

} // namespace

void check_config(const SimulationConfig& c) {
    in_range("Simulation", "config.step_s", c.step_s, min_step_s, max_step_s, " s");
    if (c.solver_iterations < 1 || c.solver_iterations > 10000)
        throw std::invalid_argument("vde::Simulation::Simulation: config.solver_iterations = " +
                                    std::to_string(c.solver_iterations) + " is out of range: expected [1, 10000]");
    if (c.model != Model::ode && c.model != Model::analytic)
        throw std::invalid_argument("vde::Simulation::Simulation: config.model is not ode or analytic");
    if (c.solver != SolverKind::quickstep && c.solver != SolverKind::dantzig)
        throw std::invalid_argument("vde::Simulation::Simulation: config.solver is not quickstep or dantzig");
    in_range("Simulation", "config.contact_max_correcting_vel_m_s", c.contact_max_correcting_vel_m_s, 1e-6, 1000.0,
             " m/s");
    in_range("Simulation", "config.collision_event_impulse_n_s", c.collision_event_impulse_n_s, 0.0, 1e9, " N·s");
}

void check_pose(const Pose& p) {
    in_range("add_vehicle", "pose.position.x", p.position.x, -max_start_coordinate_m, max_start_coordinate_m, " m");
    in_range("add_vehicle", "pose.position.y", p.position.y, -max_start_coordinate_m, max_start_coordinate_m, " m");
    // z is the height above the terrain at which the wheels just touch it: below 0 they start
    // inside the ground, where the solver pushes them through instead of out (a car started 1 m
    // down fell to -481 m).
    in_range("add_vehicle", "pose.position.z (height above the terrain; below 0 the wheels start inside it)",
             p.position.z, 0.0, max_start_height_m, " m");
    in_range("add_vehicle", "pose.yaw_rad", p.yaw_rad, -max_start_yaw_rad, max_start_yaw_rad, " rad");
    in_range("add_vehicle", "pose.roll_rad", p.roll_rad, -std::numbers::pi, std::numbers::pi, " rad");
}

void check_forward_speed(double v) {
    in_range("set_velocity", "forward_speed_m_s", v, -max_set_speed_m_s, max_set_speed_m_s, " m/s");
}

constexpr double max_hand_torque_nm = 100.0;

void check_inputs(const DriverInputs& in, const VehicleSettings& vehicle) {
    in_range("set_inputs", "inputs.throttle", in.throttle, 0.0, 1.0, "");
    in_range("set_inputs", "inputs.brake", in.brake, 0.0, 1.0, "");
    in_range("set_inputs", "inputs.clutch", in.clutch, 0.0, 1.0, " (0 = engaged, 1 = disengaged)");
    in_range("set_inputs", "inputs.steering", in.steering, -1.0, 1.0, " (-1 = full right, 1 = full left)");
    in_range("set_inputs", "inputs.handbrake", in.handbrake, 0.0, 1.0, "");
    // Hands produce tens of N·m at most; a larger value is a unit mistake, not a driver.
    in_range("set_inputs", "inputs.steering_torque_nm", in.steering_torque_nm, -max_hand_torque_nm, max_hand_torque_nm,
             " N·m at the steering wheel");
    if (in.steer_by_torque && !vehicle.steering.column)
        throw std::invalid_argument("vde::Simulation::set_inputs: inputs.steer_by_torque needs the vehicle's "
                                    "[steering.column] table, and " +
                                    (vehicle.name.empty() ? std::string("this vehicle") : vehicle.name) + " has none");
    const int top = static_cast<int>(vehicle.transmission.gear_ratios.size());
    if (in.gear < -1 || in.gear > top)
        throw std::invalid_argument("vde::Simulation::set_inputs: inputs.gear = " + std::to_string(in.gear) +
                                    " is out of range: expected [-1, " + std::to_string(top) +
                                    "] (-1 reverse, 0 neutral, 1.." + std::to_string(top) + " forward for " +
                                    (vehicle.name.empty() ? std::string("this vehicle") : vehicle.name) + ")");
    if (in.gear == -1 && !(vehicle.transmission.reverse_ratio > 0.0))
        throw std::invalid_argument("vde::Simulation::set_inputs: inputs.gear = -1, but the vehicle has no reverse gear");
}

void check_point(double x, double y) {
    in_range("terrain_height", "x", x, -max_start_coordinate_m, max_start_coordinate_m, " m");
    in_range("terrain_height", "y", y, -max_start_coordinate_m, max_start_coordinate_m, " m");
}

} // namespace vde::sim
