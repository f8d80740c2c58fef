// The rules of coupling a trailer (vde::Simulation::attach_trailer) and the coupled trailer's
// placement, on what the model reports: plain arithmetic, no model.
#pragma once

#include "vde/simulation.hpp"

namespace vde::sim {

// Throws std::invalid_argument, saying why, unless the pair may couple: tow has a [tow_ball],
// trailer a [hitch], neither is the other, the ball and the coupling head (world frame, m) are
// within Simulation::max_coupling_gap_m and both vehicles are at rest.
void check_coupling(const VehicleSettings& tow, const VehicleState& tow_state, const Vec3& ball_m,
                    const VehicleSettings& trailer, const VehicleState& trailer_state, const Vec3& head_m);

// The heading of a state's orientation about world z, rad.
double heading_rad(const VehicleState& s);

// The pose that puts a trailer's coupling head over a ball at ball_m (world frame, m), the
// trailer heading along heading_rad, wheels on the terrain.
Pose coupled_pose(const VehicleSettings& trailer, const Vec3& ball_m, double heading_rad);

} // namespace vde::sim
