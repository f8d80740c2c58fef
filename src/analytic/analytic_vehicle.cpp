#include "analytic/analytic_vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "analytic/lateral_dynamics.hpp"
#include "analytic/load_transfer.hpp"
#include "analytic/longitudinal_solver.hpp"
#include "analytic/steering.hpp"
#include "analytic/vec.hpp"
#include "core/engine.hpp"

namespace vde::analytic {

namespace {
// The slip ratio is measured against at least this speed (the ODE car's floor), so it stays finite
// at standstill for the aids and the tyre curve's limits, m/s.
constexpr double slip_speed_floor_m_s = 0.5;
// The tyre's slip stiffness G = Cκ/|v| is capped at this speed's value, m/s: finite, yet stiff
// enough that a braked car on a 15 % slope creeps well under a millimetre a minute.
constexpr double stiffness_speed_floor_m_s = 1e-4;
// The stiffness is built on at least this share of the static load (as the ODE car does).
constexpr double min_load_share = 0.1;
// How fast the geometric turning model pulls the lateral and yaw velocities onto its own, s: much
// quicker than any turn-in, so below the blend the car follows R = L / sin δ.
constexpr double geometric_time_constant_s = 0.02;
// Time constant of the reported accelerations, s: the same low-pass as the ODE car's.
constexpr double accel_filter_s = 0.05;

Quat quat_multiply(const Quat& a, const Quat& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Heading about world z, then pitch (nose up positive, so −pitch about y), then roll about x.
Quat orientation(double yaw, double pitch, double roll) {
    const Quat qz{std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)};
    const Quat qy{std::cos(-0.5 * pitch), 0.0, std::sin(-0.5 * pitch), 0.0};
    const Quat qx{std::cos(0.5 * roll), std::sin(0.5 * roll), 0.0, 0.0};
    return quat_multiply(quat_multiply(qz, qy), qx);
}

struct Tangents {
    Vec3 forward, left, normal;
};

// Columns of Rz(yaw)·Ry(−pitch)·Rx(roll): the ground's unit tangent along the heading, across it,
// and its normal.
Tangents tangents(double yaw, double pitch, double roll) {
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    return {{cy * cp, sy * cp, sp},
            {cy * (-sp * sr) - sy * cr, sy * (-sp * sr) + cy * cr, cp * sr},
            {cy * (-sp * cr) + sy * sr, sy * (-sp * cr) - cy * sr, cp * cr}};
}
} // namespace

AnalyticVehicle::AnalyticVehicle(const VehicleSettings& settings, const Ground& ground, const WorldSettings& world,
                                 double step_s, const Pose& pose)
    : settings_(settings), ground_(&ground), gravity_(world.gravity_m_s2),
      h_(step_s), air_density_(world.air_density_kg_m3), geo_(make_car_geometry(settings_, world.gravity_m_s2)),
      core_(std::make_unique<core::VehicleCore>(settings_, step_s)), suspension_(geo_, step_s) {
    if (pose.roll_rad != 0.0)
        throw std::invalid_argument("vde::Simulation::add_vehicle: pose.roll_rad must be 0 for the analytic model, "
                                    "which has no state off its wheels");
    yaw_ = pose.yaw_rad;
    double dx = 0.0, dy = 0.0;
    rotate_z(yaw_, settings_.body.cg_position_m.x, settings_.body.cg_position_m.y, dx, dy);
    x_ = pose.position.x + dx;
    y_ = pose.position.y + dy;
    plane_ = ground_plane(x_, y_, yaw_);
    suspension_.reset(plane_.wheel_height_m, pose.position.z);
    load_ = geo_.static_load_n;
    // As if the car had been standing here: the tyres hold it against the slope.
    ground_fx_ = geo_.mass_kg * gravity_ * plane_.forward.z;
    ground_fy_ = geo_.mass_kg * gravity_ * plane_.left.z;
    update_state(0.0, 0.0, 1.0);
}

AnalyticVehicle::GroundPlane AnalyticVehicle::ground_plane(double x, double y, double yaw) const {
    GroundPlane p;
    for (std::size_t i = 0; i < 4; ++i) {
        double wx = 0.0, wy = 0.0;
        rotate_z(yaw, geo_.x_from_cg_m[i], geo_.y_from_cg_m[i], wx, wy);
        p.wheel_height_m[i] = ground_->height(x + wx, y + wy);
        p.surface[i] = ground_->surfaces().surface_at(x + wx, y + wy);
    }
    const auto& z = p.wheel_height_m;
    const double mean_track = 0.5 * (geo_.track_m[0] + geo_.track_m[1]);
    p.pitch_rad = std::atan2(0.5 * (z[0] + z[1]) - 0.5 * (z[2] + z[3]), geo_.wheelbase_m);
    p.roll_rad = std::atan2(0.5 * (z[0] + z[2]) - 0.5 * (z[1] + z[3]), mean_track);
    const Tangents t = tangents(yaw, p.pitch_rad, p.roll_rad);
    p.forward = t.forward;
    p.left = t.left;
    p.normal = t.normal;
    return p;
}

void AnalyticVehicle::set_forward_speed(double speed) {
    u_ = speed;
    v_ = r_ = 0.0;
    core::WheelArray omega(4, 0.0);
    for (std::size_t i = 0; i < 4; ++i) omega_[i] = omega[i] = speed / geo_.radius_m[i];
    core_->powertrain().match_engine_to_wheels(omega);
    update_state(0.0, 0.0, 1.0);
}

void AnalyticVehicle::continue_from(const AnalyticVehicle& old) {
    time_ = old.time_;
    distance_ = old.distance_;
    inputs_ = old.inputs_;
    state_.time_s = time_;
    state_.distance_m = distance_;
}

void AnalyticVehicle::step() {
    const double h = h_, M = geo_.mass_kg, g = gravity_;
    const GroundPlane start = plane_;
    // A flat car that never leaves the ground: the assists see its speeds and yaw rate only.
    core::BodySample body;
    body.forward_speed_m_s = u_;
    body.lateral_speed_m_s = v_;
    body.angular_velocity_rad_s = {0.0, 0.0, r_};
    core_->sense_body(body);
    core_->steer(inputs_, h);
    for (std::size_t i = 0; i < 4; ++i) steer_[i] = core_->requests()[i].steer_rad;
    // The suspension's compliance and roll steer, from the last step's lateral forces and travel
    // (samples_ still holds the step before's, so they are refreshed here).
    if (compliance_.active()) {
        std::array<core::WheelSample, 4> last = samples_;
        for (std::size_t i = 0; i < 4; ++i) {
            last[i].lateral_force_n = fy_[i];
            last[i].travel_m = suspension_.travel(static_cast<int>(i));
        }
        std::array<double, 4> extra{};
        compliance_.angles(last, extra);
        for (std::size_t i = 0; i < 4; ++i) steer_[i] += extra[i];
    }

    // Loads from the weight-transfer formulas with the ground forces of the last step, plus each
    // axle's aerodynamic downforce at the last step's speed, shared by its two wheels.
    load_ = wheel_loads(geo_, M * g * start.normal.z, ground_fx_, ground_fy_);
    for (std::size_t i = 0; i < 4; ++i) load_[i] += 0.5 * core_->axle_downforce_n()[i / 2];

    // Each contact's velocity in its wheel's frame, its slips, and the tyre's limits and stiffnesses.
    // The grip of the surface under each wheel (friction_scale on a world without surfaces).
    std::array<double, 4> vx{}, cos_d{}, sin_d{}, ck{}, ca{}, grip{};
    for (std::size_t i = 0; i < 4; ++i) grip[i] = ground_->surfaces().grip_scale(start.surface[i]);
    std::array<core::FrictionLimits, 4> lim{};
    for (std::size_t i = 0; i < 4; ++i) {
        cos_d[i] = std::cos(steer_[i]);
        sin_d[i] = std::sin(steer_[i]);
        const double bx = u_ - r_ * geo_.y_from_cg_m[i], by = v_ + r_ * geo_.x_from_cg_m[i];
        vx[i] = cos_d[i] * bx + sin_d[i] * by;
        const double vy = -sin_d[i] * bx + cos_d[i] * by;
        slip_ratio_[i] = (omega_[i] * geo_.radius_m[i] - vx[i]) / std::max(std::abs(vx[i]), slip_speed_floor_m_s);
        slip_angle_[i] = slip_angle(vx[i], vy);
        const double stiff_load = std::max(load_[i], min_load_share * geo_.static_load_n[i]);
        const core::TyreModel& tyre = core_->tyre(static_cast<int>(i));
        lim[i] = tyre.limits(slip_ratio_[i], slip_angle_[i], stiff_load);
        ck[i] = tyre.longitudinal_stiffness(stiff_load);
        ca[i] = tyre.cornering_stiffness(stiff_load);
    }

    // Drive, brake and rolling-resistance torques from the shared vehicle core, as the ODE car.
    for (std::size_t i = 0; i < 4; ++i) {
        samples_[i] = {omega_[i], slip_ratio_[i], load_[i], suspension_.travel(static_cast<int>(i))};
        // The last step's tyre forces; the analytic wheel's heading is the body's turned by its steer.
        samples_[i].ground_fx_n = std::cos(steer_[i]) * fx_[i] - std::sin(steer_[i]) * fy_[i];
        samples_[i].ground_fy_n = std::sin(steer_[i]) * fx_[i] + std::cos(steer_[i]) * fy_[i];
        samples_[i].slip_angle_rad = slip_angle_[i];
        samples_[i].lateral_force_n = fy_[i];
        samples_[i].grip_scale = grip[i];
        samples_[i].rolling_resistance = ground_->surfaces().rolling_resistance(start.surface[i]);
    }
    const std::vector<core::WheelRequest>& req = core_->update(h, inputs_, samples_, state_.longitudinal_accel_m_s2);

    // Forces other than the tyres' along body x: drag −C_drag·|v|·v, the slope's W·sin θ, and the
    // side forces' share, with the −M·v·r of a rotating frame (both only as far as the two-track
    // model is in charge: the geometric model turns the velocity without changing the speed).
    const double w = dynamic_weight(u_, geometric_turning_below_m_s, two_track_turning_above_m_s);
    const core::AeroForces aero = core_->aero(air_density_, {u_, v_, 0.0});
    const double drag_x = aero.drag_n.x, drag_y = aero.drag_n.y;
    const double grav_x = -M * g * start.forward.z, grav_y = -M * g * start.left.z;
    double other_x = drag_x + grav_x + w * M * v_ * r_;
    for (std::size_t i = 0; i < 4; ++i) other_x -= w * fy_[i] * sin_d[i];

    std::array<WheelLongitudinal, 4> lon{};
    for (std::size_t i = 0; i < 4; ++i) {
        WheelLongitudinal& wl = lon[i];
        wl.inertia_kgm2 = geo_.spin_inertia_kgm2[i];
        wl.radius_m = geo_.radius_m[i];
        wl.omega_rad_s = omega_[i];
        wl.drive_nm = req[i].drive_nm;
        // Brakes and rolling resistance (Crr·Fz·R, so at a steady roll the road sees the report's
        // F_rr = Crr·Fz) resist the spin.
        wl.friction_nm = req[i].resist_nm;
        wl.slip_stiffness_n_s_per_m = ck[i] / std::max(std::abs(vx[i]), stiffness_speed_floor_m_s);
        wl.force_limit_n = lim[i].longitudinal * grip[i] * load_[i];
        wl.cos_steer = cos_d[i];
        wl.vx_offset_m_s = vx[i] - cos_d[i] * u_;
    }
    // A locked differential is a solid axle: its two wheels spin as one within the step, as the
    // ODE car's angular motor holds them. (The core's locking torque, which closes the speed gap
    // against the bare wheels' inertia, leaves a gap the tyres' slip stiffness reopens: the
    // kart's lock gave 41 % of its closed-form yaw moment at 25 km/h.)
    std::array<bool, 2> locked{};
    for (std::size_t k = 0; k < 2; ++k) {
        const AxleSettings& a = settings_.axles[k];
        locked[k] = a.driven && a.wheel_count == 2 && a.differential.type == DifferentialType::locked;
    }
    const LongitudinalStep ls = solve_longitudinal(M, u_, other_x, lon, h, locked);
    const double u_new = ls.u_m_s;
    for (std::size_t i = 0; i < 4; ++i) {
        omega_[i] = ls.wheels[i].omega_rad_s;
        fx_[i] = ls.wheels[i].force_n;
    }

    // Turning: the two-track step, then the pull towards the geometric model below the blend.
    double v_new = v_, r_new = r_;
    std::array<double, 4> fy{};
    if (w > 0.0) {
        std::array<WheelLateral, 4> lat{};
        for (std::size_t i = 0; i < 4; ++i)
            lat[i] = {geo_.x_from_cg_m[i], geo_.y_from_cg_m[i], steer_[i], fx_[i], ca[i],
                      lim[i].lateral * grip[i] * load_[i]};
        const LateralStep t = two_track_step(M, geo_.yaw_inertia_kgm2, u_new, v_, r_, drag_y + grav_y,
                                                core_->body_torque_nm().z, lat, h);
        v_new = v_ + w * (t.v_m_s - v_);
        r_new = r_ + w * (t.r_rad_s - r_);
        fy = t.lateral_force_n;
    }
    {
        const double df = settings_.front_axle().steered ? bicycle_angle(steer_[0], steer_[1]) : 0.0;
        const double dr = settings_.rear_axle().steered ? bicycle_angle(steer_[2], steer_[3]) : 0.0;
        // ω = u·tan δ / L about the point where the axle lines meet; the CG is c ahead of the rear axle.
        const double r_geo = u_new * (std::tan(df) - std::tan(dr)) / geo_.wheelbase_m;
        const double v_geo = u_new * std::tan(dr) + r_geo * geo_.cg_to_rear_m;
        const double pull = (1.0 - w) * h / geometric_time_constant_s;
        v_new = (v_new + pull * v_geo) / (1.0 + pull);
        r_new = (r_new + pull * r_geo) / (1.0 + pull);
    }
    for (std::size_t i = 0; i < 4; ++i) fy_[i] = w * fy[i];

    const double ax = (u_new - u_) / h - v_new * r_new;
    const double ay = (v_new - v_) / h + u_new * r_new;
    const double v_old = v_;
    u_ = u_new;
    v_ = v_new;
    r_ = r_new;

    // Move over the ground's tangent plane (semi-implicit: the new velocities and heading).
    yaw_ += h * r_;
    const Tangents along = tangents(yaw_, start.pitch_rad, start.roll_rad);
    x_ += h * (u_ * along.forward.x + v_ * along.left.x);
    y_ += h * (u_ * along.forward.y + v_ * along.left.y);
    plane_ = ground_plane(x_, y_, yaw_);

    std::array<double, 4> delta_load{};
    for (std::size_t i = 0; i < 4; ++i) delta_load[i] = load_[i] - geo_.static_load_n[i];
    suspension_.step(start.wheel_height_m, plane_.wheel_height_m, delta_load);

    // The ground's forces on the car for the next step's weight transfer: the tyres' own along x;
    // across, what the car's lateral acceleration took (which the geometric model does not split
    // between the tyres), less gravity and drag.
    ground_fx_ = 0.0;
    for (std::size_t i = 0; i < 4; ++i) ground_fx_ += fx_[i] * cos_d[i] - fy_[i] * sin_d[i];
    ground_fy_ = M * ((v_ - v_old) / h + u_ * r_) - grav_y - drag_y;

    time_ += h;
    const double horizontal = std::hypot(u_ * along.forward.x + v_ * along.left.x, u_ * along.forward.y + v_ * along.left.y);
    distance_ += horizontal * h;
    update_state(ax, ay, std::min(1.0, h / accel_filter_s));
}

void AnalyticVehicle::update_state(double ax, double ay, double blend) {
    VehicleState s;
    // The wheel list is reused, so a step allocates nothing: every field is written below.
    s.wheels.swap(state_.wheels);
    s.time_s = time_;
    // The body is the plane through the four corner points of the suspension.
    std::array<double, 4> q{}, qd{};
    for (int i = 0; i < 4; ++i) {
        q[static_cast<std::size_t>(i)] = suspension_.body_height(i);
        qd[static_cast<std::size_t>(i)] = suspension_.body_speed(i);
    }
    const double L = geo_.wheelbase_m, t = 0.5 * (geo_.track_m[0] + geo_.track_m[1]);
    const double slope_x = (0.5 * (q[0] + q[1]) - 0.5 * (q[2] + q[3])) / L;
    const double slope_y = (0.5 * (q[0] + q[2]) - 0.5 * (q[1] + q[3])) / t;
    const double rate_x = (0.5 * (qd[0] + qd[1]) - 0.5 * (qd[2] + qd[3])) / L;
    const double rate_y = (0.5 * (qd[0] + qd[2]) - 0.5 * (qd[1] + qd[3])) / t;
    double xm = 0.0, ym = 0.0, qm = 0.0, qdm = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
        xm += 0.25 * geo_.x_from_cg_m[i];
        ym += 0.25 * geo_.y_from_cg_m[i];
        qm += 0.25 * q[i];
        qdm += 0.25 * qd[i];
    }
    const double pitch = std::atan(slope_x), roll = std::atan(slope_y);
    const double base = qm - slope_x * xm - slope_y * ym; // the body plane below the CG
    s.position = {x_, y_, base + geo_.cg_height_m / (std::cos(pitch) * std::cos(roll))};
    s.orientation = orientation(yaw_, pitch, roll);

