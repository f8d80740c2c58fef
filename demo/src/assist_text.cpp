#include "assist_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace drive {

namespace {

// The thresholds of each assist's law (docs/vehicle-format.md#gameplay, src/core/*_assist.*):
constexpr double slip_fade_from_m_s = 2.0;        // below this the slip-reading assists do nothing
constexpr double righting_tilt_rad = std::numbers::pi / 6.0; // self-righting acts past 30° of tilt
constexpr double governor_band_m_s = 0.5;         // the governor closes the throttle over this band
constexpr double shown_scale_below = 0.95;        // a steering scale worth showing as acting

// v in the body frame of q (vehicle frame to world): q* v q.
vde::Vec3 to_body(const vde::Quat& q, const vde::Vec3& v) {
    const double w = q.w, x = -q.x, y = -q.y, z = -q.z; // the inverse rotation
    const double tx = 2.0 * (y * v.z - z * v.y), ty = 2.0 * (z * v.x - x * v.z), tz = 2.0 * (x * v.y - y * v.x);
    return {v.x + w * tx + (y * tz - z * ty), v.y + w * ty + (z * tx - x * tz), v.z + w * tz + (x * ty - y * tx)};
}

// The body's up axis' world z: 1 upright, 0 on its side, -1 on its roof.
double up_z(const vde::Quat& q) { return 1.0 - 2.0 * (q.x * q.x + q.y * q.y); }

int wheels_in_contact(const vde::VehicleState& s) {
    return static_cast<int>(std::count_if(s.wheels.begin(), s.wheels.end(), [](const vde::WheelState& w) { return w.in_contact; }));
}

double speed(const vde::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

} // namespace

std::vector<AssistStatus> assist_status(const vde::GameplaySettings& g, const vde::VehicleState& s,
                                        const vde::DriverInputs& in) {
    std::vector<AssistStatus> out;
    const vde::Vec3 v = to_body(s.orientation, s.velocity);
    const double forward = std::abs(v.x);
    const bool airborne = !s.wheels.empty() && wheels_in_contact(s) == 0;
    if (g.steering_assist_speed_m_s > 0.0) {
        const double v0 = g.steering_assist_speed_m_s, smin = g.steering_assist_min_scale;
        const double scale = smin + (1.0 - smin) * v0 * v0 / (v0 * v0 + forward * forward);
        out.push_back({"steering", std::abs(in.steering) > 0.05 && scale < shown_scale_below});
    }
    if (g.counter_steer_gain > 0.0) out.push_back({"counter-steer", false});
    if (g.stability_assist_gain_s_per_rad > 0.0) out.push_back({"stability", false});
    if (g.drift_assist_torque_nm_per_rad > 0.0) {
        const double slip = forward > 1e-6 ? std::atan2(std::abs(v.y), forward) : 0.0;
        out.push_back({"drift", forward > slip_fade_from_m_s && slip > g.drift_assist_max_slip_rad});
    }
    if (g.air_control_pitch_torque_nm > 0.0 || g.air_control_roll_torque_nm > 0.0) {
        const bool input = (g.air_control_pitch_torque_nm > 0.0 && in.throttle != in.brake) ||
                           (g.air_control_roll_torque_nm > 0.0 && in.steering != 0.0);
        out.push_back({"air control", airborne && input});
    }
    if (g.self_righting_torque_nm > 0.0) {
        const bool tilted = up_z(s.orientation) < std::cos(righting_tilt_rad);
        const bool few = 2 * wheels_in_contact(s) < static_cast<int>(s.wheels.size());
        out.push_back({"self-righting", tilted && few && speed(s.velocity) < g.self_righting_max_speed_m_s});
    }
    if (g.top_speed_limit_m_s > 0.0) {
        char name[48];
        std::snprintf(name, sizeof name, "limiter %.0f km/h", g.top_speed_limit_m_s * 3.6);
        out.push_back({name, in.throttle > 0.0 && s.forward_speed_m_s > g.top_speed_limit_m_s - governor_band_m_s});
    }
    return out;
}

std::string preset_name(double blend) {
    if (blend >= 1.0) return "arcade";
    if (blend <= 0.0) return "simulation";
    char buf[32];
    std::snprintf(buf, sizeof buf, "preset %.2f", blend);
    return buf;
}

std::string assist_text(const vde::GameplaySettings& g, const vde::VehicleState& s, const vde::DriverInputs& in) {
    std::string head = preset_name(g.preset_blend);
    std::transform(head.begin(), head.end(), head.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    head += " (X)";
    const std::vector<AssistStatus> list = assist_status(g, s, in);
    if (list.empty()) return head + "   no assists";
    std::string on, acting;
    for (const AssistStatus& a : list) {
        on += (on.empty() ? "" : ", ") + a.name;
        if (a.acting) acting += (acting.empty() ? "" : ", ") + a.name;
    }
    return head + "   on: " + on + (acting.empty() ? "" : "   acting: " + acting);
}

} // namespace drive
