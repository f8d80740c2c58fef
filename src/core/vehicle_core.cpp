#include "core/vehicle_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/gameplay.hpp"

namespace vde::core {

namespace {
WheelArray spin_inertia(const VehicleSettings& s, const std::vector<WheelInfo>& wheels) {
    WheelArray inertia;
    for (const WheelInfo& w : wheels) inertia.push_back(s.axles[w.axle].wheel_inertia_kgm2);
    return inertia;
}
// A trailer's powertrain: an engine that makes no torque on one driven axle of the trailer's own,
// only so the models have a Powertrain to read (the state's engine fields); update() never steps
// it, so no torque reaches a wheel.
std::unique_ptr<const VehicleSettings> trailer_placeholder(const VehicleSettings& s) {
    if (!s.is_trailer()) return nullptr;
    auto p = std::make_unique<VehicleSettings>(s);
    p->engine.torque_curve = {{0.0, 0.0}, {1000.0, 0.0}};
    p->engine.idle_rpm = 500.0;
    p->engine.stall_rpm = 100.0;
    p->engine.redline_rpm = 1000.0;
    p->engine.inertia_kgm2 = 0.1;
    p->transmission = {};
    p->transmission.gear_ratios = {1.0};
    p->transmission.reverse_ratio = 1.0;
    p->transmission.final_drive_ratio = 1.0;
    p->transmission.efficiency = 1.0;
    p->transmission.clutch_max_torque_nm = 1.0;
    p->transmission.launch_rpm = 700.0;
    p->axles.front().driven = true;
    p->axles.front().differential = {};
    return p;
}
} // namespace

VehicleCore::VehicleCore(const VehicleSettings& settings, double step_s)
    : settings_(&settings), wheels_(wheel_list(settings)), steering_(settings), feedback_(settings, wheels_, steering_),
      feedback_samples_(wheels_.size()), brakes_(settings, wheels_), bars_(settings, wheels_),
      linkage_(settings, wheels_), aids_(settings), trailer_placeholder_(trailer_placeholder(settings)),
      powertrain_(std::make_unique<Powertrain>(trailer_placeholder_ ? *trailer_placeholder_ : settings,
                                               spin_inertia(settings, wheels_), step_s)),
      damage_(settings, wheels_), requests_(wheels_.size()) {
    if (settings.steering.column) column_.emplace(*settings.steering.column);
    for (const WheelInfo& w : wheels_) {
        const TyreSettings& t = settings.axles[w.axle].tyre;
        const std::vector<double>& grip = settings.gameplay.axle_grip_scale;
        tyres_.push_back(scale_grip(make_tyre_model(t, t.model == TyreModelKind::magic_formula ? &t.magic_formula : nullptr),
                                    grip.empty() ? 1.0 : grip[static_cast<std::size_t>(w.axle)]));
    }
    const std::size_t n = wheels_.size();
    omega_.assign(n, 0.0);
    slip_.assign(n, 0.0);
    travel_.assign(n, 0.0);
    scratch_.assign(n, 0.0);
    no_drive_.assign(n, 0.0);
    brake_.assign(n, 0.0);
    fx_.assign(n, 0.0);
    fy_.assign(n, 0.0);
    linkage_n_.assign(n, 0.0);
    for (const AxleSettings& a : settings.axles)
        downforce_area_m2_.push_back(settings.gameplay.downforce_scale * a.downforce_area_m2);
    downforce_n_.assign(settings.axles.size(), 0.0);
    load_.assign(n, 0.0);
    grip_.assign(n, 0.0);
    assists_.emplace(settings, wheels_, tyres_);
}

void VehicleCore::assists_changed() {
    const BodySample body = assists_->body();
    assists_.emplace(*settings_, wheels_, tyres_);
    assists_->sense(body);
    // update() writes it only while an assist is on: switched off, nothing of the last may linger.
    body_torque_nm_ = {};
}

AeroForces VehicleCore::aero(double air_density, const Vec3& v) {
    const double cda = settings_->aero.drag_coefficient * settings_->aero.frontal_area_m2;
    return aero_loads({air_density, cda, downforce_area_m2_, {v.x, v.y, v.z}}, downforce_n_);
}

double VehicleCore::steering_wheel_angle_rad() const {
    return column_ ? column_->angle_rad() : 0.0;
}

void VehicleCore::steer(const DriverInputs& inputs, double dt_s) {
    double command = inputs.steering;
    if (inputs.steer_by_torque) {
        if (!column_)
            throw std::invalid_argument("steering by torque needs the vehicle's [steering.column] table; \"" +
                                        settings_->name + "\" has none");
        command = column_->step(dt_s, inputs.steering_torque_nm, road_torque_nm_) / column_->lock_rad();
    } else if (column_) {
        column_->follow(command * column_->lock_rad(), dt_s);
    }
    if (!inputs.steer_by_torque && assists_->stability_active()) {
        // The stability assist's reference is the driver's wish, not the counter-steer help's.
        steering_.angles(assists_->intended_command(command), scratch_);
        intended_steer_rad_ = 0.0;
        int n = 0;
        for (std::size_t i = 0; i < wheels_.size(); ++i) {
            if (wheels_[i].axle != 0) continue;
            intended_steer_rad_ += scratch_[i];
            ++n;
        }
        intended_steer_rad_ /= n;
    }
    // Steering by torque, the driver's hands hold the column: the assist cannot turn it for them.
    if (!inputs.steer_by_torque && assists_->steering_active()) command = assists_->steer_command(command);
    command_ = command;
    steering_.angles(command, scratch_);
    for (std::size_t i = 0; i < wheels_.size(); ++i) requests_[i].steer_rad = scratch_[i];
    if (!damage_.any()) return;
    // A bent wheel points off by its bend; a broken steering arm no longer follows the command.
    for (std::size_t i = 0; i < wheels_.size(); ++i) {
        const int w = static_cast<int>(i);
        if (damage_.wheel(w).steering_broken) requests_[i].steer_rad = 0.0;
        requests_[i].steer_rad += damage_.steer_offset_rad(w);
    }
}

const std::vector<WheelRequest>& VehicleCore::update(double dt_s, const DriverInputs& inputs,
                                                     std::span<const WheelSample> wheels, double car_accel_m_s2) {
    for (std::size_t i = 0; i < wheels_.size(); ++i) {
        omega_[i] = wheels[i].spin_rad_s;
        slip_[i] = wheels[i].slip_ratio;
        travel_[i] = wheels[i].travel_m;
        fx_[i] = wheels[i].ground_fx_n;
        fy_[i] = wheels[i].ground_fy_n;
    }
    DriverInputs in = inputs;
    if (settings_->gameplay.top_speed_limit_m_s > 0.0) {
        // The road speed as a tachograph sees it: the wheels' mean rolling speed.
        double road = 0.0;
        for (std::size_t i = 0; i < wheels_.size(); ++i) road += omega_[i] * axle_of(static_cast<int>(i)).wheel_radius_m;
        road /= static_cast<double>(wheels_.size());
        in.throttle = governed_throttle(in.throttle, road, settings_->gameplay.top_speed_limit_m_s);
    }
    in.throttle *= aids_.throttle_scale(dt_s, slip_, powertrain_->torque_share());
    in.throttle = std::min(in.throttle, damage_.throttle_cap());
    powertrain_->set_seized(damage_.engine_seized());
    const WheelArray& drive = trailer_placeholder_ ? no_drive_ : powertrain_->step(dt_s, in, omega_, car_accel_m_s2, inputs.throttle);
    brakes_.torques(inputs.brake, inputs.handbrake, aids_.brake_scale(dt_s, slip_), brake_);
    if (assists_->stability_active() || assists_->torque_active()) {
        for (std::size_t i = 0; i < wheels_.size(); ++i) {
            load_[i] = wheels[i].load_n;
            grip_[i] = wheels[i].grip_scale;
        }
        if (assists_->stability_active()) assists_->add_brakes(intended_steer_rad_, grip_, brakes_, brake_);
        body_torque_nm_ = assists_->body_torque_nm(dt_s, inputs, load_);
    }
    bars_.forces(travel_, scratch_);
    if (linkage_.active()) linkage_.forces(fx_, fy_, linkage_n_);
    for (std::size_t i = 0; i < wheels_.size(); ++i) {
        WheelRequest& r = requests_[i];
        r.drive_nm = drive[i];
        // Rolling resistance grows with the tyre's rolling speed |omega R| (tyre_curve.hpp).
        const double radius = axle_of(static_cast<int>(i)).wheel_radius_m;
        // The surface's coefficient adds to the tyre's (0 on the base surface of every world
        // without surfaces, so the sum is the tyre's own bit for bit).
        const double crr = tyres_[i]->rolling_resistance(std::abs(omega_[i]) * radius) + wheels[i].rolling_resistance +
                           damage_.extra_rolling_resistance(static_cast<int>(i));
        r.resist_nm = brake_[i] + crr * wheels[i].load_n * radius;
        r.anti_roll_n = scratch_[i];
        r.linkage_n = linkage_n_[i];
        FeedbackSample& f = feedback_samples_[i];
        f.load_n = wheels[i].load_n;
        f.lateral_force_n = wheels[i].lateral_force_n;
        f.aligning_nm = wheels[i].load_n > 0.0
                            ? tyres_[i]->aligning_moment(wheels[i].slip_ratio, wheels[i].slip_angle_rad, wheels[i].load_n)
                            : 0.0;
    }
    if (column_) road_torque_nm_ = feedback_.torque(command_, feedback_samples_);
    return requests_;
}

} // namespace vde::core
