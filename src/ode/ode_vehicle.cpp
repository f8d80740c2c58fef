#include "ode/ode_vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>
#include <numbers>

#include "core/rolling_radius.hpp"
#include "core/static_loads.hpp"
#include "ode/ode_context.hpp"
#include "ode/phase_timer.hpp"
#include "ode/suspension_mapping.hpp"
#include "ode/uncapped_push.hpp"
#include "ode/vec_math.hpp"
#include "ode/wheel_contact.hpp"

namespace vde::ode {

namespace {
// Contacts are kept stiff; the car's compliance is in its suspension (ode-facts: soft tyre
// contacts let wheels sink through a trimesh). k = ERP/(h·CFM) is about 2.5e8 N/m at 2 ms.
constexpr double contact_erp = 0.5;
constexpr double contact_cfm = 1e-6;
// Below this forward speed the slip ratio is measured against it instead, so it stays finite at
// standstill; the tyre's linear region itself (force-dependent slip) needs no such floor.
constexpr double slip_speed_floor_m_s = 0.5;
// After a wheel lands, the tyre stiffness is built on at least this share of its static load:
// the contact force of a step that had no contact is zero, and a zero stiffness would mean an
// infinite slip coefficient for one step.
constexpr double min_load_share = 0.1;
// Steering is held by hinge2's axis-1 stops; a stiff stop ERP cuts axis drift about 4× (ode-facts).
constexpr double steer_stop_erp = 0.8;
// Time constant of the reported accelerations, s.
constexpr double accel_filter_s = 0.05;

Vec3 rotate_z(const Vec3& v, double yaw) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}
} // namespace

struct OdeVehicle::Wheel {
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    dJointID joint = nullptr;
    dJointFeedback feedback{};       // the tyre contact's forces
    dJointFeedback joint_feedback{}; // the hinge2's forces on chassis and wheel
    bool has_contact_joint = false;
    Vec3 contact_normal;
    Vec3 forward;  // unit heading in the contact plane, world frame
    Vec3 lateral;  // unit, normal × forward (left)
    double design_sag_m = 0.0; // spring deflection at design ride height, m
    double static_load_n = 0.0;
    double load_n = 0.0;        // normal force of the last step, N
    double slip_ratio = 0.0;
    double slip_angle = 0.0;
    double fx = 0.0, fy = 0.0;
    double body_fx = 0.0, body_fy = 0.0; // the same force along the chassis' x and y axes, N
    double steer = 0.0;
    double inertia = 0.0;       // spin inertia, kg·m²
    double mu_long = 0.0;       // the tyre contact's longitudinal friction coefficient, the last step it touched
    // The contact disk's radius: the file's radius for a rigid tyre; for a compliant one the free
    // radius R0 whose effective rolling radius R0 − δ/3 at the static load is the file's, m
    double free_radius_m = 0.0;
    int surface = -1;           // under the contact (or the wheel, off the ground), core/surface_lookup.hpp
    SurfaceClass surface_class = SurfaceClass::asphalt;
    // This step's tyre contact, found before the vehicle core runs (sense_tyre_contacts) so
    // the aids judge the slip the contact will be built from, not the step before's.
    std::optional<WheelContact> contact;
    dGeomID ground = nullptr;   // what the contact is with: the terrain or a ramp
    double grip_scale = 1.0;    // the surface's and the damage's grip factor at the contact
    double disk_radius_m = 0.0; // this step's contact disk: the free radius less any flat tyre's loss, m
    double roll_radius_m = 0.0; // the radius the tyre rolls on this step, as the slip ratio measures it, m
    double forward_speed_m_s = 0.0; // the wheel centre's speed along `forward` this step, m/s
};

