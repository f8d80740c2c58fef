#include "io/damage_file.hpp"

#include <sstream>

#include "vde/errors.hpp"

namespace vde::io {

namespace {

struct Key {
    const char* name;
    double DamageSettings::*field;
    double lo, hi;
    const char* what;
};
// One list for the file reader and the in-code check, so the two cannot drift apart.
constexpr Key keys[] = {
    {"wheel_bend_impulse_n_s", &DamageSettings::wheel_bend_impulse_n_s, 0.0, 1e6, "an impulse (N·s), or 0 for never"},
    {"toe_deg_per_kn_s", &DamageSettings::toe_deg_per_kn_s, 0.0, 100.0, "degrees of toe per kN·s (deg/(kN·s))"},
    {"max_toe_deg", &DamageSettings::max_toe_deg, 0.0, 45.0, "a toe angle (deg)"},
    {"camber_deg_per_kn_s", &DamageSettings::camber_deg_per_kn_s, 0.0, 100.0, "degrees of camber per kN·s (deg/(kN·s))"},
    {"max_camber_deg", &DamageSettings::max_camber_deg, 0.0, 45.0, "a camber angle (deg)"},
    {"camber_thrust_ratio", &DamageSettings::camber_thrust_ratio, 0.0, 1.0,
     "camber stiffness / cornering stiffness (dimensionless)"},
    {"steering_break_impulse_n_s", &DamageSettings::steering_break_impulse_n_s, 0.0, 1e6,
     "an impulse (N·s), or 0 for never"},
    {"tyre_puncture_impulse_n_s", &DamageSettings::tyre_puncture_impulse_n_s, 0.0, 1e6,
     "an impulse (N·s), or 0 for never"},
    {"flat_tyre_grip_scale", &DamageSettings::flat_tyre_grip_scale, 0.05, 1.0, "a friction scale (dimensionless)"},
    {"flat_tyre_rolling_resistance", &DamageSettings::flat_tyre_rolling_resistance, 0.0, 1.0,
     "a rolling-resistance coefficient (force / load)"},
    {"flat_tyre_radius_loss_m", &DamageSettings::flat_tyre_radius_loss_m, 0.0, 0.2, "a radius loss (m)"},
    {"engine_limp_crush_m", &DamageSettings::engine_limp_crush_m, 0.0, 3.0, "a crush depth (m), or 0 for never"},
    {"engine_limp_throttle", &DamageSettings::engine_limp_throttle, 0.0, 1.0, "a throttle cap in [0, 1]"},
    {"engine_seize_crush_m", &DamageSettings::engine_seize_crush_m, 0.0, 3.0, "a crush depth (m), or 0 for never"},
};

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// The rules between keys; fail(key, problem) reports one.
template <class Fail>
void check_rules(const DamageSettings& d, Fail fail) {
    if (d.wheel_bend_impulse_n_s > 0.0 && d.toe_deg_per_kn_s == 0.0 && d.camber_deg_per_kn_s == 0.0)
        fail("wheel_bend_impulse_n_s", "a bend needs toe_deg_per_kn_s or camber_deg_per_kn_s above 0");
    if (d.toe_deg_per_kn_s > 0.0 && d.max_toe_deg == 0.0)
        fail("max_toe_deg", "expected a cap above 0 when toe_deg_per_kn_s is set");
    if (d.camber_deg_per_kn_s > 0.0 && d.max_camber_deg == 0.0)
        fail("max_camber_deg", "expected a cap above 0 when camber_deg_per_kn_s is set");
    if (d.engine_limp_crush_m > 0.0 && d.engine_seize_crush_m > 0.0 && d.engine_seize_crush_m < d.engine_limp_crush_m)
        fail("engine_seize_crush_m", "expected at least engine_limp_crush_m (" + num(d.engine_limp_crush_m) +
                                         "): an engine goes into limp mode before it seizes");
}

} // namespace

DamageSettings read_damage(TableReader& top) {
    DamageSettings d;
    std::optional<TableReader> t = top.optional_table("damage");
    if (!t) return d;
    TableReader& r = *t;
    for (const Key& k : keys)
        if (auto v = r.optional_number(k.name, k.lo, k.hi, k.what)) d.*k.field = *v;
    r.finish();
    check_rules(d, [&](const char* key, const std::string& problem) { r.fail(key, problem); });
    return d;
}

void check_damage(const DamageSettings& d, const std::string& file) {
    for (const Key& k : keys) {
        const double v = d.*k.field;
        if (!(v >= k.lo && v <= k.hi))
            throw FileError(file, 0, std::string("damage.") + k.name,
                            "value " + num(v) + " is out of range: expected " + k.what + " in [" + num(k.lo) + ", " +
                                num(k.hi) + "]");
    }
    check_rules(d, [&](const char* key, const std::string& problem) {
        throw FileError(file, 0, std::string("damage.") + key, problem);
    });
}

} // namespace vde::io
