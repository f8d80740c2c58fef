// One contact per wheel per step, from the tyre's mid-plane disk against the terrain.
//
// ODE's cylinder–trimesh collider returns 1–10 contacts per wheel, and at triangle seams some
// carry edge normals nearly parallel to the ground; both the bounce at seams and the per-contact
// force-dependent slip come from that. VDE lets ODE find the candidate triangles, then measures
// the disk against each triangle's own plane and keeps the deepest, so a flat trimesh is as flat
// as a plane and the tyre always has exactly one contact.
#pragma once

#include <optional>

#include <ode/ode.h>

#include "core/height_grid.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::ode {

struct WheelContact {
    Vec3 position; // on the terrain surface, world frame, m
    Vec3 normal;   // unit, out of the terrain, world frame
    double depth = 0.0; // penetration along the normal, m
};

// centre: wheel centre; axle: unit spin axis (world); radius in m. Takes shared_state_mutex()
// (ode/ode_context.hpp) around ODE's collider, so the caller must not hold it.
std::optional<WheelContact> find_wheel_contact(dGeomID wheel_geom, dGeomID terrain_geom, const Vec3& centre,
                                               const Vec3& axle, double radius);

// The same contact on a trimesh built from grid (ode/terrain.hpp), with the candidate triangles
// read off the grid cells under the wheel's box instead of found by ODE's cylinder collider,
// which costs about a third of a car's step (OPCODE's tree walk and its separating-axis tests)
// only to name triangles the grid already knows. A tyre whose face test finds no contact (just
// clear of the ground, or over a crest's edge) still asks the collider, as above.
std::optional<WheelContact> find_wheel_contact_on_grid(const core::HeightGrid& grid, dGeomID wheel_geom,
                                                       dGeomID terrain_geom, const Vec3& centre, const Vec3& axle,
                                                       double radius);

// Makes a contact's normal row the tyre's radial spring k (N/m) and damper c (N·s/m) at step h
// (s), for a tyre compressed by depth_m: the backward-Euler spring-damper of the suspension
// mapping (ode/suspension_mapping.hpp), CFM = 1/(h·k + c) and a correcting velocity
// ERP·depth/h with ERP = h·k/(h·k + c).
//
// ODE caps a contact's correcting velocity k·depth at the world's contact max correcting velocity
// (1 m/s, ode/simulation.cpp), which a tyre 15 mm down at 2 ms (about 7 m/s) would far exceed: the
// tyre would be a fraction of its rate. So the push is given as the surface's normal motion
// (dContactMotionN) with soft ERP 0, and dContactBounce with bounce 0 restores it after the cap:
// ODE 0.16.2's contact row takes c = max(min(motionN, cap), motionN) whenever the wheel closes
// slower than motionN (contact.cpp, "this cap should not limit bounce velocity"). Only a wheel
// already leaving the road faster than motionN (it clears the deflection within about a step)
// keeps the capped value; spring_push_capped() names that case.
void set_tyre_normal_row(dSurfaceParameters& surface, double depth_m, double k_n_per_m, double c_n_s_per_m, double h_s);

// Whether ODE will cap the push set_tyre_normal_row() asked for: the push is above the cap and the
// contact opens (normal speed, m/s, positive away from the road) at least as fast as it.
bool spring_push_capped(const dSurfaceParameters& surface, double opening_speed_m_s, double max_correcting_vel_m_s);

} // namespace vde::ode
