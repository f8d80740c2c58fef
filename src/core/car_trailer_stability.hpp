// The linear single-track car–trailer model and its critical (snaking) speed: the classic
// three-degree-of-freedom model of a car and a single-axle trailer at constant speed, with
// linear tyres and a ball hitch (lateral velocity and yaw rate of the car, and the articulation
// angle). Ellis, Vehicle Dynamics (1969), ch. 8; Bevan, Smith and Fisher, "Some factors influencing
// the stability of car/caravan combinations" (1983); Darling, Tilley and Gao, "An experimental
// investigation of car–trailer high-speed stability", Proc. IMechE D 223 (2009). ODE-free.
//
// Frame: both bodies' x forward, y left; yaw positive left (counter-clockwise seen from above).
// Car: CG, front axle a ahead of it, rear axle b behind, ball c behind. Trailer: hitch d ahead of
// its CG, axle e behind. The articulation angle theta = car yaw − trailer yaw.
//
// With lateral tyre forces Y_i = −C_i·(lateral velocity at axle i)/u and the hitch's lateral
// force F on the trailer, at speed u:
//   car:     m1 (v̇ + u r) = Y1 + Y2 − F,           I1 ṙ = a Y1 − b Y2 + c F
//   trailer: m2 a2 = Y3 + F,                        I2 (ṙ − θ̈) = d F − e Y3
//   with a2 = v̇ + u r − (c + d) ṙ + d θ̈ (the trailer CG's lateral acceleration),
//   the axles' lateral velocities v + a r, v − b r and v − c r + u θ − (d + e)(r − θ̇).
// Eliminating F leaves ẋ = A(u) x for x = (v, r, θ̇, θ). The combination is stable while every
// eigenvalue of A has a negative real part (Hurwitz: every coefficient of det(sI − A) positive
// and the Hurwitz determinants Δ2, Δ3 positive); the critical speed is the lowest u at which the
// trailer's yaw mode stops decaying.
#pragma once

#include <array>

#include "vde/vehicle_settings.hpp"

namespace vde::core {

struct CarTrailerParameters {
    double car_mass_kg = 0.0;        // m1, kg
    double car_yaw_inertia_kgm2 = 0.0; // I1, about the car's CG, kg·m²
    double a_m = 0.0;                // car CG to front axle, m
    double b_m = 0.0;                // car CG to rear axle, m
    double c_m = 0.0;                // car CG to the ball, m
    double front_cornering_n_per_rad = 0.0; // C1, the front axle's (both tyres), N/rad
    double rear_cornering_n_per_rad = 0.0;  // C2, N/rad
    double trailer_mass_kg = 0.0;    // m2, kg
    double trailer_yaw_inertia_kgm2 = 0.0; // I2, about the trailer's CG, kg·m²
    double d_m = 0.0;                // trailer hitch to its CG, m
    double e_m = 0.0;                // trailer CG to its axle, m
    double trailer_cornering_n_per_rad = 0.0; // C3, N/rad
};

// The model's parameters from a two-axle car with a [tow_ball] and a single-axle trailer with a
// [hitch]: whole-vehicle masses and yaw inertias (the sprung body's plus the wheels' at their
// design centres), and each axle's cornering stiffness at its static load with the trailer
// coupled (the tongue load moves load from the car's front axle to its rear), from the tyre's
// cornering stiffness per load and its load sensitivity. Throws std::invalid_argument for
// another layout.
CarTrailerParameters car_trailer_parameters(const VehicleSettings& car, const VehicleSettings& trailer,
                                            double gravity_m_s2);

// A(u) for x = (v, r, θ̇, θ), at speed u > 0, m/s.
std::array<std::array<double, 4>, 4> car_trailer_matrix(const CarTrailerParameters& p, double speed_m_s);

// Whether the combination is stable at the speed (every eigenvalue's real part negative).
bool car_trailer_stable(const CarTrailerParameters& p, double speed_m_s);

// The lowest speed at which it is not, m/s, found between 1 m/s and max_speed_m_s to 1 mm/s;
// +infinity if it is stable throughout.
double car_trailer_critical_speed(const CarTrailerParameters& p, double max_speed_m_s = 100.0);

} // namespace vde::core
