#include "support/cli_fixture.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "support/products.hpp"

namespace aoplan::testing {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void CliFixture::SetUp() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("aoplan-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" + info->name());
    fs::create_directories(dir_);
}

void CliFixture::TearDown() { fs::remove_all(dir_); }

Outcome CliFixture::run(const std::string& args) {
    const fs::path out = dir_ / "out", err = dir_ / "err";
    const std::string command = std::string(AOPLAN_CLI) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

std::string CliFixture::write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
}

std::string CliFixture::example(const std::string& name) { return examples_dir() + "/" + name; }

}  // namespace aoplan::testing
