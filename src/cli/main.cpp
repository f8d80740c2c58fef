// vde: runs scenarios and checks files. Sees only the public headers.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "output_guard.hpp"
#include "vde/errors.hpp"

namespace vde::cli {

void print_error(const std::string& message) { std::cerr << "vde: error: " << message << std::endl; }

} // namespace vde::cli

namespace {

int run_tool(int argc, char** argv) {
    using namespace vde::cli;
    CLI::App app{"vde: the Vehicle Dynamics Engine. Runs driving scenarios on the ODE car model and\n"
                 "checks vehicle, world and scenario files.",
                 "vde"};
    app.require_subcommand(1);
    app.footer("Exit status: 0 success, 1 unexpected failure, 2 bad file or arguments.");

    RunArgs run;
    CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario: live status on stderr, summary on stdout");
    run_cmd->add_option("scenario", run.scenario, "Scenario file (scenarios/*.toml)")->required();
    run_cmd->add_option("--model", run.model, "Car model: ode or analytic (docs/analytic-model.md)")->capture_default_str();
    run_cmd->add_option("--out", run.out, "Write telemetry CSV to this file");
    run_cmd->add_flag("--json", run.json, "Print the summary as one JSON object");
    run_cmd->add_flag("--quiet,-q", run.quiet, "No live status line");

    CheckArgs check;
    CLI::App* check_cmd = app.add_subcommand("check", "Load vehicle, world or scenario files and report OK or the first error");
    check_cmd->add_option("files", check.files, "Files to check")->required();
    check_cmd->add_option("--kind", check.kind, "auto (guess from the contents), vehicle, world or scenario")
        ->check(CLI::IsMember({"auto", "vehicle", "world", "scenario"}))
        ->capture_default_str();

    BenchArgs bench;
    CLI::App* bench_cmd = app.add_subcommand("bench", "Time a physics step on the shipped data against the speed goals");
    bench_cmd->add_option("--root", bench.root, "Repository root (holds vehicles/ and worlds/)")->capture_default_str();
    bench_cmd->add_option("--seconds", bench.seconds, "Wall time per case, s")->check(CLI::PositiveNumber)->capture_default_str();
    bench_cmd->add_option("--world", bench.world, "Time one case on this world (default worlds/hills.toml)");
    bench_cmd->add_option("--vehicle", bench.vehicle, "Time one case with this vehicle (default vehicles/corvette_c5.toml)");
    bench_cmd->add_option("--cars", bench.cars, "Time one case with this many cars (default 1)")->check(CLI::Range(1, 1024));
    bench_cmd->add_option("--solver", bench.solver, "dantzig or quickstep")
        ->check(CLI::IsMember({"dantzig", "quickstep"}))
        ->capture_default_str();
    bench_cmd->add_option("--threads", bench.threads, "Also run this many simulations at once, one per thread, and report the scaling")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    bench_cmd->add_flag("--json", bench.json, "One case's result as JSON");

    ManeuverArgs maneuver;
    CLI::App* maneuver_cmd = app.add_subcommand("maneuver", "Run a standard maneuver (docs/maneuvers.md) and print its metrics");
    maneuver_cmd->add_option("name", maneuver.name, "accel, topspeed, brake, skidpad, coastdown, stepsteer, lanechange, tilttable, jturn, barrier, snaking, understeer or gearspeeds")
        ->required();
    maneuver_cmd->add_option("--vehicle", maneuver.vehicle, "Vehicle file (vehicles/*.toml)")->required();
    maneuver_cmd->add_option("--world", maneuver.world, "World file (default: a flat, dry test track in ISA air)");
    maneuver_cmd->add_option("--model", maneuver.model, "Car model: ode or analytic")->capture_default_str();
    maneuver_cmd->add_option("--skidpad-diameter-m", maneuver.skidpad_diameter_m, "Skidpad circle diameter, m")
        ->check(CLI::Range(10.0, 2000.0))
        ->capture_default_str();
    maneuver_cmd->add_option("--skidpad-max-g", maneuver.skidpad_max_g, "Skidpad ramp ends at this lateral acceleration, g")
        ->check(CLI::Range(0.5, 6.0))
        ->capture_default_str();
    maneuver_cmd->add_option("--understeer-radius-m", maneuver.understeer_radius_m, "understeer: circle radius, m")
        ->check(CLI::Range(20.0, 1000.0))
        ->capture_default_str();
    maneuver_cmd->add_option("--speed-kmh", maneuver.barrier_speed_kmh, "barrier: impact speed, km/h")
        ->check(CLI::Range(1.0, 300.0))
        ->capture_default_str();
    maneuver_cmd->add_option("--trailer", maneuver.trailer, "snaking: the trailer's vehicle file (one with a [hitch])");
    maneuver_cmd->add_flag("--json", maneuver.json, "Print the result as one JSON object");
    maneuver_cmd->add_flag("--quiet,-q", maneuver.quiet, "No progress on stderr");

    ValidateArgs validate;
    CLI::App* validate_cmd =
        app.add_subcommand("validate", "Run the maneuvers on every shipped car and write the validation report");
    validate_cmd->add_option("--targets", validate.targets, "Published figures and their vehicle files")->capture_default_str();
    validate_cmd->add_option("--out", validate.out, "Markdown report to write")->capture_default_str();
    validate_cmd->add_option("--model", validate.model, "Car model: ode or analytic")->capture_default_str();
    validate_cmd->add_flag("--quiet,-q", validate.quiet, "No progress on stderr");

    CompareArgs compare;
    CLI::App* compare_cmd = app.add_subcommand(
        "compare", "Run both car models side by side against closed-form theory (docs/comparison.md)");
    compare_cmd->add_option("target", compare.target,
                            "all, suspension, launch, braking, weight_transfer, top_speed, turning_circle, slope, "
                            "cornering, or a scenario file")
        ->required();
    compare_cmd->add_option("--vehicle", compare.vehicle, "Vehicle file (vehicles/*.toml); a scenario's own by default");
    compare_cmd->add_option("--out-dir", compare.out_dir, "Folder for the SVG plots (default: <doc folder>/img or compare-out)");
    compare_cmd->add_option("--doc", compare.doc, "Write the Markdown report here (e.g. docs/comparison.md)");
    compare_cmd->add_flag("--strict", compare.strict, "Exit with status 1 when a check fails");
    compare_cmd->add_flag("--quiet,-q", compare.quiet, "No progress on stderr");

    SweepArgs sweep;
    CLI::App* sweep_cmd = app.add_subcommand(
        "sweep", "Run a maneuver or scenario over a grid or random sample of parameters (docs/sweeps.md)");
    sweep_cmd->add_option("sweep", sweep.sweep, "Sweep file")->required();
    CLI::Option* sweep_jobs = sweep_cmd->add_option("--jobs,-j", sweep.jobs, "Worker threads (default: one per hardware thread)")
        ->check(CLI::Range(1, 1024));
    CLI::Option* sweep_dask = sweep_cmd->add_option("--dask", sweep.dask, "Run on the Dask cluster at this scheduler address (tcp://host:8786)")
        ->excludes(sweep_jobs);
    sweep_cmd->add_option("--chunk-size", sweep.chunk_size, "Points per Dask task (default: four tasks per worker)")
        ->check(CLI::Range(1, 1000000))
        ->needs(sweep_dask);
    sweep_cmd->add_option("--out", sweep.out, "Results CSV; the JSON goes beside it (default: <sweep file name>.csv here)");
    sweep_cmd->add_flag("--fresh", sweep.fresh, "Run every point again instead of resuming from the journal");
    sweep_cmd->add_flag("--quiet,-q", sweep.quiet, "No progress on stderr");

    RaceArgs race;
    CLI::App* race_cmd = app.add_subcommand("race", "A headless race of AI drivers on a closed track (docs/ai.md)");
    race_cmd->add_option("--world", race.world, "World file (worlds/*.toml)")->required();
    CLI::Option* track_opt =
        race_cmd->add_option("--track", race.track, "Track file with a closed centre line (worlds/tracks/*.toml)");
    CLI::Option* road_opt = race_cmd->add_option("--road", race.road, "Or a closed road of the world, by its name");
    track_opt->excludes(road_opt);
    race_cmd->require_option(1, 0);
    race_cmd->add_option("--vehicles", race.vehicles, "Vehicle files, comma-separated, pole first")->required()->delimiter(',');
    race_cmd->add_option("--laps", race.laps, "Laps to race")->check(CLI::Range(1, 100))->capture_default_str();
    race_cmd->add_option("--limit-fraction", race.limit_fraction, "Share of the grip limit the drivers use")
        ->check(CLI::Range(0.05, 1.0))
        ->capture_default_str();
    race_cmd->add_option("--skill", race.skill, "Drivers' skill, 0..1")->check(CLI::Range(0.0, 1.0))->capture_default_str();
    race_cmd->add_option("--aggression", race.aggression, "Drivers' aggression, 0..1")->check(CLI::Range(0.0, 1.0))->capture_default_str();
    race_cmd->add_option("--max-time-s", race.max_time_s, "Stop the race here, s (default: from the laps and the track)")
        ->check(CLI::Range(1.0, 1e6));
    race_cmd->add_flag("--json", race.json, "Print the result as one JSON object");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Help is a "parse error" with exit code 0; CLI11 prints it for the right subcommand.
        if (e.get_exit_code() == 0) return app.exit(e);
        print_error(std::string(e.what()) + " (see vde --help)");
        return exit_bad_input;
    }

