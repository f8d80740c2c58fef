// vde::RacingDriver: a PathFollower on the racing line at a share of the limit set by the
// driver's parameters, a time gap to the car ahead, and recovery after a spin or an excursion.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vde/ai.hpp"

namespace vde {

namespace {
constexpr double pi = 3.14159265358979323846;

PathFollowerSettings follower_settings(const RacingDriverSettings& r) {
    if (!(r.skill >= 0.0 && r.skill <= 1.0)) throw std::invalid_argument("RacingDriver: skill must be in [0, 1]");
    if (!(r.aggression >= 0.0 && r.aggression <= 1.0)) throw std::invalid_argument("RacingDriver: aggression must be in [0, 1]");
    PathFollowerSettings f;
    f.speed.limit_fraction = r.limit_fraction;
    // Braking nearer the limit the more aggressive (70 % of the cornering share at 0, all of it at 1).
    f.speed.braking_fraction = r.limit_fraction * (0.7 + 0.3 * r.aggression);
    f.speed.max_speed_m_s = 120.0;
    // A skilled driver looks a little less far ahead (0.6 s at 0, 0.5 s at 1: tighter tracking)
    // and learns the car faster.
    f.steering.lookahead_time_s = 0.6 - 0.1 * r.skill;
    f.steering.yaw_trim_rate_per_s = 1.0 + r.skill;
    return f;
}
} // namespace

RacingDriver::RacingDriver(const DrivePath& track, const VehicleSettings& vehicle, const WorldSettings& world,
                           RacingDriverSettings settings)
    : track_(track), settings_(settings), follower_(racing_line(track, settings.line), vehicle, world, follower_settings(settings)) {
    // Following: a time gap from 1.2 s (cautious) to 0.4 s (aggressive), with braking up to the car's grip.
    follow_.time_gap_s = 1.2 - 0.8 * settings.aggression;
    follow_.min_gap_m = 2.0;
}

DriverInputs RacingDriver::drive(const VehicleState& state, double dt_s, const std::vector<PathObstacle>& others) {
    const PlanePoint cg{state.position.x, state.position.y};
    track_location_ = located_ ? track_.locate(cg, track_location_.sample) : track_.locate(cg);
    located_ = true;
    const double heading_error = std::remainder(vehicle_yaw(state) - track_location_.heading_rad, 2.0 * pi);
    const double edge = 0.5 * track_.width_m();
    const bool off = std::abs(track_location_.offset_m) > edge + settings_.off_track_margin_m;
    const bool spun = std::abs(heading_error) > settings_.spin_heading_rad;
    if (off || spun) recovering_ = true;
    else if (recovering_ && std::abs(track_location_.offset_m) < edge - 1.0 && std::abs(heading_error) < 0.3)
        recovering_ = false;

    double cap = std::numeric_limits<double>::infinity();
    if (recovering_) cap = settings_.recovery_speed_m_s;
    // The car ahead on the line: hold the time gap behind it (a gap controller with the IDM's
    // desired gap s0 + v·T), braking harder the closer it is.
    const PathLocation& on_line = follower_.location();
    const LeaderGap lead = leader_ahead(follower_.path(), on_line, follower_.limits().front_m, 1.5, others, 120.0);
    if (lead.found) {
        const double wanted = follow_.min_gap_m + std::max(0.0, lead.speed_m_s) * follow_.time_gap_s;
        cap = std::min(cap, std::max(0.0, lead.speed_m_s + (lead.gap_m - wanted) / std::max(follow_.time_gap_s, 0.3)));
    }
    follower_.set_speed_cap(cap);
    return follower_.drive(state, dt_s);
}

} // namespace vde
