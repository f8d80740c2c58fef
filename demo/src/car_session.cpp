#include "car_session.hpp"

#include <cmath>

#include "vde/files.hpp"
#include "vde/telemetry.hpp"

namespace drive {

CarSession::CarSession(vde::WorldSettings world, vde::VehicleSettings car, vde::Pose start,
                       vde::SimulationConfig config)
    : world_(std::move(world)), car_(std::move(car)), start_(start), config_(config) {
    build(start_, 0.0);
}

void CarSession::build(const vde::Pose& pose, double speed) {
    auto sim = std::make_unique<vde::Simulation>(world_, config_);
    const vde::VehicleId id = sim->add_vehicle(car_, pose);
    if (std::abs(speed) > 0.01) sim->set_velocity(id, speed);
    sim_ = std::move(sim);
    id_ = id;
    CarSnapshot s;
    s.state = sim_->state(id_);
    s.state.time_s += time_offset_s_;
    s.spin_angle_rad = current_.spin_angle_rad; // keep the treads where they were
    previous_ = current_ = s;
}

void CarSession::step(const vde::DriverInputs& inputs) {
    sim_->set_inputs(id_, inputs);
    sim_->step();
    for (const vde::CollisionEvent& e : sim_->collision_events())
        frame_collisions_.push_back({sim_->time() + time_offset_s_, e});
    previous_ = current_;
    current_.state = sim_->state(id_);
    current_.state.time_s += time_offset_s_;
    integrate_spin(current_, config_.step_s);
}

vde::Pose CarSession::present_pose() const {
    const vde::Vec3 o = vehicle_origin(car_, current_.state);
    vde::Pose p{{o.x, o.y, 0.0}, vde::euler_angles(current_.state.orientation).yaw_rad};
    // Off the edge of a bounded terrain (or fallen through it): back to the start.
    const bool bounded = world_.kind != vde::TerrainKind::flat_plane;
    const bool outside = bounded && (std::abs(o.x) > 0.5 * world_.size_x_m - 5.0 || std::abs(o.y) > 0.5 * world_.size_y_m - 5.0);
    if (outside || !std::isfinite(o.x) || !std::isfinite(o.y)) return start_;
    return p;
}

void CarSession::reset_onto_wheels() {
    time_offset_s_ = current_.state.time_s;
    build(present_pose(), 0.0);
}

void CarSession::repair() {
    sim_->repair(id_);
    current_.state = sim_->state(id_);
    current_.state.time_s += time_offset_s_;
}

void CarSession::replace_vehicle(const vde::VehicleSettings& car, bool keep_speed) {
    vde::validate_vehicle(car); // before anything changes, so a bad edit keeps the old car
    const vde::Pose pose = present_pose();
    const double speed = keep_speed ? current_.state.forward_speed_m_s : 0.0;
    car_ = car;
    time_offset_s_ = current_.state.time_s;
    build(pose, speed);
}

vde::ObjectState CarSession::object_state(int id) const { return sim_->object_state(id); }

void CarSession::restart() {
    time_offset_s_ = 0.0;
    current_ = {};
    build(start_, 0.0);
}

} // namespace drive