OdeVehicle::OdeVehicle(const VehicleSettings& settings, const StepEnvironment& env, dSpaceID parent,
                       const Pose& pose, int index)
    : settings_(settings), core_(std::make_unique<core::VehicleCore>(settings_, env.step_s)) {
    const double g = env.settings->gravity_m_s2;
    const auto& body = settings_.body;
    const std::vector<core::WheelInfo>& list = core_->wheels();
    const int n = static_cast<int>(list.size());
    double wheel_mass = 0.0;
    Vec3 wheel_moment;
    for (const core::WheelInfo& w : list) {
        const double m = settings_.axles[w.axle].wheel_mass_kg;
        wheel_mass += m;
        wheel_moment = wheel_moment + m * w.design_centre_m;
    }
    sprung_mass_kg_ = body.curb_mass_kg - wheel_mass;
    // The file gives the whole car's CG; the chassis body carries the sprung part only.
    sprung_cg_m_ = (1.0 / sprung_mass_kg_) * (body.curb_mass_kg * body.cg_position_m - wheel_moment);

    // Place the car on the terrain: pitched along the line through the ground below the first and
    // last axles, rolled by the mean left-right difference of the two-wheel axles.
    const double yaw = pose.yaw_rad;
    auto ground = [&](const Vec3& local) {
        const Vec3 w = rotate_z(local, yaw);
        return env.terrain->height(pose.position.x + w.x, pose.position.y + w.y);
    };
    auto axle_height = [&](const AxleSettings& a) {
        if (a.wheel_count == 1) return ground({a.position_x_m, 0, 0});
        return 0.5 * (ground({a.position_x_m, 0.5 * a.track_m, 0}) + ground({a.position_x_m, -0.5 * a.track_m, 0}));
    };
    const double L = settings_.wheelbase_m();
    const double h_front = axle_height(settings_.front_axle()), h_rear = axle_height(settings_.rear_axle());
    double h_left = 0.0, h_right = 0.0, track = 0.0;
    int pairs = 0;
    for (const AxleSettings& a : settings_.axles) {
        if (a.wheel_count != 2) continue;
        h_left += ground({a.position_x_m, 0.5 * a.track_m, 0});
        h_right += ground({a.position_x_m, -0.5 * a.track_m, 0});
        track += a.track_m;
        ++pairs;
    }
    const double pitch = std::atan2(h_front - h_rear, L); // nose up positive
    const double roll =
        (pairs > 0 ? std::atan2(h_left / pairs - h_right / pairs, track / pairs) : 0.0) + pose.roll_rad;
    dQuaternion qz, qy, qx, qzy, q;
    dQFromAxisAndAngle(qz, 0, 0, 1, yaw);
    dQFromAxisAndAngle(qy, 0, 1, 0, -pitch);
    dQFromAxisAndAngle(qx, 1, 0, 0, roll);
    dQMultiply0(qzy, qz, qy);
    dQMultiply0(q, qzy, qx);
    dMatrix3 Rode;
    dRfromQ(Rode, q);
    // A compliant tyre stands δ_s = Fz/k_t below its free radius, which is δ_s/3 above the rolling
    // radius the design heights are built on: lowering the car by the wheels' mean 2δ_s/3 sets it
    // down on its tyres at rest instead of dropping it onto them (about 10 mm for the Corvette).
    double tyre_sink_m = 0.0;
    {
        const core::AxleLoads at_rest = core::static_axle_loads(settings_, g);
        int wheels = 0;
        for (std::size_t k = 0; k < settings_.axles.size(); ++k) {
            const AxleSettings& a = settings_.axles[k];
            wheels += a.wheel_count;
            if (a.tyre.radial_stiffness_n_per_m > 0.0)
                tyre_sink_m += a.wheel_count * (2.0 / 3.0) *
                               core::tyre_deflection_m(at_rest.total_n[k] / a.wheel_count, a.tyre.radial_stiffness_n_per_m);
        }
        tyre_sink_m /= wheels;
    }
    const Vec3 origin{pose.position.x, pose.position.y, h_front + pose.position.z - tyre_sink_m};
    auto to_world = [&](const Vec3& local) { return origin + rotate(Rode, local); };

    space_ = dSimpleSpaceCreate(parent);
    dSpaceSetCleanup(space_, 0);

    chassis_ = dBodyCreate(env.world);
    dMass m;
    dMassSetParameters(&m, sprung_mass_kg_, 0, 0, 0, body.inertia_kgm2.x, body.inertia_kgm2.y, body.inertia_kgm2.z,
                       0, 0, 0);
    dBodySetMass(chassis_, &m);
    const Vec3 cg_world = to_world(sprung_cg_m_);
    dBodySetPosition(chassis_, cg_world.x, cg_world.y, cg_world.z);
    dBodySetRotation(chassis_, Rode);
    dBodySetAutoDisableFlag(chassis_, 0);

    // The collision box runs from the underside (ride height) to the roof.
    const double box_h = body.height_m - body.ride_height_m;
    chassis_geom_ = dCreateBox(space_, body.length_m, body.width_m, box_h);
    dGeomSetBody(chassis_geom_, chassis_);
    tags_.resize(1 + static_cast<std::size_t>(n));
    tags_[0] = {ContactOther::vehicle, index, -1};
    if (!settings_.crush_zones.empty()) {
        // The front and rear faces span the body's width about its centre line, the sides the
        // wheelbase about its middle (docs/crash.md); the roof meets the ground whole.
        std::vector<ZoneFace> faces;
        const double mid_x = 0.5 * (settings_.front_axle().position_x_m + settings_.rear_axle().position_x_m);
        for (const CrushZoneSettings& z : settings_.crush_zones) {
            if (z.side == CrushSide::front || z.side == CrushSide::rear) faces.push_back({{0, 1, 0}, -sprung_cg_m_.y});
            else if (z.side == CrushSide::roof) faces.push_back({});
            else faces.push_back({{1, 0, 0}, mid_x - sprung_cg_m_.x});
        }
        crush_ = std::make_unique<CrushBody>(settings_.crush_zones, faces, chassis_, &tags_[0],
                                             settings_.body.curb_mass_kg, env.step_s);
        tags_[0].crush = crush_.get();
    }
    dGeomSetData(chassis_geom_, &tags_[0]);
    const Vec3 box_centre{settings_.front_axle().position_x_m + body.front_overhang_m - 0.5 * body.length_m, 0.0,
                          body.ride_height_m + 0.5 * box_h};
    const Vec3 off = box_centre - sprung_cg_m_;
    dGeomSetOffsetPosition(chassis_geom_, off.x, off.y, off.z);

    // Static loads: what each axle's springs carry sets its preload, what its tyres carry the
    // tyre stiffness before the first contact force is known.
    const core::AxleLoads loads = core::static_axle_loads(settings_, g);

    for (int i = 0; i < n; ++i) {
        auto w = std::make_unique<Wheel>();
        const core::WheelInfo& info = list[i];
        const AxleSettings& a = settings_.axles[info.axle];
        const double corner = loads.sprung_n[info.axle] / a.wheel_count;
        w->static_load_n = loads.total_n[info.axle] / a.wheel_count;
        w->load_n = w->static_load_n;
        w->design_sag_m = corner / a.spring_rate_n_per_m;
        // The file's wheel radius is the rolling radius at the static load (docs/vehicle-format.md);
        // a compliant tyre's disk is the free radius that rolls on it.
        w->free_radius_m = a.tyre.radial_stiffness_n_per_m > 0.0
                               ? core::unloaded_radius_for_rolling_radius_m(
                                     a.wheel_radius_m, core::tyre_deflection_m(w->static_load_n, a.tyre.radial_stiffness_n_per_m))
                               : a.wheel_radius_m;

        w->body = dBodyCreate(env.world);
        // A cylinder's transverse inertia, with the file's spin inertia about the axle (body y).
        const double r = a.wheel_radius_m, wd = a.wheel_width_m, mw = a.wheel_mass_kg;
        const double transverse = mw * (3.0 * r * r + wd * wd) / 12.0;
        dMass wm;
        dMassSetParameters(&wm, mw, 0, 0, 0, transverse, a.wheel_inertia_kgm2, transverse, 0, 0, 0);
        dBodySetMass(w->body, &wm);
        w->inertia = a.wheel_inertia_kgm2;
        dBodySetRotation(w->body, Rode);
        dBodySetAutoDisableFlag(w->body, 0);
        // dBodySetFiniteRotationAxis is broken in 0.16.2 (ode-facts); plain infinitesimal mode.

        w->geom = dCreateCylinder(space_, w->free_radius_m, a.wheel_width_m);
        dGeomSetBody(w->geom, w->body);
        tags_[1 + static_cast<std::size_t>(i)] = {ContactOther::vehicle, index, i};
        dGeomSetData(w->geom, &tags_[1 + static_cast<std::size_t>(i)]);
        dMatrix3 rot;
        dRFromAxisAndAngle(rot, 1, 0, 0, std::numbers::pi / 2); // cylinder's z onto the axle (body y)
        dGeomSetOffsetRotation(w->geom, rot);

        // Zero spring force at the anchor: put the wheel where it would hang unloaded, fix the
        // anchor there, then lift it to the design position. The spring then starts preloaded by
        // exactly the static corner load.
        const Vec3 hanging = to_world(info.design_centre_m - Vec3{0, 0, w->design_sag_m});
        dBodySetPosition(w->body, hanging.x, hanging.y, hanging.z);
        w->joint = dJointCreateHinge2(env.world, nullptr);
        dJointAttach(w->joint, chassis_, w->body);
        dJointSetHinge2Anchor(w->joint, hanging.x, hanging.y, hanging.z);
        const Vec3 up = rotate(Rode, {0, 0, 1}), left = rotate(Rode, {0, 1, 0});
        const dReal ax1[3] = {up.x, up.y, up.z}, ax2[3] = {left.x, left.y, left.z};
        dJointSetHinge2Axes(w->joint, ax1, ax2);
        dJointSetFeedback(w->joint, &w->joint_feedback);
        const ErpCfm s = spring_damper_to_erp_cfm(a.spring_rate_n_per_m, a.damper_rate_n_s_per_m, env.step_s);
        dJointSetHinge2Param(w->joint, dParamSuspensionERP, s.erp);
        dJointSetHinge2Param(w->joint, dParamSuspensionCFM, s.cfm);
        dJointSetHinge2Param(w->joint, dParamLoStop, 0.0);
        dJointSetHinge2Param(w->joint, dParamHiStop, 0.0);
        dJointSetHinge2Param(w->joint, dParamStopERP, steer_stop_erp);
        dJointSetHinge2Param(w->joint, dParamVel2, 0.0);
        dJointSetHinge2Param(w->joint, dParamFMax2, 0.0);
        dJointSetHinge2Param(w->joint, dParamCFM2, 0.0); // a rigid brake: see world_cfm

        const Vec3 design = to_world(info.design_centre_m);
        dBodySetPosition(w->body, design.x, design.y, design.z);
        wheels_.push_back(std::move(w));
    }
    // A locked differential is a solid axle: its two wheels share one spin rate whatever the
    // tyres do. The core's coupling torque (slip / compliance) closes the gap as if the wheels
    // spun free, but a wheel on the ground also carries its tyre's force, which the explicit
    // torque cannot know within the step, so a kart in a steady turn kept half of an open
    // differential's speed difference. A velocity constraint between the two wheel bodies about
    // the axle, with no force limit, is solved together with the tyre contacts and holds exactly.
    for (int i = 0; i + 1 < n; ++i) {
        const AxleSettings& a = settings_.axles[list[i].axle];
        if (list[i + 1].axle != list[i].axle || a.wheel_count != 2 || !a.driven ||
            a.differential.type != DifferentialType::locked)
            continue;
        dJointID lock = dJointCreateAMotor(env.world, nullptr);
        dJointAttach(lock, wheels_[i]->body, wheels_[i + 1]->body);
        dJointSetAMotorMode(lock, dAMotorUser);
        dJointSetAMotorNumAxes(lock, 1);
        const Vec3 axle_dir = body_axis(wheels_[i]->body, 1);
        dJointSetAMotorAxis(lock, 0, 1, axle_dir.x, axle_dir.y, axle_dir.z); // fixed to the left wheel
        dJointSetAMotorParam(lock, dParamVel, 0.0);
        dJointSetAMotorParam(lock, dParamFMax, dInfinity);
        axle_locks_.push_back(lock);
        ++i; // both wheels of this axle are done
    }
    samples_.resize(wheels_.size());
    compliance_rad_.assign(wheels_.size(), 0.0);
    update_state(env.step_s);
    last_velocity_ = state_.velocity;
}

