// Vehicle files (vehicles/*.toml); docs/vehicle-format.md describes the format.
//
// The loader only reads: presence, types, unknown keys and the shape of the file. Every rule about
// the values themselves (ranges and the cross-field plausibility checks) lives in check_rules(),
// which load_vehicle() and validate_vehicle() both run, so a car built in code is held to exactly
// the rules a file is. To let those rules name a line, the loader records where each key was.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include "core/gameplay.hpp"
#include "core/static_loads.hpp"
#include "core/steering.hpp"
#include "core/tyre_model.hpp"
#include "core/rolling_radius.hpp"
#include "core/tyre_size.hpp"
#include "io/crush_zones_file.hpp"
#include "io/damage_file.hpp"
#include "io/gameplay_file.hpp"
#include "io/magic_formula_file.hpp"
#include "io/toml_overrides.hpp"
#include "io/toml_reader.hpp"
#include "vde/files.hpp"
#include "vde/simulation.hpp"

namespace vde {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
// Only for the spring plausibility check: the simulation takes its gravity from the world file,
// but a sag check needs some g, and any real one is within 1 % of this.
constexpr double kCheckGravity = 9.81;
// The loader leaves ranges to check_rules(); this bound only keeps inf and nan out of the settings.
constexpr double kAny = std::numeric_limits<double>::max();

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// The unit a key's suffix promises, for the loader's type errors ("expected a number (N/m)").
std::string unit_of(const std::string& key) {
    static const std::vector<std::pair<std::string, std::string>> suffixes = {
        {"_nm_s_per_rad", "N·m·s/rad"}, {"_n_s_per_m", "N·s/m"}, {"_n_per_m", "N/m"},
        {"_per_load_per_rad", "1/rad per unit load"}, {"_kgm2", "kg·m²"}, {"_m2", "m²"},
        {"_kg", "kg"}, {"_nm", "N·m"}, {"_n", "N"}, {"_rpm", "rev/min"}, {"_deg", "degrees"}, {"_rad", "rad"},
        {"_m_s", "m/s"}, {"_m", "m"}, {"_s", "s"}};
    for (const auto& [suffix, unit] : suffixes)
        if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
            return unit;
    return "dimensionless";
}

// Names the file, line and key for a rule that fails. Loading records the line of every key it
// read; settings built in code have no lines, so every line is 0.
class Locator {
public:
    explicit Locator(std::string file) : file_(std::move(file)) {}

    void record(const std::string& key, int line) { lines_[key] = line; }
    // An angle may be written in degrees or radians; the rules ask by the base name ("steering.
    // lock_angle") and get back the spelling the file used, so the message can use its unit.
    void record_angle(const std::string& base, const std::string& key, int line) {
        angle_keys_[base] = key;
        record(key, line);
    }
    std::string angle_key(const std::string& base) const {
        auto it = angle_keys_.find(base);
        return it == angle_keys_.end() ? base + "_rad" : it->second;
    }
    int line(const std::string& key) const {
        auto it = lines_.find(key);
        return it == lines_.end() ? 0 : it->second;
    }

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        fail_at(key, key, problem);
    }
    // For a problem with one element of an array: the key is the array's, the line the element's.
    [[noreturn]] void fail_at(const std::string& key, const std::string& line_key,
                              const std::string& problem) const {
        throw FileError(file_, line(line_key), key, problem);
    }

private:
    std::string file_;
    std::map<std::string, int> lines_;
    std::map<std::string, std::string> angle_keys_;
};

// ---------------------------------------------------------------------------------------------
// The rules.

