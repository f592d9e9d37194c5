#pragma once
// Runs the aoplan command line in a scratch folder of its own per test, capturing the exit
// status, standard output and standard error.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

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
    // The same for another program (a copy of aoplan, say).
    Outcome run_program(const std::string& program, const std::string& args);
    // `aoplan ARGS` with its standard output piped into the shell command READER: the status and
    // standard error are aoplan's, `out` is what READER writes (for outputs too large to keep).
    Outcome run_piped(const std::string& args, const std::string& reader);
    // `aoplan ARGS...` as a child process, sent SIGINT (Ctrl-C) once its handler is in place and
    // `after` more has passed. Standard output is thrown away. The status is -1 unless it exited
    // (as when the signal killed it), and a test failure is added if it does not end within 10 s.
    Outcome run_interrupted(const std::vector<std::string>& args, std::chrono::milliseconds after);
    // Writes a file into the scratch folder (creating folders) and returns its path.
    std::string write(const std::string& name, const std::string& text);
    [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }
    [[nodiscard]] static std::string example(const std::string& name);

    std::filesystem::path dir_;
};

}  // namespace aoplan::testing