OdeVehicle::~OdeVehicle() {
    for (dJointID lock : axle_locks_) dJointDestroy(lock);
    for (auto& w : wheels_) {
        dJointDestroy(w->joint);
        dGeomDestroy(w->geom);
        dBodyDestroy(w->body);
    }
    dGeomDestroy(chassis_geom_);
    dBodyDestroy(chassis_);
    dSpaceDestroy(space_);
}

double OdeVehicle::spin_rate(int i) const {
    const Vec3 axle_dir = body_axis(wheels_[i]->body, 1);
    const Vec3 rel = to_vec(dBodyGetAngularVel(wheels_[i]->body)) - to_vec(dBodyGetAngularVel(chassis_));
    return dot(rel, axle_dir);
}

double OdeVehicle::suspension_travel(int i) const {
    dVector3 a1, a2, ax;
    dJointGetHinge2Anchor(wheels_[i]->joint, a1);
    dJointGetHinge2Anchor2(wheels_[i]->joint, a2);
    dJointGetHinge2Axis1(wheels_[i]->joint, ax);
    // Spring deflection along axis 1 (wheel above its unloaded position is positive), less the
    // deflection at design ride height.
    return dot(to_vec(a2) - to_vec(a1), to_vec(ax)) - wheels_[i]->design_sag_m;
}

