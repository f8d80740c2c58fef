// One function per maneuver (each in its own file) and the pieces they share.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "vde/maneuvers.hpp"

namespace vde::maneuvers {

ManeuverResult run_accel(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_topspeed(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_brake(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_skidpad(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_coastdown(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_stepsteer(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_lanechange(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_tilttable(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_jturn(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_barrier(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_understeer(const VehicleSettings& vehicle, const ManeuverOptions& options);
ManeuverResult run_snaking(const VehicleSettings& vehicle, const ManeuverOptions& options); // needs options.trailer
ManeuverResult run_gearspeeds(const VehicleSettings& vehicle, const ManeuverOptions& options);

// A metric the run did not reach (a speed the car never got to) is NaN; JSON prints it as null.
inline constexpr double not_reached = std::numeric_limits<double>::quiet_NaN();

inline void add_metric(ManeuverResult& r, std::string name, double value) {
    r.metrics.push_back({std::move(name), value});
}

inline void add_metric_array(ManeuverResult& r, std::string name, std::vector<double> values) {
    r.array_metrics.push_back({std::move(name), std::move(values)});
}

// Where a sampled signal crosses a level between two steps, by linear interpolation: the time of
// the crossing, s.
inline double crossing_time(double t0, double y0, double t1, double y1, double level) {
    if (y1 == y0) return t1;
    return t0 + (level - y0) / (y1 - y0) * (t1 - t0);
}

} // namespace vde::maneuvers
