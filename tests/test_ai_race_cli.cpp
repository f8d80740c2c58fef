// vde race: exit codes, the FileError message for a bad track file, and the JSON's fields.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

struct Result {
    int exit_code = -1;
    std::string out;
    std::string err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path tmp_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path d = fs::path(VDE_BINARY_DIR) / "test_tmp" / "ai_race_cli" / info->name();
    fs::create_directories(d);
    return d;
}

Result vde(const std::string& args) {
    const fs::path d = tmp_dir();
    const std::string cmd = std::string("cd \"") + VDE_SOURCE_DIR + "\" && \"" + VDE_BINARY_DIR + "/vde\" " + args + " >\"" +
                            (d / "out.txt").string() + "\" 2>\"" + (d / "err.txt").string() + "\" </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = slurp(d / "out.txt");
    r.err = slurp(d / "err.txt");
    return r;
}

TEST(AiRaceCli, OneLapOfTheKartPrintsItsLapInJson) {
    const Result r = vde("race --world worlds/plane.toml --track worlds/tracks/oval.toml --vehicles vehicles/kart.toml --laps 1 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* key : {"\"track_length_m\"", "\"cars\"", "\"position\": 1", "\"finished\": true", "\"lap_times_s\"",
                            "\"incidents\": []"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
}

TEST(AiRaceCli, BadTrackFilesAreExitTwoWithFileLineAndKey) {
    const fs::path d = tmp_dir();
    std::ofstream(d / "bad.toml") << "width_m = 12\nclosed = true\n[oval]\nstraight_m = 100\nradius_m = -4\n";
    const Result bad = vde("race --world worlds/plane.toml --track \"" + (d / "bad.toml").string() + "\" --vehicles vehicles/kart.toml");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("bad.toml:5"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("oval.radius_m"), std::string::npos) << bad.err;

    std::ofstream(d / "open.toml") << "width_m = 12\nclosed = false\npoints_m = [[0, 0], [100, 0]]\n";
    const Result open = vde("race --world worlds/plane.toml --track \"" + (d / "open.toml").string() + "\" --vehicles vehicles/kart.toml");
    EXPECT_EQ(open.exit_code, 2);
    EXPECT_NE(open.err.find("closed"), std::string::npos) << open.err;

    const Result laps = vde("race --world worlds/plane.toml --track worlds/tracks/oval.toml --vehicles vehicles/kart.toml --laps 0");
    EXPECT_EQ(laps.exit_code, 2);
}

} // namespace