void OdeVehicle::apply_steering(const std::vector<core::WheelRequest>& req) {
    // The suspension's compliance and roll steer from this step's samples (the last step's forces
    // and travel), on top of the linkage's angle.
    // A car without them keeps the linkage's angles bit for bit.
    const bool compliant = compliance_.active();
    if (compliant) compliance_.angles(samples_, compliance_rad_);
    for (int i = 0; i < wheel_count(); ++i) {
        Wheel& w = *wheels_[i];
        const double angle =
            compliant ? req[i].steer_rad + compliance_rad_[static_cast<std::size_t>(i)] : req[i].steer_rad;
        // hinge2 measures angle 1 as the chassis turning relative to the wheel, so a wheel steered
        // left (positive about up) is a negative joint angle.
        const double joint_angle = -angle;
        // ODE ignores a LoStop above HiStop, so move the stops in the order that keeps lo <= hi.
        if (joint_angle >= -w.steer) {
            dJointSetHinge2Param(w.joint, dParamHiStop, joint_angle);
            dJointSetHinge2Param(w.joint, dParamLoStop, joint_angle);
        } else {
            dJointSetHinge2Param(w.joint, dParamLoStop, joint_angle);
            dJointSetHinge2Param(w.joint, dParamHiStop, joint_angle);
        }
        w.steer = angle;
    }
}

void OdeVehicle::apply_suspension_limits(const StepEnvironment& env) {
    for (int i = 0; i < wheel_count(); ++i) {
        const AxleSettings& a = axle(i);
        Wheel& w = *wheels_[i];
        const double travel = suspension_travel(i);
        const double bump = travel - a.bump_travel_m, droop = -a.droop_travel_m - travel;
        if (bump <= 0.0 && droop <= 0.0) continue;
        // A stop is a one-sided contact between wheel and chassis along axis 1, softened like the
        // suspension itself so it is as stiff as the file says and never explodes, and uncapped so
        // it keeps that rate at any closing speed.
        dVector3 anchor, ax;
        dJointGetHinge2Anchor2(w.joint, anchor);
        dJointGetHinge2Axis1(w.joint, ax);
        dContact c{};
        c.surface.mu = 0.0;
        for (int k = 0; k < 3; ++k) {
            c.geom.pos[k] = anchor[k];
            c.geom.normal[k] = ax[k];
        }
        c.geom.depth = std::max(bump, droop);
        const ErpCfm s = spring_damper_to_erp_cfm(a.bump_stop_rate_n_per_m, a.damper_rate_n_s_per_m, env.step_s);
        set_uncapped_spring_contact(c, s.erp, s.cfm, env.step_s, dWorldGetContactSurfaceLayer(env.world));
        dJointID j = dJointCreateContact(env.world, env.contacts, &c);
        // The contact pushes its first body along the normal: the chassis up in bump, the wheel
        // up (back toward the chassis) at full droop.
        if (bump > 0.0) dJointAttach(j, chassis_, w.body);
        else dJointAttach(j, w.body, chassis_);
    }
}

void OdeVehicle::cancel_anchor_couples() {
    // hinge2 applies its constraint force to each body at that body's own anchor. With the spring's
    // zero length at the chassis anchor, that anchor sits one spring deflection below the wheel's,
    // so the two forces form a couple F·d that no real suspension has (it acts like a pitch and
    // roll centre below the ground and adds about a third to the weight transfer). Moving the
    // chassis' share of the force to the wheel's anchor removes it; the force is last step's.
    for (auto& wp : wheels_) {
        dVector3 a1, a2;
        dJointGetHinge2Anchor(wp->joint, a1);
        dJointGetHinge2Anchor2(wp->joint, a2);
        const Vec3 t = cross(to_vec(a2) - to_vec(a1), to_vec(wp->joint_feedback.f1));
        dBodyAddTorque(chassis_, t.x, t.y, t.z);
    }
}

void OdeVehicle::apply_suspension_forces(const std::vector<core::WheelRequest>& req) {
    for (int i = 0; i < wheel_count(); ++i) {
        const double f = req[i].anti_roll_n + req[i].linkage_n;
        if (f == 0.0) continue;
        // The bar and the links push the wheel down along axis 1 and that side of the body up.
        dVector3 ax, anchor;
        dJointGetHinge2Axis1(wheels_[i]->joint, ax);
        dJointGetHinge2Anchor(wheels_[i]->joint, anchor);
        const Vec3 force = f * to_vec(ax);
        dBodyAddForce(wheels_[i]->body, -force.x, -force.y, -force.z);
        dBodyAddForceAtPos(chassis_, force.x, force.y, force.z, anchor[0], anchor[1], anchor[2]);
    }
}

