#include "sim/hitch_checks.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vde::sim {

namespace {
std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
std::string name(const VehicleSettings& s) { return s.name.empty() ? std::string("the vehicle") : "\"" + s.name + "\""; }

void check_at_rest(const char* role, const VehicleSettings& s, const VehicleState& state) {
    const double v = norm(state.velocity), w = norm(state.angular_velocity);
    if (v > Simulation::max_coupling_speed_m_s || w > Simulation::max_coupling_rate_rad_s)
        throw std::invalid_argument(std::string("vde::Simulation::attach_trailer: the ") + role + " " + name(s) +
                                    " is moving (" + fmt(v) + " m/s, " + fmt(w) +
                                    " rad/s): expected both vehicles at rest (below " +
                                    fmt(Simulation::max_coupling_speed_m_s) + " m/s and " +
                                    fmt(Simulation::max_coupling_rate_rad_s) + " rad/s) to couple");
}
} // namespace

void check_coupling(const VehicleSettings& tow, const VehicleState& tow_state, const Vec3& ball,
                    const VehicleSettings& trailer, const VehicleState& trailer_state, const Vec3& head) {
    const Vec3 gap{head.x - ball.x, head.y - ball.y, head.z - ball.z};
    const double d = norm(gap);
    if (d > Simulation::max_coupling_gap_m)
        throw std::invalid_argument("vde::Simulation::attach_trailer: the coupling head of " + name(trailer) +
                                    " is " + fmt(d) + " m from the tow ball of " + name(tow) +
                                    ": expected them within " + fmt(Simulation::max_coupling_gap_m) +
                                    " m (place the trailer with coupled_trailer_pose)");
    check_at_rest("tow vehicle", tow, tow_state);
    check_at_rest("trailer", trailer, trailer_state);
}

double heading_rad(const VehicleState& s) {
    const Quat& q = s.orientation;
    return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Pose coupled_pose(const VehicleSettings& trailer, const Vec3& ball, double heading) {
    const Vec3& h = trailer.hitch->position_m;
    const double c = std::cos(heading), s = std::sin(heading);
    // The trailer's origin lies the hitch's (x, y) behind the ball along the heading.
    return {{ball.x - (c * h.x - s * h.y), ball.y - (s * h.x + c * h.y), 0.0}, heading};
}

} // namespace vde::sim
