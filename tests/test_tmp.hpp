#pragma once
// Every test gets its own scratch directory: ctest runs the tests of one executable in parallel,
// so fixed file names in a shared directory would race. MATRVO_TEST_TMP expands to this call
// (see tests/CMakeLists.txt); the directory is <build>/tests/tmp/<Suite.Test>.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

inline std::string matrvo_test_tmp() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string leaf =
        info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("global");
    for (char& c : leaf) {
        if (c == '/' || c == '"' || c == '\\' || c == ' ') c = '_';
    }
    const std::filesystem::path d = std::filesystem::path(MATRVO_TEST_TMP_BASE) / leaf;
    std::filesystem::create_directories(d);
    return d.string();
}
