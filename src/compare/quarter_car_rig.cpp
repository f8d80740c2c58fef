#include "compare/quarter_car_rig.hpp"

#include <algorithm>

#include <ode/ode.h>

#include "ode/ode_context.hpp"
#include "ode/suspension_mapping.hpp"
#include "ode/wheel_contact.hpp"

namespace vde::compare {

namespace {
// The world softness the ODE car runs with (src/ode/simulation.cpp), for the joint's rigid rows.
constexpr double world_cfm = 1e-6;
constexpr double world_erp = 0.2;
// The car holds its steering on the hinge2 axis-1 stops with this ERP (ode_vehicle.cpp).
constexpr double steer_stop_erp = 0.8;

double deflection(dJointID j) {
    dVector3 a1, a2, ax;
    dJointGetHinge2Anchor(j, a1);
    dJointGetHinge2Anchor2(j, a2);
    dJointGetHinge2Axis1(j, ax);
    // Body 2 (the wheel) above body 1's anchor is compression, as the car measures its travel.
    return (a2[0] - a1[0]) * ax[0] + (a2[1] - a1[1]) * ax[1] + (a2[2] - a1[2]) * ax[2];
}
} // namespace

namespace {
// The car's suspension on the rig: a hinge2 whose axis 1 (vertical) is the spring-damper, its
// steering locked by the stops as on an unsteered wheel, anchored at height anchor_z_m.
dJointID suspension_joint(dWorldID world, dBodyID body, dBodyID wheel, double anchor_z_m, double k_n_per_m,
                          double c_n_s_per_m, double h_s) {
    dJointID j = dJointCreateHinge2(world, nullptr);
    dJointAttach(j, body, wheel);
    dJointSetHinge2Anchor(j, 0, 0, anchor_z_m);
    const dReal ax1[3] = {0, 0, 1}, ax2[3] = {0, 1, 0};
    dJointSetHinge2Axes(j, ax1, ax2);
    const ode::ErpCfm s = ode::spring_damper_to_erp_cfm(k_n_per_m, c_n_s_per_m, h_s);
    dJointSetHinge2Param(j, dParamSuspensionERP, s.erp);
    dJointSetHinge2Param(j, dParamSuspensionCFM, s.cfm);
    dJointSetHinge2Param(j, dParamLoStop, 0.0);
    dJointSetHinge2Param(j, dParamHiStop, 0.0);
    dJointSetHinge2Param(j, dParamStopERP, steer_stop_erp);
    return j;
}
} // namespace

RigDrop ode_quarter_car_drop(const Oscillator& corner, double g, double h, int steps) {
    ode::ensure_ode_initialised();
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -g);
    dWorldSetERP(world, world_erp);
    dWorldSetCFM(world, world_cfm);
    dWorldSetAutoDisableFlag(world, 0);

    // The wheel: kinematic, so the joint cannot move it.
    dBodyID wheel = dBodyCreate(world);
    dMass wm;
    dMassSetCylinderTotal(&wm, 40.0, 2, 0.3, 0.25);
    dBodySetMass(wheel, &wm);
    dBodySetPosition(wheel, 0, 0, 0);
    dBodySetKinematic(wheel);

    // The sprung corner mass, with its centre at the joint anchor so gravity makes no moment.
    dBodyID body = dBodyCreate(world);
    dMass bm;
    dMassSetBoxTotal(&bm, corner.mass_kg, 1.0, 1.0, 0.5);
    dBodySetMass(body, &bm);
    dBodySetPosition(body, 0, 0, 0);

    dJointID j = suspension_joint(world, body, wheel, 0.0, corner.spring_n_per_m, corner.damper_n_s_per_m, h);

    RigDrop out;
    out.step_s = h;
    out.deflection_m.reserve(static_cast<std::size_t>(steps) + 1);
    out.deflection_m.push_back(deflection(j));
    for (int i = 0; i < steps; ++i) {
        dWorldStep(world, h);
        out.deflection_m.push_back(deflection(j));
    }
    dJointDestroy(j);
    dBodyDestroy(body);
    dBodyDestroy(wheel);
    dWorldDestroy(world);
    return out;
}

