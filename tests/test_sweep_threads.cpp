// The sweep runner on several threads (src/sweep/sweep_runner.cpp): worker threads share the
// point counter, the results, the journal and the progress callback, and a stop on one thread
// must reach the others. .ci/run's ThreadSanitizer stage runs these tests (vde_thread_tests), so
// they are short: ODE launches of half a second on the plane.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "support/temp_dir.hpp"
#include "vde/sweep.hpp"

namespace {

const std::string kRoot = VDE_SOURCE_DIR;

// Eight points of a 0.5 s full-throttle launch (250 ODE steps of 2 ms each).
vde::SweepSpec eight_launches(const vde::test::TempDir& dir) {
    dir.write("launch.toml", "vehicle = \"" + kRoot + "/vehicles/mini_cooper.toml\"\n"
                             "world = \"" + kRoot + "/worlds/plane.toml\"\n"
                             "duration_s = 0.5\n"
                             "[driver]\nautomatic = true\n"
                             "[[keyframes]]\ntime_s = 0.0\nthrottle = 1.0\ngear = 1\n");
    return vde::load_sweep(dir.write("sweep.toml", "[run]\nscenario = \"launch.toml\"\n"
                                                   "[[parameters]]\nkey = \"vehicle.body.curb_mass_kg\"\n"
                                                   "from = 1000\nto = 1700\nsteps = 8\n"));
}

std::string csv_of(const vde::SweepSpec& spec, const vde::SweepRun& run) {
    std::ostringstream o;
    vde::write_sweep_csv(o, spec, run.results);
    return o.str();
}

vde::SweepOptions options(int jobs, const std::string& journal = "") {
    vde::SweepOptions o;
    o.jobs = jobs;
    o.journal = journal;
    return o;
}

} // namespace

TEST(SweepThreads, FourThreadsWithAJournalGiveTheOneThreadBits) {
    vde::test::TempDir dir;
    const vde::SweepSpec spec = eight_launches(dir);
    const vde::SweepRun one = vde::run_sweep(spec, options(1));
    vde::SweepOptions o = options(4, dir.file("four.journal"));
    std::set<std::thread::id> threads;
    int calls = 0;
    o.progress = [&](const vde::SweepProgress& p, const vde::SweepResult&) {
        threads.insert(std::this_thread::get_id()); // one call at a time, under the runner's lock
        EXPECT_EQ(p.done, ++calls);
    };
    const vde::SweepRun four = vde::run_sweep(spec, o);
    EXPECT_EQ(calls, 8);
    EXPECT_GE(threads.size(), 2u) << "the points did not run on several threads";
    for (const vde::SweepResult& r : four.results) EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(csv_of(spec, four), csv_of(spec, one));
    // The journal the four threads wrote reads back whole.
    EXPECT_EQ(vde::run_sweep(spec, options(2, dir.file("four.journal"))).resumed, 8);
}

TEST(SweepThreads, AStopOnOneThreadStopsTheOthersAndTheJournalResumes) {
    vde::test::TempDir dir;
    const vde::SweepSpec spec = eight_launches(dir);
    const std::string journal = dir.file("stopped.journal");
    vde::SweepOptions o = options(4, journal);
    o.progress = [](const vde::SweepProgress& p, const vde::SweepResult&) {
        if (p.done == 3) throw std::runtime_error("stop"); // as Python's Ctrl-C does through the callback
    };
    EXPECT_THROW(vde::run_sweep(spec, o), std::runtime_error);
    // Three were journalled before the stop; the threads still running finished their point but
    // took no new one, so fewer than all eight are kept.
    const vde::SweepRun resumed = vde::run_sweep(spec, options(4, journal));
    EXPECT_GE(resumed.resumed, 3);
    EXPECT_LT(resumed.resumed, 8);
    EXPECT_EQ(csv_of(spec, resumed), csv_of(spec, vde::run_sweep(spec, options(1))));
}
