// The check every bad-file test makes: loading the vehicle file at `path` fails with a
// vde::FileError that names that file, a line, the key, and says `part` of what was expected.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "vde/errors.hpp"
#include "vde/files.hpp"

namespace vde::test {

inline void expect_vehicle_file_error(const std::string& path, const std::string& key, const std::string& part) {
    try {
        load_vehicle(path);
        ADD_FAILURE() << "no error loading " << path;
    } catch (const FileError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.key(), key) << e.what();
        EXPECT_GT(e.line(), 0) << e.what();
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

} // namespace vde::test
