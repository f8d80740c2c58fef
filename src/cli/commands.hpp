// The subcommands of the `vde` tool. Each returns the process exit code: 0 success, 1 an
// unexpected failure, 2 a problem with the user's files or arguments.
#pragma once

#include <string>
#include <vector>

namespace vde::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;

struct RunArgs {
    std::string scenario;
    std::string model = "ode";
    std::string out;  // telemetry CSV, empty for none
    bool json = false;
    bool quiet = false;
};
int run_command(const RunArgs& args);

struct CheckArgs {
    std::vector<std::string> files;
    std::string kind = "auto";
};
int check_command(const CheckArgs& args);

struct BenchArgs {
    std::string root = "."; // repository root holding vehicles/ and worlds/
    double seconds = 2.0;   // wall time per case, s
    // One case instead of the suite when any of these is given (empty / 0: the default).
    std::string world;      // default worlds/hills.toml
    std::string vehicle;    // default vehicles/corvette_c5.toml
    int cars = 0;           // default 1
    std::string solver = "dantzig";
    int threads = 1;        // T simulations at once, one per thread; reports the scaling against one
    bool json = false;
};
int bench_command(const BenchArgs& args);

struct ManeuverArgs {
    std::string name;    // one of all_maneuvers() or rollover_maneuvers()
    std::string vehicle; // vehicle file
    std::string world;   // world file, empty for the built-in test track
    std::string model = "ode";
    double skidpad_diameter_m = 91.44; // the skidpad's circle, m
    double skidpad_max_g = 1.6;        // where the skidpad's ramp ends, g
    double understeer_radius_m = 100.0; // the understeer maneuver's circle, m
    double barrier_speed_kmh = 56.0;   // the barrier's impact speed, km/h
    std::string trailer; // snaking: the trailer's vehicle file
    bool json = false;
    bool quiet = false;
};
int maneuver_command(const ManeuverArgs& args);

struct ValidateArgs {
    std::string targets = "docs/published-figures.toml"; // the published figures and their cars
    std::string out = "docs/validation.md";
    std::string model = "ode";
    bool quiet = false;
};
int validate_command(const ValidateArgs& args);

struct CompareArgs {
    std::string target;  // a maneuver name (suspension, launch, ..., all) or a scenario file
    std::string vehicle; // vehicle file (for a scenario: replaces the scenario's own)
    std::string out_dir; // where the SVG plots go; empty: <doc's folder>/img, or compare-out
    std::string doc;     // Markdown report to write, empty for none
    bool strict = false; // exit 1 when any check fails
    bool quiet = false;
};
int compare_command(const CompareArgs& args, const std::string& command_line);

struct SweepArgs {
    std::string sweep;   // sweep file
    int jobs = 0;        // worker threads; 0: one per hardware thread
    std::string out;     // results CSV (the JSON beside it); empty: <sweep file stem>.csv
    bool fresh = false;  // forget the journal and run every point again
    bool quiet = false;
    std::string dask;    // a Dask scheduler's address: run there, through python3 -m vde (empty: here)
    int chunk_size = 0;  // points per Dask task; 0: the Python runner's default
};
int sweep_command(const SweepArgs& args);

struct RaceArgs {
    std::string world;                // world file
    std::string track;                // track file (closed), docs/ai.md
    std::string road;                 // or a closed [[roads]] entry of the world, by name
    std::vector<std::string> vehicles; // the grid, pole first
    int laps = 3;
    double limit_fraction = 0.8;      // share of the friction limit the drivers use, dimensionless
    double skill = 0.7;               // 0..1, dimensionless
    double aggression = 0.5;          // 0..1, dimensionless
    double max_time_s = 0.0;          // 0: from the track length and laps, s
    bool json = false;
};
int race_command(const RaceArgs& args);

// "vde: error: <message>" on stderr.
void print_error(const std::string& message);

} // namespace vde::cli
