// A private X server for one test process: Xvfb on a free display number, with Mesa's software
// renderer forced, so window tests neither need nor disturb a desktop and render the same
// everywhere. DISPLAY points at it while the object lives. The server shares none of the
// test's file descriptors (so a crashed test cannot leave it holding ctest's pipe) and is
// killed by the kernel when the test process dies.
#pragma once

#include <string>
#include <sys/types.h>

namespace demo_test {

class Xvfb {
public:
    Xvfb();  // throws std::runtime_error with the reason (Xvfb missing, did not start)
    ~Xvfb();
    Xvfb(const Xvfb&) = delete;
    Xvfb& operator=(const Xvfb&) = delete;
    const std::string& display() const { return display_; }

private:
    pid_t pid_ = -1;
    std::string display_;
    std::string old_display_;
    bool had_display_ = false;
};

} // namespace demo_test
