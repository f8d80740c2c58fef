// The simulation: one world, any number of cars, a fixed step. The model (ODE or analytic, see
// SimulationConfig::model) stays behind this interface.
//
//   vde::Simulation sim(vde::load_world("worlds/hills.toml"));
//   auto car = sim.add_vehicle(vde::load_vehicle("vehicles/corvette_c5.toml"), {{0, 0, 0}, 0});
//   sim.set_inputs(car, {.throttle = 1.0, .gear = 1});
//   for (int i = 0; i < 5000; ++i) sim.step();
//   double v = sim.state(car).forward_speed_m_s;
//
// Threading rules:
//   - One Simulation is used by one thread at a time (its calls are not synchronised); it may
//     move to another thread between calls.
//   - Different Simulations may step on different threads at the same time, and each gives the
//     same bits as the same run alone: each world has its own ODE threading implementation
//     (ODE's own multi-threaded stepping is never used), ODE's per-thread data is set up in each
//     thread on first use, and the state ODE shares between worlds (the trimesh collider cache
//     and QuickStep's global random generator) is used under one process-wide lock.
//   - So steps overlap except for collision and QuickStep's solve; with the (default) Dantzig
//     solver the solve, the joints and the drivetrain run in parallel (docs/reliability.md).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"
#include "vde/world_settings.hpp"

