// The body mesh as a crash left it (issue 13): each crush zone's face moves in by the zone's
// crush, and the vertices behind it follow with a smooth fall-off, so a dent is as deep as the
// physics says at the face and fades out within a short distance. Works on any drop-in body mesh
// in the vehicle frame (docs/meshes.md); the zones are full-face, as the crush model is.
#pragma once

#include <vector>

#include "mesh_data.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"

namespace drive {

struct BodyDent {
    vde::CrushSide side = vde::CrushSide::front;
    double depth_m = 0.0; // how far the zone's face has moved in, m
};

// The dents a car state shows: each zone's permanent crush (which during an impact already
// includes the dynamic crush beyond its spring-back, see core/crush_zone.hpp).
std::vector<BodyDent> body_dents(const vde::VehicleSettings& car, const vde::VehicleState& state);

// How far behind the face the dent fades out for a dent of depth c, m: long enough that no
// vertex overtakes the one behind it (the map stays one-to-one).
double dent_falloff_m(double depth_m);

// out = intact with every vertex moved by the dents (normals and colours kept).
void deform_body(const MeshData& intact, const vde::VehicleSettings& car, const std::vector<BodyDent>& dents,
                 MeshData& out);

} // namespace drive