RigTyreRun ode_quarter_car_on_tyre(const QuarterCarTyre& q, double g, double h, int steps, double lift,
                                   double wheel_offset, double body_force, double max_vel) {
    ode::ensure_ode_initialised();
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -g);
    dWorldSetERP(world, world_erp);
    dWorldSetCFM(world, world_cfm);
    dWorldSetContactMaxCorrectingVel(world, max_vel);
    dWorldSetAutoDisableFlag(world, 0);
    dJointGroupID contacts = dJointGroupCreate(0);

    // Static deflections: the tyre carries both masses, the spring the sprung one.
    const double tyre_sag = (q.sprung_kg + q.unsprung_kg) * g / q.tyre_n_per_m;
    const double spring_sag = q.sprung_kg * g / q.spring_n_per_m;
    const double radius = 0.3; // the wheel's free radius: any value, the road is at z = 0, m
    const double wheel_static = radius - tyre_sag, body_static = wheel_static + 0.2;

    dBodyID wheel = dBodyCreate(world);
    dMass wm;
    dMassSetSphereTotal(&wm, q.unsprung_kg, radius);
    dBodySetMass(wheel, &wm);
    dBodyID body = dBodyCreate(world);
    dMass bm;
    dMassSetBoxTotal(&bm, q.sprung_kg, 1.0, 1.0, 0.5);
    dBodySetMass(body, &bm);
    dBodySetPosition(body, 0, 0, body_static + lift);
    // Zero spring length at the anchor, as on the car: anchor where the wheel hangs with the
    // spring unloaded, then lift the wheel to its static place, preloading the spring by m_s·g.
    const double wheel_z = wheel_static + lift + wheel_offset;
    dBodySetPosition(wheel, 0, 0, wheel_z - spring_sag);
    dJointID j = suspension_joint(world, body, wheel, wheel_z - spring_sag, q.spring_n_per_m, q.damper_n_s_per_m, h);
    dBodySetPosition(wheel, 0, 0, wheel_z);

    RigTyreRun out;
    out.step_s = h;
    dJointFeedback fb{};
    auto sample = [&](double force) {
        out.body_m.push_back(dBodyGetPosition(body)[2] - body_static);
        out.wheel_m.push_back(dBodyGetPosition(wheel)[2] - wheel_static);
        out.tyre_n.push_back(force);
    };
    sample(0.0);
    for (int i = 0; i < steps; ++i) {
        const double depth = radius - dBodyGetPosition(wheel)[2];
        bool touching = false;
        if (depth > 0.0) {
            dContact c{};
            c.surface.mode = 0;
            c.surface.mu = 0.0;
            if (q.plain_soft_erp) {
                const ode::ErpCfm t = ode::spring_damper_to_erp_cfm(q.tyre_n_per_m, q.tyre_n_s_per_m, h);
                c.surface.mode = dContactSoftERP | dContactSoftCFM;
                c.surface.soft_erp = t.erp;
                c.surface.soft_cfm = t.cfm;
                out.capped_steps += t.erp * depth / h > max_vel;
            } else {
                ode::set_tyre_normal_row(c.surface, depth, q.tyre_n_per_m, q.tyre_n_s_per_m, h);
                out.capped_steps += ode::spring_push_capped(c.surface, dBodyGetLinearVel(wheel)[2], max_vel);
            }
            c.geom.pos[0] = 0;
            c.geom.pos[1] = 0;
            c.geom.pos[2] = 0;
            c.geom.normal[0] = 0;
            c.geom.normal[1] = 0;
            c.geom.normal[2] = 1;
            c.geom.depth = depth;
            dJointID cj = dJointCreateContact(world, contacts, &c);
            dJointAttach(cj, wheel, nullptr);
            dJointSetFeedback(cj, &fb);
            touching = true;
        }
        dBodyAddForce(body, 0, 0, body_force);
        dWorldStep(world, h);
        sample(touching ? std::max(0.0, static_cast<double>(fb.f1[2])) : 0.0);
        dJointGroupEmpty(contacts);
    }
    dJointDestroy(j);
    dJointGroupDestroy(contacts);
    dBodyDestroy(body);
    dBodyDestroy(wheel);
    dWorldDestroy(world);
    return out;
}

} // namespace vde::compare
