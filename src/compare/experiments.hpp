// The comparison experiments. Each runs both models on one vehicle, adds its rows, plots and
// explanation to the report through a Context.
#pragma once

#include <optional>
#include <string>

#include "compare/svg_plot.hpp"
#include "vde/compare.hpp"

namespace vde::compare {

class Context {
public:
    Context(const VehicleSettings& vehicle, const CompareOptions& options, CompareReport& report, std::string experiment)
        : vehicle(vehicle), options(options), report_(report), experiment_(std::move(experiment)) {}

    const VehicleSettings& vehicle;
    const CompareOptions& options;

    CompareRow& row(const std::string& quantity, std::optional<double> ode, std::optional<double> analytic,
                    std::optional<double> closed, CompareCheck check, double band, bool relative, const std::string& note);
    // Writes the plot as <plot_dir>/<file> (when plots are wanted) and lists it in the report.
    void plot(const Plot& plot, const std::string& file);
    void explain(const std::string& text);

private:
    CompareReport& report_;
    std::string experiment_;
};

void suspension_experiment(Context& c);
void launch_experiment(Context& c);
void braking_experiment(Context& c);
void weight_transfer_experiment(Context& c);
void top_speed_experiment(Context& c);
void turning_circle_experiment(Context& c);
void slope_experiment(Context& c);
void cornering_experiment(Context& c);
void understeer_experiment(Context& c);

// The linear bicycle model's understeer gradient from the vehicle file's own numbers
// (exp_understeer.cpp): static axle loads, the tyres' cornering stiffness, compliance and roll
// steer. K in rad per m/s² and in °/g (standard gravity); g: the weight's gravity, m/s².
struct BicycleUndersteer {
    double k_rad_per_m_s2 = 0.0;
    double k_deg_per_g = 0.0;
    double front_load_n = 0.0, rear_load_n = 0.0; // static, N
};
BicycleUndersteer bicycle_understeer(const VehicleSettings& v, double g, double roll_gradient_rad_per_m_s2);
// Body roll per lateral acceleration of a car rigid in roll about its roll axis, rad per m/s².
double bicycle_roll_gradient_rad_per_m_s2(const VehicleSettings& v);
// r/δ = u/(L + K·u²), 1/s.
double bicycle_yaw_gain_per_s(const VehicleSettings& v, double k_rad_per_m_s2, double speed_m_s);

} // namespace vde::compare
