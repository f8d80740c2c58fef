// Which collisions make an impact sound, and how loud: the simulation reports every contact of a
// car's body or wheels with anything but the road, every step, so a car leaning on a wall or a
// wheel resting on a kerb would sound 500 times a second. A contact sounds when it strikes (it
// began, or it closes faster than a resting contact does) hard enough to hear, and then not
// again for the same pair of parts until its cooldown has passed.
#pragma once

#include <map>
#include <optional>
#include <tuple>

#include "vde/simulation.hpp"

namespace vde::audio {

struct ImpactTriggerSettings {
    double min_impulse_n_s = 2.0;  // softer than this is not heard (a 3 kg cone nudged at 0.7 m/s), N·s
    double min_speed_m_s = 0.25;   // approach speed along the normal below which a contact is resting, m/s
    double cooldown_s = 0.3;       // the same pair of parts sounds at most this often, s
    // Gain 1 at this impulse (a car into a wall at about 2 m/s), and sqrt(impulse / it) below:
    // the sound's energy grows with the impulse, as the energy of an impact does with its speed.
    double full_gain_impulse_n_s = 3000.0;
};

struct Impact {
    vde::Vec3 point_m;         // world frame, m
    double gain = 0.0;         // linear, (0, 1]
    double impulse_n_s = 0.0;  // what it came from, N·s
    unsigned variant = 0;      // which of the recorded-in-code clips, by the pair, so two pairs differ
};

class ImpactTrigger {
public:
    explicit ImpactTrigger(const ImpactTriggerSettings& settings = {}) : settings_(settings) {}

    // One event of the step that ended at time_s (simulation time, s); an Impact to play, or none.
    std::optional<Impact> consider(const vde::CollisionEvent& event, double time_s);

    double gain_for(double impulse_n_s) const;
    const ImpactTriggerSettings& settings() const { return settings_; }

private:
    // vehicle, its part, the other kind, its id, its part
    using Pair = std::tuple<int, int, int, int, int>;
    ImpactTriggerSettings settings_;
    std::map<Pair, double> last_sounded_s_;
};

} // namespace vde::audio
