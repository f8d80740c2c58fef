#include "core/rolling_radius.hpp"

#include <algorithm>

namespace vde::core {

namespace {
// Pacejka's share of the deflection by which the effective rolling radius falls below the free
// radius for a radial tyre (rolling_radius.hpp), dimensionless.
constexpr double rolling_share = 1.0 / 3.0;
} // namespace

double tyre_deflection_m(double load_n, double k) { return std::max(0.0, load_n) / k; }

double loaded_radius_m(double r0, double deflection) { return r0 - deflection; }

double effective_rolling_radius_m(double r0, double deflection) { return r0 - rolling_share * deflection; }

double unloaded_radius_for_rolling_radius_m(double re, double deflection) { return re + rolling_share * deflection; }

} // namespace vde::core
