#include "car_session.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "vde/files.hpp"
#include "vde/telemetry.hpp"

namespace drive {

CarSession::CarSession(vde::WorldSettings world, vde::VehicleSettings car, vde::Pose start,
                       vde::SimulationConfig config)
    : world_(std::move(world)), car_(std::move(car)), start_(start), config_(config) {
    build(start_, 0.0);
}

void CarSession::build(const vde::Pose& pose, double speed) {
    // The AI cars' places before the old simulation goes.
    std::vector<std::pair<vde::Pose, double>> ai_places;
    for (const AiCar& a : ai_) ai_places.emplace_back(pose_of(a.settings, a.current.state), a.current.state.forward_speed_m_s);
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
    for (std::size_t k = 0; k < ai_.size(); ++k) place_ai(ai_[k], ai_places[k].first, ai_places[k].second);
}

void CarSession::place_ai(AiCar& a, const vde::Pose& pose, double speed) {
    a.id = sim_->add_vehicle(a.settings, pose);
    if (std::abs(speed) > 0.01) sim_->set_velocity(a.id, std::clamp(speed, -vde::max_set_speed_m_s, vde::max_set_speed_m_s));
    a.driver.reset(); // a new body: the integrators and the search hint start again
    CarSnapshot s;
    s.state = sim_->state(a.id);
    s.state.time_s += time_offset_s_;
    s.spin_angle_rad = a.current.spin_angle_rad;
    a.previous = a.current = s;
}

void CarSession::add_ai_car(const vde::VehicleSettings& car, const vde::DrivePath& path, double station,
                            const vde::PathFollowerSettings& settings) {
    vde::validate_vehicle(car, config_.step_s);
    const vde::PlanePoint p = path.point_at(station);
    ai_.push_back({car, vde::PathFollower(path, car, world_, settings), 0, {}, {}, {}});
    // The previous simulation time goes on: this car's clock starts from the session's.
    place_ai(ai_.back(), {{p.x_m, p.y_m, 0.0}, path.heading_at(station)}, 0.0);
}

void CarSession::remove_ai_car() {
    if (ai_.empty()) return;
    sim_->remove_vehicle(ai_.back().id);
    ai_.pop_back();
}

double CarSession::free_station(const vde::DrivePath& path, double ahead_m, double clear_m) const {
    const vde::PlanePoint me{current_.state.position.x, current_.state.position.y};
    double station = path.locate(me).station_m + ahead_m;
    auto clear = [&](double st) {
        const vde::PlanePoint p = path.point_at(st);
        if (std::hypot(p.x_m - me.x_m, p.y_m - me.y_m) < clear_m) return false;
        for (const AiCar& a : ai_)
            if (std::hypot(p.x_m - a.current.state.position.x, p.y_m - a.current.state.position.y) < clear_m) return false;
        return true;
    };
    // Along the path until a free place; a path full of cars gives the first candidate.
    for (double step = 0.0; step < path.length_m(); step += 5.0)
        if (clear(path.wrap(station + step))) return path.wrap(station + step);
    return path.wrap(station);
}

void CarSession::step(const vde::DriverInputs& inputs) {
    sim_->set_inputs(id_, inputs);
    for (AiCar& a : ai_) {
        a.inputs = a.driver.drive(a.current.state, config_.step_s);
        sim_->set_inputs(a.id, a.inputs);
    }
    sim_->step();
    for (const vde::CollisionEvent& e : sim_->collision_events())
        frame_collisions_.push_back({sim_->time() + time_offset_s_, e});
    previous_ = current_;
    current_.state = sim_->state(id_);
    current_.state.time_s += time_offset_s_;
    integrate_spin(current_, config_.step_s);
    for (AiCar& a : ai_) {
        a.previous = a.current;
        a.current.state = sim_->state(a.id);
        a.current.state.time_s += time_offset_s_;
        integrate_spin(a.current, config_.step_s);
    }
}

vde::Pose CarSession::present_pose() const { return pose_of(car_, current_.state); }

vde::Pose CarSession::pose_of(const vde::VehicleSettings& car, const vde::VehicleState& state) const {
    const vde::Vec3 o = vehicle_origin(car, state);
    vde::Pose p{{o.x, o.y, 0.0}, vde::euler_angles(state.orientation).yaw_rad};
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

void CarSession::set_gameplay_preset(double blend) {
    sim_->set_gameplay_preset(id_, blend);
    car_ = sim_->settings(id_); // so a later rebuild (reset, new settings) keeps the preset
}

vde::ObjectState CarSession::object_state(int id) const { return sim_->object_state(id); }

void CarSession::restart() {
    time_offset_s_ = 0.0;
    current_ = {};
    build(start_, 0.0);
}

} // namespace drive
