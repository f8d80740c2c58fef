// Compliance steer and roll steer: what the suspension's elasticity and kinematics add to each
// wheel's road-wheel angle beyond the steering linkage's. Per axle, from the file
// (AxleSettings::compliance_steer_rad_per_n, roll_steer_rad_per_rad):
//
//     δ_wheel += −c·F_y − ε·φ_axle,    φ_axle = (travel_right − travel_left) / track
//
// F_y the wheel's own lateral tyre force (positive left) and φ_axle the axle's suspension roll
// (positive right side down, ISO 8855), both of the last step, as both car models report them in
// their WheelSamples. Positive c and ε steer the wheel towards the outside of a turn.
//
// In a steady turn on a two-axle car this adds to the understeer gradient (rad per unit of a_y/g)
//
//     ΔK = c_f·W_f/n_f − c_r·W_r/n_r + (ε_f − ε_r)·dφ/d(a_y/g)
//
// W the axle's static load, n its wheel count (each wheel steers by its own share of the axle's
// force), from the bicycle model's steady state δ = L/R + α_f − α_r − (δ_c,f − δ_c,r)
// (Gillespie, Fundamentals of Vehicle Dynamics, ch. 6, "compliance steer" and "roll steer").
#pragma once

#include <span>
#include <vector>

#include "core/vehicle_core.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

class ComplianceSteer {
public:
    explicit ComplianceSteer(const VehicleSettings& settings);

    // False when every axle has both coefficients 0: the car steers exactly by its linkage.
    bool active() const { return active_; }
    // Each wheel's added road-wheel angle (rad, positive left) from the last step's samples, in
    // wheel_list() order; writes zeros when inactive.
    void angles(std::span<const WheelSample> samples, std::span<double> out_rad) const;

private:
    struct Wheel {
        int partner = -1;          // the other wheel of its axle, −1 for a single wheel
        int side = 0;              // +1 left, −1 right, 0 centre line
        double compliance = 0.0;   // rad/N
        double roll_steer = 0.0;   // rad/rad
        double track_m = 0.0;
    };
    std::vector<Wheel> wheels_;
    bool active_ = false;
};

} // namespace vde::core
