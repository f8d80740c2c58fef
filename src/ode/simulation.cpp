// The ODE backend of vde::Simulation: the world, its terrain, the cars, and the fixed step.
// vde::Simulation itself (the clock and the choice of model) is src/sim/simulation.cpp; every
// ODE call here is made in the same order as before the models were split, so results are
// bit-identical.
#include <algorithm>
#include <array>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "core/overrun_brake.hpp"
#include "ode/contact_log.hpp"
#include "ode/fixed_boxes.hpp"
#include "ode/hitches.hpp"
#include "ode/ode_context.hpp"
#include "ode/ode_vehicle.hpp"
#include "ode/phase_timer.hpp"
#include "ode/terrain.hpp"
#include "ode/world_objects.hpp"
#include "sim/backend.hpp"
#include "vde/files.hpp"

namespace vde {

namespace {
// A car standing on four braked wheels is a closed loop of rigid rows (wheel, hinge2, chassis,
// hinge2, wheel, ground) whose internal force the solver cannot determine. With a near-zero CFM
// it wanders slowly and drives the car off a slope; 1e-6 makes the loop determinate and is still
// stiff enough that hinge2 wheels do not bend. The brake motors keep a CFM of 0 (ode_vehicle.cpp),
// since their softness would be a creep.
constexpr double world_cfm = 1e-6;
constexpr double world_erp = 0.2;
// Resting contacts may overlap this much without correction, which keeps a parked car from
// jittering on its stiff contacts.
constexpr double surface_layer_m = 0.0005;

class OdeBackend final : public sim::Backend {
public:
    OdeBackend(const WorldSettings& world, const SimulationConfig& config);
    ~OdeBackend() override;
    OdeBackend(const OdeBackend&) = delete;
    OdeBackend& operator=(const OdeBackend&) = delete;

    int add_vehicle(const VehicleSettings& settings, const Pose& pose) override;
    void remove_vehicle(int index) override {
        vehicle(index);
        hitches_->detach_vehicle(index); // its hitch goes with it
        const std::lock_guard lock(ode::shared_state_mutex()); // its geoms leave the space
        vehicles_[static_cast<std::size_t>(index)].reset();
    }
    void teleport(int index, const Pose& pose, double forward_speed_m_s) override;
    void set_velocity(int index, double forward_speed_m_s) override {
        vehicle(index).set_forward_speed(forward_speed_m_s);
    }
    void set_inputs(int index, const DriverInputs& inputs) override {
        vehicle(index).set_inputs(inputs);
        if (index >= static_cast<int>(inputs_.size())) inputs_.resize(static_cast<std::size_t>(index) + 1);
        inputs_[static_cast<std::size_t>(index)] = inputs; // a trailer's overrun brake adds to them
    }
    void step() override;
    VehicleState state(int index) const override { return vehicle(index).state(); }
    const VehicleSettings& settings(int index) const override { return vehicle(index).settings(); }
    void set_gameplay(int index, const GameplaySettings& g) override { vehicle(index).set_gameplay(g); }
    double terrain_height(double x, double y) const override { return terrain_->height(x, y); }
    void set_gravity(const Vec3& g) override { dWorldSetGravity(world_, g.x, g.y, g.z); }
    const std::vector<CollisionEvent>& collision_events() const override { return events_; }
    void repair(int index) override { vehicle(index).repair(); }
    int object_count() const override { return objects_->count(); }
    ObjectState object_state(int id) const override { return objects_->state(id); }
    Vec3 vehicle_point(int index, const Vec3& local) const override { return vehicle(index).world_point(local); }
    void attach(int tow, int trailer) override {
        const ode::OdeVehicle& t = vehicle(tow);
        hitches_->attach(tow, t.chassis(), trailer, vehicle(trailer).chassis(),
                         t.world_point(t.settings().tow_ball->position_m));
    }
    void detach(int trailer) override { hitches_->detach_trailer(trailer); }
    int tow_of(int trailer) const override { return hitches_->tow_of(trailer); }
    int trailer_of(int tow) const override { return hitches_->trailer_of(tow); }
    Vec3 hitch_force_on_trailer_n(int trailer) const override { return hitches_->force_on_trailer_n(trailer); }
    StepProfile profile() const override { return profile_; }

private:
    ode::StepEnvironment env() const {
        return {world_, contacts_, terrain_.get(), &world_settings_, config_.step_s, &log_, objects_.get(),
                config_.keep_saturated_spin_rows, config_.profile_step ? &profile_.collision_s : nullptr};
    }
    void collide_cars_with_each_other();
    void apply_overrun_brakes();
    ode::OdeVehicle& vehicle(int index) const {
        if (index < 0 || index >= static_cast<int>(vehicles_.size()) || !vehicles_[static_cast<std::size_t>(index)])
            throw std::out_of_range("vde::Simulation: no vehicle with index " + std::to_string(index));
        return *vehicles_[static_cast<std::size_t>(index)];
    }