struct Range {
    double lo;
    double hi;
    bool lo_open; // lo itself is not allowed
    bool hi_open;
    bool contains(double v) const {
        return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string text() const {
        return std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
    }
};
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range above(double lo, double hi) { return {lo, hi, true, false}; } // (lo, hi]
constexpr Range exclusive(double lo, double hi) { return {lo, hi, true, true}; }

void check(const Locator& at, const std::string& key, double v, Range r, const std::string& what) {
    if (!r.contains(v))
        at.fail(key, "value " + fmt(v) + " is out of range: expected " + what + " in " + r.text());
}

// Bounds are in degrees; the message uses the unit the file used (radians for code).
void check_angle(const Locator& at, const std::string& base, double v_rad, Range deg, const std::string& what) {
    const std::string key = at.angle_key(base);
    const bool in_deg = key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0;
    if (deg.contains(v_rad * kDegPerRad)) return;
    if (in_deg) {
        at.fail(key, "value " + fmt(v_rad * kDegPerRad) + " is out of range: expected " + what +
                         " in degrees in " + deg.text());
    }
    Range rad{deg.lo / kDegPerRad, deg.hi / kDegPerRad, deg.lo_open, deg.hi_open};
    at.fail(key, "value " + fmt(v_rad) + " is out of range: expected " + what + " in radians in " + rad.text());
}

void check_tyre(const Locator& at, const std::string& p, const TyreSettings& t) {
    check(at, p + "peak_friction", t.peak_friction, above(0, 3), "longitudinal peak friction coefficient");
    check(at, p + "peak_slip_ratio", t.peak_slip_ratio, exclusive(0, 1), "slip ratio of the longitudinal peak");
    check(at, p + "sliding_friction", t.sliding_friction, above(0, 3), "sliding friction coefficient");
    check(at, p + "lateral_peak_friction", t.lateral_peak_friction, above(0, 3), "lateral peak friction coefficient");
    check(at, p + "cornering_stiffness_per_load_per_rad", t.cornering_stiffness_per_load, above(0, 100),
          "cornering stiffness per unit load (1/rad)");
    check_angle(at, p + "peak_slip_angle", t.peak_slip_angle_rad, above(0, 45), "slip angle of the lateral peak");
    check(at, p + "rolling_resistance", t.rolling_resistance, closed(0, 0.1), "rolling resistance coefficient");
    check(at, p + "rolling_resistance_doubling_speed_m_s", t.rolling_resistance_doubling_speed_m_s, closed(0, 1000),
          "speed at which the rolling resistance has doubled (m/s; 0: constant)");
    check(at, p + "load_sensitivity", t.load_sensitivity, closed(0, 1),
          "fall of friction per unit of load above the reference load");
    check(at, p + "reference_load_n", t.reference_load_n, above(0, 1e6), "reference load of the friction values (N)");
    check(at, p + "pneumatic_trail_m", t.pneumatic_trail_m, closed(0, 0.2), "pneumatic trail at zero slip (m)");
    // Published radial rates run from about 50 kN/m (a kart) to a few MN/m (a truck); 0 is a rigid tyre.
    if (t.radial_stiffness_n_per_m != 0.0)
        check(at, p + "radial_stiffness_n_per_m", t.radial_stiffness_n_per_m, closed(1e4, 1e8),
              "radial tyre stiffness (N/m; 0: rigid)");
    check(at, p + "radial_damping_n_s_per_m", t.radial_damping_n_s_per_m, closed(0, 1e5), "radial tyre damping (N·s/m)");
    if (t.radial_damping_n_s_per_m > 0.0 && t.radial_stiffness_n_per_m == 0.0)
        at.fail(p + "radial_damping_n_s_per_m", "a rigid tyre has no damping of its own: expected radial_stiffness_n_per_m "
                                                "as well, or this key removed");
    if (!t.size.empty() && t.radial_stiffness_n_per_m == 0.0)
        at.fail(p + "size", "the rolling radius from a size needs the tyre's deflection under load: expected "
                            "radial_stiffness_n_per_m as well");
    // A tyre that grips better sliding than at its peak has no peak: the curve would be inverted.
    if (t.sliding_friction > t.peak_friction)
        at.fail(p + "sliding_friction", "sliding friction " + fmt(t.sliding_friction) +
                                            " exceeds the peak friction " + fmt(t.peak_friction) +
                                            ": expected sliding_friction <= peak_friction");
}

void check_axle(const Locator& at, const std::string& p, const AxleSettings& a, std::size_t index, double prev_x) {
    if (a.name.empty()) at.fail(p + "name", "the name is empty: expected a name such as \"front\" or \"rear\"");
    if (index == 0) {
        // The vehicle frame is defined by the front axle, so any other value is a different frame.
        if (a.position_x_m != 0.0)
            at.fail(p + "position_x_m", "value " + fmt(a.position_x_m) +
                                            " is not allowed: expected 0 (the vehicle frame's origin is on the "
                                            "ground below the front axle)");
    } else {
        check(at, p + "position_x_m", a.position_x_m, closed(-30, -0.3),
              "axle x (m; negative: behind the front axle)");
        // Axles are listed front to rear; two at one x would be one axle, and the order names them.
        if (!(a.position_x_m < prev_x - 0.2))
            at.fail(p + "position_x_m", "axle x " + fmt(a.position_x_m) + " m is not at least 0.2 m behind the axle before it (" +
                                            fmt(prev_x) + " m): expected distinct axles listed front to rear");
    }
    if (a.wheel_count != 1 && a.wheel_count != 2)
        at.fail(p + "wheels", "value " + std::to_string(a.wheel_count) +
                                  " is out of range: expected 1 (a single wheel on the centre line) or 2 (left and right)");
    if (a.wheel_count == 2) check(at, p + "track_m", a.track_m, closed(0.3, 5), "track (m)");
    else if (a.track_m != 0.0)
        at.fail(p + "track_m", "value " + fmt(a.track_m) + " is not allowed: a single wheel sits on the centre line, expected 0");
    check(at, p + "wheel_radius_m", a.wheel_radius_m, closed(0.05, 2), "loaded wheel radius (m)");
    check(at, p + "wheel_width_m", a.wheel_width_m, closed(0.02, 2), "tyre width (m)");
    // A kart's wheel is about 2 kg; far lighter wheels under a heavy body strain the solver.
    check(at, p + "wheel_mass_kg", a.wheel_mass_kg, closed(0.5, 1000), "mass of one wheel with tyre, hub and brake (kg)");
    // A wheel's spin inertia lies between a hoop's (all mass at the rim, m r²) and a small share of
    // it (a dense hub): outside that the numbers are not one wheel.
    const double hoop = a.wheel_mass_kg * a.wheel_radius_m * a.wheel_radius_m;
    check(at, p + "wheel_inertia_kgm2", a.wheel_inertia_kgm2, closed(0.05 * hoop, hoop),
          "spin inertia of one wheel (kg·m²; between 0.05 m r² and the hoop's m r²)");
    check(at, p + "spring_rate_n_per_m", a.spring_rate_n_per_m, above(0, 1e8), "wheel spring rate (N/m)");
    check(at, p + "spring_free_length_m", a.spring_free_length_m, above(0, 5), "spring free length (m)");
    check(at, p + "damper_rate_n_s_per_m", a.damper_rate_n_s_per_m, closed(0, 1e7), "wheel damping rate (N·s/m)");
    check(at, p + "bump_travel_m", a.bump_travel_m, above(0, 1), "bump travel (m)");
    check(at, p + "droop_travel_m", a.droop_travel_m, above(0, 1), "droop travel (m)");
    check(at, p + "bump_stop_rate_n_per_m", a.bump_stop_rate_n_per_m, above(0, 1e10), "bump stop rate (N/m)");
    // A stop softer than the spring would not stop anything: the spring would carry on compressing.
    if (a.bump_stop_rate_n_per_m < a.spring_rate_n_per_m)
        at.fail(p + "bump_stop_rate_n_per_m", "bump stop rate " + fmt(a.bump_stop_rate_n_per_m) +
                                                  " N/m is below the spring rate " + fmt(a.spring_rate_n_per_m) +
                                                  " N/m: expected a stop at least as stiff as the spring");
    if (a.steered) {
        check(at, p + "steering_ratio", a.steering_ratio, closed(-1, 1),
              "road-wheel angle per unit of the lock angle (negative: counter-phase)");
        if (a.steering_ratio == 0.0)
            at.fail(p + "steering_ratio", "value 0 is not allowed on a steered axle: expected a non-zero ratio in [-1, 1], or steered = false");
    }
    check(at, p + "downforce_area_m2", a.downforce_area_m2, closed(-5, 20),
          "downforce area Cl·A at this axle (m²; negative: lift)");
    if (a.braked) check(at, p + "brake_share", a.brake_share, closed(0, 1), "fraction of the full-pedal brake torque on this axle");
    // Road cars measure 0.05-0.3 degrees per kN (Gillespie, Fundamentals of Vehicle Dynamics, ch. 6);
    // 2e-5 rad/N (1.1 deg/kN) bounds it well clear of a wheel steered loose, where the step's lag
    // would make the loop c·Cα unstable.
    check(at, p + "compliance_steer_rad_per_n", a.compliance_steer_rad_per_n, closed(-2e-5, 2e-5),
          "road-wheel steer per newton of the wheel's lateral force (rad/N; positive away from the force)");
    if (a.wheel_count == 1 && a.roll_steer_rad_per_rad != 0.0)
        at.fail(p + "roll_steer_rad_per_rad", "value " + fmt(a.roll_steer_rad_per_rad) +
                                                  " is not allowed: a single wheel has no suspension roll, expected it removed");
    // Road cars have roll-steer coefficients of a few tenths at most.
    check(at, p + "roll_steer_rad_per_rad", a.roll_steer_rad_per_rad, closed(-0.5, 0.5),
          "road-wheel steer per radian of suspension roll (rad/rad; positive towards the side rolled to)");
    check_tyre(at, p + "tyre.", a.tyre);
}

void check_differential(const Locator& at, const std::string& p, const DifferentialSettings& d) {
    if (d.type == DifferentialType::limited_slip) {
        check(at, p + "locking_coefficient", d.locking_coefficient, closed(0, 1),
              "locking coefficient (transferred torque / input torque)");
        check(at, p + "preload_nm", d.preload_nm, closed(0, 1e5), "preload (N·m)");
    } else if (d.type == DifferentialType::viscous) {
        check(at, p + "viscous_nm_s_per_rad", d.viscous_nm_s_per_rad, above(0, 1e6),
              "viscous coupling rate (N·m·s/rad)");
    }
}

void check_engine(const Locator& at, const EngineSettings& e) {
    const std::string curve = "engine.torque_curve";
    if (e.torque_curve.size() < 2)
        at.fail(curve, "the curve has " + std::to_string(e.torque_curve.size()) +
                           " point(s): expected at least 2 [rpm, torque_nm] pairs");
    double peak = 0.0;
    for (std::size_t k = 0; k < e.torque_curve.size(); ++k) {
        const TorquePoint& pt = e.torque_curve[k];
        const std::string point = curve + "[" + std::to_string(k + 1) + "]";
        const std::string label = "point " + std::to_string(k + 1) + ": ";
        if (!closed(0, 30000).contains(pt.rpm))
            at.fail_at(curve, point,
                       label + "rpm " + fmt(pt.rpm) + " is out of range: expected engine speed in [0, 30000]");
        if (!closed(0, 1e5).contains(pt.torque_nm))
            at.fail_at(curve, point, label + "torque " + fmt(pt.torque_nm) +
                                         " N·m is out of range: expected full-throttle torque in [0, 100000]");
        if (k > 0 && pt.rpm <= e.torque_curve[k - 1].rpm)
            at.fail_at(curve, point, label + "rpm " + fmt(pt.rpm) + " does not follow " +
                                         fmt(e.torque_curve[k - 1].rpm) +
                                         ": expected the points strictly sorted by increasing rpm");
        peak = std::max(peak, pt.torque_nm);
    }
    if (peak <= 0.0) at.fail(curve, "every torque is 0: expected a curve with some positive torque");
    check(at, "engine.idle_rpm", e.idle_rpm, above(0, 30000), "idle speed (rev/min)");
    check(at, "engine.idle_governor_max_throttle", e.idle_governor_max_throttle, above(0, 1),
          "largest throttle the idle controller may open (0..1)");
    check(at, "engine.stall_rpm", e.stall_rpm, above(0, 30000), "engine speed below which it stalls (rev/min)");
    if (e.stall_rpm >= e.idle_rpm)
        at.fail("engine.stall_rpm", "stall speed " + fmt(e.stall_rpm) + " is not below idle " + fmt(e.idle_rpm) +
                                        ": expected stall_rpm < idle_rpm");
    check(at, "engine.redline_rpm", e.redline_rpm, above(0, 30000), "redline (rev/min)");
    if (e.redline_rpm <= e.idle_rpm)
        at.fail("engine.redline_rpm", "redline " + fmt(e.redline_rpm) + " is not above idle " + fmt(e.idle_rpm) +
                                          ": expected idle_rpm < redline_rpm");
    // The engine runs anywhere between idle and redline, so the curve must say what it gives there
    // rather than leave the model to extrapolate.
    if (e.torque_curve.front().rpm > e.idle_rpm)
        at.fail(curve, "the curve starts at " + fmt(e.torque_curve.front().rpm) + " rpm, above idle_rpm " +
                           fmt(e.idle_rpm) + ": expected it to cover idle..redline");
    if (e.torque_curve.back().rpm < e.redline_rpm)
        at.fail(curve, "the curve ends at " + fmt(e.torque_curve.back().rpm) + " rpm, below redline_rpm " +
                           fmt(e.redline_rpm) + ": expected it to cover idle..redline");
    // A 50 cm³ scooter's crank and flywheel is about 0.002 kg·m²; far less lets one step's torque
    // spin the engine to absurd speeds.
    check(at, "engine.inertia_kgm2", e.inertia_kgm2, closed(1e-3, 100), "engine rotating inertia (kg·m²)");
    check(at, "engine.braking_torque_nm", e.braking_torque_nm, closed(0, 1e5),
          "closed-throttle drag torque at redline (N·m)");
    check(at, "engine.sound_rpm", e.sound_rpm, closed(0, 30000), "recording speed of the sample (0: read from its pitch)");
    if (e.cylinders < 1 || e.cylinders > 24)
        at.fail("engine.cylinders", "value " + std::to_string(e.cylinders) +
                                        " is out of range: expected a number of cylinders in [1, 24]");
}

void check_transmission(const Locator& at, const TransmissionSettings& t, const EngineSettings& e) {
    const std::string gears = "transmission.gear_ratios";
    if (t.gear_ratios.empty())
        at.fail(gears, "no forward gears: expected at least one ratio, first gear first");
    for (std::size_t k = 0; k < t.gear_ratios.size(); ++k) {
        const std::string label = "gear " + std::to_string(k + 1) + ": ";
        if (!above(0, 50).contains(t.gear_ratios[k]))
            at.fail(gears, label + "ratio " + fmt(t.gear_ratios[k]) + " is out of range: expected a ratio in (0, 50]");
        if (k > 0 && t.gear_ratios[k] >= t.gear_ratios[k - 1])
            at.fail(gears, label + "ratio " + fmt(t.gear_ratios[k]) + " is not below gear " + std::to_string(k) +
                               "'s " + fmt(t.gear_ratios[k - 1]) +
                               ": expected strictly descending ratios, first gear first");
    }
    check(at, "transmission.reverse_ratio", t.reverse_ratio, above(0, 50), "reverse ratio magnitude");
    check(at, "transmission.final_drive_ratio", t.final_drive_ratio, above(0, 50), "final drive ratio");
    // Real drivelines lose 2-15 %; below half, the engine would be driving a brake, and values
    // near 0 make the clutch's reflected inertia (divided by the efficiency) meaningless.
    check(at, "transmission.efficiency", t.efficiency, closed(0.5, 1), "driveline efficiency");
    check(at, "transmission.clutch_max_torque_nm", t.clutch_max_torque_nm, above(0, 1e6), "clutch capacity (N·m)");
    check(at, "transmission.shift_time_s", t.shift_time_s, closed(0, 10), "shift time (s)");
    // The automatic clutch closes progressively from idle to launch speed, so launch must lie
    // strictly between idle and redline or the clutch law has no range to work in.
    if (!(t.launch_rpm > e.idle_rpm && t.launch_rpm < e.redline_rpm))
        at.fail("transmission.launch_rpm", "value " + fmt(t.launch_rpm) +
                                               " is out of range: expected the automatic clutch's full-engagement "
                                               "speed strictly between idle_rpm (" + fmt(e.idle_rpm) +
                                               ") and redline_rpm (" + fmt(e.redline_rpm) + ")");
    double peak = 0.0;
    for (const TorquePoint& p : e.torque_curve) peak = std::max(peak, p.torque_nm);
    // A clutch that slips at full throttle in every gear is a broken car, not a design choice.
    if (t.clutch_max_torque_nm < peak)
        at.fail("transmission.clutch_max_torque_nm",
                "clutch capacity " + fmt(t.clutch_max_torque_nm) + " N·m is below the engine's peak torque " +
                    fmt(peak) + " N·m: expected at least the peak torque (typically 1.3-1.6 times it)");
}

// Every driven axle is one leaf of the driveline tree, every inter-axle differential one inner
// node, and exactly one node (the root) is fed by the gearbox.
void check_driveline(const Locator& at, const VehicleSettings& s) {
    if (s.is_trailer()) return; // check_towing: no axle of a trailer is driven
    std::map<std::string, int> uses; // name -> how many differentials name it as a branch
    std::vector<std::string> driven;
    for (std::size_t k = 0; k < s.axles.size(); ++k) {
        const AxleSettings& a = s.axles[k];
        const std::string p = "axles[" + std::to_string(k + 1) + "].";
        if (a.driven) {
            driven.push_back(a.name);
            uses[a.name] = 0;
            if (a.wheel_count == 2) check_differential(at, p + "differential.", a.differential);
        }
    }
    if (driven.empty()) at.fail("axles[1].driven", "no axle is driven: expected driven = true on at least one axle");
    const auto& diffs = s.transmission.inter_axle_differentials;
    for (std::size_t k = 0; k < diffs.size(); ++k) {
        const std::string p = "transmission.inter_axle_differentials[" + std::to_string(k + 1) + "].";
        const InterAxleDifferentialSettings& d = diffs[k];
        if (d.name.empty()) at.fail(p + "name", "the name is empty: expected a name such as \"centre\"");
        if (uses.count(d.name))
            at.fail(p + "name", "\"" + d.name + "\" is already the name of a driven axle or differential: expected a unique name");
        uses[d.name] = 0;
        check(at, p + "first_torque_share", d.first_torque_share, exclusive(0, 1),
              "share of the input torque sent to the first branch");
        check_differential(at, p, d.coupling);
    }
    for (std::size_t k = 0; k < diffs.size(); ++k) {
        const std::string p = "transmission.inter_axle_differentials[" + std::to_string(k + 1) + "].";
        for (const auto& [key, branch] : {std::pair{"first", diffs[k].first}, std::pair{"second", diffs[k].second}}) {
            auto it = uses.find(branch);
            if (it == uses.end())
                at.fail(p + key, "\"" + branch + "\" is not a driven axle or an inter-axle differential: expected one of their names");
            if (branch == diffs[k].name) at.fail(p + key, "a differential cannot feed itself: expected another branch");
            if (++it->second > 1)
                at.fail(p + key, "\"" + branch + "\" is fed twice: expected each driven axle and differential to be one branch only");
        }
    }
    int roots = 0;
    for (const auto& [name, n] : uses) roots += n == 0;
    // N leaves need N - 1 joining nodes; with each name fed at most once, one root means a tree.
    if (diffs.size() + 1 != driven.size() || roots != 1)
        at.fail(diffs.empty() ? "transmission" : "transmission.inter_axle_differentials",
                std::to_string(driven.size()) + " driven axle(s) and " + std::to_string(diffs.size()) +
                    " inter-axle differential(s) do not form one driveline: expected " +
                    std::to_string(driven.size() - 1) + " differential(s) joining every driven axle into one tree");
}

void check_spring_lengths(const Locator& at, const VehicleSettings& s) {
    std::vector<double> loads;
    try {
        loads = core::static_axle_loads(s, kCheckGravity).sprung_n;
    } catch (const std::invalid_argument& e) {
        // The CG was checked first, so what is left is an axle whose springs would pull.
        at.fail("axles", std::string(e.what()) + ": expected lighter wheels, or the CG nearer the axle that lifts");
    }
    for (std::size_t i = 0; i < s.axles.size(); ++i) {
        const std::string p = "axles[" + std::to_string(i + 1) + "].";
        const AxleSettings& a = s.axles[i];
        if (loads[i] <= 0.0)
            at.fail(p + "wheel_mass_kg", "this axle's springs would carry " + fmt(loads[i]) +
                                             " N: expected lighter wheels, or the CG nearer this axle");
        const double sag = loads[i] / a.wheel_count / a.spring_rate_n_per_m;
        const double needed = sag + a.bump_travel_m;
        // The spring must still have length left at the bump stop, or the stop could never be reached.
        if (a.spring_free_length_m <= needed)
            at.fail(p + "spring_free_length_m",
                    "free length " + fmt(a.spring_free_length_m) + " m is not longer than static sag " + fmt(sag) +
                        " m + bump travel " + fmt(a.bump_travel_m) + " m: expected more than " + fmt(needed) + " m");
    }
}

// A tyre with a size designation: the file's wheel_radius_m must be the effective rolling radius
// the size gives at the static load, R0 − δ/3 with δ = Fz/k_t (core/rolling_radius.hpp), within
// rolling_radius_tolerance. The file keeps the radius (both models and every driver read it); the
// size proves it.
constexpr double rolling_radius_tolerance = 0.01; // 1 %: a size's R0 is nominal to a few mm
void check_tyre_sizes(const Locator& at, const VehicleSettings& s) {
    const std::vector<double> loads = core::static_axle_loads(s, kCheckGravity).total_n;
    for (std::size_t i = 0; i < s.axles.size(); ++i) {
        const AxleSettings& a = s.axles[i];
        if (a.tyre.size.empty()) continue;
        const std::string p = "axles[" + std::to_string(i + 1) + "].";
        const core::TyreSize size = *core::parse_tyre_size(a.tyre.size).size;
        const double r0 = size.unloaded_radius_m();
        const double load = loads[i] / a.wheel_count;
        const double re = core::effective_rolling_radius_m(r0, core::tyre_deflection_m(load, a.tyre.radial_stiffness_n_per_m));
        if (std::abs(a.wheel_radius_m - re) > rolling_radius_tolerance * re)
            at.fail(p + "wheel_radius_m",
                    "value " + fmt(a.wheel_radius_m) + " m is not the rolling radius of tyre.size \"" + a.tyre.size +
                        "\" (unloaded " + fmt(r0) + " m, effective " + fmt(re) + " m at the static load " + fmt(load) +
                        " N): expected " + fmt(re) + " m within 1 %");
    }
}

// The steered axles must be able to aim at one turn centre: no two with the same ratio (their
// lines never meet) and, with Ackermann geometry, each steering towards the centre line. The core
// checks that; its message names an axle from 0, the file counts from 1.
void check_steering_geometry(const Locator& at, const VehicleSettings& s) {
    try {
        const core::Steering steering(s);
        std::vector<double> angles(static_cast<std::size_t>(s.wheel_count()));
        steering.angles(1.0, angles);
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        std::string key = "axles", problem = what;
        const std::size_t colon = what.find(": ");
        if (what.rfind("axles[", 0) == 0 && colon != std::string::npos) {
            const std::size_t close = what.find(']');
            key = "axles[" + std::to_string(std::stoul(what.substr(6, close - 6)) + 1) + what.substr(close, colon - close);
            problem = what.substr(colon + 2);
        } else if (colon != std::string::npos) {
            problem = what.substr(colon + 2);
        }
        at.fail(key, "the steered axles do not aim at one turn centre (" + problem +
                         "): expected steering ratios that differ, and Ackermann axles steering towards the "
                         "unsteered axles' line (in phase ahead of it, against the command behind it)");
    }
}

// The linkage heights are measured against the CG: a roll centre above it would roll the body into
// the turn, and anti-pitch past 100 % pitches it the wrong way; both are a typing error, not a car.
void check_linkage(const Locator& at, const std::string& p, const AxleSettings& a, const BodySettings& body) {
    const double h = body.cg_position_m.z;
    if (a.wheel_count == 1 && a.roll_centre_height_m != 0.0)
        at.fail(p + "roll_centre_height_m", "value " + fmt(a.roll_centre_height_m) +
                                                " is not allowed: a single wheel has no roll centre, expected it removed");
    // Below-ground roll centres occur on lowered strut suspensions, by a few centimetres.
    check(at, p + "roll_centre_height_m", a.roll_centre_height_m, closed(-0.2, h),
          "roll-centre height above the ground (m; from -0.2 up to the CG height " + fmt(h) + " m)");
    check(at, p + "pitch_centre_height_m", a.pitch_centre_height_m, closed(0, h),
          "anti-pitch height (m; from 0 up to the CG height " + fmt(h) + " m, which is 100 % anti-dive or anti-squat)");
    // The lever x_axle − x_cg divides the height: an axle under the CG has no side-view lever.
    const double lever = std::abs(a.position_x_m - body.cg_position_m.x);
    if (a.pitch_centre_height_m != 0.0 && lever < 0.2)
        at.fail(p + "pitch_centre_height_m", "the axle is " + fmt(lever) +
                                                 " m from the CG along x, too close for anti-pitch geometry: expected it removed, "
                                                 "or an axle at least 0.2 m from the CG");
}

void check_column(const Locator& at, const SteeringColumnSettings& c, double lock_rad) {
    const std::string p = "steering.column.";
    // Overall ratios run from about 5:1 (karts) to 30:1 (heavy trucks without much assist).
    check_angle(at, p + "steering_wheel_lock", c.steering_wheel_lock_rad, closed(lock_rad * kDegPerRad, 1800),
                "steering-wheel angle at full lock (deg; at least the road-wheel lock angle)");
    check(at, p + "inertia_kgm2", c.inertia_kgm2, above(0, 10), "steering wheel, column and rack inertia (kg·m²)");
    check(at, p + "damping_nm_s_per_rad", c.damping_nm_s_per_rad, closed(0, 1000), "column damping (N·m·s/rad)");
    check(at, p + "friction_nm", c.friction_nm, closed(0, 50), "column dry friction (N·m)");
    check_angle(at, p + "caster", c.caster_rad, closed(-5, 20), "caster angle");
    check(at, p + "mechanical_trail_m", c.mechanical_trail_m, closed(-0.05, 0.15), "mechanical trail (m)");
    check_angle(at, p + "kingpin_inclination", c.kingpin_inclination_rad, closed(0, 20), "kingpin inclination");
    check(at, p + "scrub_radius_m", c.scrub_radius_m, closed(-0.1, 0.15), "scrub radius (m; positive outboard)");
    check(at, p + "assist", c.assist, closed(0, 0.95), "power-assist share of the rack torque");
    if (c.ratio_on_centre == 0.0 && c.ratio_transition_rad == 0.0) return; // constant ratio
    if (c.ratio_on_centre == 0.0)
        at.fail(at.angle_key(p + "ratio_transition"),
                "a variable ratio needs both keys: expected " + p + "ratio_on_centre beside it");
    if (c.ratio_transition_rad == 0.0)
        at.fail(p + "ratio_on_centre", "a variable ratio needs both keys: expected " + p +
                                           "ratio_transition_deg (or _rad) beside it");
    check(at, p + "ratio_on_centre", c.ratio_on_centre, closed(1, 50),
          "on-centre steering ratio (steering-wheel angle per road-wheel angle, dimensionless)");
    check_angle(at, p + "ratio_transition", c.ratio_transition_rad,
                above(0, c.steering_wheel_lock_rad * kDegPerRad),
                "steering-wheel angle where the ratio reaches its at-lock value (deg; at most steering_wheel_lock)");
    // The at-lock ratio follows from the lock angles; it must come out as a real steering's.
    const double g = core::variable_ratio_gain_at_lock(lock_rad, c.steering_wheel_lock_rad, c.ratio_on_centre,
                                                       c.ratio_transition_rad);
    const double overall = c.steering_wheel_lock_rad / lock_rad;
    if (!(g > 0.0) || 1.0 / g < 1.0 || 1.0 / g > 50.0)
        at.fail(p + "ratio_on_centre",
                "value " + fmt(c.ratio_on_centre) + " with this transition leaves a ratio at lock of " +
                    (g > 0.0 ? fmt(1.0 / g) : std::string("none (the centre alone turns the wheels past the lock)")) +
                    ": expected the at-lock ratio in [1, 50]; the constant overall ratio is " + fmt(overall) +
                    ", so keep ratio_on_centre nearer it or shorten ratio_transition");
}

// A trailer (docs/vehicle-format.md#towing): no axle driven or steered, brakes only with a
// [brakes] table, no tow ball of its own, and a coupling head ahead of its axles on the centre
// line, low enough to meet a tow ball.
void check_towing(const Locator& at, const VehicleSettings& s) {
    const Vec3& h = s.hitch->position_m;
    const std::string key = "hitch.position_m";
    if (!(h.x >= 0.3 && h.x <= 15.0))
        at.fail(key, "x = " + fmt(h.x) + " m: expected the coupling head 0.3 to 15 m ahead of the first axle "
                                         "(a hitch behind the axles would carry no nose weight)");
    if (!(std::abs(h.y) <= 0.05))
        at.fail(key, "y = " + fmt(h.y) + " m: expected the coupling head on the centre line (|y| <= 0.05 m)");
    if (!(h.z > 0.0 && h.z <= std::min(2.0, s.body.height_m)))
        at.fail(key, "z = " + fmt(h.z) + " m: expected a height above the ground, at most 2 m and the body height");
    if (s.tow_ball)
        at.fail("tow_ball", "a trailer (it has a [hitch]) cannot tow: expected [tow_ball] removed");
    bool braked = false;
    for (std::size_t k = 0; k < s.axles.size(); ++k) {
        const std::string p = "axles[" + std::to_string(k + 1) + "].";
        const AxleSettings& a = s.axles[k];
        if (a.driven)
            at.fail(p + "driven", "a trailer has no engine: expected driven = false");
        if (a.steered)
            at.fail(p + "steered", "a trailer is steered by its hitch: expected steered = false");
        if (a.braked && !(s.brakes.max_torque_nm > 0.0))
            at.fail(p + "braked", "braked = true but the trailer has no brake torque: expected a [brakes] table "
                                  "with max_torque_nm, or braked = false");
        braked |= a.braked;
    }
    if (!braked && s.brakes.max_torque_nm > 0.0)
        at.fail("brakes.max_torque_nm", "the trailer has a brake torque but no braked axle: expected [brakes] "
                                        "removed, or braked = true on an axle");
    if (const auto& o = s.hitch->overrun_brake) {
        // The device's loop (push -> brake force -> less push) repeats one step late; its damper,
        // integrated implicitly, keeps it stable while damper_s > h (ratio - 1) / 2, which these
        // bounds hold for every accepted step (h <= 0.02 s).
        check(at, "hitch.overrun_brake_ratio", o->ratio, closed(0.5, 10),
              "brake force per newton of push on the ball (dimensionless)");
        check(at, "hitch.overrun_brake_threshold_n", o->threshold_n,
              closed(0, 0.2 * s.body.curb_mass_kg * kCheckGravity),
              "push the overrun device takes before it brakes (N, at most a fifth of the trailer's weight)");
        check(at, "hitch.overrun_brake_damper_s", o->damper_time_s, closed(0.1, 2), "overrun damper's lag (s)");
        if (!braked)
            at.fail("hitch.overrun_brake_ratio", "an overrun brake needs brakes: expected a [brakes] table and "
                                                 "braked = true on an axle, or the overrun_brake keys removed");
    }
}

// The tow ball sits behind the last axle on the centre line, at a height the body reaches.
void check_tow_ball(const Locator& at, const VehicleSettings& s) {
    const Vec3& b = s.tow_ball->position_m;
    const std::string key = "tow_ball.position_m";
    const double rear = s.rear_axle().position_x_m;
    if (!(b.x <= rear - 0.1 && b.x >= rear - 10.0))
        at.fail(key, "x = " + fmt(b.x) + " m: expected the ball 0.1 to 10 m behind the last axle (x = " + fmt(rear) +
                         " m)");
    if (!(std::abs(b.y) <= 0.05))
        at.fail(key, "y = " + fmt(b.y) + " m: expected the ball on the centre line (|y| <= 0.05 m)");
    if (!(b.z > 0.0 && b.z <= std::min(2.0, s.body.height_m)))
        at.fail(key, "z = " + fmt(b.z) + " m: expected a height above the ground, at most 2 m and the body height");
}

void check_axles(const Locator& at, const VehicleSettings& s) {
    // A trailer stands on its axles and its hitch; the static-loads solve counts the hitch as one
    // more (rigid) support, so a trailer has one axle fewer than the solver's limit.
    if (s.is_trailer() && (s.axles.empty() || s.axles.size() > 4))
        at.fail("axles", std::to_string(s.axles.size()) + " axle(s): expected 1 to 4 [[axles]] on a trailer");
    if (!s.is_trailer() && (s.axles.size() < 2 || s.axles.size() > 5))
        at.fail("axles", std::to_string(s.axles.size()) +
                             " axle(s): expected 2 to 5 [[axles]] (a vehicle on one axle needs a hitch to stand)");
    std::set<std::string> names;
    bool steered = false;
    double brake_sum = 0.0;
    bool braked = false, hand = false;
    for (std::size_t k = 0; k < s.axles.size(); ++k) {
        const std::string p = "axles[" + std::to_string(k + 1) + "].";
        const AxleSettings& a = s.axles[k];
        check_axle(at, p, a, k, k == 0 ? 0.0 : s.axles[k - 1].position_x_m);
        if (!names.insert(a.name).second)
            at.fail(p + "name", "\"" + a.name + "\" names two axles: expected unique axle names");
        steered |= a.steered;
        if (a.braked) {
            braked = true;
            brake_sum += a.brake_share;
        }
        hand |= a.handbrake;
        check_linkage(at, p, a, s.body);
        if (a.track_m >= s.body.width_m)
            at.fail(p + "track_m", "track " + fmt(a.track_m) + " m is not narrower than the body width " +
                                       fmt(s.body.width_m) + " m: expected track_m < body.width_m");
    }
    // The rule of at least one steered, driven and braked axle is a powered vehicle's; a trailer's
    // are in check_towing.
    if (!steered && !s.is_trailer())
        at.fail("axles[1].steered", "no axle is steered: expected steered = true on at least one axle");
    if (!braked && !s.is_trailer())
        at.fail("axles[1].braked", "no axle is braked: expected braked = true on at least one axle");
    // The pedal's torque goes to the braked axles by their shares; shares that do not add up would
    // silently change the car's total brake torque.
    if (braked && std::abs(brake_sum - 1.0) > 1e-9)
        at.fail("axles[1].brake_share", "the braked axles' brake_share values add up to " + fmt(brake_sum) +
                                            ": expected them to add up to 1");
    if (s.brakes.handbrake_torque_nm > 0.0 && !hand)
        at.fail("brakes.handbrake_torque_nm", "a handbrake torque is given but no axle has handbrake = true: "
                                              "expected handbrake = true on an axle, or 0");
    // The body and its wheels roll on the springs about the ground; each radian moves the CG out by
    // h and adds W·h of roll moment, so the springs and bars must be stiffer than that or the body
    // falls over on them (standard gravity: the world's is not known here).
    double k_roll = 0.0;
    for (const AxleSettings& a : s.axles)
        if (a.wheel_count == 2) k_roll += a.spring_rate_n_per_m * a.track_m * a.track_m / 2.0;
    for (const AntiRollBarSettings& bar : s.anti_roll_bars)
        for (const AxleSettings& a : s.axles)
            if (a.name == bar.axle) k_roll += bar.rate_n_per_m * a.track_m * a.track_m;
    const double tipping = s.body.curb_mass_kg * 9.80665 * s.body.cg_position_m.z;
    if (k_roll <= tipping)
        at.fail("axles[1].spring_rate_n_per_m", "the springs and bars give a roll stiffness of " + fmt(k_roll) +
                                                    " N·m/rad, not above the W·h = " + fmt(tipping) +
                                                    " N·m/rad the body needs to stand up on them: expected stiffer springs or bars");
    std::set<std::string> barred;
    for (std::size_t k = 0; k < s.anti_roll_bars.size(); ++k) {
        const std::string p = "anti_roll_bars[" + std::to_string(k + 1) + "].";
        const AntiRollBarSettings& bar = s.anti_roll_bars[k];
        auto it = std::find_if(s.axles.begin(), s.axles.end(), [&](const AxleSettings& a) { return a.name == bar.axle; });
        if (it == s.axles.end())
            at.fail(p + "axle", "\"" + bar.axle + "\" is not an axle: expected the name of one of the [[axles]]");
        if (it->wheel_count != 2)
            at.fail(p + "axle", "axle \"" + bar.axle + "\" has one wheel: expected an axle with a left and a right wheel");
        if (!barred.insert(bar.axle).second)
            at.fail(p + "axle", "axle \"" + bar.axle + "\" has two anti-roll bars: expected one bar per axle");
        check(at, p + "rate_n_per_m", bar.rate_n_per_m, closed(0, 1e8), "anti-roll rate (N/m)");
    }
    check_driveline(at, s);
}

// Bounds that keep the explicit parts of the step stable. The anti-roll bar is a force computed
// from the last step's travel and applied between wheel and body: for the wheel (mass m) on the
// bar's stiffness 2k that integrates stably while 2k·h²/m stays well below 1; 0.5 keeps a margin
// of two.
void check_step_limits(const VehicleSettings& s, const Locator& at, double step_s) {
    for (std::size_t k = 0; k < s.anti_roll_bars.size(); ++k) {
        const AntiRollBarSettings& bar = s.anti_roll_bars[k];
        for (const AxleSettings& a : s.axles) {
            if (a.name != bar.axle) continue;
            const double limit = 0.25 * a.wheel_mass_kg / (step_s * step_s);
            if (bar.rate_n_per_m > limit)
                at.fail("anti_roll_bars[" + std::to_string(k + 1) + "].rate_n_per_m",
                        "rate " + fmt(bar.rate_n_per_m) + " N/m is above what the " + fmt(step_s * 1000.0) +
                            " ms step integrates stably on " + fmt(a.wheel_mass_kg) +
                            " kg wheels: expected at most 0.25 m / h² = " + fmt(limit) + " N/m");
        }
    }
}

void check_rules(const VehicleSettings& s, const Locator& at, double step_s) {
    if (s.name.empty()) at.fail("name", "the name is empty: expected a non-empty name");

    const BodySettings& b = s.body;
    check(at, "body.curb_mass_kg", b.curb_mass_kg, closed(50, 20000), "curb mass (kg, wheels included)");
    const char* axes[] = {"roll", "pitch", "yaw"};
    const double inertia[] = {b.inertia_kgm2.x, b.inertia_kgm2.y, b.inertia_kgm2.z};
    for (int k = 0; k < 3; ++k)
        check(at, "body.inertia_kgm2", inertia[k], above(0, 1e6), std::string(axes[k]) + " inertia (kg·m²)");
    // A body's radius of gyration about any axis is a sizeable part of its size: at least 5 % of
    // the body's width is far below any vehicle, and rules out near-zero inertias the solver
    // cannot step.
    for (int k = 0; k < 3; ++k) {
        const double min_inertia = b.curb_mass_kg * 0.5 * std::pow(0.05 * b.width_m, 2);
        if (inertia[k] < min_inertia)
            at.fail("body.inertia_kgm2", std::string(axes[k]) + " inertia " + fmt(inertia[k]) +
                                             " kg·m² is implausibly small: expected at least " + fmt(min_inertia) +
                                             " kg·m² (half the curb mass at a radius of gyration of 5 % of the width)");
    }
    // Principal moments of any real body obey this; ODE rejects a mass that does not.
    for (int k = 0; k < 3; ++k)
        if (inertia[k] > inertia[(k + 1) % 3] + inertia[(k + 2) % 3])
            at.fail("body.inertia_kgm2", std::string(axes[k]) + " inertia " + fmt(inertia[k]) +
                                             " exceeds the sum of the other two: expected principal moments that "
                                             "satisfy the triangle inequality");
    check(at, "body.length_m", b.length_m, closed(0.5, 30), "body length (m)");
    check(at, "body.width_m", b.width_m, closed(0.3, 5), "body width (m)");
    check(at, "body.height_m", b.height_m, closed(0.3, 6), "body height (m)");
    check(at, "body.front_overhang_m", b.front_overhang_m, closed(0, 10), "front overhang (m)");
    check(at, "body.ride_height_m", b.ride_height_m, above(0, 1), "ride height (m)");

    check(at, "aero.drag_coefficient", s.aero.drag_coefficient, above(0, 2), "drag coefficient Cd");
    check(at, "aero.frontal_area_m2", s.aero.frontal_area_m2, above(0, 30), "frontal area (m²)");

    if (s.is_trailer()) check_towing(at, s); // before the axles: their flags are a trailer's
    check_axles(at, s);
    if (!s.is_trailer()) {
        check_engine(at, s.engine);
        check_transmission(at, s.transmission, s.engine);
    }
    if (s.tow_ball) check_tow_ball(at, s);

    const BrakeSettings& br = s.brakes;
    // A trailer's brakes are optional (check_towing); when it has braked axles it has a torque.
    if (!s.is_trailer() || br.max_torque_nm > 0.0)
        check(at, "brakes.max_torque_nm", br.max_torque_nm, above(0, 1e7), "total brake torque at full pedal (N·m)");
    check(at, "brakes.handbrake_torque_nm", br.handbrake_torque_nm, closed(0, 1e7), "handbrake torque (N·m)");

    if (!s.is_trailer()) {
        check_angle(at, "steering.lock_angle", s.steering.lock_angle_rad, above(0, 80), "inner-wheel lock angle");
        check(at, "steering.ackermann", s.steering.ackermann, closed(0, 1), "Ackermann fraction (0 parallel, 1 full)");
        if (s.steering.column) check_column(at, *s.steering.column, s.steering.lock_angle_rad);
    }

    // Cross-field plausibility: each failure names the key most likely to be the wrong one.
    double wheels = 0.0;
    for (const AxleSettings& a : s.axles) wheels += a.wheel_count * a.wheel_mass_kg;
    if (b.curb_mass_kg <= wheels)
        at.fail("body.curb_mass_kg", "curb mass " + fmt(b.curb_mass_kg) + " kg is not more than the wheels (" +
                                         fmt(wheels) + " kg): expected the curb mass to include the wheels and a body");
    const Vec3& cg = b.cg_position_m;
    const std::string last = "axles[" + std::to_string(s.axles.size()) + "]";
    if (s.is_trailer()) {
        // The trailer stands on its axles and the hitch: its CG must lie between the two, or it
        // would lift its nose off the ball (behind the axles) or stand on the ball alone.
        if (!(cg.x > s.rear_axle().position_x_m && cg.x < s.hitch->position_m.x))
            at.fail("body.cg_position_m", "CG outside the trailer's supports: x = " + fmt(cg.x) +
                                              " m, expected strictly between " + last + ".position_x_m (" +
                                              fmt(s.rear_axle().position_x_m) + ") and hitch.position_m x (" +
                                              fmt(s.hitch->position_m.x) + ")");
    } else if (!(cg.x > s.rear_axle().position_x_m && cg.x < s.front_axle().position_x_m))
        at.fail("body.cg_position_m", "CG outside the wheelbase: x = " + fmt(cg.x) +
                                          " m, expected strictly between " + last + ".position_x_m (" +
                                          fmt(s.rear_axle().position_x_m) + ") and axles[1].position_x_m (" +
                                          fmt(s.front_axle().position_x_m) + ")");
    double half_track = 1e9;
    for (const AxleSettings& a : s.axles)
        if (a.wheel_count == 2) half_track = std::min(half_track, 0.5 * a.track_m);
    if (!(std::abs(cg.y) < half_track))
        at.fail("body.cg_position_m", "CG outside the track: y = " + fmt(cg.y) + " m, expected |y| < " +
                                          fmt(half_track) + " m (half the narrower track)");
    if (!(cg.z > b.ride_height_m && cg.z < b.height_m))
        at.fail("body.cg_position_m", "CG height z = " + fmt(cg.z) + " m, expected above the ride height (" +
                                          fmt(b.ride_height_m) + " m) and below the body height (" +
                                          fmt(b.height_m) + " m)");
    if (b.front_overhang_m + s.wheelbase_m() > b.length_m)
        at.fail("body.front_overhang_m", "front overhang " + fmt(b.front_overhang_m) + " m + wheelbase " +
                                             fmt(s.wheelbase_m()) + " m exceed the body length " + fmt(b.length_m) +
                                             " m: expected front_overhang_m <= length_m - wheelbase");
    if (s.aero.frontal_area_m2 > b.width_m * b.height_m)
        at.fail("aero.frontal_area_m2", "frontal area " + fmt(s.aero.frontal_area_m2) +
                                            " m² exceeds width × height " + fmt(b.width_m * b.height_m) +
                                            " m²: expected at most the bounding rectangle (typically 0.8-0.85 of it)");
    check_spring_lengths(at, s);
    check_tyre_sizes(at, s);
    check_step_limits(s, at, step_s);
    if (!s.is_trailer()) check_steering_geometry(at, s); // after the lock angle and Ackermann ranges
}

// ---------------------------------------------------------------------------------------------
// The loader: reads each key with the strict reader and records its line for the rules.

double number(io::TableReader& r, Locator& at, const std::string& key) {
    const double v = r.number(key, -kAny, kAny, unit_of(key).c_str());
    at.record(r.dotted(key), r.line_of(key));
    return v;
}

std::string text(io::TableReader& r, Locator& at, const std::string& key) {
    std::string v = r.string(key);
    at.record(r.dotted(key), r.line_of(key));
    return v;
}

bool flag(io::TableReader& r, Locator& at, const std::string& key) {
    const bool v = r.boolean(key);
    at.record(r.dotted(key), r.line_of(key));
    return v;
}

std::vector<double> list(io::TableReader& r, Locator& at, const std::string& key) {
    std::vector<double> v = r.numbers(key, 0, -kAny, kAny, unit_of(key).c_str());
    at.record(r.dotted(key), r.line_of(key));
    return v;
}

// [x, y, z] or [roll, pitch, yaw]: exactly three numbers.
Vec3 vec3(io::TableReader& r, Locator& at, const std::string& key, const char* components) {
    const std::vector<double> v = list(r, at, key);
    if (v.size() != 3)
        r.fail(key, "expected exactly 3 numbers " + std::string(components) + " (" + unit_of(key) + "), got " +
                        std::to_string(v.size()));
    return {v[0], v[1], v[2]};
}

// An angle is written either as <base>_deg or as <base>_rad, exactly one of them.
double angle(io::TableReader& r, Locator& at, const std::string& base) {
    const std::string deg = base + "_deg";
    const std::string rad = base + "_rad";
    const bool has_deg = r.has(deg);
    const bool has_rad = r.has(rad);
    if (has_deg && has_rad)
        r.fail(rad, "the angle is given twice: expected either " + deg + " or " + rad + ", not both");
    if (!has_deg && !has_rad)
        r.fail(deg, "missing required field: expected " + deg + " (degrees) or " + rad + " (radians)");
    const std::string& key = has_deg ? deg : rad;
    const double v = r.number(key, -kAny, kAny, unit_of(key).c_str());
    at.record_angle(r.dotted(base), r.dotted(key), r.line_of(key));
    return has_deg ? v / kDegPerRad : v;
}

double pair_value(const toml::node& n) {
    if (auto f = n.as_floating_point()) return f->get();
    return static_cast<double>(n.as_integer()->get());
}

std::vector<TorquePoint> torque_curve(io::TableReader& r, Locator& at) {
    const std::string key = "torque_curve";
    const std::string dotted = r.dotted(key);
    const toml::node& n = r.node(key);
    at.record(dotted, r.line_of(key));
    const toml::array* points = n.as_array();
    if (!points) r.fail(key, "expected an array of [rpm, torque_nm] pairs, got " + io::type_name(n));
    std::vector<TorquePoint> curve;
    for (std::size_t k = 0; k < points->size(); ++k) {
        const toml::node& e = *points->get(k);
        const int line = static_cast<int>(e.source().begin.line);
        const std::string label = "point " + std::to_string(k + 1) + ": ";
        const toml::array* pair = e.as_array();
        if (!pair || pair->size() != 2 || !pair->get(0)->is_number() || !pair->get(1)->is_number())
            throw FileError(r.file(), line, dotted,
                            label + "expected a pair [rpm, torque_nm] of two numbers, got " +
                                (pair ? "an array of " + std::to_string(pair->size()) + " element(s) or non-numbers"
                                      : io::type_name(e)));
        TorquePoint p{pair_value(*pair->get(0)), pair_value(*pair->get(1))};
        if (!std::isfinite(p.rpm) || !std::isfinite(p.torque_nm))
            throw FileError(r.file(), line, dotted, label + "expected finite numbers");
        at.record(dotted + "[" + std::to_string(k + 1) + "]", line);
        curve.push_back(p);
    }
    return curve;
}

// The type and its parameters, from a table that may hold other keys too (an inter-axle
// differential's branches); the caller finishes the table.
DifferentialSettings differential_fields(io::TableReader& t, Locator& at) {
    const std::string type = t.choice("type", {"open", "limited_slip", "viscous", "locked"});
    at.record(t.dotted("type"), t.line_of("type"));
    DifferentialSettings d;
    d.type = type == "open"           ? DifferentialType::open
             : type == "limited_slip" ? DifferentialType::limited_slip
             : type == "viscous"      ? DifferentialType::viscous
                                      : DifferentialType::locked;
    struct Param {
        const char* key;
        const char* owner;
        double DifferentialSettings::*field;
    };
    static const Param params[] = {
        {"locking_coefficient", "limited_slip", &DifferentialSettings::locking_coefficient},
        {"preload_nm", "limited_slip", &DifferentialSettings::preload_nm},
        {"viscous_nm_s_per_rad", "viscous", &DifferentialSettings::viscous_nm_s_per_rad}};
    // Parameters of another type would be silently ignored, which hides a wrong type.
    for (const Param& p : params) {
        if (type == p.owner) d.*p.field = number(t, at, p.key);
        else if (t.has(p.key))
            t.fail(p.key, std::string("only a \"") + p.owner + "\" differential has this parameter and this one is \"" +
                              type + "\": expected it removed, or type = \"" + p.owner + "\"");
    }
    return d;
}

// The slip-curve fields of a Magic Formula tyre, from its coefficients: the pure-slip peaks and
// stiffness at the nominal load, the locked-wheel friction, and the fall of the lateral peak from
// the nominal load to 1.5 times it as the load sensitivity.
void summarise_magic_formula(TyreSettings& t) {
    const auto model = core::make_magic_formula_model(t.magic_formula, t.rolling_resistance,
                                                      t.rolling_resistance_doubling_speed_m_s);
    const double fz0 = t.magic_formula.nominal_load_n;
    const core::FrictionLimits peak = model->peak_friction(fz0);
    t.peak_friction = peak.longitudinal;
    t.lateral_peak_friction = peak.lateral;
    t.peak_slip_ratio = model->peak_slip_ratio();
    t.peak_slip_angle_rad = model->peak_slip_angle_rad();
    t.sliding_friction = std::min(peak.longitudinal, std::abs(model->force_per_load(-1.0, 0.0, fz0).longitudinal));
    t.cornering_stiffness_per_load = model->cornering_stiffness(fz0) / fz0;
    t.reference_load_n = fz0;
    t.load_sensitivity = std::clamp(2.0 * (1.0 - model->peak_friction(1.5 * fz0).lateral / peak.lateral), 0.0, 1.0);
}

// The tyre's radial spring and its size designation: the same keys for either force model.
void tyre_radial_keys(io::TableReader& r, Locator& at, TyreSettings& t) {
    if (r.has("radial_stiffness_n_per_m")) t.radial_stiffness_n_per_m = number(r, at, "radial_stiffness_n_per_m");
    if (r.has("radial_damping_n_s_per_m")) t.radial_damping_n_s_per_m = number(r, at, "radial_damping_n_s_per_m");
    if (r.has("size")) {
        t.size = text(r, at, "size");
        const core::TyreSizeResult parsed = core::parse_tyre_size(t.size);
        if (!parsed.size) r.fail("size", "\"" + t.size + "\" is not a tyre size designation: " + parsed.error);
    }
}

TyreSettings tyre(io::TableReader& axle, Locator& at) {
    io::TableReader r = axle.table("tyre");
    TyreSettings t;
    tyre_radial_keys(r, at, t);
    const std::string model = r.has("model") ? r.choice("model", {"slip_curve", "magic_formula"}) : "slip_curve";
    if (model == "magic_formula") {
        t.model = TyreModelKind::magic_formula;
        t.magic_formula_file = text(r, at, "magic_formula_file");
        t.rolling_resistance = number(r, at, "rolling_resistance");
        t.rolling_resistance_doubling_speed_m_s = number(r, at, "rolling_resistance_doubling_speed_m_s");
        const std::filesystem::path dir = std::filesystem::path(r.file()).parent_path();
        try {
            t.magic_formula = io::load_magic_formula_file((dir / t.magic_formula_file).string());
        } catch (const FileError& e) {
            // Name both: the coefficient file's own error, and the key that pointed at it.
            r.fail("magic_formula_file", "the coefficient file \"" + t.magic_formula_file + "\" is not usable: " +
                                             e.what());
        }
        summarise_magic_formula(t);
        // The slip-curve keys would be silently ignored: the coefficients define this tyre.
        r.finish();
        return t;
    }
    t.peak_friction = number(r, at, "peak_friction");
    t.peak_slip_ratio = number(r, at, "peak_slip_ratio");
    t.sliding_friction = number(r, at, "sliding_friction");
    t.lateral_peak_friction = number(r, at, "lateral_peak_friction");
    t.cornering_stiffness_per_load = number(r, at, "cornering_stiffness_per_load_per_rad");
    t.peak_slip_angle_rad = angle(r, at, "peak_slip_angle");
    t.rolling_resistance = number(r, at, "rolling_resistance");
    t.rolling_resistance_doubling_speed_m_s = number(r, at, "rolling_resistance_doubling_speed_m_s");
    t.load_sensitivity = number(r, at, "load_sensitivity");
    t.reference_load_n = number(r, at, "reference_load_n");
    if (r.has("pneumatic_trail_m")) t.pneumatic_trail_m = number(r, at, "pneumatic_trail_m");
    r.finish();
    return t;
}

AxleSettings axle(io::TableReader& r, Locator& at, bool trailer) {
    AxleSettings a;
    a.name = text(r, at, "name");
    a.position_x_m = number(r, at, "position_x_m");
    a.wheel_count = r.integer("wheels", std::numeric_limits<int>::min(), std::numeric_limits<int>::max(),
                              "number of wheels on the axle");
    at.record(r.dotted("wheels"), r.line_of("wheels"));
    a.track_m = number(r, at, "track_m");
    a.wheel_radius_m = number(r, at, "wheel_radius_m");
    a.wheel_width_m = number(r, at, "wheel_width_m");
    a.wheel_mass_kg = number(r, at, "wheel_mass_kg");
    a.wheel_inertia_kgm2 = number(r, at, "wheel_inertia_kgm2");
    a.spring_rate_n_per_m = number(r, at, "spring_rate_n_per_m");
    a.spring_free_length_m = number(r, at, "spring_free_length_m");
    a.damper_rate_n_s_per_m = number(r, at, "damper_rate_n_s_per_m");
    a.bump_travel_m = number(r, at, "bump_travel_m");
    a.droop_travel_m = number(r, at, "droop_travel_m");
    a.bump_stop_rate_n_per_m = number(r, at, "bump_stop_rate_n_per_m");
    // A parameter that only means something with its flag set would be silently ignored without it.
    auto only_if = [&](bool on, const char* flag_key, const char* key, double& out) {
        if (on) out = number(r, at, key);
        else if (r.has(key))
            r.fail(key, std::string("only applies with ") + flag_key + " = true: expected it removed, or " + flag_key +
                            " = true");
    };
    a.steered = flag(r, at, "steered");
    // Said here, before the steering ratio or a differential would be asked for.
    if (trailer && a.steered) r.fail("steered", "a trailer is steered by its hitch: expected steered = false");
    only_if(a.steered, "steered", "steering_ratio", a.steering_ratio);
    a.driven = flag(r, at, "driven");
    if (trailer && a.driven) r.fail("driven", "a trailer has no engine: expected driven = false");
    a.braked = flag(r, at, "braked");
    only_if(a.braked, "braked", "brake_share", a.brake_share);
    a.handbrake = flag(r, at, "handbrake");
    if (r.has("downforce_area_m2")) a.downforce_area_m2 = number(r, at, "downforce_area_m2");
    if (r.has("roll_centre_height_m")) a.roll_centre_height_m = number(r, at, "roll_centre_height_m");
    if (r.has("pitch_centre_height_m")) a.pitch_centre_height_m = number(r, at, "pitch_centre_height_m");
    if (r.has("compliance_steer_rad_per_n")) a.compliance_steer_rad_per_n = number(r, at, "compliance_steer_rad_per_n");
    if (r.has("roll_steer_rad_per_rad")) a.roll_steer_rad_per_rad = number(r, at, "roll_steer_rad_per_rad");
    a.wheel_mesh = text(r, at, "wheel_mesh");
    a.tyre = tyre(r, at);
    const bool has_diff = a.driven && a.wheel_count == 2;
    if (has_diff) {
        if (!r.has("differential"))
            r.fail("differential", "missing required table [" + r.dotted("differential") +
                                       "]: a driven axle with two wheels drives them through it");
        io::TableReader d = r.table("differential");
        a.differential = differential_fields(d, at);
        d.finish();
    } else if (r.has("differential")) {
        r.fail("differential", std::string(a.driven ? "a single driven wheel" : "an axle that is not driven") +
                                   " has no differential: expected [" + r.dotted("differential") + "] removed");
    }
    r.finish();
    return a;
}

TransmissionSettings transmission(io::TableReader& top, Locator& at) {
    io::TableReader r = top.table("transmission");
    TransmissionSettings t;
    t.gear_ratios = list(r, at, "gear_ratios");
    t.reverse_ratio = number(r, at, "reverse_ratio");
    t.final_drive_ratio = number(r, at, "final_drive_ratio");
    t.efficiency = number(r, at, "efficiency");
    t.clutch_max_torque_nm = number(r, at, "clutch_max_torque_nm");
    t.shift_time_s = number(r, at, "shift_time_s");
    t.launch_rpm = number(r, at, "launch_rpm");
    if (r.has("inter_axle_differentials")) {
        for (io::TableReader& d : r.tables("inter_axle_differentials")) {
            InterAxleDifferentialSettings x;
            x.name = text(d, at, "name");
            x.first = text(d, at, "first");
            x.second = text(d, at, "second");
            x.first_torque_share = number(d, at, "first_torque_share");
            x.coupling = differential_fields(d, at);
            d.finish();
            t.inter_axle_differentials.push_back(std::move(x));
        }
    }
    r.finish();
    return t;
}

} // namespace

