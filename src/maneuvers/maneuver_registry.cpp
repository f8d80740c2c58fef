// Maneuver names, the test track, and run_maneuver's dispatch.
#include <stdexcept>
#include <string>

#include "maneuvers/maneuver_runs.hpp"
#include "vde/maneuvers.hpp"

namespace vde {

const std::vector<ManeuverKind>& all_maneuvers() {
    static const std::vector<ManeuverKind> kinds = {ManeuverKind::accel,     ManeuverKind::topspeed,
                                                    ManeuverKind::brake,     ManeuverKind::skidpad,
                                                    ManeuverKind::coastdown, ManeuverKind::stepsteer,
                                                    ManeuverKind::lanechange};
    return kinds;
}

const std::vector<ManeuverKind>& rollover_maneuvers() {
    static const std::vector<ManeuverKind> kinds = {ManeuverKind::tilttable, ManeuverKind::jturn};
    return kinds;
}

const std::vector<ManeuverKind>& crash_maneuvers() {
    static const std::vector<ManeuverKind> kinds = {ManeuverKind::barrier};
    return kinds;
}

const std::vector<ManeuverKind>& towing_maneuvers() {
    static const std::vector<ManeuverKind> kinds = {ManeuverKind::snaking};
    return kinds;
}

const std::vector<ManeuverKind>& handling_maneuvers() {
    static const std::vector<ManeuverKind> kinds = {ManeuverKind::understeer};
    return kinds;
}

const std::vector<ManeuverKind>& drivetrain_maneuvers() {
    static const std::vector<ManeuverKind> kinds = {ManeuverKind::gearspeeds};
    return kinds;
}

const char* maneuver_name(ManeuverKind kind) {
    switch (kind) {
    case ManeuverKind::accel: return "accel";
    case ManeuverKind::topspeed: return "topspeed";
    case ManeuverKind::brake: return "brake";
    case ManeuverKind::skidpad: return "skidpad";
    case ManeuverKind::coastdown: return "coastdown";
    case ManeuverKind::stepsteer: return "stepsteer";
    case ManeuverKind::lanechange: return "lanechange";
    case ManeuverKind::tilttable: return "tilttable";
    case ManeuverKind::jturn: return "jturn";
    case ManeuverKind::barrier: return "barrier";
    case ManeuverKind::snaking: return "snaking";
    case ManeuverKind::understeer: return "understeer";
    case ManeuverKind::gearspeeds: return "gearspeeds";
    }
    return "?";
}

ManeuverKind parse_maneuver(const std::string& name) {
    std::string names;
    for (const auto* list : {&all_maneuvers(), &rollover_maneuvers(), &crash_maneuvers(), &towing_maneuvers(),
                             &handling_maneuvers(), &drivetrain_maneuvers()})
        for (ManeuverKind k : *list) {
            if (name == maneuver_name(k)) return k;
            names += std::string(names.empty() ? "" : ", ") + maneuver_name(k);
        }
    throw std::invalid_argument("unknown maneuver \"" + name + "\": expected one of " + names);
}

std::optional<double> ManeuverResult::metric(const std::string& name) const {
    for (const ManeuverMetric& m : metrics)
        if (m.name == name) return m.value;
    return std::nullopt;
}

std::optional<std::vector<double>> ManeuverResult::metric_array(const std::string& name) const {
    for (const ManeuverArrayMetric& m : array_metrics)
        if (m.name == name) return m.values;
    return std::nullopt;
}

WorldSettings test_track() {
    WorldSettings w;
    w.name = "test track (flat, dry, ISA sea level)";
    w.kind = TerrainKind::flat_plane;
    w.gravity_m_s2 = 9.81;        // m/s², as the bundled worlds use
    w.air_density_kg_m3 = 1.225;  // ISA sea level, kg/m³
    w.friction_scale = 1.0;       // dry asphalt, the surface the tyre data describe
    w.body_friction = 0.5;   // painted steel and plastic on asphalt
    return w;
}

ManeuverResult run_maneuver(ManeuverKind kind, const VehicleSettings& vehicle, const ManeuverOptions& options) {
    using namespace maneuvers;
    // A trailer has no engine and, on one axle, cannot stand alone: it runs as the snaking
    // maneuver's trailer, behind a tow vehicle.
    if (vehicle.is_trailer())
        throw std::invalid_argument(std::string(maneuver_name(kind)) + ": \"" + vehicle.name +
                                    "\" is a trailer: expected a powered vehicle (a trailer runs as snaking's --trailer)");
    ManeuverResult r;
    switch (kind) {
    case ManeuverKind::accel: r = run_accel(vehicle, options); break;
    case ManeuverKind::topspeed: r = run_topspeed(vehicle, options); break;
    case ManeuverKind::brake: r = run_brake(vehicle, options); break;
    case ManeuverKind::skidpad: r = run_skidpad(vehicle, options); break;
    case ManeuverKind::coastdown: r = run_coastdown(vehicle, options); break;
    case ManeuverKind::stepsteer: r = run_stepsteer(vehicle, options); break;
    case ManeuverKind::lanechange: r = run_lanechange(vehicle, options); break;
    case ManeuverKind::tilttable: r = run_tilttable(vehicle, options); break;
    case ManeuverKind::jturn: r = run_jturn(vehicle, options); break;
    case ManeuverKind::snaking: r = run_snaking(vehicle, options); break;
    case ManeuverKind::barrier: r = run_barrier(vehicle, options); break;
    case ManeuverKind::understeer: r = run_understeer(vehicle, options); break;
    case ManeuverKind::gearspeeds: r = run_gearspeeds(vehicle, options); break;
    }
    r.kind = kind;
    r.vehicle = vehicle.name;
    r.model = options.model;
    return r;
}

} // namespace vde
