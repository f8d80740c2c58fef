#include "body_deformation.hpp"

#include <algorithm>

namespace drive {

namespace {
// The smallest fade: sheet metal creases over a few centimetres even for a shallow dent, m.
constexpr double min_falloff_m = 0.25;

// 1 at the face (u <= 0), falling smoothly to 0 at u = d.
double weight(double u, double d) {
    if (u <= 0.0) return 1.0;
    if (u >= d) return 0.0;
    const double t = u / d;
    return 1.0 - t * t * (3.0 - 2.0 * t);
}
} // namespace

std::vector<BodyDent> body_dents(const vde::VehicleSettings& car, const vde::VehicleState& state) {
    std::vector<BodyDent> out;
    for (std::size_t k = 0; k < car.crush_zones.size() && k < state.crush.size(); ++k)
        if (state.crush[k].residual_m > 0.0) out.push_back({car.crush_zones[k].side, state.crush[k].residual_m});
    return out;
}

double dent_falloff_m(double depth_m) {
    // x' = x − c·w(u): dx'/dx = 1 + c·w'(u) with the smoothstep's steepest w' = −1.5/d, so any
    // d > 1.5·c keeps it one-to-one; 2·c leaves a margin.
    return std::max(min_falloff_m, 2.0 * depth_m + min_falloff_m);
}

void deform_body(const MeshData& intact, const vde::VehicleSettings& car, const std::vector<BodyDent>& dents,
                 MeshData& out) {
    out = intact;
    if (dents.empty()) return;
    const vde::BodySettings& b = car.body;
    const double front = car.front_axle().position_x_m + b.front_overhang_m;
    const double rear = front - b.length_m, left = 0.5 * b.width_m, right = -0.5 * b.width_m, roof = b.height_m;
    for (MeshVertex& v : out.vertices) {
        V3& p = v.position;
        for (const BodyDent& d : dents) {
            const double c = d.depth_m, fall = dent_falloff_m(c);
            switch (d.side) {
            case vde::CrushSide::front: p.x -= float(c * weight(front - p.x, fall)); break;
            case vde::CrushSide::rear: p.x += float(c * weight(p.x - rear, fall)); break;
            case vde::CrushSide::left: p.y -= float(c * weight(left - p.y, fall)); break;
            case vde::CrushSide::right: p.y += float(c * weight(p.y - right, fall)); break;
            case vde::CrushSide::roof: p.z -= float(c * weight(roof - p.z, fall)); break;
            }
        }
    }
    out.compute_bounds();
}

} // namespace drive
