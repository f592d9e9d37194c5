// Limits on graph building at the command line: --max-nodes, --time-limit, the memory estimate
// (--max-memory) each stop the command with status 3, and Ctrl-C with status 130, and a message
// saying how far it got and what would help (never the status 1 of "no plan exists");
// --generator and --threads give the same answers whatever their value.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/products.hpp"

namespace {

namespace fs = std::filesystem;

// The command's status and standard error (standard output too, for the counts).
struct Result {
    int status = -1;
    std::string out, err;
};

class Limits : public ::testing::Test {
protected:
    fs::path dir_ = fs::path(::testing::TempDir()) / ("aoplan-limits-" + std::to_string(::getpid()));

    void SetUp() override { fs::create_directories(dir_); }
    void TearDown() override { fs::remove_all(dir_); }

    [[nodiscard]] std::string text_of(const std::string& name) const {
        std::ifstream in(dir_ / name);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    Result run(const std::string& args) {
        const int raw = std::system((std::string(AOPLAN_CLI) + " " + args + " >" + (dir_ / "o").string() + " 2>" +
                                     (dir_ / "e").string())
                                        .c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text_of("o"), text_of("e")};
    }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name) << text;
        return (dir_ / name).string();
    }
};

TEST_F(Limits, MaxNodesStopsCountPlanAndGraph) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(10));
    for (const std::string command : {"count", "graph", "plan"}) {
        SCOPED_TRACE(command);
        const Result r = run(command + " " + model + " --max-nodes 50" + (command == "plan" ? " --limit 100000" : ""));
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find("the node limit (50) was reached after 50 nodes and"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("hyperarcs in"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("raise --max-nodes"), std::string::npos) << r.err;
    }
    // Within the limit the answer is as before.
    const Result ok = run("count " + model + " --max-nodes 1023 --json");
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("\"nodes\": 1023"), std::string::npos) << ok.out;
}

TEST_F(Limits, MaxNodesStopsReplace) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(8));
    const Result r = run("replace " + model + " --part p3 --count --max-nodes 5");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("the node limit (5) was reached"), std::string::npos) << r.err;
}

TEST_F(Limits, TimeAndMemoryLimitsStopARepairCountSayingHowFarItGot) {
    // The middle part of a 30-part chain: its disassembly cuts i pieces off the 15 parts on one
    // side and j off the 14 on the other, in any interleaving:
    // sum over i, j of C(14, i-1) C(13, j-1) C(i+j, i) = 4,703,712,233,037 disassembly trees.
    // Its benches are every way of cutting each side into runs (2^14 times 2^13 of them): far
    // more states than 0.3 s reach or 50 MB hold.
    const std::string model = write("chain.json", aoplan::testing::chain_product(30));
    struct Case {
        std::string option, reached, help;
    };
    for (const Case& c : {Case{"--time-limit 0.3", "the time limit was reached", "raise --time-limit"},
                          Case{"--max-memory 50", "the memory limit (50 MB) was reached", "raise --max-memory"}}) {
        const Result r = run("replace " + model + " --part p15 --count " + c.option);
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find(c.reached + " while counting repair plans, after "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(" of the 4703712233037 disassembly trees"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.help), std::string::npos) << r.err;
    }
}

TEST_F(Limits, TimeLimitStopsCount) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(20));
    const Result r = run("count " + model + " --time-limit 0.3");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("the time limit was reached after"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("raise --time-limit"), std::string::npos) << r.err;
}

TEST_F(Limits, MemoryEstimateRefusesAHopelessRun) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(30));
    for (const std::string command : {"count", "graph"}) {
        const Result r = run(command + " " + model + " --max-memory 2");
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find("refused before building: the whole product alone has more than"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("GB allowed"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
    }
}

TEST_F(Limits, InterruptStopsCleanly) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(22));
    // A background job of a non-interactive shell starts with SIGINT ignored; aoplan installs its
    // own handler, so the signal still reaches it.
    const std::string script = std::string(AOPLAN_CLI) + " count " + model + " 2>" + (dir_ / "e").string() +
                               " & pid=$!; sleep 0.5; kill -INT $pid; wait $pid";
    const int raw = std::system(("sh -c '" + script + "'").c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 130);
    const std::string message = text_of("e");
    EXPECT_NE(message.find("interrupted after"), std::string::npos) << message;
    EXPECT_NE(message.find("nodes and"), std::string::npos) << message;
}

TEST_F(Limits, GeneratorsGiveTheSameCounts) {
    const std::string model = write("chain.json", aoplan::testing::chain_product(12));
    std::string first;
    for (const std::string g : {"fast", "connected", "naive"}) {
        const Result r = run("count " + model + " --json --generator " + g);
        EXPECT_EQ(r.status, 0) << r.err;
        if (first.empty()) first = r.out;
        EXPECT_EQ(r.out, first);
    }
    const Result bad = run("count " + model + " --generator quick");
    EXPECT_EQ(bad.status, 2);
}

TEST_F(Limits, ThreadCountsGiveTheSameOutput) {
    // Counting runs on --threads threads; its output must not depend on them. The counts are
    // DESIGN §8's: complete 11 (2047 nodes, 86,526 hyperarcs), chain 70 (more than 64 parts).
    const std::string complete = write("complete.json", aoplan::testing::complete_product(11));
    const std::string chain = write("chain.json", aoplan::testing::chain_product(70));
    const std::pair<std::string, std::string> cases[] = {
        {"count " + complete + " --json", R"("nodes": 2047, "hyperarcs": 86526)"},
        {"count " + chain + " --json --mode disassembly", R"("nodes": 2485, "hyperarcs": 57155)"}};
    for (const auto& [command, counts] : cases) {
        SCOPED_TRACE(command);
        std::string first;
        for (const std::string threads : {"1", "2", "3"}) {
            const Result r = run(command + " --threads " + threads);
            EXPECT_EQ(r.status, 0) << r.err;
            EXPECT_NE(r.out.find(counts), std::string::npos) << threads << " threads: " << r.out;
            if (first.empty()) first = r.out;
            EXPECT_EQ(r.out, first) << threads << " threads";  // trees and sequences too
        }
    }
    EXPECT_EQ(run("graph " + complete + " --format json --threads 2").status, 0);  // accepted where it has no effect
    EXPECT_EQ(run("count " + complete + " --threads many").status, 2);
}

}  // namespace
