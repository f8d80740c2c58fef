// One car in one world, as the demo drives it: the vde::Simulation, the last two physics
// snapshots for interpolation, and the things a driver does that the physics API does not
// have a call for (put the car back on its wheels, swap in changed settings). Both rebuild the
// Simulation, which takes a few milliseconds, and place the car where it was.
#pragma once

#include <memory>
#include <vector>

#include "car_pose.hpp"
#include "vde/simulation.hpp"
#include "vde/world_settings.hpp"

namespace drive {

// A collision reported by one physics step, with the simulated time at the end of that step.
struct TimedCollision {
    double time_s = 0.0; // s
    vde::CollisionEvent event;
};

class CarSession {
public:
    CarSession(vde::WorldSettings world, vde::VehicleSettings car, vde::Pose start,
               vde::SimulationConfig config = {});

    // One fixed physics step with these inputs.
    void step(const vde::DriverInputs& inputs);
    // Forgets the collisions of the last frame: the steps after this one collect a frame's worth.
    void begin_frame() { frame_collisions_.clear(); }
    const std::vector<TimedCollision>& frame_collisions() const { return frame_collisions_; }
    const CarSnapshot& previous() const { return previous_; }
    const CarSnapshot& current() const { return current_; }
    CarSnapshot interpolated(double alpha) const { return interpolate(previous_, current_, alpha); }

    // Upright and standing at the car's present x, y and heading (at the start if it has left the
    // terrain).
    void reset_onto_wheels();
    // Undoes the crash damage (vde::Simulation::repair) where the car stands.
    void repair();
    // New settings for the same car, at its present place, heading and forward speed. Throws
    // vde::FileError when the settings break the vehicle rules (the old car is kept then).
    void replace_vehicle(const vde::VehicleSettings& car, bool keep_speed = true);
    // Back to the start pose.
    void restart();

    const vde::VehicleSettings& vehicle() const { return car_; }
    const vde::WorldSettings& world() const { return world_; }
    double step_s() const { return config_.step_s; }
    double time_s() const { return sim_->time(); }
    double terrain_height(double x, double y) const { return sim_->terrain_height(x, y); }

    // The world's objects (ids index world().objects): where each is now. A rebuild (reset,
    // new settings) puts the props back where the world file placed them.
    int object_count() const { return sim_->object_count(); }
    vde::ObjectState object_state(int object_id) const;

private:
    void build(const vde::Pose& pose, double speed_m_s);
    vde::Pose present_pose() const;

    vde::WorldSettings world_;
    vde::VehicleSettings car_;
    vde::Pose start_;
    vde::SimulationConfig config_;
    std::unique_ptr<vde::Simulation> sim_;
    vde::VehicleId id_ = 0;
    double time_offset_s_ = 0.0; // simulated time before the latest rebuild
    CarSnapshot previous_, current_;
    std::vector<TimedCollision> frame_collisions_;
};

} // namespace drive
