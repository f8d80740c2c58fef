#include "core/powertrain.hpp"

#include <algorithm>
#include <cmath>

namespace vde::core {

namespace {
// Time constant of the road-load estimate the automatic box shifts on, s.
constexpr double shift_filter_s = 0.5;

// The radius the road load is judged on: that of the axle with the largest share of the drive
// (the rearmost of equals).
double drive_radius(const VehicleSettings& s, const std::vector<WheelInfo>& wheels, const WheelArray& share) {
    std::vector<double> axle_share(s.axles.size(), 0.0);
    for (std::size_t w = 0; w < wheels.size(); ++w) axle_share[wheels[w].axle] += share[w];
    std::size_t best = 0;
    for (std::size_t k = 0; k < axle_share.size(); ++k)
        if (axle_share[k] >= axle_share[best]) best = k;
    return s.axles[best].wheel_radius_m;
}
} // namespace

Powertrain::Powertrain(const VehicleSettings& settings, const WheelArray& wheel_inertia, double step_s)
    : settings_(&settings), engine_(settings.engine, settings.gameplay.engine_power_scale), gearbox_(settings.transmission), inertia_(wheel_inertia),
      driveline_(settings, wheel_list(settings), wheel_inertia, step_s), torque_(wheel_inertia.size(), 0.0),
      drive_radius_m_(drive_radius(settings, wheel_list(settings), driveline_.share())),
      engine_omega_(engine_.idle_omega()) {}

double Powertrain::propshaft_omega(const WheelArray& omega) const { return driveline_.shaft_omega(omega); }

double Powertrain::input_inertia(double ratio) const {
    const WheelArray& share = driveline_.share();
    double compliance = 0.0;
    for (std::size_t i = 0; i < share.size(); ++i) compliance += share[i] * share[i] / inertia_[i];
    return 1.0 / (ratio * ratio * settings_->transmission.efficiency * compliance);
}

void Powertrain::match_engine_to_wheels(const WheelArray& omega) {
    const double ratio = gearbox_.overall_ratio(gearbox_.gear());
    engine_omega_ = std::max(engine_.idle_omega(), std::abs(ratio * propshaft_omega(omega)));
}

double Powertrain::road_load_nm() const {
    // What the road takes at the driven wheels: the drive torque less what went into
    // accelerating the car (its mass seen through the driven wheels' radius, plus all wheels'
    // spin inertia).
    const double r = drive_radius_m_;
    double inertia = settings_->body.curb_mass_kg * r * r;
    for (double i : inertia_) inertia += i;
    return wheel_torque_filtered_ - inertia * accel_filtered_ / r;
}

const WheelArray& Powertrain::step(double dt_s, const DriverInputs& in, const WheelArray& omega, double car_accel_m_s2,
                                   double pedal) {
    // A slow filter: the shift decision needs the trend, not the tyre's step-to-step ripple. While
    // the limiter has cut the fuel the wheels get no drive and the car slows: that says nothing
    // about the road, so the estimate holds what it learnt with fuel on.
    if (!engine_.limiter_active()) {
        const double blend = std::min(1.0, dt_s / shift_filter_s);
        accel_filtered_ += blend * (car_accel_m_s2 - accel_filtered_);
        wheel_torque_filtered_ += blend * (last_wheel_torque_ - wheel_torque_filtered_);
    }
    if (in.automatic) {
        // Drive (any forward gear asked) lets the box choose; reverse and neutral pass through.
        int wanted = in.gear;
        if (in.gear > 0) {
            wanted = gearbox_.gear() > 0 ? gearbox_.gear() : 1;
            if (gearbox_.gear() > 0 && !gearbox_.shifting())
                wanted = gearbox_.automatic_choice(engine_, engine_omega_, pedal, road_load_nm());
        }
        gearbox_.request(wanted);
    } else {
        gearbox_.request(in.gear);
    }
    gearbox_.advance(dt_s);

    const double ratio = gearbox_.overall_ratio(gearbox_.gear());
    const bool connected = ratio != 0.0 && !gearbox_.shifting();
    // A driver lifts during a shift; the engine would otherwise flare to the limiter.
    const double throttle = gearbox_.shifting() ? 0.0 : in.throttle;
    engine_torque_ = engine_.torque(engine_omega_, throttle);

    // Engagement: the pedal, and, with the automatic clutch, a centrifugal-style law that is
    // open at idle and closed by launch speed, so the car pulls away without stalling and the
    // engine is never dragged below idle.
    engagement_ = std::clamp(1.0 - in.clutch, 0.0, 1.0);
    if (in.auto_clutch) {
        const double idle = engine_.idle_omega();
        const double launch = rpm_to_rad_s(settings_->transmission.launch_rpm);
        engagement_ *= std::clamp((engine_omega_ - idle) / (launch - idle), 0.0, 1.0);
    }
    if (!connected) engagement_ = 0.0;

    clutch_torque_ = 0.0;
    double shaft = 0.0;
    if (connected && engagement_ > 0.0) {
        const double input_omega = ratio * propshaft_omega(omega);
        const double capacity = engagement_ * settings_->transmission.clutch_max_torque_nm;
        clutch_torque_ = clutch_.torque(dt_s, engine_omega_, engine_.inertia(), engine_torque_, input_omega,
                                        input_inertia(ratio), capacity);
        // Losses always take power away: the wheels get less when driven, and the crank gets
        // less when the wheels drive it.
        const double eta = settings_->transmission.efficiency;
        const bool driving = clutch_torque_ * input_omega >= 0.0;
        shaft = clutch_torque_ * ratio * (driving ? eta : 1.0 / eta);
    } else {
        clutch_.disengage();
    }
    // Also with no drive: a locked or viscous coupling still ties its sides together.
    driveline_.split(shaft, omega, dt_s, torque_);
    last_wheel_torque_ = 0.0;
    for (double t : torque_) last_wheel_torque_ += t;
    engine_omega_ = std::max(0.0, engine_omega_ + dt_s * (engine_torque_ - clutch_torque_) / engine_.inertia());
    if (engine_.running() && (seized_ || engine_omega_ < engine_.stall_omega())) engine_.stall();
    // The starter cranks a declutched engine; it fires from cranking speed and the governor takes
    // it up to idle.
    const bool declutched = !connected || in.clutch > 0.9;
    if (!engine_.running() && in.starter && declutched && !seized_) {
        engine_.restart();
        engine_omega_ = std::max(engine_omega_, engine_.stall_omega());
    }
    return torque_;
}

} // namespace vde::core