void OdeVehicle::apply_drivetrain_and_brakes(const std::vector<core::WheelRequest>& req, const StepEnvironment& env) {
    for (int i = 0; i < wheel_count(); ++i) {
        Wheel& w = *wheels_[i];
        const Vec3 axle_dir = body_axis(w.body, 1);
        const Vec3 t = req[i].drive_nm * axle_dir;
        dBodyAddTorque(w.body, t.x, t.y, t.z);
        dBodyAddTorque(chassis_, -t.x, -t.y, -t.z);
        // Brakes and rolling resistance resist the wheel's rotation relative to its hub. An axis-2
        // motor with zero target speed does that implicitly: it holds a parked wheel still
        // without chatter and never reverses a rolling one.
        const double resist = req[i].resist_nm;
        dJointSetHinge2Param(w.joint, dParamVel2, 0.0);
        const double rate = samples_[i].spin_rad_s; // read this step, before the core's update; nothing has moved since
        // A wheel spinning faster than this step's largest possible change of spin (brake, drive
        // and the tyre's grip at half again last step's load, twice over) cannot reach zero
        // relative speed in it, so its motor row would only push at its limit against the
        // spin: the same torque applied directly is the same step to round-off, with one LCP
        // row fewer (4 of a rolling car's 36).
        const double tyre_nm = 1.5 * std::max(w.load_n, w.static_load_n) * w.mu_long * axle(i).wheel_radius_m;
        const double reach_rad_s = 2.0 * env.step_s * (resist + std::abs(req[i].drive_nm) + tyre_nm) / w.inertia;
        if (!env.keep_saturated_spin_rows && std::abs(rate) > reach_rad_s && resist > 0.0) {
            dJointSetHinge2Param(w.joint, dParamFMax2, 0.0); // ODE then adds no row
            dVector3 ax;
            dJointGetHinge2Axis2(w.joint, ax);
            const double m = rate > 0.0 ? -resist : resist; // on the wheel, against its spin
            dBodyAddTorque(w.body, m * ax[0], m * ax[1], m * ax[2]);
            dBodyAddTorque(chassis_, -m * ax[0], -m * ax[1], -m * ax[2]);
            continue;
        }
        dJointSetHinge2Param(w.joint, dParamFMax2, resist);
    }
}

void OdeVehicle::apply_aero(double air_density) {
    // Still air: the drag opposes the body's velocity, at the CG; each axle's downforce pushes
    // the body down along its own z at that axle's line, which gives the aero pitching moment.
    const core::AeroForces a = core_->aero(air_density, to_vec(dBodyGetLinearVel(chassis_)));
    dBodyAddForce(chassis_, a.drag_n.x, a.drag_n.y, a.drag_n.z);
    if (a.total_downforce_n == 0.0) return;
    const Vec3 down = -1.0 * body_axis(chassis_, 2);
    for (std::size_t k = 0; k < settings_.axles.size(); ++k) {
        const double f = core_->axle_downforce_n()[k];
        if (f == 0.0) continue;
        const Vec3 at = to_vec(dBodyGetPosition(chassis_)) +
                        rotate(dBodyGetRotation(chassis_), Vec3{settings_.axles[k].position_x_m, 0.0, 0.0} - sprung_cg_m_);
        const Vec3 force = f * down;
        dBodyAddForceAtPos(chassis_, force.x, force.y, force.z, at.x, at.y, at.z);
    }
}

void OdeVehicle::sense_tyre_contacts(const StepEnvironment& env) {
    const core::SurfaceLookup& surfaces = env.terrain->surfaces();
    for (int i = 0; i < wheel_count(); ++i) {
        Wheel& w = *wheels_[i];
        w.has_contact_joint = false;
        w.contact.reset();
        const Vec3 centre = to_vec(dBodyGetPosition(w.body));
        const Vec3 axle_dir = body_axis(w.body, 1);
        // A flat tyre rolls lower on its rim (core/damage.hpp); x − 0 leaves an intact one's radius exact.
        const double rolling_radius = w.free_radius_m - core_->damage().radius_loss_m(i);
        const core::HeightGrid* grid = env.terrain->grid();
        auto contact = grid ? find_wheel_contact_on_grid(*grid, w.geom, env.terrain->geom(), centre, axle_dir, rolling_radius)
                            : find_wheel_contact(w.geom, env.terrain->geom(), centre, axle_dir, rolling_radius);
        dGeomID ground = env.terrain->geom();
        bool on_ramp_top = false;
        int ramp_surface = -1;
        dReal wheel_box[6];
        if (env.objects && !env.objects->drivable().empty()) dGeomGetAABB(w.geom, wheel_box);
        if (env.objects)
            for (const WorldObjects::Drivable& d : env.objects->drivable()) {
                // Only ramps whose box the wheel's box meets: the collider is not free, and this runs
                // for every wheel every step.
                dReal ramp_box[6];
                dGeomGetAABB(d.geom, ramp_box);
                if (wheel_box[0] > ramp_box[1] || ramp_box[0] > wheel_box[1] || wheel_box[2] > ramp_box[3] ||
                    ramp_box[2] > wheel_box[3] || wheel_box[4] > ramp_box[5] || ramp_box[4] > wheel_box[5])
                    continue;
                // A ramp is ground too: the tyre stands on whichever surface it sinks into deepest.
                const auto on_ramp = find_wheel_contact(w.geom, d.geom, centre, axle_dir, rolling_radius);
                if (on_ramp && (!contact || on_ramp->depth > contact->depth)) {
                    contact = on_ramp;
                    ground = d.geom;
                    on_ramp_top = true;
                    ramp_surface = d.surface;
                }
            }
        // The tyre grips as the surface under its contact point lets it: a ramp's own, or the
        // terrain's there (a world without surfaces: friction_scale everywhere, as before).
        const Vec3 at = contact ? contact->position : centre;
        w.surface = on_ramp_top ? ramp_surface : surfaces.surface_at(at.x, at.y);
        w.surface_class = surfaces.surface_class(w.surface);
        w.grip_scale = surfaces.grip_scale(w.surface) * core_->damage().grip_scale(i);
        if (!contact) continue;
        w.contact = contact;
        w.ground = ground;
        const Vec3 n = contact->normal;
        w.contact_normal = n;
        w.forward = normalised(cross(axle_dir, n));
        w.lateral = cross(n, w.forward);

        // Contact-point velocity of the ground-fixed frame: the wheel centre's velocity.
        const Vec3 vc = to_vec(dBodyGetLinearVel(w.body));
        const double vx = dot(vc, w.forward);
        const double vy = dot(vc, w.lateral);
        // Rolling is about the wheel's own rotation in space, not relative to a pitching body.
        const double omega = dot(to_vec(dBodyGetAngularVel(w.body)), axle_dir);
        // A rigid tyre rolls on the distance from hub to contact, which the stiff contact's resting
        // penetration (about the surface layer) shortens a little. A compliant one rolls on its
        // effective radius R0 − δ/3 (core/rolling_radius.hpp), the contact's depth being its deflection.
        const double k_t = axle(i).tyre.radial_stiffness_n_per_m;
        const double radius = k_t > 0.0 ? core::effective_rolling_radius_m(rolling_radius, contact->depth)
                                        : rolling_radius - contact->depth;
        w.forward_speed_m_s = vx;
        w.disk_radius_m = rolling_radius;
        w.roll_radius_m = radius;
        w.slip_ratio = (omega * radius - vx) / std::max(std::abs(vx), slip_speed_floor_m_s);
        w.slip_angle = -std::atan2(vy, std::max(std::abs(vx), 1e-9));
        if (std::abs(vx) < 1e-9 && std::abs(vy) < 1e-9) w.slip_angle = 0.0;
        w.has_contact_joint = true; // the joint add_tyre_contacts makes this step
    }
}

