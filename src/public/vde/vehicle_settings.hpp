// Everything that describes one car: the in-memory form of a vehicle file (vehicles/*.toml).
// Settings only; run-time state lives in the models. All values are SI.
//
// Vehicle frame (ISO 8855): x forward, y left, z up. Its origin is the point on the ground
// below the centre of the front axle when the car stands at its design ride height under its
// curb load. Every position in these settings is given in that frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vde/tyre_settings_mf.hpp"

namespace vde {

struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

// One point of the full-throttle engine curve.
struct TorquePoint {
    double rpm = 0.0;       // engine speed, rev/min
    double torque_nm = 0.0; // full-throttle torque at the crank, N·m
};

struct BodySettings {
    double curb_mass_kg = 0.0;      // whole car, wheels included, kg
    Vec3 cg_position_m;             // whole-car centre of gravity in the vehicle frame, m
    Vec3 inertia_kgm2;              // sprung-body principal inertia about its CG: roll, pitch, yaw, kg·m²
    double length_m = 0.0;          // overall body length, m
    double width_m = 0.0;           // overall body width, m
    double height_m = 0.0;          // overall body height, m
    double front_overhang_m = 0.0;  // front bumper ahead of the front axle, m
    double ride_height_m = 0.0;     // underside clearance above flat ground at curb load, m
    std::string mesh;               // body mesh file, relative to the vehicle file
};

struct AeroSettings {
    double drag_coefficient = 0.0; // Cd, dimensionless
    double frontal_area_m2 = 0.0;  // A, m²
};

// Which force model the tyre uses (docs/tyre-models.md).
enum class TyreModelKind {
    slip_curve,    // the report's slip-ratio curve and a lateral slip-angle curve in a friction ellipse
    magic_formula, // Pacejka's Magic Formula from a coefficient file
};

// The fields from peak_friction to reference_load_n define the slip-curve tyre. For a Magic
// Formula tyre the loader derives them from its coefficients (the pure-slip peaks at the nominal
// load), so the aids, drivers and sound can read a tyre's peaks whatever its model.
struct TyreSettings {
    TyreModelKind model = TyreModelKind::slip_curve;
    std::string magic_formula_file;        // magic_formula: coefficient file, relative to the vehicle file
    MagicFormulaSettings magic_formula;    // magic_formula: the coefficients read from it
    double peak_friction = 0.0;            // longitudinal peak mu, dimensionless
    double peak_slip_ratio = 0.0;          // slip ratio where the peak occurs, dimensionless
    double sliding_friction = 0.0;         // mu at full slide (slip ratio 1), dimensionless
    double lateral_peak_friction = 0.0;    // lateral peak mu, dimensionless
    double cornering_stiffness_per_load = 0.0; // C_alpha / Fz, 1/rad
    double peak_slip_angle_rad = 0.0;      // slip angle at the lateral peak, rad
    double rolling_resistance = 0.0;       // Crr at low speed: rolling force / normal load, dimensionless
    // Crr grows with rolling speed, Crr(v) = Crr·(1 + v / this) (Wong; Gillespie); 0 keeps it constant, m/s
    double rolling_resistance_doubling_speed_m_s = 0.0;
    // Load sensitivity: the friction and stiffness above hold at reference_load_n and scale by
    // 1 - load_sensitivity·(Fz/Fz0 - 1) at another load Fz, dimensionless (0: none)
    double load_sensitivity = 0.0;
    double reference_load_n = 0.0;         // Fz0, N
    // Pneumatic trail at zero slip: a third of the contact patch's half length in the brush model,
    // which sets the aligning moment. Optional (0: no aligning moment), m
    double pneumatic_trail_m = 0.0;
    // The tyre as a radial spring and damper between rim and road, in series with the suspension
    // (ride rate = series(wheel rate, this); wheel hop at sqrt((k_s + k_t)/m_unsprung)). Optional
    // (0: a rigid tyre, the contact as stiff as the solver makes it), N/m
    double radial_stiffness_n_per_m = 0.0;
    double radial_damping_n_s_per_m = 0.0; // the tyre's own radial damping, optional (0: none), N·s/m
    // The sidewall size designation ("175/65 R15"); optional (empty: none). With it the loader checks
    // wheel_radius_m against the effective rolling radius the size and the static load give
    // (core/tyre_size.hpp, core/rolling_radius.hpp).
    std::string size;
};

// A differential between two outputs: an axle's left and right wheels, or two branches of the
// driveline (an AWD car's centre differential, a truck's inter-axle differential).
enum class DifferentialType { open, limited_slip, viscous, locked };

struct DifferentialSettings {
    DifferentialType type = DifferentialType::open;
    double locking_coefficient = 0.0;   // limited_slip: transferred torque / input torque, dimensionless
    double preload_nm = 0.0;            // limited_slip: locking torque with no input torque, N·m
    double viscous_nm_s_per_rad = 0.0;  // viscous: locking torque per unit speed difference, N·m·s/rad
};

// One axle: a left/right pair of wheels that are mirror images, or a single wheel on the centre
// line (a tricycle's or a motorbike-style wheel).
struct AxleSettings {
    std::string name;                 // names the axle for the driveline and anti-roll bars ("front", "rear", "tag")
    double position_x_m = 0.0;        // axle line along x in the vehicle frame, m
    int wheel_count = 2;              // 1 (on the centre line) or 2 (left and right), dimensionless
    double track_m = 0.0;             // wheel-centre to wheel-centre distance (0 with one wheel), m
    double wheel_radius_m = 0.0;      // loaded rolling radius, m
    double wheel_width_m = 0.0;       // tyre section width, m
    double wheel_mass_kg = 0.0;       // one wheel with tyre, hub and brake, kg
    double wheel_inertia_kgm2 = 0.0;  // one wheel's spin inertia about its axle, kg·m²
    double spring_rate_n_per_m = 0.0; // wheel rate of one corner, N/m
    double spring_free_length_m = 0.0; // free length of the spring (report's "original length"), m
    double damper_rate_n_s_per_m = 0.0; // wheel damping rate of one corner, N·s/m
    double bump_travel_m = 0.0;       // compression from design ride height to the bump stop, m
    double droop_travel_m = 0.0;      // extension from design ride height to the droop stop, m
    double bump_stop_rate_n_per_m = 0.0; // stiffness of the bump and droop stops, N/m
    bool steered = false;             // the driver's steering turns this axle
    // Road-wheel angle of this axle per unit of the steering's lock angle: 1 for a front axle,
    // negative for counter-phase rear steer, dimensionless
    double steering_ratio = 0.0;
    bool driven = false;              // the driveline drives this axle
    bool braked = true;               // the service brake acts on this axle's wheels
    double brake_share = 0.0;         // fraction of the full-pedal brake torque on this axle, dimensionless
    bool handbrake = false;           // the handbrake acts on this axle's wheels
    DifferentialSettings differential; // driven axles with two wheels: between left and right
    // Aerodynamic downforce at this axle as Cl·A (force = ½·rho·ClA·v², acting at the axle line, so
    // the axles' shares also set the aero pitching moment); negative is lift. Optional in the file
    // (0: none), m²
    double downforce_area_m2 = 0.0;
    // Height of this axle's roll centre above the ground at design ride height: the lateral tyre
    // forces reach the body through the linkage as if applied there, so this share of the roll
    // moment bypasses the springs. Optional (0: on the ground), two-wheel axles only, m
    double roll_centre_height_m = 0.0;
    // Side-view anti-pitch geometry: the height at which the line from this axle's contact patches
    // through the linkage's instantaneous centre crosses the vertical through the CG. The axle's
    // longitudinal tyre forces lift (or pull down) the body by F_x·h/(x_axle − x_cg); equal to the
    // CG height it is 100 % anti-dive (front) or anti-squat (rear). Optional (0: none), m
    double pitch_centre_height_m = 0.0;
    // Lateral-force compliance steer: each wheel's road-wheel angle per newton of its own lateral
    // tyre force, positive steering it away from the force (towards the outside of a turn), as a
    // tie rod and bushes give when the force acts behind the steering axis: on a front axle
    // positive adds understeer, on a rear axle oversteer. δ = −c·F_y. Optional (0: rigid), rad/N
    double compliance_steer_rad_per_n = 0.0;
    // Roll steer: each wheel's road-wheel angle per radian of the axle's suspension roll
    // (travel_right − travel_left)/track, positive steering towards the side the body rolls to
    // (the outside of a turn): on a front axle positive adds understeer, on a rear axle
    // oversteer (Gillespie's sign). δ = −ε·φ. Optional (0: none), two-wheel axles only, rad/rad
    double roll_steer_rad_per_rad = 0.0;
    std::string wheel_mesh;           // wheel mesh file (left wheel; mirrored for the right), relative to the vehicle file
    TyreSettings tyre;
};

// An anti-roll bar joins the left and right wheels of one axle.
struct AntiRollBarSettings {
    std::string axle;              // name of the axle it joins
    double rate_n_per_m = 0.0;     // force per metre of left/right travel difference, N/m
};

// A differential that joins two branches of the driveline; a branch is a driven axle or another
// inter-axle differential, by name. The one no other differential names is fed by the gearbox.
struct InterAxleDifferentialSettings {
    std::string name;
    std::string first;                 // axle or differential name
    std::string second;                // axle or differential name
    double first_torque_share = 0.5;   // share of the input torque to `first` when both turn alike, dimensionless
    DifferentialSettings coupling;
};

enum class CylinderLayout { in_line, vee, flat };
enum class Aspiration { natural, turbo, supercharged };

struct EngineSettings {
    std::vector<TorquePoint> torque_curve; // sorted by rpm
    double idle_rpm = 0.0;                 // rev/min
    // The idle controller's authority: the largest throttle it may open to hold idle (a real idle
    // air valve passes a small share of the wide-open air), so a lugged engine can stall, dimensionless
    double idle_governor_max_throttle = 0.0;
    double stall_rpm = 0.0;                // below this the engine stops firing (it stalls), rev/min
    double redline_rpm = 0.0;              // rev limiter cuts fuel here, rev/min
    double inertia_kgm2 = 0.0;             // crank, flywheel and clutch, kg·m²
    double braking_torque_nm = 0.0;        // closed-throttle drag torque at redline (linear in rpm), N·m
    int cylinders = 0;                     // for the sound of the engine
    CylinderLayout layout = CylinderLayout::in_line; // for the sound: how the cylinders are arranged
    Aspiration aspiration = Aspiration::natural;     // for the sound: turbo whistle, supercharger whine
    std::string sound;                     // recorded sample, or empty for synthesis
    double sound_rpm = 0.0;                // engine speed the sample was recorded at, rev/min (0: from its pitch)
};

struct TransmissionSettings {
    std::vector<double> gear_ratios;   // forward gears, first to top, dimensionless
    double reverse_ratio = 0.0;        // magnitude, dimensionless
    double final_drive_ratio = 0.0;    // dimensionless
    double efficiency = 0.0;           // fraction of crank torque reaching the wheels, dimensionless
    double clutch_max_torque_nm = 0.0; // clutch capacity, N·m
    double shift_time_s = 0.0;         // time the clutch is open during a shift, s
    double launch_rpm = 0.0;           // automatic clutch: fully closed at this engine speed, rev/min
    // With more than one driven axle: the tree of differentials between them.
    std::vector<InterAxleDifferentialSettings> inter_axle_differentials;
};

struct BrakeSettings {
    double max_torque_nm = 0.0;         // all braked wheels together at full pedal, N·m
    double handbrake_torque_nm = 0.0;   // all handbrake wheels together, N·m
};

// The steering system between the driver's hands and the steered wheels: what turns the road's
// forces into a torque at the steering wheel, and lets a driver steer by torque.
struct SteeringColumnSettings {
    // Steering-wheel angle from centre at full lock (half the lock-to-lock angle); over the lock
    // angle it is the overall steering ratio, rad
    double steering_wheel_lock_rad = 0.0;
    double inertia_kgm2 = 0.0;          // steering wheel, column and rack, seen at the steering wheel, kg·m²
    double damping_nm_s_per_rad = 0.0;  // viscous damping at the steering wheel, N·m·s/rad
    double friction_nm = 0.0;           // dry (Coulomb) friction at the steering wheel, N·m
    double caster_rad = 0.0;            // caster angle of the steering axis, rad
    // Caster (mechanical) trail at the ground: the contact patch's distance behind the steering
    // axis, R·tan(caster) for an axis through the wheel centre, m
    double mechanical_trail_m = 0.0;
    double kingpin_inclination_rad = 0.0; // steering axis' lean towards the car's centre, seen from the front, rad
    double scrub_radius_m = 0.0;        // steering axis to contact-patch centre at the ground, positive outboard, m
    // Share of the rack torque the power steering carries; the driver feels the rest, dimensionless
    double assist = 0.0;
    // Variable ratio (optional; 0 = the constant overall ratio steering_wheel_lock_rad /
    // lock_angle_rad). The local ratio dθ/dδ at the centre, steering-wheel rad per road-wheel rad,
    // dimensionless; the road wheels' gain dδ/dθ = 1/ratio then blends linearly to its at-lock
    // value by ratio_transition_rad and stays there, the at-lock value being the one that still
    // reaches lock_angle_rad at steering_wheel_lock_rad (so the turning circle is unchanged).
    double ratio_on_centre = 0.0;
    double ratio_transition_rad = 0.0; // steering-wheel angle where the blend ends, rad
};

struct SteeringSettings {
    double lock_angle_rad = 0.0;  // road-wheel angle of the inner front wheel at full lock, rad
    double ackermann = 0.0;       // 0 = parallel steer, 1 = full Ackermann geometry
    // Optional ([steering.column]): without it the car steers by angle only and reports no
    // steering torque.
    std::optional<SteeringColumnSettings> column;
};

// Electronic aids. Both act on the slip ratios the tyres report, against the tyre's own peak.
struct DriverAidSettings {
    bool abs = false;               // anti-lock brakes: eases each wheel's brake as it passes peak slip
    bool traction_control = false;  // cuts engine torque as the driven wheels pass peak slip
};

// Gameplay parameters (issue 10), the [gameplay] table of a vehicle file: each acts through the
// vehicle core on the same physics, and each default leaves the vehicle as its data say.
struct GameplaySettings {
    double engine_power_scale = 1.0;     // full-throttle torque × this at every engine speed, dimensionless
    double top_speed_limit_m_s = 0.0;    // a governor closes the throttle as the road speed nears this, m/s; 0: none
    double downforce_scale = 1.0;        // every axle's downforce_area_m2 × this, dimensionless
    std::vector<double> axle_grip_scale; // tyre friction × this, one per axle, front first; empty: all 1

