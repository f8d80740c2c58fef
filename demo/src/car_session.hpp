// One car in one world, as the demo drives it: the vde::Simulation, the last two physics
// snapshots for interpolation, and the things a driver does that the physics API does not
// have a call for (put the car back on its wheels, swap in changed settings). Both rebuild the
// Simulation, which takes a few milliseconds, and place the car where it was.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "car_pose.hpp"
#include "vde/ai.hpp"
#include "vde/simulation.hpp"
#include "vde/world_settings.hpp"

namespace drive {

// A collision reported by one physics step, with the simulated time at the end of that step.
struct TimedCollision {
    double time_s = 0.0; // s
    vde::CollisionEvent event;
};

// An AI car sharing the world (issue 12): its settings, the AI that drives it every step and its
// last two physics snapshots.
struct AiCar {
    vde::VehicleSettings settings;
    vde::PathFollower driver;
    vde::VehicleId id = 0;
    CarSnapshot previous, current;
    vde::DriverInputs inputs; // what the AI asked for in the last step (the engine sound reads them)
    // A race (race_mode.hpp): a racing driver instead of the path follower, and whether the car is
    // held on the brakes (before the start, after its finish).
    std::optional<vde::RacingDriver> racer;
    bool held = false;
};

// The trailer (issue 10): at most one, coupled to the player's car or standing where it was left.
struct Trailer {
    vde::VehicleSettings settings;
    vde::VehicleId id = 0;
    bool coupled = false;
    CarSnapshot previous, current;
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
    vde::VehicleId player_id() const { return id_; } // the player's car in the simulation
    const CarSnapshot& previous() const { return previous_; }
    const CarSnapshot& current() const { return current_; }
    CarSnapshot interpolated(double alpha) const { return interpolate(previous_, current_, alpha); }

    // Upright and standing at the car's present x, y and heading (at the start if it has left the
    // terrain).
    void reset_onto_wheels();
    // Undoes the crash damage (vde::Simulation::repair) where the car stands.
    void repair();
    // Switches the car's gameplay assists to a preset blend (0 simulation .. 1 arcade) as it
    // drives (vde::Simulation::set_gameplay_preset): no rebuild, the car carries on.
    void set_gameplay_preset(double blend);
    // New settings for the same car, at its present place, heading and forward speed. Throws
    // vde::FileError when the settings break the vehicle rules (the old car is kept then).
    void replace_vehicle(const vde::VehicleSettings& car, bool keep_speed = true);
    // Back to the start pose.
    void restart();
    // The player's car moved to pose, at rest (its start: a race's grid slot).
    void teleport_player(const vde::Pose& pose) {
        start_ = pose;
        restart();
    }

    // AI cars: each placed at a station of a path (a world road), heading along it, at rest, and
    // driven by its own PathFollower every step. A rebuild (reset, new settings) keeps each where
    // it is, at its speed. Throws vde::FileError for settings that break the vehicle rules.
    void add_ai_car(const vde::VehicleSettings& car, const vde::DrivePath& path, double station_m,
                    const vde::PathFollowerSettings& settings = {});
    // An AI car for a race: placed at pose (on its grid slot) at rest, driven by a RacingDriver on
    // track that sees every other car (the player's included) as an obstacle.
    void add_ai_racer(const vde::VehicleSettings& car, const vde::DrivePath& track, const vde::Pose& pose,
                      const vde::RacingDriverSettings& settings = {});
    // Holds AI car k (or every one) on its brakes, or lets it go.
    void hold_ai(std::size_t k, bool held) { ai_[k].held = held; }
    void hold_all_ai(bool held) {
        for (AiCar& a : ai_) a.held = held;
    }
    // Every car as another's obstacle: the player's first, then each AI car.
    std::vector<vde::PathObstacle> obstacles() const;
    void remove_ai_car(); // the last one added; none: nothing
    std::size_t ai_count() const { return ai_.size(); }
    const AiCar& ai_car(std::size_t k) const { return ai_[k]; }
    CarSnapshot ai_interpolated(std::size_t k, double alpha) const {
        return interpolate(ai_[k].previous, ai_[k].current, alpha);
    }
    // Where the player's car is on a path, and the station of the nearest free place at least
    // `ahead_m` further along it: no car within `clear_m` of it.
    double free_station(const vde::DrivePath& path, double ahead_m, double clear_m) const;

    // Towing (vde::Simulation::add_trailer / attach_trailer / detach_trailer). Each returns an
    // empty string when done, else why not, for the HUD. A rebuild (reset, new settings, a new
    // car) keeps a coupled trailer coupled behind the car, at rest (a car that has no tow ball
    // leaves it standing), and a standing one where it stands.
    //   add_trailer: the trailer coupled behind the car, which must have a tow ball and stand still.
    //   detach_trailer: uncoupled where both stand; both must be at rest.
    //   reattach_trailer: the standing trailer coupled again: the car at rest with its tow ball within
    //     reattach_reach_m of the coupling head and its heading within reattach_angle_rad of the
    //     trailer's; the trailer is set on the ball (Simulation::coupled_trailer_pose, as a person
    //     lifts the jockey wheel onto it) and coupled.
    static constexpr double rest_speed_m_s = vde::Simulation::max_coupling_speed_m_s;
    static constexpr double reattach_reach_m = 0.5;
    static constexpr double reattach_angle_rad = 0.35; // 20°
    std::string add_trailer(const vde::VehicleSettings& trailer);
    std::string detach_trailer();
    std::string reattach_trailer();
    const std::optional<Trailer>& trailer() const { return trailer_; }
    CarSnapshot trailer_interpolated(double alpha) const {
        return interpolate(trailer_->previous, trailer_->current, alpha);
    }
    // Horizontal distance from the car's tow ball to the trailer's coupling head, m (infinity
    // without a tow ball or a trailer).
    double hitch_gap_m() const;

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
    vde::Pose pose_of(const vde::VehicleSettings& car, const vde::VehicleState& state) const;
    void place_ai(AiCar& ai, const vde::Pose& pose, double speed_m_s);
    void place_trailer(const vde::Pose& standing);
    std::string at_rest_or_why() const;

    vde::WorldSettings world_;
    vde::VehicleSettings car_;
    vde::Pose start_;
    vde::SimulationConfig config_;
    std::unique_ptr<vde::Simulation> sim_;
    vde::VehicleId id_ = 0;
    double time_offset_s_ = 0.0; // simulated time before the latest rebuild
    CarSnapshot previous_, current_;
    std::vector<TimedCollision> frame_collisions_;
    std::vector<AiCar> ai_;
    std::optional<Trailer> trailer_;
    std::vector<vde::VehicleLimits> ai_limits_; // each AI car's size, for obstacles()
    vde::VehicleLimits limits_;                 // the player's car's
};

} // namespace drive
