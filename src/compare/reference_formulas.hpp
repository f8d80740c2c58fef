// The closed forms' own reading of a vehicle file's tyre and engine numbers.
//
// A reference that called core::TyreCurve or core::Engine would share any error in them with
// the models it checks, and the comparison could not see it. These are the formulas the file
// format defines (docs/vehicle-format.md), written again here and used only by src/compare.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vde/vehicle_settings.hpp"

namespace vde::compare::reference {

// The tyre's friction scales with 1 - k·(Fz/Fz0 - 1), held where the force k would make fall
// with more load peaks, at Fz0·(1 + k)/(2k), dimensionless.
inline double load_factor(const TyreSettings& t, double load_n) {
    const double k = t.load_sensitivity;
    if (k <= 0.0 || t.reference_load_n <= 0.0) return 1.0;
    const double held = std::min(std::max(load_n, 0.0), t.reference_load_n * (1.0 + k) / (2.0 * k));
    return 1.0 - k * (held / t.reference_load_n - 1.0);
}

// Rolling resistance coefficient at a rolling speed (m/s): the file's value, doubling at
// rolling_resistance_doubling_speed_m_s when that is given, dimensionless.
inline double rolling_coefficient(const TyreSettings& t, double speed_m_s) {
    const double v2 = t.rolling_resistance_doubling_speed_m_s;
    return v2 > 0.0 ? t.rolling_resistance * (1.0 + std::abs(speed_m_s) / v2) : t.rolling_resistance;
}

// Slope of the traction curve at zero slip: peak friction over peak slip, times the load, N per
// unit slip ratio.
inline double longitudinal_stiffness(const TyreSettings& t, double load_n) {
    return t.peak_friction / t.peak_slip_ratio * load_factor(t, load_n) * load_n;
}

// Slope of the lateral curve at zero slip angle, N/rad.
inline double cornering_stiffness(const TyreSettings& t, double load_n) {
    return t.cornering_stiffness_per_load * load_factor(t, load_n) * load_n;
}

// The full-load torque curve, linear between the file's points and flat beyond them, N·m, at
// an engine speed in rad/s.
inline double full_load_torque(const EngineSettings& e, double omega_rad_s) {
    const double rpm = omega_rad_s * 30.0 / std::numbers::pi;
    const auto& c = e.torque_curve;
    if (rpm <= c.front().rpm) return c.front().torque_nm;
    for (std::size_t i = 1; i < c.size(); ++i)
        if (rpm <= c[i].rpm)
            return c[i - 1].torque_nm + (rpm - c[i - 1].rpm) / (c[i].rpm - c[i - 1].rpm) * (c[i].torque_nm - c[i - 1].torque_nm);
    return c.back().torque_nm;
}

} // namespace vde::compare::reference
