#include "analytic/longitudinal_solver.hpp"

#include <algorithm>
#include <cmath>

namespace vde::analytic {

namespace {
// phi(ω') = I(ω' − ω) − h·T_drive + h·R·F(ω') rises with ω'. Returns the ω' where phi = target.
double spin_for(const WheelLongitudinal& w, double v, double h, double target) {
    const double I = w.inertia_kgm2, R = w.radius_m, Fm = w.force_limit_n, G = w.slip_stiffness_n_s_per_m;
    const double base = target + h * w.drive_nm;
    if (Fm <= 0.0 || G <= 0.0) return w.omega_rad_s + base / I; // no grip: the wheel spins freely
    // Linear region first; if its force is outside the limit, the answer is on that saturated side.
    const double mid = (base + I * w.omega_rad_s + h * R * G * v) / (I + h * R * R * G);
    const double f = G * (R * mid - v);
    if (f > Fm) return w.omega_rad_s + (base - h * R * Fm) / I;
    if (f < -Fm) return w.omega_rad_s + (base + h * R * Fm) / I;
    return mid;
}

double force_at(const WheelLongitudinal& w, double v, double omega) {
    if (w.force_limit_n <= 0.0 || w.slip_stiffness_n_s_per_m <= 0.0) return 0.0;
    return std::clamp(w.slip_stiffness_n_s_per_m * (w.radius_m * omega - v), -w.force_limit_n, w.force_limit_n);
}
} // namespace

WheelStep solve_wheel(const WheelLongitudinal& w, double v, double h) {
    const double stuck = h * w.friction_nm;
    // Would the friction hold the wheel still? The torque it would need is phi(0).
    const double phi0 = -w.inertia_kgm2 * w.omega_rad_s - h * w.drive_nm + h * w.radius_m * force_at(w, v, 0.0);
    double omega = 0.0;
    if (phi0 < -stuck) omega = spin_for(w, v, h, -stuck);      // turns forward, friction resists
    else if (phi0 > stuck) omega = spin_for(w, v, h, stuck);   // turns backward
    return {omega, force_at(w, v, omega)};
}

std::array<WheelStep, 2> solve_locked_pair(const WheelLongitudinal& a, double va, const WheelLongitudinal& b, double vb,
                                           double h) {
    // The pair's summed equation Σ[I(ω' − ω) − h·T_drive + h·R·F(ω')] = −h·ΣT_friction·sign rises
    // with the common ω' (each term does), so it has one root; the friction holds the pair still
    // when it can, as a single wheel's does. The internal torque that keeps the two together
    // (the axle's twist) drops out of the sum.
    auto phi = [&](double omega) {
        return a.inertia_kgm2 * (omega - a.omega_rad_s) - h * a.drive_nm + h * a.radius_m * force_at(a, va, omega) +
               b.inertia_kgm2 * (omega - b.omega_rad_s) - h * b.drive_nm + h * b.radius_m * force_at(b, vb, omega);
    };
    const double stuck = h * (a.friction_nm + b.friction_nm);
    double omega = 0.0;
    const double phi0 = phi(0.0);
    if (phi0 < -stuck || phi0 > stuck) {
        const double target = phi0 < -stuck ? -stuck : stuck;
        // Bracket: without tyre forces the pair would reach ω_free; the bounded forces move it by
        // at most h·ΣR·F_max/ΣI. The root lies between 0 and that, on the side the wheels turn.
        const double inertia = a.inertia_kgm2 + b.inertia_kgm2;
        const double reach = (std::abs(phi0) + h * (a.radius_m * a.force_limit_n + b.radius_m * b.force_limit_n) +
                              inertia * (std::abs(a.omega_rad_s) + std::abs(b.omega_rad_s))) /
                                 inertia +
                             1.0;
        double lo = phi0 < -stuck ? 0.0 : -reach, hi = phi0 < -stuck ? reach : 0.0;
        for (int i = 0; i < 200 && lo < hi; ++i) {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            if (phi(mid) > target) hi = mid;
            else lo = mid;
        }
        omega = 0.5 * (lo + hi);
    }
    return {WheelStep{omega, force_at(a, va, omega)}, WheelStep{omega, force_at(b, vb, omega)}};
}

LongitudinalStep solve_longitudinal(double mass, double u, double other, const std::array<WheelLongitudinal, 4>& wheels,
                                    double h, std::array<bool, 2> locked_axle) {
    LongitudinalStep out;
    auto residual = [&](double u_new) {
        double f = other;
        for (std::size_t k = 0; k < 2; ++k) {
            const WheelLongitudinal& a = wheels[2 * k];
            const WheelLongitudinal& b = wheels[2 * k + 1];
            const double va = a.cos_steer * u_new + a.vx_offset_m_s, vb = b.cos_steer * u_new + b.vx_offset_m_s;
            if (locked_axle[k]) {
                const std::array<WheelStep, 2> pair = solve_locked_pair(a, va, b, vb, h);
                out.wheels[2 * k] = pair[0];
                out.wheels[2 * k + 1] = pair[1];
            } else {
                out.wheels[2 * k] = solve_wheel(a, va, h);
                out.wheels[2 * k + 1] = solve_wheel(b, vb, h);
            }
            f += a.cos_steer * out.wheels[2 * k].force_n + b.cos_steer * out.wheels[2 * k + 1].force_n;
        }
        return mass * (u_new - u) - h * f;
    };
    // The tyre forces are bounded, so the root lies within this bracket; the residual rises with
    // u_new (a faster car slips less), so bisection finds it to rounding.
    double bound = std::abs(other);
    for (const WheelLongitudinal& w : wheels) bound += std::max(0.0, w.force_limit_n);
    const double reach = h * bound / mass + 1e-12 * (1.0 + std::abs(u));
    double lo = u - reach, hi = u + reach;
    for (int i = 0; i < 200 && lo < hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if (residual(mid) > 0.0) hi = mid;
        else lo = mid;
    }
    out.u_m_s = 0.5 * (lo + hi);
    residual(out.u_m_s); // leave the wheels at the final speed
    return out;
}

} // namespace vde::analytic