namespace vde {

enum class SolverKind { quickstep, dantzig };

// Which model moves the cars. Both read the same VehicleSettings and share the engine, clutch,
// gearbox, differentials, tyre curve, driver aids and aerodynamics; only the body dynamics differ.
//   ode      — rigid bodies and joints: a chassis and four wheels on hinge2 suspension joints.
//   analytic — the equations of the original report (chapter 5): a point-mass longitudinal model
//              with weight transfer, a kinematic/two-track turning model and a mass-spring-damper
//              per corner, on the same terrain surface (docs/analytic-model.md).
enum class Model { ode, analytic };

// The accepted fixed step, s: the one range for the Simulation and for scenario files, so what
// `vde check` accepts `vde run` runs. The tyre parameters lag one step and contacts are discrete;
// wheel-axis drift and implicit-Euler error grow fast with the step (14° of steering error at
// 10 ms against 0.14° at 2 ms), so 20 ms is the most that still drives; below 10 µs a second of
// driving is 100,000 steps.
inline constexpr double min_step_s = 1e-5;
inline constexpr double max_step_s = 0.02;

// Bounds on arguments, beyond which a call is a mistake rather than a request (each call below
// throws std::invalid_argument naming the argument and its range):
inline constexpr double max_set_speed_m_s = 150.0;       // set_velocity: 540 km/h, past any road car
inline constexpr double max_start_coordinate_m = 1e7;    // add_vehicle, terrain_height: |x|, |y|
inline constexpr double max_start_height_m = 1e4;        // add_vehicle: pose.position.z above the terrain
inline constexpr double max_start_yaw_rad = 1000.0;      // add_vehicle: |pose.yaw_rad| (finite)

struct SimulationConfig {
    Model model = Model::ode;     // which model moves the cars
    double step_s = 0.002;        // fixed physics step, s, in [min_step_s, max_step_s]
    // The direct solver is exact: a braked car on a slope holds still (QuickStep leaves a residual
    // that creeps centimetres a minute) and, with one merged contact per wheel, it is also faster.
    SolverKind solver = SolverKind::dantzig; // ODE only
    int solver_iterations = 50;   // QuickStep iterations per step (ODE only)
    std::uint32_t seed = 1;       // seeds ODE's global random generator (QuickStep's shuffle; ODE only)
    // collision_events() lists a contact that carried at least this normal impulse in a step,
    // and every contact that began, N·s, >= 0. Tyre contacts with the road are never events.
    double collision_event_impulse_n_s = 1.0;
    // Brakes and rolling resistance are motor rows on each wheel's spin axis. A wheel spinning
    // too fast for its row to reach zero relative speed in one step only ever meets the row at
    // its limit, so VDE applies that torque directly and leaves the row out: 4 rows fewer in a
    // rolling car's 36, the same motion to round-off. true keeps every row, the reference that
    // claim is tested against (ODE only).
    bool keep_saturated_spin_rows = false;
    // ODE pushes overlapping bodies apart at no more than this speed, m/s, in (0, 1000], so a
    // deep crash overlap does not fling them. Compliant parts (bump stops) are exempt: their
    // rate holds at any closing speed.
    double contact_max_correcting_vel_m_s = 1.0;
    // Time each step's phases (Simulation::step_profile): a few clock reads a step, off by default.
    bool profile_step = false;
};

// Where the steps' time went, wall seconds summed since the simulation began
// (SimulationConfig::profile_step). VDE's own code (vehicle core, forces, state) is
// total − collision − solve.
struct StepProfile {
    long long steps = 0;
    double total_s = 0.0;     // the whole of Simulation::step
    double collision_s = 0.0; // tyre, body, object and car-to-car contact queries (ODE model)
    double solve_s = 0.0;     // ODE's constraint solve, dWorldStep or dWorldQuickStep (ODE model)
};

// A car's handle. Generational: the low 20 bits are a slot, the bits above count how often the
// slot was reused, so an id kept after remove_vehicle never names the car added after it. The
// first car added to a simulation is 0, the second 1, and so on until a removal.
using VehicleId = int;

// What a vehicle touched in the last step (Simulation::collision_events). One event per pair of
// touching parts, however many contact points they share.
// terrain: the ground, or a fixed box built in code (WorldSettings::fixed_boxes), other_id -1.
enum class ContactOther { terrain, object, vehicle };
struct CollisionEvent {
    VehicleId vehicle = -1;
    int vehicle_part = -1;           // -1: the body; k >= 0: wheel k (vde/vehicle_state.hpp order)
    ContactOther other = ContactOther::terrain;
    int other_id = -1;               // object: index into WorldSettings::objects; vehicle: its VehicleId
    int other_part = -1;             // vehicle: its part, as vehicle_part; otherwise -1
    Vec3 point_m;                    // impulse-weighted mean of the contact points, world frame, m
    Vec3 normal;                     // unit, from the other party into the vehicle, world frame
    double impulse_n_s = 0.0;        // normal impulse on the vehicle's part over the step, N·s (>= 0)
    Vec3 impulse_vector_n_s;         // whole contact impulse on the vehicle's part (normal and friction), N·s
    double relative_speed_m_s = 0.0; // approach speed along the normal before the step, m/s (> 0 closing)
    bool began = false;              // the two parts did not touch in the step before
    int crush_zone = -1;             // the vehicle's crush zone that took it (VehicleSettings::crush_zones), -1: none
    double crush_m = 0.0;            // that zone's dynamic crush this step, m
};

class Simulation {
public:
    // Checks config (step_s, solver_iterations) and calls validate_world (vde/files.hpp): a bad
    // config is std::invalid_argument, a bad world a vde::FileError.
    explicit Simulation(const WorldSettings& world, const SimulationConfig& config = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // Places the car with its vehicle-frame origin at pose.position (z is taken as height above
    // the terrain under the car: 0 puts the wheels on it, and a negative z, which would start them
    // inside it, is refused) and its suspension at the static equilibrium of the file data.
    VehicleId add_vehicle(const VehicleSettings& settings, const Pose& pose);

    // Gives a car standing at rest a forward speed along its heading, with every wheel spinning
    // at the matching rolling speed (no slip), so a run can start at speed (scenarios' start.speed_kmh).
    // |forward_speed_m_s| <= max_set_speed_m_s.
    void set_velocity(VehicleId id, double forward_speed_m_s);

    // Takes a car out of the world. Its id is then invalid for good (std::invalid_argument).
    void remove_vehicle(VehicleId id);
    // Moves a car to pose, placed as add_vehicle places it (on the terrain, suspension at rest,
    // wheels rolling at the speed), keeping its settings, inputs, clock and distance_m: a jump
    // adds nothing to the path length. |forward_speed_m_s| <= max_set_speed_m_s.
    void teleport(VehicleId id, const Pose& pose, double forward_speed_m_s = 0.0);
    // Puts a car back on its wheels where it is (same x, y and heading), at rest: after a rollover.
    void reset(VehicleId id);
    // Undoes a car's crash damage (VehicleState::crush) where it stands.
    void repair(VehicleId id);

    // ---- Towing (issue 10; docs/vehicles.md#towing). ODE model only: the analytic model refuses
    // each call with std::invalid_argument. A trailer is a vehicle whose file has a [hitch]; a tow
    // vehicle's has a [tow_ball]. Coupled, the two chassis share a ball joint at the tow ball.
    //
    // What the hitch carries, from the last step (zero before the first step after coupling). The
    // ball's force on the trailer, in the trailer's frame.
    struct HitchForce {
        double tongue_load_n = 0.0;  // the trailer's nose weight on the ball (the ball's upward push on the trailer), N
        double longitudinal_n = 0.0; // along the trailer's x, positive pulling it forward, N
        double lateral_n = 0.0;      // along the trailer's y, positive pushing its nose left, N
    };
    // Largest distance between the tow ball and the trailer's coupling head that attach_trailer
    // accepts, m, and the speeds below which both count as at rest, m/s and rad/s.
    static constexpr double max_coupling_gap_m = 0.05;
    static constexpr double max_coupling_speed_m_s = 0.05;
    static constexpr double max_coupling_rate_rad_s = 0.05;
    // Couples trailer to tow at tow's ball (the trailer's coupling head is taken to be there).
    // std::invalid_argument, saying why, unless tow has a [tow_ball] and tows nothing, trailer is
    // a trailer not coupled yet, the two points are within max_coupling_gap_m and both vehicles
    // are at rest (every speed and turn rate below the limits above).
    void attach_trailer(VehicleId tow, VehicleId trailer);
    // Uncouples the trailer where it stands (std::invalid_argument if it is not coupled). A
    // single-axle trailer left alone tips onto its nose, as a real one without its jockey wheel.
    void detach_trailer(VehicleId trailer);
    // The vehicle towing trailer, or -1 if it is not coupled; the trailer tow is towing, or -1.
    VehicleId tow_of(VehicleId trailer) const;
    VehicleId trailer_of(VehicleId tow) const;
    // The coupled trailer's hitch force (std::invalid_argument if it is not coupled).
    HitchForce hitch_force(VehicleId trailer) const;
    // Where to add_vehicle a trailer so its coupling head is at tow's ball now: straight behind
    // it, at its heading, in its design attitude. A ball higher than the head lifts the trailer
    // off the ground by the difference (coupled, it then settles onto its wheels, nose-up about
    // the ball); a lower ball leaves the gap. std::invalid_argument unless tow has a [tow_ball]
    // and trailer a [hitch].
    Pose coupled_trailer_pose(VehicleId tow, const VehicleSettings& trailer) const;
    // Adds the trailer at coupled_trailer_pose and couples it (tow must be at rest).
    VehicleId add_trailer(VehicleId tow, const VehicleSettings& trailer);
    // remove_vehicle of either vehicle removes the hitch. teleport and reset rebuild a vehicle's
    // bodies, so they uncouple it first: to move a pair, teleport the tow vehicle, then teleport
    // the trailer to coupled_trailer_pose and attach_trailer again.
    // Whether id names a car in this simulation now.
    bool contains(VehicleId id) const;

    // Pedals and handbrake in [0, 1], steering in [-1, 1], gear in [-1, number of forward gears]
    // (-1 only if the car has a reverse gear); NaN or anything else is std::invalid_argument.
    void set_inputs(VehicleId id, const DriverInputs& inputs);
    void step();

    double time() const;
    double step_size() const;
    // Every call that takes a VehicleId throws std::invalid_argument for an id add_vehicle did not
    // return, or one whose car was removed.
    VehicleState state(VehicleId id) const;
    const VehicleSettings& settings(VehicleId id) const;
    // Switches a running car's assists to `preset = blend` of its [gameplay] table (0 is
    // "simulation": every assist off; 1 is "arcade"; docs/vehicle-format.md#gameplay), worked out
    // from its own body as the file reader does, from the next step on. Its motion, engine,
    // gearbox and damage carry on; its power scale, limiter, downforce and grip stay. Any assist
    // key the file gave explicitly gives way to the preset too. A car switched on the ground is
    // from then on bit for bit one built with that preset (tests/test_gameplay_switch.cpp); in
    // the air, air control waits its 0.05 s from the switch. blend in [0, 1], else
    // std::invalid_argument.
    void set_gameplay_preset(VehicleId id, double blend);

    // Terrain height and upward unit normal below a world point (x, y); used to place cars.
    double terrain_height(double x, double y) const;

    // Turns the gravity vector, m/s² in the world frame, e.g. to tilt a test rig slowly without
    // moving its ground (the tilt table). Each component finite and the magnitude within the world
    // range [0.1, 100] m/s²; the analytic model refuses (std::invalid_argument). Cars added later
    // still take their static loads from the world's gravity_m_s2.
    void set_gravity(const Vec3& gravity_m_s2);

    // The contacts of the last step() between a car's body or wheels and anything but the road
    // under its tyres (config.collision_event_impulse_n_s). A car against another car is one
    // event, named by the car with the lower id. The analytic model has no bodywork: none.
    const std::vector<CollisionEvent>& collision_events() const;

    // The step's time split (all zero unless config.profile_step).
    StepProfile step_profile() const;

    // The world's objects (WorldSettings::objects, ids are indices): where each is now. Static
    // ones stay where they were placed; props move, and fall asleep once settled.
    int object_count() const;
    ObjectState object_state(int object_id) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace vde
