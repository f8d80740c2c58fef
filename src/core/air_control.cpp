#include "core/air_control.hpp"

namespace vde::core {

void AirControl::update(double dt_s, std::span<const double> load) {
    for (double f : load)
        if (f > 0.0) {
            airborne_s_ = 0.0;
            return;
        }
    airborne_s_ += dt_s;
}

Vec3 AirControl::torque_nm(const DriverInputs& in) const {
    if (!active() || !airborne()) return {};
    return {-roll_nm_ * in.steering, pitch_nm_ * (in.throttle - in.brake), 0.0};
}

} // namespace vde::core
