// A radial tyre's radii under load (the tyre as a linear radial spring k_t):
//     loaded radius     R_l = R0 − δ,      δ = Fz / k_t (the hub's drop towards the road)
//     effective radius  R_e ≈ R0 − δ/3     (the distance travelled per radian of wheel spin)
// R_e lies between R0 and R_l because the steel belt of a radial tyre hardly stretches: the tread
// passes through the flattened contact patch at the belt's speed, so a revolution covers nearly
// the undeformed circumference. The δ/3 rule is Pacejka's approximation for radial tyres
// (H. B. Pacejka, Tyre and Vehicle Dynamics, 3rd ed., 2012, §9.2 on the effective rolling radius,
// and J. Y. Wong, Theory of Ground Vehicles, 4th ed., 2008, §1.3, who gives the same ordering
// R_l < R_e < R0 for radial tyres).
#pragma once

namespace vde::core {

// δ = Fz / k_t, m; load_n >= 0 (N), stiffness > 0 (N/m).
double tyre_deflection_m(double load_n, double radial_stiffness_n_per_m);
// R0 − δ, m.
double loaded_radius_m(double unloaded_radius_m, double deflection_m);
// R0 − δ/3, m.
double effective_rolling_radius_m(double unloaded_radius_m, double deflection_m);
// The unloaded radius whose effective rolling radius at deflection δ is r_e: r_e + δ/3, m.
double unloaded_radius_for_rolling_radius_m(double rolling_radius_m, double deflection_m);

} // namespace vde::core
