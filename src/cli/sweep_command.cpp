// vde sweep: runs a sweep file's points on several threads (docs/sweeps.md), with a progress bar
// and an ETA on stderr; the results go to a CSV and a JSON file, and every finished point to a
// journal beside them, so a stopped sweep picks up where it was. With --dask the points run on a
// Dask cluster instead, through the Python package's runner (the same files and journal).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "output_guard.hpp"
#include "python_handoff.hpp"
#include "vde/errors.hpp"
#include "vde/sweep.hpp"

namespace vde::cli {

namespace {

std::string clock_text(double s) {
    const long t = static_cast<long>(s + 0.5);
    char buf[32];
    if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
}

// A 20-character bar of the share done, "[#####...............]".
std::string bar_text(int done, int total) {
    constexpr int width = 20;
    const int filled = total > 0 ? done * width / total : width;
    return "[" + std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(width - filled), '.') + "]";
}

// Written beside the target and renamed over it, so a reader never sees half a results file.
template <class Write>
void write_file(const std::string& path, Write&& write) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw FileError(path, 0, "", "cannot create the file");
        write(out);
        out.flush();
        if (!out) throw FileError(path, 0, "", "cannot write the file (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw FileError(path, 0, "", "cannot replace the file: " + ec.message());
}

// Dask's client is Python: `python3 -m vde sweep ... --dask ADDRESS` runs the sweep there, with
// the same results files and journal. Returns only when Python cannot be started.
int dask_sweep(const SweepArgs& args, const std::string& csv) {
    const PythonPackage python = find_python_package();
    if (!python.problem.empty()) {
        print_error("vde sweep --dask: " + python.problem);
        return exit_bad_input;
    }
    std::vector<std::string> words{"sweep", args.sweep, "--dask", args.dask, "--out", csv};
    if (args.chunk_size > 0) words.insert(words.end(), {"--chunk-size", std::to_string(args.chunk_size)});
    if (args.fresh) words.emplace_back("--fresh");
    if (args.quiet) words.emplace_back("--quiet");
    print_error("vde sweep --dask: " + exec_python_module(python, words));
    return exit_failure;
}

} // namespace

int sweep_command(const SweepArgs& args) {
    const SweepSpec spec = load_sweep(args.sweep);
    std::string csv = args.out;
    if (csv.empty()) csv = std::filesystem::path(args.sweep).stem().string() + ".csv";
    const std::string json = std::filesystem::path(csv).replace_extension(".json").string();
    const std::string journal = csv + ".journal";
    for (const std::string& out : {csv, json, journal}) {
        const std::string clash = input_overwritten_by(out, {args.sweep, spec.vehicle_path, spec.world_path, spec.scenario_path});
        if (!clash.empty()) {
            print_error("the output " + out + " is the input file " + clash);
            return exit_bad_input;
        }
    }
    // The sweep file and the outputs are checked here, so a mistake reads the same with --dask.
    if (!args.dask.empty()) return dask_sweep(args, csv);
    if (args.fresh) std::filesystem::remove(journal);
    const int jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

    const bool live = !args.quiet && isatty(STDERR_FILENO);
    SweepOptions options;
    options.jobs = jobs;
    options.journal = journal;
    if (!args.quiet) {
        options.progress = [&](const SweepProgress& p, const SweepResult& r) {
            char buf[200];
            std::snprintf(buf, sizeof buf, "sweep: %d/%d points (%d failed) %s %s elapsed, ETA %s", p.done, p.total,
                          p.failed, bar_text(p.done, p.total).c_str(), clock_text(p.elapsed_s).c_str(),
                          clock_text(p.eta_s).c_str());
            if (live) std::cerr << '\r' << buf << "\033[K" << std::flush;
            else std::cerr << buf << '\n';
            if (!r.ok) std::cerr << (live ? "\n" : "") << "sweep: point " << r.index << " failed: " << r.error << '\n';
        };
    }
    const SweepRun run = run_sweep(spec, options);
    if (live) std::cerr << '\n';

    write_file(csv, [&](std::ostream& o) { write_sweep_csv(o, spec, run.results); });
    write_file(json, [&](std::ostream& o) { write_sweep_json(o, spec, run.results); });
    int failed = 0;
    for (const SweepResult& r : run.results) failed += r.ok ? 0 : 1;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f", run.wall_time_s);
    std::cout << "sweep " << spec.name << ": " << run.results.size() << " points (" << run.resumed << " resumed, "
              << failed << " failed) in " << buf << " s on " << jobs << (jobs == 1 ? " thread" : " threads") << "\n"
              << "results: " << csv << ", " << json << " (journal " << journal << ")\n";
    if (failed > 0) {
        print_error(std::to_string(failed) + " point(s) failed; their errors are in the results' error column");
        return exit_failure;
    }
    return exit_ok;
}

} // namespace vde::cli
