// The ODE car against the report's analytic model and against closed-form theory, side by side.
//
//   vde::CompareOptions opt;
//   opt.plot_dir = "docs/img";
//   vde::CompareReport r = vde::compare_maneuver("all", vde::load_vehicle("vehicles/corvette_c5.toml"), opt);
//   std::cout << vde::format_compare_table(r);
//
// Each row is one quantity from one experiment with up to three values (ODE, analytic, closed
// form) and a check: which two of them theory says must agree, and how closely. Rows whose
// values theory does not expect to agree are informational and carry a note saying why.
// docs/comparison.md is generated from a report (`vde compare all ... --doc docs/comparison.md`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vde/scenario.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/world_settings.hpp"

namespace vde {

// Which values of a row must agree.
enum class CompareCheck {
    none,               // informational: the values are shown, nothing is asserted
    ode_vs_closed,      // the ODE value against the closed form
    analytic_vs_closed, // the analytic value against the closed form
    both_vs_closed,     // each model against the closed form
    ode_vs_analytic,    // the two models against each other (no closed form exists)
};

struct CompareRow {
    std::string experiment; // e.g. "1 suspension"
    std::string quantity;   // what, with its unit, e.g. "FL static sag (mm)"
    std::optional<double> ode;
    std::optional<double> analytic;
    std::optional<double> closed_form;
    CompareCheck check = CompareCheck::none;
    double band = 0.0;      // the allowed |difference|: a fraction of the reference, or absolute
    bool relative = true;   // band is relative to the reference value (else in the row's unit)
    std::string note;       // why the values agree or part

    // Differences the check looks at: (ODE or analytic) − reference, relative or absolute as the
    // band is. Empty where the check does not use that value.
    std::optional<double> ode_difference() const;
    std::optional<double> analytic_difference() const;
    // true/false for a checked row; nothing for an informational one (or a missing value).
    std::optional<bool> passed() const;
};

struct ComparePlot {
    std::string experiment;
    std::string file;  // file name, within CompareOptions::plot_dir
    std::string title;
};

struct CompareReport {
    std::string vehicle_name;
    std::vector<CompareRow> rows;
    std::vector<ComparePlot> plots;
    // Per experiment, the explanation of what disagrees and why (paragraphs for the docs).
    std::vector<std::pair<std::string, std::string>> explanations;

    int checks() const;  // rows with a verdict
    int failures() const;
};

struct CompareOptions {
    std::string plot_dir; // SVG plots are written here (created if missing); empty: no plots
};

// The experiments, in order: suspension, launch, braking, weight_transfer, top_speed,
// turning_circle, slope, cornering, understeer. "all" runs every one.
const std::vector<std::string>& compare_maneuvers();

// Runs one experiment (or "all") with both models on the vehicle. Throws std::invalid_argument
// for an unknown name.
CompareReport compare_maneuver(const std::string& name, const VehicleSettings& vehicle, const CompareOptions& options = {});

// Plays a scenario with both models and compares what its summary reports (no closed forms).
CompareReport compare_scenario(const Scenario& scenario, const VehicleSettings& vehicle, const WorldSettings& world,
                               const CompareOptions& options = {});

// The table as aligned plain text, one line per row, and a summary line of checks and failures.
std::string format_compare_table(const CompareReport& report);

// docs/comparison.md: the command that made it, the table, the plots (linked as
// image_prefix + file) and the explanations.
std::string compare_markdown(const CompareReport& report, const std::string& image_prefix, const std::string& command);

} // namespace vde