VehicleSettings load_vehicle(const std::string& path) { return load_vehicle(path, {}); }

VehicleSettings load_vehicle(const std::string& path, const FileOverrides& overrides) {
    toml::table root = io::parse_toml_file(path);
    io::apply_overrides(root, path, overrides);
    io::TableReader top(root, path, "");
    Locator at(path);
    VehicleSettings s;
    s.source_path = path;
    s.name = text(top, at, "name");

    {
        io::TableReader r = top.table("body");
        BodySettings& b = s.body;
        b.curb_mass_kg = number(r, at, "curb_mass_kg");
        b.cg_position_m = vec3(r, at, "cg_position_m", "[x, y, z]");
        b.inertia_kgm2 = vec3(r, at, "inertia_kgm2", "[roll, pitch, yaw]");
        b.length_m = number(r, at, "length_m");
        b.width_m = number(r, at, "width_m");
        b.height_m = number(r, at, "height_m");
        b.front_overhang_m = number(r, at, "front_overhang_m");
        b.ride_height_m = number(r, at, "ride_height_m");
        b.mesh = text(r, at, "mesh");
        r.finish();
    }
    {
        io::TableReader r = top.table("aero");
        s.aero.drag_coefficient = number(r, at, "drag_coefficient");
        s.aero.frontal_area_m2 = number(r, at, "frontal_area_m2");
        r.finish();
    }
    // A [hitch] makes the vehicle a trailer: no engine, transmission, steering or driver aids.
    const bool trailer = top.has("hitch");
    if (trailer) {
        io::TableReader r = top.table("hitch");
        s.hitch = HitchSettings{vec3(r, at, "position_m", "[x, y, z]"), std::nullopt};
        // The overrun brake's three keys come together: any one asks for the other two.
        if (r.has("overrun_brake_ratio") || r.has("overrun_brake_threshold_n") || r.has("overrun_brake_damper_s"))
            s.hitch->overrun_brake = OverrunBrakeSettings{number(r, at, "overrun_brake_ratio"),
                                                          number(r, at, "overrun_brake_threshold_n"),
                                                          number(r, at, "overrun_brake_damper_s")};
        r.finish();
        for (const char* table : {"engine", "transmission", "steering", "driver_aids", "tow_ball"})
            if (top.has(table))
                top.fail(table, std::string("a trailer (it has a [hitch]) has no [") + table + "]: expected [" + table +
                                    "] removed" +
                                    (std::string(table) == "tow_ball" ? " (a trailer cannot tow)" : ""));
    } else {
        // Said here, before the first missing table of a powered vehicle is reported.
        if (!top.has("engine"))
            top.fail("engine", "missing required table [engine]: expected [engine], or a [hitch] table if this "
                               "vehicle is a trailer");
        if (top.has("tow_ball")) {
            io::TableReader r = top.table("tow_ball");
            s.tow_ball = TowBallSettings{vec3(r, at, "position_m", "[x, y, z]")};
            r.finish();
        }
    }
    for (io::TableReader& r : top.tables("axles")) s.axles.push_back(axle(r, at, trailer));
    if (top.has("anti_roll_bars")) {
        for (io::TableReader& r : top.tables("anti_roll_bars")) {
            AntiRollBarSettings bar;
            bar.axle = text(r, at, "axle");
            bar.rate_n_per_m = number(r, at, "rate_n_per_m");
            r.finish();
            s.anti_roll_bars.push_back(bar);
        }
    }
    if (!trailer) {
        io::TableReader r = top.table("engine");
        EngineSettings& e = s.engine;
        e.torque_curve = torque_curve(r, at);
        e.idle_rpm = number(r, at, "idle_rpm");
        e.idle_governor_max_throttle = number(r, at, "idle_governor_max_throttle");
        e.stall_rpm = number(r, at, "stall_rpm");
        e.redline_rpm = number(r, at, "redline_rpm");
        e.inertia_kgm2 = number(r, at, "inertia_kgm2");
        e.braking_torque_nm = number(r, at, "braking_torque_nm");
        // The range belongs to check_rules(); here only "is it an integer".
        e.cylinders = r.integer("cylinders", std::numeric_limits<int>::min(), std::numeric_limits<int>::max(),
                                "number of cylinders");
        at.record(r.dotted("cylinders"), r.line_of("cylinders"));
        const std::string layout = r.choice("layout", {"inline", "v", "flat"});
        e.layout = layout == "v" ? CylinderLayout::vee : layout == "flat" ? CylinderLayout::flat : CylinderLayout::in_line;
        const std::string aspiration = r.choice("aspiration", {"natural", "turbo", "supercharged"});
        e.aspiration = aspiration == "turbo" ? Aspiration::turbo
                       : aspiration == "supercharged" ? Aspiration::supercharged
                                                      : Aspiration::natural;
        e.sound = text(r, at, "sound");
        e.sound_rpm = number(r, at, "sound_rpm");
        r.finish();
    }
    if (!trailer) s.transmission = transmission(top, at);
    if (!trailer || top.has("brakes")) { // a trailer's brakes are optional
        io::TableReader r = top.table("brakes");
        s.brakes.max_torque_nm = number(r, at, "max_torque_nm");
        s.brakes.handbrake_torque_nm = number(r, at, "handbrake_torque_nm");
        r.finish();
    }
    if (!trailer) {
        io::TableReader r = top.table("steering");
        s.steering.lock_angle_rad = angle(r, at, "lock_angle");
        s.steering.ackermann = number(r, at, "ackermann");
        if (r.has("column")) {
            io::TableReader c = r.table("column");
            SteeringColumnSettings col;
            col.steering_wheel_lock_rad = angle(c, at, "steering_wheel_lock");
            col.inertia_kgm2 = number(c, at, "inertia_kgm2");
            col.damping_nm_s_per_rad = number(c, at, "damping_nm_s_per_rad");
            col.friction_nm = number(c, at, "friction_nm");
            col.caster_rad = angle(c, at, "caster");
            col.mechanical_trail_m = number(c, at, "mechanical_trail_m");
            col.kingpin_inclination_rad = angle(c, at, "kingpin_inclination");
            col.scrub_radius_m = number(c, at, "scrub_radius_m");
            col.assist = number(c, at, "assist");
            // The variable ratio is optional: both keys or neither (check_column says which is missing).
            if (c.has("ratio_on_centre")) col.ratio_on_centre = number(c, at, "ratio_on_centre");
            if (c.has("ratio_transition_deg") || c.has("ratio_transition_rad"))
                col.ratio_transition_rad = angle(c, at, "ratio_transition");
            c.finish();
            s.steering.column = col;
        }
        r.finish();
    }
    if (!trailer) {
        io::TableReader r = top.table("driver_aids");
        s.aids.abs = r.boolean("abs");
        s.aids.traction_control = r.boolean("traction_control");
        r.finish();
    }
    s.gameplay = io::read_gameplay(top, s);
    s.crush_zones = io::read_crush_zones(top);
    s.damage = io::read_damage(top);
    top.finish();

    check_rules(s, at, SimulationConfig{}.step_s);
    io::check_crush_zones(s, path);
    core::check_gameplay(s, path); // the ranges were checked as read; this adds the clutch rule
    return s;
}

void validate_vehicle(const VehicleSettings& settings, double step_s) {
    check_rules(settings, Locator(settings.source_path.empty() ? "<code>" : settings.source_path), step_s);
    io::check_crush_zones(settings, settings.source_path.empty() ? "<code>" : settings.source_path);
    io::check_damage(settings.damage, settings.source_path.empty() ? "<code>" : settings.source_path);
    core::check_gameplay(settings, settings.source_path.empty() ? "<code>" : settings.source_path);
}

} // namespace vde
