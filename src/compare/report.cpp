// The comparison report: its rows and checks, the experiment list, and the table and Markdown.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "compare/experiments.hpp"

namespace vde {

namespace {
std::optional<double> difference(std::optional<double> value, std::optional<double> reference, bool relative) {
    if (!value || !reference) return std::nullopt;
    if (!relative) return *value - *reference;
    if (*reference == 0.0) return std::nullopt;
    return (*value - *reference) / std::abs(*reference);
}
} // namespace

std::optional<double> CompareRow::ode_difference() const {
    switch (check) {
    case CompareCheck::ode_vs_closed:
    case CompareCheck::both_vs_closed: return difference(ode, closed_form, relative);
    case CompareCheck::ode_vs_analytic: return difference(ode, analytic, relative);
    default: return std::nullopt;
    }
}

std::optional<double> CompareRow::analytic_difference() const {
    switch (check) {
    case CompareCheck::analytic_vs_closed:
    case CompareCheck::both_vs_closed: return difference(analytic, closed_form, relative);
    default: return std::nullopt;
    }
}

std::optional<bool> CompareRow::passed() const {
    if (check == CompareCheck::none) return std::nullopt;
    const std::optional<double> a = ode_difference(), b = analytic_difference();
    const bool needs_ode = check != CompareCheck::analytic_vs_closed;
    const bool needs_analytic = check == CompareCheck::analytic_vs_closed || check == CompareCheck::both_vs_closed;
    if ((needs_ode && !a) || (needs_analytic && !b)) return false; // a value the check needs is missing
    bool ok = true;
    if (a) ok = ok && std::abs(*a) <= band;
    if (b) ok = ok && std::abs(*b) <= band;
    return ok;
}

int CompareReport::checks() const {
    int n = 0;
    for (const CompareRow& r : rows) n += r.passed().has_value();
    return n;
}

int CompareReport::failures() const {
    int n = 0;
    for (const CompareRow& r : rows) n += r.passed() == std::optional<bool>(false);
    return n;
}

namespace compare {

CompareRow& Context::row(const std::string& quantity, std::optional<double> ode, std::optional<double> analytic,
                         std::optional<double> closed, CompareCheck check, double band, bool relative,
                         const std::string& note) {
    CompareRow r;
    r.experiment = experiment_;
    r.quantity = quantity;
    r.ode = ode;
    r.analytic = analytic;
    r.closed_form = closed;
    r.check = check;
    r.band = band;
    r.relative = relative;
    r.note = note;
    report_.rows.push_back(r);
    return report_.rows.back();
}

void Context::plot(const Plot& p, const std::string& file) {
    if (!options.plot_dir.empty()) {
        std::filesystem::create_directories(options.plot_dir);
        write_svg(p, (std::filesystem::path(options.plot_dir) / file).string());
    }
    report_.plots.push_back({experiment_, file, p.title});
}

void Context::explain(const std::string& text) { report_.explanations.emplace_back(experiment_, text); }

} // namespace compare

namespace {
struct Experiment {
    const char* name;
    const char* title;
    void (*run)(compare::Context&);
};

const std::vector<Experiment>& experiments() {
    static const std::vector<Experiment> list = {
        {"suspension", "1 suspension", compare::suspension_experiment},
        {"launch", "2 launch", compare::launch_experiment},
        {"braking", "3 braking", compare::braking_experiment},
        {"weight_transfer", "4 weight transfer", compare::weight_transfer_experiment},
        {"top_speed", "5 top speed", compare::top_speed_experiment},
        {"turning_circle", "6 turning circle", compare::turning_circle_experiment},
        {"slope", "7 slope", compare::slope_experiment},
        {"cornering", "8 cornering", compare::cornering_experiment},
        {"understeer", "9 understeer", compare::understeer_experiment},
    };
    return list;
}
} // namespace

const std::vector<std::string>& compare_maneuvers() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const Experiment& e : experiments()) n.emplace_back(e.name);
        return n;
    }();
    return names;
}