    // The assists (docs/vehicle-format.md#gameplay). Each is a driver's input, a brake request or
    // a torque on the body, worked out by the core from what the body and wheels measured; a 0
    // switches it off. `preset` in a file fills them from the vehicle's own mass and inertia.
    double preset_blend = 0.0;               // the file's preset: 0 simulation .. 1 arcade (the values below hold it), dimensionless
    double steering_assist_speed_m_s = 0.0;  // speed at which the steering command's scale is halfway to its minimum, m/s; 0: off
    double steering_assist_min_scale = 1.0;  // the command's scale at high speed, dimensionless
    double counter_steer_gain = 0.0;         // road-wheel angle added per radian of body slip angle, rad/rad
    double stability_assist_gain_s_per_rad = 0.0; // a wheel's share of its full-pedal torque per rad/s of yaw-rate error, s/rad
    double drift_assist_max_slip_rad = 0.0;  // body slip angle the drift assist lets the car reach, rad
    double drift_assist_torque_nm_per_rad = 0.0; // yaw torque per radian of slip beyond it, N·m/rad; 0: off
    double air_control_pitch_torque_nm = 0.0; // pitch torque at full throttle (nose down) or brake (nose up) while airborne, N·m
    double air_control_roll_torque_nm = 0.0;  // roll torque at full steering (towards the steered side) while airborne, N·m
    double self_righting_torque_nm = 0.0;     // roll torque that turns a car on its roof or side back onto its wheels, N·m
    double self_righting_max_speed_m_s = 3.0; // self-righting acts only below this speed, m/s
};

// One crush zone of the body ([[crush_zones]], issue 13): the linear crush model of accident
// reconstruction (Campbell, SAE 740565; CRASH3, NHTSA 1981): while the zone is being crushed
// deeper, the force per unit width of its face is A + B·C at crush C; when it is unloaded it
// springs back elastically along a steeper line (rebound_b), so a crush leaves a residual depth
// and the car rebounds a little, as in McHenry's and Neptune's revision of CRASH3/SMAC (SAE 980029).
enum class CrushSide { front, rear, left, right, roof };
struct CrushZoneSettings {
    CrushSide side = CrushSide::front;
    double a_n_per_m = 0.0;          // Campbell A: force per unit width as crush begins, N/m
    double b_n_per_m2 = 0.0;         // Campbell B: its rise per metre of crush, N/m²
    double rebound_b_n_per_m2 = 0.0; // unloading stiffness per unit width (> B), N/m²
    double width_m = 0.0;            // width of the zone's face, m
    double max_crush_m = 0.0;        // depth of the crushable structure; beyond it the body is rigid, m
};

// Damage that matters to driving ([damage], issue 13). A wheel's hit is the impulse it takes
// from objects and other cars over one contact episode (consecutive steps of touching); a hit past
// a threshold bends its suspension, punctures its tyre or breaks its steering. The engine goes
// into limp mode, then seizes, as the front zone's permanent crush grows. Every threshold 0 turns
// its effect off; the defaults leave a car that never takes damage.
struct DamageSettings {
    double wheel_bend_impulse_n_s = 0.0;        // a hit past this bends the suspension, N·s; 0: never
    double toe_deg_per_kn_s = 0.0;              // toe offset per kN·s of the hit beyond the threshold, deg/(kN·s)
    double max_toe_deg = 0.0;                   // the bend's toe offset is capped here, deg
    double camber_deg_per_kn_s = 0.0;           // camber offset per kN·s beyond the threshold, deg/(kN·s)
    double max_camber_deg = 0.0;                // the bend's camber offset is capped here, deg
    // Camber thrust as an equivalent slip angle: camber stiffness / cornering stiffness, so a
    // camber offset γ steers the wheel's force as a toe of ratio·γ would, dimensionless.
    double camber_thrust_ratio = 0.0;
    double steering_break_impulse_n_s = 0.0;    // a steered wheel's hit past this breaks its steering arm, N·s; 0: never
    double tyre_puncture_impulse_n_s = 0.0;     // a hit past this deflates the tyre, N·s; 0: never
    double flat_tyre_grip_scale = 1.0;          // a flat tyre's friction × this, dimensionless
    double flat_tyre_rolling_resistance = 0.0;  // Crr a flat tyre adds, force / load, dimensionless
    double flat_tyre_radius_loss_m = 0.0;       // how much lower a flat tyre rolls, m
    double engine_limp_crush_m = 0.0;           // front zone's permanent crush that sends the engine into limp mode, m; 0: never
    double engine_limp_throttle = 1.0;          // the most throttle limp mode lets through, 0..1
    double engine_seize_crush_m = 0.0;          // front zone's permanent crush that stops the engine for good (until repaired), m; 0: never
};

// Towing (issue 10; docs/vehicle-format.md#towing). A trailer is a vehicle with no engine: its
// [hitch] gives the coupling head, and its axles are neither driven nor steered. A tow vehicle's
// [tow_ball] gives the ball the hitch couples to. Both points are in the vehicle's own frame, and
// vde::Simulation::attach_trailer joins them with a ball joint.
// A trailer's overrun (inertia) brake: the coupling head slides into the drawbar when the
// trailer pushes on the ball, and a lever turns that into brake force, so the trailer brakes in
// proportion to the push above a threshold, through a damper (core/overrun_brake.hpp).
struct OverrunBrakeSettings {
    double ratio = 0.0;         // brake force at the trailer's tyres per newton of push above the threshold, dimensionless
    double threshold_n = 0.0;   // push on the ball the device takes before it brakes, N
    double damper_time_s = 0.0; // the damper's lag: the brake force follows its demand as a first-order lag, s
};
struct HitchSettings {
    Vec3 position_m; // the trailer's coupling head (the ball's centre when coupled), vehicle frame, m
    std::optional<OverrunBrakeSettings> overrun_brake; // absent: the trailer brakes only by its own inputs
};
struct TowBallSettings {
    Vec3 position_m; // the tow ball's centre, vehicle frame, m
};

struct VehicleSettings {
    std::string name;
    std::string source_path; // file the settings came from (empty if built in code)