void OdeVehicle::add_tyre_contacts(const StepEnvironment& env) {
    for (int i = 0; i < wheel_count(); ++i) {
        Wheel& w = *wheels_[i];
        if (!w.contact) continue;
        const WheelContact* contact = &*w.contact;
        const Vec3& n = w.contact_normal;
        const double scale = w.grip_scale;
        const double speed = std::abs(w.forward_speed_m_s);
        const core::TyreModel& tyre = core_->tyre(i);
        const double load = std::max(w.load_n, min_load_share * w.static_load_n);
        const core::FrictionLimits lim = tyre.limits(w.slip_ratio, w.slip_angle, load);
        const double k_t = axle(i).tyre.radial_stiffness_n_per_m;

        dContact c{};
        // mu as a coefficient of this step's normal force (dContactApprox1). Known shortfall
        // (issue 15): a fully sliding tyre passes only about 96 % of mu·N in ODE's Dantzig solve.
        // Limits given as forces from last step's load reach 100 %, but their explicit load
        // feedback tipped the cartoon car over in a limit turn and made the saturated-spin-row
        // shortcut differ beyond round-off, so they are not used yet.
        c.surface.mode = dContactApprox1 | dContactFDir1 | dContactMu2 | dContactSlip1 | dContactSlip2 |
                         dContactSoftERP | dContactSoftCFM;
        c.surface.mu = lim.longitudinal * scale;
        w.mu_long = c.surface.mu;
        c.surface.mu2 = lim.lateral * scale;
        // Force-dependent slip: slip velocity = slip × force. With F = C·(slip velocity)/|v| in the
        // tyre's linear region, the coefficient is |v|/C; at standstill it is 0, pure static
        // friction, so a parked car does not creep.
        c.surface.slip1 = speed / tyre.longitudinal_stiffness(load);
        c.surface.slip2 = speed / tyre.cornering_stiffness(load);
        if (k_t > 0.0) {
            // The contact is the tyre's radial spring (ode/wheel_contact.hpp: past the contact cap).
            set_tyre_normal_row(c.surface, contact->depth, k_t, axle(i).tyre.radial_damping_n_s_per_m, env.step_s);
            // ODE rolls a wheel on the distance from its centre to the contact point, so a point on
            // the road surface would roll it on the loaded radius R0 − δ, 4 % small for the Mini.
            // The friction rows act R_e from the centre instead (2δ/3 below the surface), so the
            // wheel rolls on its effective radius, as the slip above measures it.
            set_dvec(c.geom.pos, contact->position + ((w.disk_radius_m - contact->depth) - w.roll_radius_m) * n);
        } else {
            c.surface.soft_erp = contact_erp;
            c.surface.soft_cfm = contact_cfm;
            set_dvec(c.geom.pos, contact->position);
        }
        set_dvec(c.geom.normal, n);
        set_dvec(c.fdir1, w.forward);
        c.geom.depth = contact->depth;
        c.geom.g1 = w.geom;
        c.geom.g2 = w.ground;
        dJointID j = dJointCreateContact(env.world, env.contacts, &c);
        dJointAttach(j, w.body, nullptr);
        dJointSetFeedback(j, &w.feedback);
    }
}

void OdeVehicle::add_body_contacts(const StepEnvironment& env) {
    // An upright car's body is clear of the ground nearly every step; proving it from the grid
    // saves the collider's walk of OPCODE's tree.
    if (env.terrain->box_clear_of(chassis_geom_)) return;
    std::array<dContactGeom, 8> raw{};
    int n = 0;
    {
        const std::lock_guard lock(shared_state_mutex()); // the trimesh collider's one global cache
        n = dCollide(chassis_geom_, env.terrain->geom(), static_cast<int>(raw.size()), raw.data(), sizeof(dContactGeom));
    }
    for (int i = 0; i < n; ++i) {
        dContact c{};
        c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        c.surface.mu = env.settings->body_friction;
        c.surface.soft_erp = contact_erp;
        c.surface.soft_cfm = contact_cfm;
        c.geom = raw[i];
        const int zone = crush_ ? crush_->terrain_zone(c.geom) : -1;
        if (c.geom.depth <= 0.0) continue; // the dented face has not reached the ground
        dJointID j = dJointCreateContact(env.world, env.contacts, &c);
        dJointAttach(j, chassis_, nullptr);
        const double crush = zone >= 0 ? crush_->zones()[static_cast<std::size_t>(zone)].deepest_m() : 0.0;
        const dJointFeedback* fb = env.log ? env.log->record(j, c.geom, &tags_[0], nullptr, zone, crush) : nullptr;
        if (zone >= 0) crush_->note_terrain(zone, c.geom, j, fb);
    }
}