    const double cy = std::cos(yaw_), sy = std::sin(yaw_);
    const Tangents along = tangents(yaw_, plane_.pitch_rad, plane_.roll_rad);
    // Along the ground horizontally; vertically as the body's plane moves.
    s.velocity = {u_ * along.forward.x + v_ * along.left.x, u_ * along.forward.y + v_ * along.left.y,
                  qdm - rate_x * xm - rate_y * ym};
    // Pitch rate (nose up) is a negative rotation about the body's y axis.
    s.angular_velocity = {rate_y * cy + rate_x * sy, rate_y * sy - rate_x * cy, r_};
    s.forward_speed_m_s = u_;
    s.longitudinal_accel_m_s2 = state_.longitudinal_accel_m_s2 + blend * (ax - state_.longitudinal_accel_m_s2);
    s.lateral_accel_m_s2 = state_.lateral_accel_m_s2 + blend * (ay - state_.lateral_accel_m_s2);
    const core::Powertrain& pt = core_->powertrain();
    s.steering_torque_nm = core_->steering_torque_nm();
    s.steering_wheel_angle_rad = core_->steering_wheel_angle_rad();
    s.engine_rpm = core::rad_s_to_rpm(pt.engine_omega());
    s.engine_running = pt.engine().running();
    s.engine_torque_nm = pt.engine_torque();
    s.gear = pt.gear();
    s.clutch_engagement = pt.clutch_engagement();
    s.wheels.resize(4);
    for (std::size_t i = 0; i < 4; ++i) {
        WheelState& ws = s.wheels[i];
        ws.axle = static_cast<int>(i / 2);
        ws.spin_rad_s = omega_[i];
        ws.steer_rad = steer_[i];
        ws.slip_ratio = slip_ratio_[i];
        ws.slip_angle_rad = slip_angle_[i];
        ws.normal_load_n = load_[i];
        ws.longitudinal_force_n = fx_[i];
        ws.lateral_force_n = fy_[i];
        ws.suspension_travel_m = suspension_.travel(static_cast<int>(i));
        ws.in_contact = true;
        ws.surface = plane_.surface[i];
        ws.surface_class = ground_->surfaces().surface_class(plane_.surface[i]);
    }
    s.distance_m = distance_;
    state_ = std::move(s);
}

} // namespace vde::analytic