    BodySettings body;
    AeroSettings aero;
    std::vector<AxleSettings> axles; // front to rear, 2 to 5; the first is at x = 0
    std::vector<AntiRollBarSettings> anti_roll_bars;
    EngineSettings engine;
    TransmissionSettings transmission;
    BrakeSettings brakes;
    SteeringSettings steering;
    DriverAidSettings aids;
    GameplaySettings gameplay;
    std::vector<CrushZoneSettings> crush_zones; // none: a rigid body that never deforms
    DamageSettings damage;
    // Present: the vehicle is a trailer, and engine, transmission, steering and driver_aids are
    // unused (left as built; the file has none of those tables).
    std::optional<HitchSettings> hitch;
    std::optional<TowBallSettings> tow_ball; // present: the vehicle can tow a trailer

    bool is_trailer() const { return hitch.has_value(); }

    // The outermost axles, which bound the wheelbase.
    const AxleSettings& front_axle() const { return axles.front(); }
    const AxleSettings& rear_axle() const { return axles.back(); }
    AxleSettings& front_axle() { return axles.front(); }
    AxleSettings& rear_axle() { return axles.back(); }
    double wheelbase_m() const { return axles.front().position_x_m - axles.back().position_x_m; }
    // The rearmost driven axle (a rear- or four-wheel-drive car's rear axle, a front-driven car's
    // front axle). Needs a validated vehicle: at least one axle is driven.
    const AxleSettings& driven_axle() const {
        for (auto it = axles.rbegin(); it != axles.rend(); ++it)
            if (it->driven) return *it;
        return axles.back();
    }
    // The rate of the anti-roll bar on the named axle, 0 without one, N/m.
    double anti_roll_rate_n_per_m(const std::string& axle_name) const {
        for (const AntiRollBarSettings& b : anti_roll_bars)
            if (b.axle == axle_name) return b.rate_n_per_m;
        return 0.0;
    }
    int wheel_count() const {
        int n = 0;
        for (const AxleSettings& a : axles) n += a.wheel_count;
        return n;
    }
};

} // namespace vde
