#include "damage_text.hpp"

#include <cstdio>
#include <numbers>

namespace drive {

namespace {
const char* side_name(vde::CrushSide s) {
    switch (s) {
    case vde::CrushSide::front: return "front";
    case vde::CrushSide::rear: return "rear";
    case vde::CrushSide::left: return "left";
    case vde::CrushSide::right: return "right";
    case vde::CrushSide::roof: return "roof";
    }
    return "?";
}

// "FL", "RR", "A2L" (a middle axle), "C" (a single wheel on the centre line).
std::string wheel_name(const vde::VehicleSettings& car, const vde::VehicleState& state, std::size_t i) {
    const int axle = state.wheels[i].axle;
    const int last = static_cast<int>(car.axles.size()) - 1;
    std::string n = axle == 0 ? "F" : axle == last ? "R" : "A" + std::to_string(axle + 1);
    if (car.axles[static_cast<std::size_t>(axle)].wheel_count == 1) return n + "C";
    const bool left = i == 0 || state.wheels[i - 1].axle != axle;
    return n + (left ? "L" : "R");
}
} // namespace

std::string damage_text(const vde::VehicleSettings& car, const vde::VehicleState& state) {
    constexpr double to_deg = 180.0 / std::numbers::pi;
    std::string out;
    char buf[96];
    auto add = [&](const char* part) { out += (out.empty() ? "" : "   ") + std::string(part); };
    for (std::size_t k = 0; k < car.crush_zones.size() && k < state.crush.size(); ++k)
        if (state.crush[k].residual_m >= 0.005) {
            std::snprintf(buf, sizeof buf, "%s dented %.2f m", side_name(car.crush_zones[k].side), state.crush[k].residual_m);
            add(buf);
        }
    for (std::size_t i = 0; i < state.wheels.size(); ++i) {
        const vde::WheelState& w = state.wheels[i];
        const std::string n = wheel_name(car, state, i);
        if (w.toe_offset_rad != 0.0 || w.camber_offset_rad != 0.0) {
            std::snprintf(buf, sizeof buf, "%s bent: toe %+.1f° camber %+.1f°", n.c_str(), w.toe_offset_rad * to_deg,
                          w.camber_offset_rad * to_deg);
            add(buf);
        }
        if (w.tyre_flat) add((n + " flat tyre").c_str());
        if (w.steering_broken) add((n + " steering broken").c_str());
    }
    if (state.engine_seized) add("engine seized");
    else if (state.engine_limp) add("engine in limp mode");
    return out.empty() ? out : "DAMAGE (K repairs)   " + out;
}

} // namespace drive