    try {
        if (run_cmd->parsed()) return run_command(run);
        if (check_cmd->parsed()) return check_command(check);
        if (bench_cmd->parsed()) return bench_command(bench);
        if (maneuver_cmd->parsed()) return maneuver_command(maneuver);
        if (validate_cmd->parsed()) return validate_command(validate);
        if (sweep_cmd->parsed()) return sweep_command(sweep);
        if (race_cmd->parsed()) return race_command(race);
        if (compare_cmd->parsed()) {
            std::string line = "vde";
            for (int i = 1; i < argc; ++i) {
                const std::string a = argv[i];
                if (a != "-q" && a != "--quiet") line += " " + a; // the docs record what to type, not how quietly
            }
            return compare_command(compare, line);
        }
        return exit_bad_input;
    } catch (const vde::FileError& e) {
        print_error(e.what());
        return exit_bad_input;
    } catch (const std::exception& e) {
        print_error(e.what());
        return exit_failure;
    } catch (...) {
        print_error("unknown failure");
        return exit_failure;
    }
}

} // namespace

int main(int argc, char** argv) {
    using namespace vde::cli;
    const int status = run_tool(argc, argv);
    // Output that never arrived (`vde check FILE > /dev/full`) is a failure, not a success.
    if (!flush_standard_output()) {
        print_error("cannot write to standard output (disk full or pipe closed?)");
        return status == exit_ok ? exit_failure : status;
    }
    return status;
}
