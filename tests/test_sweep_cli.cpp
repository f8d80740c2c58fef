// `vde sweep` as a user runs it: results files, progress on stderr, the same bytes for --jobs 1
// and --jobs 2, a resumed run, and a bad sweep file's error and exit status.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kRoot = VDE_SOURCE_DIR;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct CliRun {
    int status = -1;
    std::string out, err;
};

CliRun vde_sweep(const vde::test::TempDir& dir, const std::string& args) {
    const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
    const std::string cmd = "\"" + std::string(VDE_BINARY_DIR) + "/vde\" sweep " + args + " >\"" + out + "\" 2>\"" + err +
                            "\" </dev/null";
    const int s = std::system(cmd.c_str());
    CliRun r;
    r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string write_sweep(const vde::test::TempDir& dir) {
    return dir.write("arb.toml", "name = \"mini brake torque\"\n[run]\nmaneuver = \"brake\"\nmodel = \"analytic\"\n"
                                 "vehicle = \"" + kRoot + "/vehicles/mini_cooper.toml\"\n"
                                 "[[parameters]]\nkey = \"vehicle.brakes.max_torque_nm\"\nvalues = [3000, 4000, 5000]\n");
}

} // namespace

TEST(SweepCli, OneAndTwoJobsWriteTheSameResults) {
    vde::test::TempDir dir;
    const std::string sweep = write_sweep(dir);
    const CliRun one = vde_sweep(dir, "\"" + sweep + "\" --jobs 1 --out \"" + dir.file("one.csv") + "\"");
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_NE(one.err.find("sweep: 3/3 points (0 failed) [####################]"), std::string::npos) << one.err;
    EXPECT_NE(one.err.find("sweep: 1/3 points (0 failed) [######..............]"), std::string::npos) << one.err;
    EXPECT_NE(one.err.find("ETA"), std::string::npos) << one.err;
    EXPECT_NE(one.out.find("3 points (0 resumed, 0 failed)"), std::string::npos) << one.out;
    const CliRun two = vde_sweep(dir, "\"" + sweep + "\" -j 2 -q --out \"" + dir.file("two.csv") + "\"");
    ASSERT_EQ(two.status, 0) << two.err;
    EXPECT_TRUE(two.err.empty()) << two.err;
    const std::string csv = slurp(dir.file("one.csv"));
    EXPECT_EQ(csv, slurp(dir.file("two.csv")));
    EXPECT_EQ(csv.rfind("point,vehicle.brakes.max_torque_nm,ok,", 0), 0u) << csv;
    EXPECT_EQ(slurp(dir.file("one.json")), slurp(dir.file("two.json")));
    EXPECT_NE(slurp(dir.file("one.json")).find("\"name\": \"mini brake torque\""), std::string::npos);

    // A second run keeps every point from the journal; --fresh runs them again.
    const CliRun again = vde_sweep(dir, "\"" + sweep + "\" -q --out \"" + dir.file("one.csv") + "\"");
    EXPECT_NE(again.out.find("3 points (3 resumed, 0 failed)"), std::string::npos) << again.out;
    EXPECT_EQ(slurp(dir.file("one.csv")), csv);
    const CliRun fresh = vde_sweep(dir, "\"" + sweep + "\" -q --fresh --out \"" + dir.file("one.csv") + "\"");
    EXPECT_NE(fresh.out.find("3 points (0 resumed, 0 failed)"), std::string::npos) << fresh.out;
}

TEST(SweepCli, ABadSweepFileIsExitStatusTwoWithItsLineAndKey) {
    vde::test::TempDir dir;
    const std::string sweep =
        dir.write("bad.toml", "[run]\nmaneuver = \"brake\"\nvehicle = \"" + kRoot + "/vehicles/mini_cooper.toml\"\n"
                              "[[parameters]]\nkey = \"vehicle.brakes.max_torque_nm\"\nvalues = [3000, \"lots\"]\n");
    const CliRun r = vde_sweep(dir, "\"" + sweep + "\" -q");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(sweep + ":6: key 'parameters[1].values'"), std::string::npos) << r.err;
}
