#include "python_handoff.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <unistd.h>

namespace fs = std::filesystem;

// python/CMakeLists.txt defines these for a build with the bindings: the interpreter they were
// built for, and the install's Python folder relative to the installed `vde` (bin/).
#ifndef VDE_PYTHON_EXECUTABLE
#define VDE_PYTHON_EXECUTABLE "/usr/bin/python3"
#endif
#ifndef VDE_PYTHON_RELATIVE_DIR
#define VDE_PYTHON_RELATIVE_DIR ""
#endif

namespace vde::cli {

namespace {

// A folder holding the package: its __init__.py and the compiled module (_vde.cpython-311-...so).
bool holds_package(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / "vde" / "__init__.py", ec)) return false;
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "vde", ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("_vde", 0) == 0 && e.path().extension() == ".so") return true;
    }
    return false;
}

fs::path executable_dir() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : self.parent_path();
}

} // namespace

PythonPackage find_python_package() {
    PythonPackage p;
    const char* interpreter = std::getenv("VDE_PYTHON");
    const std::string python = interpreter && *interpreter ? interpreter : VDE_PYTHON_EXECUTABLE;
    if (::access(python.c_str(), X_OK) != 0) {
        p.problem = "cannot run Python " + python + " (" + std::strerror(errno) +
                    "): install python3 (Debian's, the bindings were built for it) or set VDE_PYTHON";
        return p;
    }

    std::vector<fs::path> candidates;
    if (const char* dir = std::getenv("VDE_PYTHONPATH"); dir && *dir) {
        candidates.emplace_back(dir);
    } else {
        const fs::path here = executable_dir();
        if (!here.empty()) {
            candidates.push_back(here / "python"); // the build tree: build/vde beside build/python/vde
            if (std::string(VDE_PYTHON_RELATIVE_DIR) != "")
                candidates.push_back((here / VDE_PYTHON_RELATIVE_DIR).lexically_normal()); // an install
        }
    }
    for (const fs::path& c : candidates) {
        if (holds_package(c)) {
            p.interpreter = python;
            p.package_dir = c.string();
            return p;
        }
    }
    std::string looked;
    for (const fs::path& c : candidates) looked += (looked.empty() ? "" : ", ") + c.string();
    p.problem = "the Python package vde (vde/__init__.py and its compiled _vde module) is not in " +
                (looked.empty() ? std::string("any folder beside this executable") : looked) +
                ": build VDE with its Python bindings (pybind11-dev, -DVDE_BUILD_PYTHON=ON) or set VDE_PYTHONPATH "
                "to the folder holding vde/";
    return p;
}

std::string exec_python_module(const PythonPackage& package, const std::vector<std::string>& args) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = package.package_dir + (old && *old ? ":" + std::string(old) : "");
    if (::setenv("PYTHONPATH", path.c_str(), 1) != 0) return std::string("cannot set PYTHONPATH: ") + std::strerror(errno);
    std::vector<std::string> words{package.interpreter, "-m", "vde"};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    // What this process printed must arrive before Python's output.
    std::cout.flush();
    std::cerr.flush();
    ::execv(package.interpreter.c_str(), argv.data());
    return "cannot run " + package.interpreter + ": " + std::strerror(errno);
}

} // namespace vde::cli
