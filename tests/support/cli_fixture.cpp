#include "support/cli_fixture.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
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

Outcome CliFixture::run(const std::string& args) { return run_program(AOPLAN_CLI, args); }

Outcome CliFixture::run_program(const std::string& program, const std::string& args) {
    const fs::path out = dir_ / "out", err = dir_ / "err";
    const std::string command = program + " " + args + " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

Outcome CliFixture::run_piped(const std::string& args, const std::string& reader) {
    const fs::path out = dir_ / "out", err = dir_ / "err", status = dir_ / "status";
    const std::string script = "{ " + std::string(AOPLAN_CLI) + " " + args + " 2>" + err.string() + "; echo $? >" +
                               status.string() + "; } | " + reader + " >" + out.string();
    const int raw = std::system(script.c_str());
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << "the reader failed: " << reader;
    const std::string code = slurp(status);
    return {code.empty() ? -1 : std::stoi(code), slurp(out), slurp(err)};
}

namespace {

// Whether process `pid` catches SIGINT: the bit of SIGINT in the SigCgt mask of
// /proc/PID/status. Without /proc, after a while.
bool catches_interrupt(pid_t pid, std::chrono::steady_clock::time_point started) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    if (!in) return std::chrono::steady_clock::now() - started > std::chrono::milliseconds(500);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1;
    return false;
}

}  // namespace

Outcome CliFixture::run_interrupted(const std::vector<std::string>& args, std::chrono::milliseconds after) {
    using namespace std::chrono_literals;
    const fs::path err = dir_ / "err";
    std::string cli = AOPLAN_CLI;
    std::vector<std::string> words{cli};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, cli.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (spawned != 0) {
        ADD_FAILURE() << "cannot start " << cli;
        return {};
    }
    int raw = 0;
    auto ended = [&] { return ::waitpid(pid, &raw, WNOHANG) == pid; };
    const auto started = std::chrono::steady_clock::now();
    bool done = false;
    while (!(done = ended()) && !catches_interrupt(pid, started) && std::chrono::steady_clock::now() - started < 10s)
        std::this_thread::sleep_for(2ms);
    if (!done) {
        std::this_thread::sleep_for(after);
        ::kill(pid, SIGINT);
        const auto sent = std::chrono::steady_clock::now();
        while (!(done = ended()) && std::chrono::steady_clock::now() - sent < 10s) std::this_thread::sleep_for(5ms);
        if (!done) {
            ADD_FAILURE() << "the command did not stop within 10 s of SIGINT";
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &raw, 0);
        }
    } else {
        ADD_FAILURE() << "the command ended before it was interrupted";
    }
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, "", slurp(err)};
}

std::string CliFixture::write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
}

std::string CliFixture::example(const std::string& name) { return examples_dir() + "/" + name; }

}  // namespace aoplan::testing
