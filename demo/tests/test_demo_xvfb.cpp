// The test harness's X server must not outlive a test that crashes: an Xvfb left holding the
// crashed test's output pipe once kept ctest waiting for its whole 300 s timeout.
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <poll.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/xvfb.hpp"

namespace {
// Dead but not yet reaped (in a container, process 1 may never reap an orphan): gone all the same.
bool zombie(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const auto close_paren = line.rfind(')');
    return close_paren != std::string::npos && close_paren + 2 < line.size() && line[close_paren + 2] == 'Z';
}
} // namespace

TEST(DemoXvfb, ACrashedTestLeavesNoServerBehindNorItsOutputPipeOpen) {
    int out[2];
    ASSERT_EQ(pipe(out), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // The "test": its stdout is the pipe, as ctest's is; it starts a server and crashes.
        dup2(out[1], STDOUT_FILENO);
        close(out[0]);
        close(out[1]);
        auto* x = new demo_test::Xvfb; // never destroyed: the crash skips every destructor
        std::printf("%s\n", x->display().c_str());
        std::fflush(stdout);
        std::abort();
    }
    close(out[1]);
    // Everything the child wrote, until every holder of the pipe's write end is gone.
    std::string text;
    pollfd p{out[0], POLLIN, 0};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    bool eof = false;
    while (!eof && std::chrono::steady_clock::now() < deadline) {
        if (poll(&p, 1, 500) <= 0) continue;
        char buf[256];
        const ssize_t n = read(out[0], buf, sizeof buf);
        if (n <= 0) eof = true;
        else text.append(buf, static_cast<std::size_t>(n));
    }
    close(out[0]);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT);
    ASSERT_TRUE(eof) << "the crashed test's output pipe is still held open 30 s on";
    ASSERT_GE(text.size(), 2u) << "the server did not start: " << text;
    // And the server itself is gone: its lock file names its process, which no longer exists.
    const std::string number = text.substr(1, text.find('\n') - 1);
    std::ifstream lock("/tmp/.X" + number + "-lock");
    long pid = 0;
    if (lock >> pid) {
        bool gone = false;
        for (int i = 0; i < 50 && !gone; ++i) {
            gone = (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) || zombie(static_cast<pid_t>(pid));
            if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        EXPECT_TRUE(gone) << "Xvfb (pid " << pid << ") outlived the test that started it";
    }
}
