// The gameplay parameters' parts in the core (VehicleSettings::gameplay): a tyre whose friction is
// scaled, and the top-speed governor. Both sit on the same physics: a scaled tyre is a tyre with
// more or less grip, the governor is a driver lifting off.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "core/tyre_model.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

// Wraps a tyre model and multiplies every friction it gives (limits, forces, peaks and the
// aligning moment) by `scale`; the stiffnesses and the rolling resistance stay the tyre's, so a
// low-grip tyre reaches its smaller peak at a smaller slip.
std::unique_ptr<TyreModel> scale_grip(std::unique_ptr<TyreModel> tyre, double scale);

// The throttle the governor lets through at a road speed: all of it up to governor_band_m_s
// below the limit, none at it, linear between; no limit (limit <= 0) lets everything through.
inline constexpr double governor_band_m_s = 0.5;
double governed_throttle(double throttle, double road_speed_m_s, double limit_m_s);

// One assist key of [gameplay] and its range: the file reader and check_gameplay both read this
// list, so the two cannot drift apart.
struct AssistKey {
    const char* name;
    double GameplaySettings::*field;
    double lo, hi;
    const char* what;
};
std::span<const AssistKey> assist_keys();

// The gameplay parameters' ranges for settings built in code (vehicle files are checked as they
// are read): throws vde::FileError naming `file` and the dotted key.
void check_gameplay(const VehicleSettings& settings, const std::string& file);

} // namespace vde::core