CompareReport compare_maneuver(const std::string& name, const VehicleSettings& vehicle, const CompareOptions& options) {
    CompareReport report;
    report.vehicle_name = vehicle.name;
    bool found = false;
    for (const Experiment& e : experiments()) {
        if (name != "all" && name != e.name) continue;
        found = true;
        compare::Context c(vehicle, options, report, e.title);
        e.run(c);
    }
    if (!found) {
        std::string list;
        for (const std::string& n : compare_maneuvers()) list += (list.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown maneuver \"" + name + "\": expected all, " + list + " or a scenario file");
    }
    return report;
}

namespace {
std::string fmt(std::optional<double> v) {
    if (!v) return "-";
    char buf[32];
    const double a = std::abs(*v);
    if (a != 0.0 && (a >= 1e5 || a < 1e-3)) std::snprintf(buf, sizeof buf, "%.4g", *v);
    else if (a >= 100.0) std::snprintf(buf, sizeof buf, "%.1f", *v);
    else if (a >= 10.0) std::snprintf(buf, sizeof buf, "%.2f", *v);
    else std::snprintf(buf, sizeof buf, "%.3f", *v);
    return buf;
}

std::string fmt_diff(std::optional<double> d, bool relative) {
    if (!d) return "";
    char buf[32];
    if (relative) std::snprintf(buf, sizeof buf, "%+.2f %%", 100.0 * *d);
    else std::snprintf(buf, sizeof buf, "%+.3g", *d);
    return buf;
}

std::string difference_text(const CompareRow& r) {
    if (r.check == CompareCheck::none) {
        // Informational: still say how far apart the models are, when both have a value.
        if (!r.ode || !r.analytic || *r.analytic == 0.0) return "";
        return "(ODE−an. " + fmt_diff((*r.ode - *r.analytic) / std::abs(*r.analytic), true) + ")";
    }
    const std::string a = fmt_diff(r.ode_difference(), r.relative), b = fmt_diff(r.analytic_difference(), r.relative);
    if (!a.empty() && !b.empty()) return "ODE " + a + ", an. " + b;
    if (!a.empty()) return r.check == CompareCheck::ode_vs_analytic ? "ODE−an. " + a : "ODE " + a;
    if (!b.empty()) return "an. " + b;
    return "";
}

std::string band_text(const CompareRow& r) {
    if (r.check == CompareCheck::none) return "info";
    const char* who = "";
    switch (r.check) {
    case CompareCheck::ode_vs_closed: who = "ODE~CF"; break;
    case CompareCheck::analytic_vs_closed: who = "an.~CF"; break;
    case CompareCheck::both_vs_closed: who = "both~CF"; break;
    case CompareCheck::ode_vs_analytic: who = "ODE~an."; break;
    default: break;
    }
    char buf[48];
    if (r.relative) std::snprintf(buf, sizeof buf, "%s ±%g %%", who, 100.0 * r.band);
    else std::snprintf(buf, sizeof buf, "%s ±%g", who, r.band);
    return buf;
}

std::string verdict_text(const CompareRow& r) {
    const std::optional<bool> p = r.passed();
    if (!p) return "-";
    return *p ? "pass" : "FAIL";
}

std::string pad(const std::string& s, std::size_t width) {
    // Width in code points, so that ± and − line up.
    std::size_t cps = 0;
    for (unsigned char c : s) cps += (c & 0xC0) != 0x80;
    return s + std::string(width > cps ? width - cps : 0, ' ');
}
} // namespace