void OdeVehicle::prepare_step(const StepEnvironment& env) {
    {
        // The tyres' contacts and slips at the state this step starts from: the vehicle core's
        // aids (ABS, traction control) must judge the slip the contacts are built from. Read a
        // step late, ABS held the tyres at 96-97 % of their peak instead of the analytic car's 99.7 %.
        const PhaseTimer timer(env.collision_s);
        sense_tyre_contacts(env);
    }
    core_->sense_body(body_sample());
    core_->steer(inputs_, env.step_s);
    for (int i = 0; i < wheel_count(); ++i) {
        const Wheel& w = *wheels_[i];
        core::WheelSample& s = samples_[i];
        s.spin_rad_s = spin_rate(i);
        s.slip_ratio = w.has_contact_joint ? w.slip_ratio : 0.0;
        s.load_n = w.has_contact_joint ? w.load_n : 0.0;
        s.travel_m = suspension_travel(i);
        s.ground_fx_n = w.has_contact_joint ? w.body_fx : 0.0;
        s.ground_fy_n = w.has_contact_joint ? w.body_fy : 0.0;
        s.slip_angle_rad = w.has_contact_joint ? w.slip_angle : 0.0;
        s.lateral_force_n = w.has_contact_joint ? w.fy : 0.0;
        s.grip_scale = env.terrain->surfaces().grip_scale(w.surface);
        s.rolling_resistance = env.terrain->surfaces().rolling_resistance(w.surface);
    }
    const std::vector<core::WheelRequest>& req =
        core_->update(env.step_s, inputs_, samples_, state_.longitudinal_accel_m_s2);
    apply_steering(req);
    apply_drivetrain_and_brakes(req, env);
    apply_suspension_forces(req);
    cancel_anchor_couples();
    apply_suspension_limits(env);
    apply_aero(env.settings->air_density_kg_m3);
    // The gameplay assists' torque (drift assist, air control, self-righting) acts on the body alone.
    const Vec3& t = core_->body_torque_nm();
    if (t.x != 0.0 || t.y != 0.0 || t.z != 0.0) dBodyAddRelTorque(chassis_, t.x, t.y, t.z);
    add_tyre_contacts(env);
    const PhaseTimer timer(env.collision_s);
    add_body_contacts(env);
}

core::BodySample OdeVehicle::body_sample() const {
    const Vec3 fwd = body_axis(chassis_, 0), left = body_axis(chassis_, 1), up = body_axis(chassis_, 2);
    const Vec3 v = to_vec(dBodyGetLinearVel(chassis_)), w = to_vec(dBodyGetAngularVel(chassis_));
    core::BodySample b;
    b.forward_speed_m_s = dot(v, fwd);
    b.lateral_speed_m_s = dot(v, left);
    b.normal_speed_m_s = dot(v, up);
    b.angular_velocity_rad_s = {dot(w, fwd), dot(w, left), dot(w, up)};
    b.up_in_body = {fwd.z, left.z, up.z};
    return b;
}

void OdeVehicle::finish_step(const StepEnvironment& env) {
    if (crush_) crush_->finish_terrain(env.step_s);
    for (auto& wp : wheels_) {
        Wheel& w = *wp;
        if (!w.has_contact_joint) {
            w.load_n = w.fx = w.fy = w.body_fx = w.body_fy = 0.0;
            continue;
        }
        const Vec3 f = to_vec(w.feedback.f1);
        w.load_n = std::max(0.0, dot(f, w.contact_normal));
        w.fx = dot(f, w.forward);
        w.fy = dot(f, w.lateral);
        w.body_fx = dot(f, body_axis(chassis_, 0));
        w.body_fy = dot(f, body_axis(chassis_, 1));
    }
    ++steps_;
    time_s_ = static_cast<double>(steps_) * env.step_s;
    update_state(env.step_s);
}

