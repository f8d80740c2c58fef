#include "core/compliance_steer.hpp"

#include "core/wheel_list.hpp"

namespace vde::core {

ComplianceSteer::ComplianceSteer(const VehicleSettings& settings) {
    const std::vector<WheelInfo> list = wheel_list(settings);
    wheels_.resize(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        const AxleSettings& a = settings.axles[static_cast<std::size_t>(list[i].axle)];
        Wheel& w = wheels_[i];
        w.side = list[i].side;
        w.compliance = a.compliance_steer_rad_per_n;
        w.roll_steer = a.roll_steer_rad_per_rad;
        w.track_m = a.track_m;
        for (std::size_t j = 0; j < list.size(); ++j)
            if (j != i && list[j].axle == list[i].axle) w.partner = static_cast<int>(j);
        active_ = active_ || w.compliance != 0.0 || w.roll_steer != 0.0;
    }
}

void ComplianceSteer::angles(std::span<const WheelSample> samples, std::span<double> out) const {
    for (std::size_t i = 0; i < wheels_.size(); ++i) {
        const Wheel& w = wheels_[i];
        out[i] = 0.0;
        if (!active_) continue;
        out[i] = -w.compliance * samples[i].lateral_force_n;
        if (w.partner >= 0 && w.roll_steer != 0.0 && w.track_m > 0.0) {
            // Compression of the right wheel less the left's, over the track: the axle's roll.
            const double own = samples[i].travel_m, other = samples[static_cast<std::size_t>(w.partner)].travel_m;
            const double right_minus_left = w.side > 0 ? other - own : own - other;
            out[i] -= w.roll_steer * right_minus_left / w.track_m;
        }
    }
}

} // namespace vde::core
