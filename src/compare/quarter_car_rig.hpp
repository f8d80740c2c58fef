// The hinge2 suspension row on its own: one body of a corner's sprung mass hanging from a wheel
// held fixed in space, joined by a hinge2 whose axis-1 row carries the spring and damper as
// SuspensionERP/CFM, exactly as the ODE car sets them (ode/suspension_mapping.hpp). Nothing else
// moves, so the result is the joint's own dynamics at the step size, to set against the closed
// forms of the continuous oscillator and of backward Euler.
#pragma once

#include <vector>

#include "compare/step_response.hpp"

namespace vde::compare {

struct RigDrop {
    std::vector<double> deflection_m; // spring compression at every step from t = 0, m
    double step_s = 0.0;
};

// Lets the body go at rest with the spring unloaded (a drop by its own weight: a step load m·g)
// and records steps + 1 samples.
RigDrop ode_quarter_car_drop(const Oscillator& corner, double gravity_m_s2, double step_s, int steps);

// A quarter car on its tyre: the sprung corner mass on a hinge2 to a free wheel of the unsprung
// mass, the wheel standing on the road through one contact whose normal row is the tyre's radial
// spring and damper, set exactly as the ODE car sets it (ode::set_tyre_normal_row). Friction 0.
struct QuarterCarTyre {
    double sprung_kg = 0.0;        // kg
    double unsprung_kg = 0.0;      // kg
    double spring_n_per_m = 0.0;   // wheel rate, N/m
    double damper_n_s_per_m = 0.0; // N·s/m
    double tyre_n_per_m = 0.0;     // radial tyre stiffness, N/m
    double tyre_n_s_per_m = 0.0;   // radial tyre damping, N·s/m
    // The tyre as a plain soft-ERP/CFM contact instead, whose push ODE caps at the world's contact
    // max correcting velocity: only to show what the car's bypass avoids.
    bool plain_soft_erp = false;
};

struct RigTyreRun {
    std::vector<double> body_m;    // sprung body height from its static position, m
    std::vector<double> wheel_m;   // wheel centre height from its static position, m
    std::vector<double> tyre_n;    // tyre normal force of each step (0 off the road), N
    int capped_steps = 0;          // steps whose tyre push ODE's contact cap clipped (ode/wheel_contact.hpp)
    double step_s = 0.0;
};

// Starts both bodies at rest, at their static positions raised by lift_m, the wheel by
// wheel_offset_m more; a constant body_force_n (up positive) acts on the body throughout.
// Records steps + 1 samples. The world has the ODE car's contact cap (max_correcting_vel_m_s).
RigTyreRun ode_quarter_car_on_tyre(const QuarterCarTyre& q, double gravity_m_s2, double step_s, int steps,
                                   double lift_m, double wheel_offset_m, double body_force_n,
                                   double max_correcting_vel_m_s);

} // namespace vde::compare