void OdeVehicle::update_state(double h, bool moved) {
    VehicleState s;
    // The wheel list is reused, so a step allocates nothing: every field is written below.
    s.wheels.swap(state_.wheels);
    s.time_s = time_s_;
    // Whole-car CG and momentum: chassis plus wheels.
    const double total = settings_.body.curb_mass_kg;
    Vec3 p = sprung_mass_kg_ * to_vec(dBodyGetPosition(chassis_));
    Vec3 v = sprung_mass_kg_ * to_vec(dBodyGetLinearVel(chassis_));
    for (int i = 0; i < wheel_count(); ++i) {
        const double m = axle(i).wheel_mass_kg;
        p = p + m * to_vec(dBodyGetPosition(wheels_[i]->body));
        v = v + m * to_vec(dBodyGetLinearVel(wheels_[i]->body));
    }
    s.position = (1.0 / total) * p;
    s.velocity = (1.0 / total) * v;
    const dReal* q = dBodyGetQuaternion(chassis_);
    s.orientation = {q[0], q[1], q[2], q[3]};
    s.angular_velocity = to_vec(dBodyGetAngularVel(chassis_));
    const Vec3 fwd = body_axis(chassis_, 0), left = body_axis(chassis_, 1);
    s.forward_speed_m_s = dot(s.velocity, fwd);
    // Stiff contacts make the step-to-step velocity change ripple; the reported acceleration is
    // low-passed over accel_filter_s, as a logged accelerometer would be.
    const Vec3 a = (1.0 / h) * (s.velocity - last_velocity_);
    const double blend = std::min(1.0, h / accel_filter_s);
    s.longitudinal_accel_m_s2 = state_.longitudinal_accel_m_s2 + blend * (dot(a, fwd) - state_.longitudinal_accel_m_s2);
    s.lateral_accel_m_s2 = state_.lateral_accel_m_s2 + blend * (dot(a, left) - state_.lateral_accel_m_s2);
    last_velocity_ = s.velocity;
    const core::Powertrain& pt = core_->powertrain();
    s.steering_torque_nm = core_->steering_torque_nm();
    s.steering_wheel_angle_rad = core_->steering_wheel_angle_rad();
    s.engine_rpm = core::rad_s_to_rpm(pt.engine_omega());
    s.engine_running = pt.engine().running();
    s.engine_torque_nm = pt.engine_torque();
    s.gear = pt.gear();
    s.clutch_engagement = pt.clutch_engagement();
    if (settings_.is_trailer()) { // its powertrain is a placeholder (core/vehicle_core.hpp)
        s.engine_rpm = 0.0;
        s.engine_running = false;
        s.engine_torque_nm = 0.0;
        s.gear = 0;
        s.clutch_engagement = 0.0;
    }
    s.wheels.resize(wheels_.size());
    for (int i = 0; i < wheel_count(); ++i) {
        const Wheel& w = *wheels_[i];
        WheelState& ws = s.wheels[i];
        ws.axle = core_->wheels()[i].axle;
        ws.spin_rad_s = spin_rate(i);
        ws.steer_rad = -dJointGetHinge2Angle1(w.joint);
        ws.slip_ratio = w.slip_ratio;
        ws.slip_angle_rad = w.slip_angle;
        ws.normal_load_n = w.load_n;
        ws.longitudinal_force_n = w.fx;
        ws.lateral_force_n = w.fy;
        ws.suspension_travel_m = suspension_travel(i);
        ws.in_contact = w.has_contact_joint;
        ws.surface = w.surface;
        ws.surface_class = w.surface_class;
    }
    const Vec3 horizontal{s.velocity.x, s.velocity.y, 0.0};
    s.distance_m = state_.distance_m + (moved && time_s_ > 0.0 ? length(horizontal) * h : 0.0);
    if (crush_) {
        s.crush.resize(crush_->zones().size());
        for (std::size_t k = 0; k < s.crush.size(); ++k)
            s.crush[k] = {crush_->zones()[k].deepest_m(), crush_->zones()[k].residual_m()};
    }
    copy_damage(s);
    state_ = std::move(s);
}

void OdeVehicle::copy_damage(VehicleState& s) const {
    const core::Damage& d = core_->damage();
    s.engine_limp = d.engine_limp();
    s.engine_seized = d.engine_seized();
    for (int i = 0; i < wheel_count(); ++i) {
        const core::WheelDamage& w = d.wheel(i);
        WheelState& ws = s.wheels[static_cast<std::size_t>(i)];
        ws.toe_offset_rad = w.toe_rad;
        ws.camber_offset_rad = w.camber_rad;
        ws.steering_broken = w.steering_broken;
        ws.tyre_flat = w.flat;
    }
}

void OdeVehicle::take_wheel_hit(int wheel, const Vec3& impulse) {
    // Into the car's frame: Rᵀ J.
    const dReal* R = dBodyGetRotation(chassis_);
    core_->damage().wheel_impulse(wheel, {R[0] * impulse.x + R[4] * impulse.y + R[8] * impulse.z,
                                          R[1] * impulse.x + R[5] * impulse.y + R[9] * impulse.z,
                                          R[2] * impulse.x + R[6] * impulse.y + R[10] * impulse.z});
}

void OdeVehicle::end_damage_step() {
    double front = 0.0;
    if (crush_)
        for (const core::CrushZone& z : crush_->zones())
            if (z.settings().side == CrushSide::front) front = z.residual_m();
    core::Damage& d = core_->damage();
    d.end_step(front);
    // Only a damaged car has anything new to report since update_state.
    if (d.any()) copy_damage(state_);
}

void OdeVehicle::set_forward_speed(double speed) {
    const Vec3 fwd = body_axis(chassis_, 0);
    const Vec3 v = speed * fwd;
    dBodySetLinearVel(chassis_, v.x, v.y, v.z);
    dBodySetAngularVel(chassis_, 0, 0, 0);
    core::WheelArray omega(wheels_.size(), 0.0);
    for (int i = 0; i < wheel_count(); ++i) {
        dBodySetLinearVel(wheels_[i]->body, v.x, v.y, v.z);
        const Vec3 w = (speed / axle(i).wheel_radius_m) * body_axis(wheels_[i]->body, 1);
        dBodySetAngularVel(wheels_[i]->body, w.x, w.y, w.z);
        omega[i] = speed / axle(i).wheel_radius_m;
    }
    core_->powertrain().match_engine_to_wheels(omega);
    last_velocity_ = to_vec(dBodyGetLinearVel(chassis_));
    update_state(1.0, false);
    last_velocity_ = state_.velocity;
}

Vec3 OdeVehicle::world_point(const Vec3& local) const {
    // The chassis body sits at the sprung CG, so a vehicle-frame point is offset from it.
    const Vec3 rel = local - sprung_cg_m_;
    dVector3 out;
    dBodyGetRelPointPos(chassis_, rel.x, rel.y, rel.z, out);
    return to_vec(out);
}

void OdeVehicle::continue_from(const OdeVehicle& old) {
    steps_ = old.steps_;
    time_s_ = old.time_s_;
    inputs_ = old.inputs_;
    state_.distance_m = old.state_.distance_m;
    state_.time_s = time_s_;
    if (crush_ && old.crush_) crush_->continue_from(*old.crush_);
    core_->damage().continue_from(old.core_->damage());
    copy_damage(state_);
}

void OdeVehicle::repair() {
    if (crush_) crush_->repair();
    core_->damage().repair();
    update_state(0.0, false);
}

} // namespace vde::ode
