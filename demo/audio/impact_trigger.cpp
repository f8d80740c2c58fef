#include "audio/impact_trigger.hpp"

#include <algorithm>
#include <cmath>

namespace vde::audio {

double ImpactTrigger::gain_for(double impulse_n_s) const {
    return std::clamp(std::sqrt(std::max(impulse_n_s, 0.0) / settings_.full_gain_impulse_n_s), 0.0, 1.0);
}

std::optional<Impact> ImpactTrigger::consider(const vde::CollisionEvent& e, double time_s) {
    if (e.impulse_n_s < settings_.min_impulse_n_s) return std::nullopt;
    if (e.relative_speed_m_s < settings_.min_speed_m_s) return std::nullopt; // resting, or sliding along
    const Pair pair{e.vehicle, e.vehicle_part, static_cast<int>(e.other), e.other_id, e.other_part};
    const auto it = last_sounded_s_.find(pair);
    if (it != last_sounded_s_.end() && time_s - it->second < settings_.cooldown_s) return std::nullopt;
    last_sounded_s_[pair] = time_s;
    Impact i;
    i.point_m = e.point_m;
    i.impulse_n_s = e.impulse_n_s;
    i.gain = gain_for(e.impulse_n_s);
    i.variant = static_cast<unsigned>(std::abs(e.other_id * 7 + e.vehicle_part * 3 + static_cast<int>(e.other)));
    return i;
}

} // namespace vde::audio
