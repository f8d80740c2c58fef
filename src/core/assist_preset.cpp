#include "core/assist_preset.hpp"

namespace vde::core {

void apply_assist_preset(GameplaySettings& p, const BodySettings& body, double b, double g) {
    using A = ArcadeAssists;
    const Vec3& inertia = body.inertia_kgm2;
    p.preset_blend = b;
    p.steering_assist_speed_m_s = b > 0.0 ? A::steering_speed_m_s : 0.0;
    p.steering_assist_min_scale = 1.0 - b * (1.0 - A::steering_min_scale);
    p.counter_steer_gain = b * A::counter_steer_gain;
    p.stability_assist_gain_s_per_rad = b * A::stability_gain_s_per_rad;
    p.drift_assist_max_slip_rad = A::drift_max_slip_rad;
    p.drift_assist_torque_nm_per_rad = b * A::drift_accel_per_s2 * inertia.z;
    p.air_control_pitch_torque_nm = b * A::air_accel_rad_s2 * inertia.y;
    p.air_control_roll_torque_nm = b * A::air_accel_rad_s2 * inertia.x;
    p.self_righting_torque_nm = b * A::righting_weight_share * body.curb_mass_kg * g * 0.5 * body.width_m;
}

} // namespace vde::core
