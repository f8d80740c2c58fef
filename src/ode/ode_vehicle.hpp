// The car as ODE bodies: a chassis and its wheels (any number, from the vehicle file's axles) on hinge2 joints (axis 1 suspension and
// steering, axis 2 spin), with every force of the drivetrain, brakes, tyres and air applied each
// step as joint torques, body forces and contact parameters.
#pragma once

#include <memory>

#include <ode/ode.h>

#include <vector>

#include "core/compliance_steer.hpp"
#include "core/vehicle_core.hpp"
#include "ode/contact_log.hpp"
#include "ode/crush_body.hpp"
#include "ode/terrain.hpp"
#include "ode/world_objects.hpp"
#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"
#include "vde/world_settings.hpp"

namespace vde::ode {

struct StepEnvironment {
    dWorldID world;
    dJointGroupID contacts;
    const Terrain* terrain;
    const WorldSettings* settings;
    double step_s;
    ContactLog* log;             // records the body's contacts with the ground (events)
    const WorldObjects* objects; // ramps the tyres drive on
    bool keep_saturated_spin_rows = false; // SimulationConfig's
    double* collision_s = nullptr;         // with SimulationConfig::profile_step: the contact queries' time, s
};

class OdeVehicle {
public:
    // index: the backend's number for the car, which its geoms' PartyTags carry.
    OdeVehicle(const VehicleSettings& settings, const StepEnvironment& env, dSpaceID space, const Pose& pose,
               int index);
    ~OdeVehicle();
    OdeVehicle(const OdeVehicle&) = delete;
    OdeVehicle& operator=(const OdeVehicle&) = delete;

    void set_inputs(const DriverInputs& inputs) { inputs_ = inputs; }
    // Before dWorldStep: contacts, joint settings, forces and torques for this step.
    void prepare_step(const StepEnvironment& env);
    // After dWorldStep: reads contact forces and updates the reported state.
    void finish_step(const StepEnvironment& env);
    // Sets the car rolling straight ahead at a speed, wheels turning with it, engine matched.
    void set_forward_speed(double speed_m_s);
    // For a car rebuilt at a new place (teleport, reset): continue the old one's clock, path
    // length and inputs.
    void continue_from(const OdeVehicle& old);
    // After the collision phase, before the step: the crush zones' forces for what they hit.
    void apply_crush(ContactLog& log, double step_s) {
        if (crush_) crush_->apply(log, step_s);
    }
    // After the step's collision events: an impulse on wheel k from an object or another car
    // (world frame, N·s) for the damage model; then, once per step, the end of it.
    void take_wheel_hit(int wheel, const Vec3& impulse_n_s);
    void end_damage_step();
    // Undoes every crush and all damage (the repair of the API).
    void repair();
    // New gameplay assists from the next step on (vde::Simulation::set_gameplay_preset).
    void set_gameplay(const GameplaySettings& gameplay) {
        settings_.gameplay = gameplay;
        core_->assists_changed();
    }

    VehicleState state() const { return state_; }
    const VehicleSettings& settings() const { return settings_; }
    dSpaceID space() const { return space_; }
    // Towing (ode/hitches.hpp): the chassis the hitch joins, and where a vehicle-frame point of the
    // body is now in the world, m.
    dBodyID chassis() const { return chassis_; }
    Vec3 world_point(const Vec3& vehicle_frame_m) const;

private:
    struct Wheel;
    const AxleSettings& axle(int i) const { return core_->axle_of(i); }
    int wheel_count() const { return static_cast<int>(wheels_.size()); }
    double spin_rate(int i) const;
    double suspension_travel(int i) const; // compression from design ride height, m
    void copy_damage(VehicleState& s) const;
    void apply_steering(const std::vector<core::WheelRequest>& req);
    void apply_suspension_limits(const StepEnvironment& env);
    void apply_suspension_forces(const std::vector<core::WheelRequest>& req);
    void cancel_anchor_couples();
    void apply_drivetrain_and_brakes(const std::vector<core::WheelRequest>& req, const StepEnvironment& env);
    void apply_aero(double air_density);
    void sense_tyre_contacts(const StepEnvironment& env);
    void add_tyre_contacts(const StepEnvironment& env);
    void add_body_contacts(const StepEnvironment& env);
    core::BodySample body_sample() const; // the chassis's motion for the gameplay assists
    // moved: false when the state changes by decree (a new speed), not by a step, so the path
    // length does not grow.
    void update_state(double h, bool moved = true);

    VehicleSettings settings_;
    DriverInputs inputs_;
    dSpaceID space_;
    dBodyID chassis_;
    dGeomID chassis_geom_;
    Vec3 sprung_cg_m_;         // sprung-body CG in the vehicle frame, m
    double sprung_mass_kg_;
    std::unique_ptr<core::VehicleCore> core_;
    std::vector<std::unique_ptr<Wheel>> wheels_;
    std::vector<dJointID> axle_locks_; // one per locked-differential axle: its wheels' common spin
    std::vector<core::WheelSample> samples_;
    // Compliance and roll steer from the file (core/compliance_steer.hpp), added to the linkage's angles.
    core::ComplianceSteer compliance_{settings_};
    std::vector<double> compliance_rad_;
    VehicleState state_;
    std::vector<PartyTag> tags_; // [0] the body, [1 + k] wheel k; sized once, geoms point at them
    std::unique_ptr<CrushBody> crush_; // none for a body without crush zones
    Vec3 last_velocity_;
    double time_s_ = 0.0;
    long long steps_ = 0;
};

} // namespace vde::ode
