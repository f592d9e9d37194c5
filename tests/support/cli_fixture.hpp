#pragma once
// Runs the aoplan command line in a scratch folder of its own per test, capturing the exit
// status, standard output and standard error.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace aoplan::testing {

struct Outcome {
    int status = -1;
    std::string out;
    std::string err;
};

[[nodiscard]] std::string slurp(const std::filesystem::path& p);

class CliFixture : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // `aoplan ARGS`, its output captured.
    Outcome run(const std::string& args);
    // Writes a file into the scratch folder (creating folders) and returns its path.
    std::string write(const std::string& name, const std::string& text);
    [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }
    [[nodiscard]] static std::string example(const std::string& name);

    std::filesystem::path dir_;
};

}  // namespace aoplan::testing