std::string format_compare_table(const CompareReport& report) {
    std::vector<std::vector<std::string>> cells;
    cells.push_back({"experiment", "quantity", "ODE", "analytic", "closed form", "difference", "band", "result"});
    for (const CompareRow& r : report.rows)
        cells.push_back({r.experiment, r.quantity, fmt(r.ode), fmt(r.analytic), fmt(r.closed_form), difference_text(r),
                         band_text(r), verdict_text(r)});
    std::vector<std::size_t> width(cells[0].size(), 0);
    for (const auto& row : cells)
        for (std::size_t i = 0; i < row.size(); ++i) {
            std::size_t cps = 0;
            for (unsigned char c : row[i]) cps += (c & 0xC0) != 0x80;
            width[i] = std::max(width[i], cps);
        }
    std::ostringstream o;
    for (const auto& row : cells) {
        std::string line;
        for (std::size_t i = 0; i < row.size(); ++i) line += pad(row[i], width[i] + (i + 1 < row.size() ? 2 : 0));
        while (!line.empty() && line.back() == ' ') line.pop_back();
        o << line << '\n';
    }
    o << report.checks() - report.failures() << " of " << report.checks() << " checks pass";
    if (report.failures() > 0) o << ", " << report.failures() << " fail";
    o << " (" << report.rows.size() - static_cast<std::size_t>(report.checks()) << " informational rows)\n";
    return o.str();
}

std::string compare_markdown(const CompareReport& report, const std::string& image_prefix, const std::string& command) {
    std::ostringstream o;
    o << "# ODE car against the analytic model and theory\n\n";
    o << "Generated by `" << command << "` for " << report.vehicle_name
      << ". Do not edit by hand: change the code or the vehicle file and regenerate. The models and their "
         "integrators are described in [analytic-model.md](analytic-model.md) and [physics.md](physics.md).\n\n";
    o << "Columns: **ODE** is the rigid-body car (`--model ode`), **analytic** the report's model (`--model analytic`), "
         "**closed form** the textbook value from the vehicle file alone. **difference** is each checked value less its "
         "reference; **band** names which values must agree (CF = closed form) and how closely; rows marked *info* are "
         "shown because the values are expected to part, and the explanations below say why.\n\n";
    o << "**Which closed forms are independent.** The tyre and engine numbers every closed form uses (load "
         "sensitivity, rolling resistance, slip and cornering stiffness, the full-load torque curve) are read from the "
         "vehicle file by the references' own formulas (`src/compare/reference_formulas.hpp`), not through "
         "`core::TyreCurve` or `core::Engine`, so an error there shows as a difference. Not independent: the static "
         "axle loads and masses (from the analytic model's `make_car_geometry`), the steered wheels' angles in the "
         "cornering and turning-circle experiments (from the vehicle core's Ackermann geometry), and the suspension "
         "rig's step response (the quarter-car rig).\n\n";
    o << "**" << report.checks() - report.failures() << " of " << report.checks() << " checks pass.**\n\n";
    std::string current;
    auto table_head = [&] {
        o << "| quantity | ODE | analytic | closed form | difference | band | result | note |\n";
        o << "|---|---:|---:|---:|---|---|---|---|\n";
    };
    std::map<std::string, std::vector<const ComparePlot*>> plots;
    for (const ComparePlot& p : report.plots) plots[p.experiment].push_back(&p);
    std::map<std::string, std::vector<std::string>> texts;
    for (const auto& [e, t] : report.explanations) texts[e].push_back(t);
    auto close_section = [&](const std::string& e) {
        if (e.empty()) return;
        o << '\n';
        for (const std::string& t : texts[e]) o << t << "\n\n";
        for (const ComparePlot* p : plots[e]) o << "![" << p->title << "](" << image_prefix << p->file << ")\n\n";
    };
    for (const CompareRow& r : report.rows) {
        if (r.experiment != current) {
            close_section(current);
            current = r.experiment;
            o << "## " << current << "\n\n";
            table_head();
        }
        std::string verdict = verdict_text(r);
        if (verdict == "-") verdict = "info";
        if (verdict == "FAIL") verdict = "**FAIL**";
        o << "| " << r.quantity << " | " << fmt(r.ode) << " | " << fmt(r.analytic) << " | " << fmt(r.closed_form) << " | "
          << difference_text(r) << " | " << (r.check == CompareCheck::none ? std::string("—") : band_text(r)) << " | "
          << verdict << " | " << r.note << " |\n";
    }
    close_section(current);
    return o.str();
}

} // namespace vde
