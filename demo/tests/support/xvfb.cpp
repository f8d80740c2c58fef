#include "support/xvfb.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace demo_test {

Xvfb::Xvfb() {
    // -displayfd: Xvfb picks a free display number itself and writes it to the pipe once it
    // accepts connections, so parallel tests never race for :99.
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
        // If the test process dies without running the destructor (a crash, an abort), the
        // server must go with it: the kernel sends it SIGKILL when its parent exits. Checked
        // again after setting it, in case the parent died first.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(1);
        // Nothing of the test's but the display pipe: an Xvfb that outlived a crashed test
        // still holding ctest's output pipe once hung ctest for its whole 300 s timeout. Its
        // own chatter goes nowhere, which keeps the test's output readable too.
        const int null = open("/dev/null", O_RDWR);
        if (null >= 0) {
            dup2(null, STDIN_FILENO);
            dup2(null, STDOUT_FILENO);
            dup2(null, STDERR_FILENO);
        }
        const int keep = fds[1];
        for (int fd = 3, last = static_cast<int>(sysconf(_SC_OPEN_MAX)); fd < std::min(last, 4096); ++fd)
            if (fd != keep) close(fd);
        const std::string fd = std::to_string(keep);
        execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x800x24", "-nolisten", "tcp",
               "-noreset", static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    char c = 0;
    while (poll(&p, 1, 15000) > 0 && read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    close(fds[0]);
    if (number.empty()) {
        int status = 0;
        kill(pid_, SIGTERM);
        waitpid(pid_, &status, 0);
        pid_ = -1;
        throw std::runtime_error(WIFEXITED(status) && WEXITSTATUS(status) == 127
                                     ? "Xvfb is not installed (tools/install-deps.sh installs it)"
                                     : "Xvfb did not start");
    }
    display_ = ":" + number;
    if (const char* d = std::getenv("DISPLAY")) {
        had_display_ = true;
        old_display_ = d;
    }
    setenv("DISPLAY", display_.c_str(), 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1); // llvmpipe, even on a machine with a GPU
    unsetenv("WAYLAND_DISPLAY");
    unsetenv("SDL_VIDEODRIVER");
}

Xvfb::~Xvfb() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        int status = 0;
        waitpid(pid_, &status, 0);
    }
    if (had_display_) setenv("DISPLAY", old_display_.c_str(), 1);
    else unsetenv("DISPLAY");
}

} // namespace demo_test