    SimulationConfig config_;
    // Collision and solve seconds (config_.profile_step); env() hands out a pointer into it.
    mutable StepProfile profile_;
    WorldSettings world_settings_;
    dWorldID world_ = nullptr;
    dSpaceID space_ = nullptr;
    dJointGroupID contacts_ = nullptr;
    std::unique_ptr<ode::Terrain> terrain_;
    std::unique_ptr<ode::FixedBoxes> boxes_;
    std::unique_ptr<ode::WorldObjects> objects_;
    // Every car's own space sits in this one, so one broadphase pass finds the cars whose
    // boxes overlap instead of a test of every pair.
    dSpaceID car_spaces_ = nullptr;
    mutable ode::ContactLog log_; // mutable: env() hands it to the cars, which add to it while stepping
    std::vector<CollisionEvent> events_;
    std::vector<CollisionEvent> all_events_; // this step's, before the config's impulse filter
    std::vector<std::unique_ptr<ode::OdeVehicle>> vehicles_;
    std::unique_ptr<ode::Hitches> hitches_; // ball joints between coupled chassis
    std::vector<DriverInputs> inputs_;      // each car's inputs as set_inputs gave them
    unsigned long rng_state_ = 0;
    // This world's own threading implementation: ODE's default one is a single object that all
    // worlds share, and two worlds stepping on two threads broke its job list.
    dThreadingImplementationID threading_ = nullptr;
};

OdeBackend::OdeBackend(const WorldSettings& world, const SimulationConfig& config) {
    ode::ensure_ode_initialised();
    config_ = config;
    world_settings_ = world;
    world_ = dWorldCreate();
    threading_ = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
    dWorldSetGravity(world_, 0, 0, -world.gravity_m_s2);
    dWorldSetERP(world_, world_erp);
    dWorldSetCFM(world_, world_cfm);
    dWorldSetContactSurfaceLayer(world_, surface_layer_m);
    dWorldSetContactMaxCorrectingVel(world_, config.contact_max_correcting_vel_m_s);
    dWorldSetQuickStepNumIterations(world_, config.solver_iterations);
    dWorldSetAutoDisableFlag(world_, 0);
    space_ = dHashSpaceCreate(nullptr);
    car_spaces_ = dHashSpaceCreate(nullptr);
    dSpaceSetCleanup(car_spaces_, 0); // each car destroys its own space
    contacts_ = dJointGroupCreate(0);
    hitches_ = std::make_unique<ode::Hitches>(world_);
    try {
        const std::lock_guard lock(ode::shared_state_mutex()); // a trimesh geom is made
        terrain_ = std::make_unique<ode::Terrain>(world, space_);
        boxes_ = std::make_unique<ode::FixedBoxes>(world, space_);
        objects_ = std::make_unique<ode::WorldObjects>(world, world_, *terrain_);
    } catch (...) { // a bad heightmap: the destructor will not run, so free what exists
        boxes_.reset();
        terrain_.reset();
        dJointGroupDestroy(contacts_);
        dSpaceDestroy(car_spaces_);
        dSpaceDestroy(space_);
        dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
        dWorldDestroy(world_);
        dThreadingFreeImplementation(threading_);
        throw;
    }
    // QuickStep shuffles its rows with ODE's one global generator; each simulation keeps its own
    // generator state and swaps it in around its step, so runs repeat whatever else is running.
    rng_state_ = config.seed;
}

OdeBackend::~OdeBackend() {
    ode::ensure_ode_initialised(); // this thread may never have used ODE
    {
        const std::lock_guard lock(ode::shared_state_mutex()); // trimesh geoms go
        hitches_.reset(); // its joints, before their bodies and the world
        vehicles_.clear();
        objects_.reset();
        boxes_.reset();
        terrain_.reset();
        if (contacts_) dJointGroupDestroy(contacts_);
        if (space_) dSpaceDestroy(space_);
        if (car_spaces_) dSpaceDestroy(car_spaces_);
    }
    if (world_) {
        dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
        dWorldDestroy(world_);
    }
    if (threading_) dThreadingFreeImplementation(threading_);
}

int OdeBackend::add_vehicle(const VehicleSettings& settings, const Pose& pose) {
    ode::ensure_ode_initialised();
    const std::lock_guard lock(ode::shared_state_mutex()); // its geoms meet the trimesh
    const int index = static_cast<int>(vehicles_.size());
    vehicles_.push_back(std::make_unique<ode::OdeVehicle>(settings, env(), car_spaces_, pose, index));
    return static_cast<int>(vehicles_.size() - 1);
}

void OdeBackend::teleport(int index, const Pose& pose, double forward_speed_m_s) {
    const ode::OdeVehicle& old = vehicle(index);
    ode::ensure_ode_initialised();
    hitches_->detach_vehicle(index); // its bodies are rebuilt: a moved car or trailer is uncoupled
    {
        const std::lock_guard lock(ode::shared_state_mutex());
        auto fresh = std::make_unique<ode::OdeVehicle>(old.settings(), env(), car_spaces_, pose, index);
        fresh->continue_from(old);
        vehicles_[static_cast<std::size_t>(index)] = std::move(fresh);
    }
    if (forward_speed_m_s != 0.0) vehicles_[static_cast<std::size_t>(index)]->set_forward_speed(forward_speed_m_s);
}

// A trailer with an overrun brake brakes by the last step's push on its ball (core/overrun_brake.hpp),
// on top of its own inputs; uncoupled, by its own inputs alone.
void OdeBackend::apply_overrun_brakes() {
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
        if (!vehicles_[i]) continue;
        const VehicleSettings& s = vehicles_[i]->settings();
        if (!s.hitch || !s.hitch->overrun_brake) continue;
        const int index = static_cast<int>(i);
        DriverInputs in = i < inputs_.size() ? inputs_[i] : DriverInputs{};
        if (hitches_->tow_of(index) >= 0) {
            // The push: the ball's force on the trailer against the trailer's forward axis.
            const Vec3 f = hitches_->force_on_trailer_n(index);
            const dReal* R = dBodyGetRotation(vehicles_[i]->chassis());
            const double push = -(f.x * R[0] + f.y * R[4] + f.z * R[8]);
            const OverrunBrakeSettings& o = *s.hitch->overrun_brake;
            double& force = hitches_->overrun_force_n(index);
            force = core::overrun_step_n(o, force, core::overrun_demand_n(o, push), config_.step_s);
            in.brake = std::max(in.brake, core::overrun_pedal(s, force));
        }
        vehicles_[i]->set_inputs(in);
    }
}

void OdeBackend::step() {
    ode::ensure_ode_initialised(); // a simulation may move to another thread between steps
    log_.begin_step();
    apply_overrun_brakes();
    std::unique_lock shared(ode::shared_state_mutex()); // see ode_context.hpp
    objects_->refresh(); // a prop that fell asleep gives up its body and geoms
    shared.unlock();
    const ode::StepEnvironment e = env();
    double* collision = config_.profile_step ? &profile_.collision_s : nullptr;
    double* solve = config_.profile_step ? &profile_.solve_s : nullptr;
    // Each car's own step runs unlocked, in parallel with other simulations: its tyres read the
    // height grid, and it takes the lock only around ODE's trimesh collider (wheel_contact.hpp).
    for (auto& v : vehicles_)
        if (v) v->prepare_step(e);
    shared.lock(); // the collision phase with objects and other cars
    for (auto& v : vehicles_)
        if (v) {
            const ode::PhaseTimer timer(collision);
            boxes_->collide(v->space(), world_, contacts_, log_);
            objects_->collide_car(v->space(), log_, contacts_);
        }
    {
        const ode::PhaseTimer timer(collision);
        objects_->collide_props(*terrain_, log_, contacts_);
        collide_cars_with_each_other();
    }
    for (auto& v : vehicles_)
        if (v) v->apply_crush(log_, config_.step_s);
    if (config_.solver == SolverKind::quickstep) {
        // QuickStep draws from the global generator: keep the lock, and swap this simulation's
        // own generator state in and out, so it repeats whatever else runs.
        dRandSetSeed(rng_state_);
        {
            const ode::PhaseTimer timer(solve);
            dWorldQuickStep(world_, config_.step_s);
        }
        rng_state_ = dRandGetSeed();
        shared.unlock();
    } else {
        shared.unlock(); // the Dantzig solver draws no random numbers
        const ode::PhaseTimer timer(solve);
        dWorldStep(world_, config_.step_s);
    }
    for (auto& v : vehicles_)
        if (v) v->finish_step(e);
    // Every contact feeds the damage model, however small; the events list keeps what the
    // config asks for.
    log_.collect(config_.step_s, 0.0, all_events_);
    for (const CollisionEvent& c : all_events_) {
        // A wheel's only terrain events are with fixed boxes, rigs built in code (a tilt table's
        // lip holds the downhill wheels for as long as the table tilts): they do not damage it.
        const bool rig = c.other == ContactOther::terrain;
        if (c.vehicle_part >= 0 && !rig && vehicles_[static_cast<std::size_t>(c.vehicle)])
            vehicles_[static_cast<std::size_t>(c.vehicle)]->take_wheel_hit(c.vehicle_part, c.impulse_vector_n_s);
        if (c.other == ContactOther::vehicle && c.other_part >= 0 && vehicles_[static_cast<std::size_t>(c.other_id)])
            vehicles_[static_cast<std::size_t>(c.other_id)]->take_wheel_hit(
                c.other_part, Vec3{-c.impulse_vector_n_s.x, -c.impulse_vector_n_s.y, -c.impulse_vector_n_s.z});
    }
    for (auto& v : vehicles_)
        if (v) v->end_damage_step();
    events_.clear();
    for (const CollisionEvent& c : all_events_)
        if (c.began || c.impulse_n_s >= config_.collision_event_impulse_n_s) events_.push_back(c);
    dJointGroupEmpty(contacts_);
}

void OdeBackend::collide_cars_with_each_other() {
    if (vehicles_.size() < 2) return;
    struct Ctx {
        ode::ContactLog* log;
        dWorldID world;
        dJointGroupID contacts;
        ode::ContactMaterial body;
        const ode::Hitches* hitches;
    } ctx{&log_, world_, contacts_, objects_->bodywork(), hitches_.get()};
    // First the car spaces whose boxes overlap, then the parts of each such pair.
    dSpaceCollide(car_spaces_, &ctx, [](void* data, dGeomID a, dGeomID b) {
        dSpaceCollide2(a, b, data, [](void* d, dGeomID g1, dGeomID g2) {
            auto* c = static_cast<Ctx*>(d);
            const auto* t1 = static_cast<const ode::PartyTag*>(dGeomGetData(g1));
            const auto* t2 = static_cast<const ode::PartyTag*>(dGeomGetData(g2));
            // A coupled pair meets at the ball: the drawbar passes under the tow car's bumper, which
            // the two collision boxes would not allow at an angle.
            if (c->hitches->coupled(t1->id, t2->id)) return;
            std::array<dContactGeom, 4> raw{};
            const int n = dCollide(g1, g2, static_cast<int>(raw.size()), raw.data(), sizeof(dContactGeom));
            // Bodywork against bodywork, or a tyre (rubber, the reference material) against either.
            const ode::ContactMaterial m1 = t1->part < 0 ? c->body : ode::tyre_rubber;
            const ode::ContactMaterial m2 = t2->part < 0 ? c->body : ode::tyre_rubber;
            // Body on body: the crush zones of either car take it (in series when both have
            // one), kept by the lower-index car of those that have zones.
            const bool bodies = t1->part < 0 && t2->part < 0 && (t1->crush || t2->crush);
            const bool first_keeps = t1->crush && (!t2->crush || t1->id < t2->id);
            for (int i = 0; i < n; ++i) {
                if (bodies && (first_keeps ? t1->crush->take_car(raw[i], true, t2, m1.friction * m2.friction)
                                           : t2->crush->take_car(raw[i], false, t1, m1.friction * m2.friction)))
                    continue;
                c->log->add(c->world, c->contacts, raw[i], t1, t2, m1, m2);
            }
        });
    });
}

} // namespace

std::unique_ptr<sim::Backend> sim::make_ode_backend(const WorldSettings& world, const SimulationConfig& config) {
    return std::make_unique<OdeBackend>(world, config);
}

} // namespace vde
