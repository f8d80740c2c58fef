// One implicit step of the car's forward motion and the four wheels' spin together.
//
// The report's equations, per wheel (5.3.1.1, "Torque on the drive wheels"):
//   I·dω/dt = T_drive − R·F − T_brake            F = traction force from the slip
// and for the car, M·du/dt = Σ F·cos δ + F_other (drag, W·sin θ, ...).
//
// In the linear region the tyre force is F = Cκ·(ωR − v)/|v| (slip ratio × Cκ). At low speed
// that is a very stiff damper, far too stiff for an explicit step (the classic slip-ratio blow-up
// near standstill), so the step is backward Euler in ω and u:
//   - F = clamp(G·(ω'R − v'), ±F_max), G = Cκ/|v| taken at the start of the step (as the ODE car
//     sets its contact slip), with F_max from the shared tyre curve's friction limit;
//   - brakes and rolling resistance are Coulomb friction on the wheel: they hold it at rest when
//     they can, and never reverse it;
//   - the wheel equations are piecewise linear, so each is solved exactly for a given u', and u'
//     is the root of a monotone scalar equation, found by bisection.
// At standstill G grows without bound and the tyre becomes a constraint limited by F_max: a parked
// car holds on its brakes instead of creeping, as with ODE's static friction.
#pragma once

#include <array>

namespace vde::analytic {

struct WheelLongitudinal {
    double inertia_kgm2 = 0.0;
    double radius_m = 0.0;
    double omega_rad_s = 0.0;   // spin at the start of the step, positive rolling forward
    double drive_nm = 0.0;      // from the powertrain, positive forward
    double friction_nm = 0.0;   // brake + rolling resistance, a Coulomb bound >= 0
    double slip_stiffness_n_s_per_m = 0.0; // G, N per m/s of slip velocity
    double force_limit_n = 0.0; // |F| <= this
    double cos_steer = 1.0;     // share of the wheel's heading force along the body x axis
    double vx_offset_m_s = 0.0; // contact speed along the heading = cos_steer·u + this
};

struct WheelStep {
    double omega_rad_s = 0.0; // at the end of the step
    double force_n = 0.0;     // traction force along the heading over the step
};

// The end-of-step spin and force of one wheel for a given contact speed along its heading.
WheelStep solve_wheel(const WheelLongitudinal& w, double contact_speed_m_s, double h_s);

struct LongitudinalStep {
    double u_m_s = 0.0; // forward speed of the CG at the end of the step
    std::array<WheelStep, 4> wheels{};
};

// The end-of-step common spin and the two forces of a locked axle's wheels (a solid axle, the
// file's "locked" differential): both spin alike, whatever their contacts ask, as the ODE car's
// angular motor between them holds them (docs/physics.md, "Differentials").
std::array<WheelStep, 2> solve_locked_pair(const WheelLongitudinal& a, double contact_speed_a_m_s,
                                           const WheelLongitudinal& b, double contact_speed_b_m_s, double h_s);

// mass_kg: M. other_force_n: every other force on the car along body x, held over the step.
// locked_axle[k]: wheels 2k and 2k+1 turn as one (a locked differential).
LongitudinalStep solve_longitudinal(double mass_kg, double u_m_s, double other_force_n,
                                    const std::array<WheelLongitudinal, 4>& wheels, double h_s,
                                    std::array<bool, 2> locked_axle = {false, false});

} // namespace vde::analytic
