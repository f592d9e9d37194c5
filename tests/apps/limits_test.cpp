// Limits on graph building at the command line: --max-nodes, --time-limit, the memory estimate
// (--max-memory) each stop the command with status 3, and Ctrl-C with status 130, and a message
// saying how far it got and what would help (never the status 1 of "no plan exists");
// --generator and --threads give the same answers whatever their value.

#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace {

using aoplan::testing::Outcome;
using namespace std::chrono_literals;

class Limits : public aoplan::testing::CliFixture {};

// Limits that mean nothing are refused (status 2, the option and the value named) rather than
// taken silently (nan), printed as the largest double (inf), or obeyed into a hang (a hundred
// thousand threads).
TEST_F(Limits, MeaninglessLimitValuesAreRefused) {
    const std::string model = example("four-part.json");
    const struct {
        const char* option;
        const char* message;
    } cases[] = {
        {"--time-limit nan", "--time-limit: expected a finite number, 0 or more, found \"nan\""},
        {"--time-limit inf", "--time-limit: expected a finite number, 0 or more, found \"inf\""},
        {"--time-limit -1", "--time-limit: expected a finite number, 0 or more, found \"-1\""},
        {"--time-limit 1e400", "--time-limit: the number \"1e400\" is too large"},
        {"--time-limit 2s", "--time-limit: expected a finite number, 0 or more, found \"2s\""},
        {"--max-memory nan", "--max-memory: expected a finite number, 0 or more, found \"nan\""},
        {"--max-nodes -1", "--max-nodes: expected a whole number of nodes, 0 or more, found \"-1\""},
        {"--max-nodes 1.5", "--max-nodes: expected a whole number of nodes, 0 or more, found \"1.5\""},
        {"--threads 100000", "--threads: expected a whole number from 0 (every core) to 256, found \"100000\""},
        {"--threads 18446744073709551615",
         "--threads: expected a whole number from 0 (every core) to 256, found \"18446744073709551615\""},
    };
    for (const auto& c : cases) {
        const Outcome r = run("count " + model + " " + c.option);
        EXPECT_EQ(r.status, 2) << c.option;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.option << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << c.option;
    }
    // The bounds themselves are fine (a small limit is a limit: 3 if a loaded machine reaches it).
    for (const char* ok : {"--threads 256", "--threads 0", "--time-limit 0", "--max-nodes 0"}) {
        EXPECT_EQ(run("count " + model + " " + ok).status, 0) << ok;
    }
    const Outcome small = run("count " + model + " --time-limit 1e-3");
    EXPECT_TRUE(small.status == 0 || (small.status == 3 && small.err.find("the time limit was reached") != std::string::npos))
        << small.err;
}

TEST_F(Limits, MaxNodesStopsCountPlanAndGraph) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(10));
    for (const std::string command : {"count", "graph", "plan"}) {
        SCOPED_TRACE(command);
        const Outcome r = run(command + " " + model + " --max-nodes 50" + (command == "plan" ? " --limit 100000" : ""));
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find("the node limit (50) was reached after 50 nodes and"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("hyperarcs in"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("raise --max-nodes"), std::string::npos) << r.err;
    }
    // Within the limit the answer is as before.
    const Outcome ok = run("count " + model + " --max-nodes 1023 --json");
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("\"nodes\":1023"), std::string::npos) << ok.out;
}

TEST_F(Limits, MaxNodesStopsReplace) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(8));
    const Outcome r = run("replace " + model + " --part p3 --count --max-nodes 5");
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
        const Outcome r = run("replace " + model + " --part p15 --count " + c.option);
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find(c.reached + " while counting repair plans, after "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(" of the 4703712233037 disassembly trees"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.help), std::string::npos) << r.err;
    }
}

TEST_F(Limits, TimeLimitStopsCount) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(20));
    const Outcome r = run("count " + model + " --time-limit 0.3");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("the time limit was reached after"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("raise --time-limit"), std::string::npos) << r.err;
}

TEST_F(Limits, MemoryEstimateRefusesAHopelessRun) {
    // The complete 30-part product with one attachment over all its parts: no part is loose, so
    // the estimate counts the whole product's tasks, up to what 2 MB would hold.
    nlohmann::json fastened = nlohmann::json::parse(aoplan::testing::complete_product(30));
    fastened["attachments"] = {{{"id", "band"}, {"type", "strap"}, {"parts", nlohmann::json::array()}}};
    for (const auto& part : fastened["parts"]) fastened["attachments"][0]["parts"].push_back(part["id"]);
    const std::string model = write("fastened.json", fastened.dump());
    for (const std::string command : {"count", "graph --format json"}) {
        const Outcome r = run(command + " " + model + " --max-memory 2");
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find("refused before building: the whole product alone has more than"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("GB allowed"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
    }
}

TEST_F(Limits, MemoryEstimateOfAHugeProductIsAtOnce) {
    // 300 parts all in contact, each free along every direction: 299 of them come off in any
    // combination, so the graph has at least 2^299 nodes. Counting the whole product's tasks
    // one by one, up to the default limit, took minutes; the bound is found at once (the time
    // is mostly reading the 44,850 contacts). Under the sanitizers reading them alone takes
    // seconds: 120 parts (7,140 contacts, 2^119 nodes) make the same point there.
#ifdef AOPLAN_SANITIZED
    const std::size_t parts = 120;
    const std::string least = "at least 2^119 = 6.65e+35 nodes";
#else
    const std::size_t parts = 300;
    const std::string least = "at least 2^299 = 1.02e+90 nodes";
#endif
    const std::string model = write("complete.json", aoplan::testing::complete_product(parts));
    for (const std::string command : {"count ", "graph --format json "}) {
        const auto started = std::chrono::steady_clock::now();
        const Outcome r = run(command + model);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_EQ(r.err.rfind("error: refused before building: " + std::to_string(parts - 1) +
                                  " parts can each come off alone, in any combination",
                              0),
                  0u)
            << r.err;
        EXPECT_NE(r.err.find(least), std::string::npos) << r.err;
        EXPECT_LT(seconds, 10.0);
    }
}

TEST_F(Limits, EveryTimeLimitHoldsWithinHalfAgain) {
    // Each command that can run long, on products that take far longer than 1 s: status 3 within
    // 1.5 s (and half a second for the process to start and read its model on a loaded machine).
    const std::string complete = write("complete20.json", aoplan::testing::complete_product(20));
    const std::string chain = write("chain30.json", aoplan::testing::chain_product(30));
    // The allowance: a loaded machine (the suite runs two tests at once); under the sanitizers
    // also the freeing of a graph of 200 MB at the exit, which ASan makes slow (0.4 s alone,
    // measured with a 0.3 s limit on an idle machine, and up to 1.3 s while the suite runs).
#ifdef AOPLAN_SANITIZED
    const double slack = 1.5;
#else
    const double slack = 0.5;
#endif
    for (const std::string& args :
         {"count " + complete, "count " + complete + " --threads 1", "plan " + complete, "plan " + complete + " --best",
          "plan " + complete + " --top 3 --criterion makespan", "replace " + complete + " --part p3",
          "replace " + complete + " --part p3 --top 1000", "replace " + complete + " --part p3 --best --criterion changes",
          "replace " + chain + " --part p15 --count",
          "graph " + complete + " --format json -o " + path("graph.json")}) {
        SCOPED_TRACE(args);
        const auto started = std::chrono::steady_clock::now();
        const Outcome r = run_piped(args + " --time-limit 1", "wc -c");
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_NE(r.err.find("the time limit was reached"), std::string::npos) << r.err;
        EXPECT_LT(seconds, 1.5 + slack);
    }
}

TEST_F(Limits, ChangesRankingStopsWithinItsTimeLimit) {
    // The complete 16-part product: its graph alone (43 million hyperarcs) takes seconds to
    // build, so a changes search must stop inside the graph, not after it. The incumbent (the
    // time-optimal plan) needs the whole graph too, so there is no plan yet: status 3.
    const std::string model = write("complete16.json", aoplan::testing::complete_product(16));
    for (const std::string& command : {"plan " + model, "replace " + model + " --part p3"}) {
        SCOPED_TRACE(command);
        const auto started = std::chrono::steady_clock::now();
        const Outcome r = run(command + " --best --criterion changes --time-limit 0.5");
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_EQ(r.err.rfind("error: the time limit was reached after ", 0), 0u) << r.err;
        EXPECT_LT(seconds, 0.5 * 1.5 + 0.5);  // with the process's start and the model's loading
    }
}

TEST_F(Limits, EveryLimitGivesStatusThreeOnCountPlanAndReplace) {
    // Each limit on each command, set so that it is met before the answer is known: status 3
    // (not the 1 of "no plan exists": every one of these products has plans), the limit named
    // and what would help. The complete 20-part product has 2^20 - 1 nodes; its root alone has
    // 2^19 - 1 tasks, more than 0.2 s or 20 MB allow.
    const std::string small = write("complete8.json", aoplan::testing::complete_product(8));
    const std::string large = write("complete20.json", aoplan::testing::complete_product(20));
    struct Case {
        std::string args, reached, help;
    };
    const std::string nodes = "the node limit (40) was reached after ", time = "the time limit was reached after ",
                      memory = "the memory limit (20 MB) was reached after ";
    const Case cases[] = {
        {"count " + small + " --max-nodes 40", nodes, "raise --max-nodes"},
        {"plan " + small + " --max-nodes 40", nodes, "raise --max-nodes"},
        {"replace " + small + " --part p3 --max-nodes 40", nodes, "raise --max-nodes"},
        {"replace " + small + " --part p3 --count --max-nodes 40", nodes, "raise --max-nodes"},
        {"replace " + small + " --part p3 --best --max-nodes 40", nodes, "raise --max-nodes"},
        {"count " + large + " --time-limit 0.2", time, "raise --time-limit"},
        {"plan " + large + " --time-limit 0.2", time, "raise --time-limit"},
        {"replace " + large + " --part p3 --time-limit 0.2", time, "raise --time-limit"},
        {"count " + large + " --max-memory 20", "refused before building", "raise --max-memory"},
        {"plan " + large + " --max-memory 20 --limit 1", memory, "raise --max-memory"},
        {"replace " + large + " --part p3 --max-memory 20 --limit 1", memory, "raise --max-memory"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const Outcome r = run(c.args);
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_EQ(r.err.rfind("error: " + c.reached, 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.help), std::string::npos) << r.err;
    }
}

// The lines of a stream, through a reader that keeps only their number and the last one (a
// stream cut by a time limit can be long).
struct Tail {
    long long lines = -1;
    std::string last;
};
Tail tail_of(const std::string& out) {
    std::istringstream in(out);
    Tail t;
    in >> t.lines;
    in.ignore(1);
    std::getline(in, t.last);
    return t;
}
const std::string count_and_last = R"(awk '{ n++; last = $0 } END { print n + 0; print last }')";

TEST_F(Limits, TimeLimitAfterPlansWereStreamedStillGivesStatusThree) {
    // The 16-part chain has Catalan(15) = 9,694,845 assembly trees over a graph of 136 nodes
    // (its repairs more plans still): far more than 0.2 s lists, and the first come at once. The
    // list is cut at the time limit, by the list's own check between plans or by a graph
    // expansion; what was streamed comes whole, and the status is 3, not 0.
    const std::string chain = write("chain.json", aoplan::testing::chain_product(16));
    struct Case {
        std::string args;
        std::size_t tasks;  // in each plan
    };
    for (const Case& c : {Case{"plan " + chain + " --jsonl --time-limit 0.2", 15},
                          Case{"replace " + chain + " --part p8 --jsonl --time-limit 0.2", 0}}) {
        SCOPED_TRACE(c.args);
        const Outcome r = run_piped(c.args, count_and_last);
        EXPECT_EQ(r.status, 3) << r.err;
        EXPECT_EQ(r.err.rfind("error: the time limit was reached after ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find("raise --time-limit"), std::string::npos) << r.err;
        const Tail t = tail_of(r.out);
        ASSERT_GT(t.lines, 0) << r.out;
        const auto plan = nlohmann::json::parse(t.last);  // the last line is whole
        if (c.tasks) {
            EXPECT_EQ(plan["tasks"].size(), c.tasks);
        } else {
            EXPECT_EQ(plan["part"], "p8");
        }
        // Stopped between plans (rather than in a graph expansion): the message counts the lines.
        if (r.err.find(" nodes and ") == std::string::npos) {
            EXPECT_EQ(r.err.rfind("error: the time limit was reached after " + std::to_string(t.lines) + " plan", 0), 0u)
                << r.err;
        }
    }
    // Plans as text: the same.
    const Outcome text = run_piped("plan " + chain + " --time-limit 0.2", "grep -c '^Plan '");
    EXPECT_EQ(text.status, 3) << text.err;
    EXPECT_GT(std::stoll(text.out), 0);
    EXPECT_NE(text.err.find("raise --time-limit"), std::string::npos) << text.err;
}

TEST_F(Limits, LimitOnPlansIsARequestNotALimitError) {
    // --limit N stops the list where the user asked: success, with exactly N plans, whatever
    // other limits are set (and not reached).
    const std::string chain = write("chain.json", aoplan::testing::chain_product(16));
    const std::string limits = " --time-limit 60 --max-nodes 100000 --max-memory 1000";
    Outcome r = run("plan " + chain + " --jsonl --limit 5" + limits);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 5);
    EXPECT_EQ(r.err, "");
    r = run("replace " + chain + " --part p8 --limit 3" + limits);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Plan 3: replace p8"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("Plan 4:"), std::string::npos) << r.out;
    r = run("plan " + chain + " --limit 0" + limits);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST_F(Limits, ChangesRankingCutShortBeforeAPlanIsALimitNotNoPlan) {
    // An 8-part chain whose attachments need three tools in turn, a tool change costing 100 times
    // a task: the bound (times only) is loose, so the changes search for --top 2 (no incumbent)
    // takes hundreds of states before its first plan, past a time limit of a microsecond. The
    // plans exist (without the limit: status 0), so the status is 3, not 1.
    auto name = [](char letter, int i) {  // p3, t1, a7
        std::string out(1, letter);
        out += std::to_string(i);
        return out;
    };
    nlohmann::json m = {{"parts", nlohmann::json::array()}, {"contacts", nlohmann::json::array()},
                        {"attachments", nlohmann::json::array()}, {"resources", {{"tools", {"t0", "t1", "t2"}}}},
                        {"costs", {{"tool_change", 100}}}};
    for (int i = 0; i < 8; ++i) m["parts"].push_back({{"id", name('p', i)}});
    for (int i = 0; i + 1 < 8; ++i) {
        const nlohmann::json pair = {name('p', i), name('p', i + 1)};
        const nlohmann::json tool = {{"tools", {name('t', i % 3)}}};
        m["contacts"].push_back({{"parts", pair}});
        m["attachments"].push_back({{"id", name('a', i)}, {"type", "screw"}, {"parts", pair},
                                    {"requires", {{"disassembly", tool}, {"assembly", tool}}}});
    }
    const std::string model = write("tools.json", m.dump());
    for (const std::string& command : {"plan " + model, "replace " + model + " --part p5"}) {
        SCOPED_TRACE(command);
        const Outcome found = run(command + " --top 2 --criterion changes --json");
        ASSERT_EQ(found.status, 0) << found.err;
        EXPECT_EQ(nlohmann::json::parse(found.out)["plans"].size(), 2u);
        const Outcome cut = run(command + " --top 2 --criterion changes --time-limit 0.000001");
        EXPECT_EQ(cut.status, 3) << cut.err;
        // Stopped in the search, or in one of its graphs, which share its deadline.
        EXPECT_EQ(cut.err.rfind("error: the time limit was reached ", 0), 0u) << cut.err;
        EXPECT_NE(cut.err.find("raise --time-limit (0 for no limit)\n"), std::string::npos) << cut.err;
        EXPECT_EQ(cut.out, "");
    }
}

TEST_F(Limits, InterruptGivesStatus130) {
    // Ctrl-C while the graph of the complete 22-part product is counted, while plans of the
    // 16-part chain are listed, and while the repair plans of the 30-part chain are counted
    // over benches (see TimeAndMemoryLimitsStopARepairCountSayingHowFarItGot): each stops with
    // status 130 (an exit, not death by the signal) and says how far it got.
    const std::string complete = write("complete.json", aoplan::testing::complete_product(22));
    const std::string chain16 = write("chain16.json", aoplan::testing::chain_product(16));
    const std::string chain30 = write("chain30.json", aoplan::testing::chain_product(30));
    struct Case {
        std::vector<std::string> args;
        std::string said, how_far;
    };
    const Case cases[] = {
        {{"count", complete}, "error: interrupted after ", " nodes and "},
        {{"plan", chain16}, "error: interrupted after ", ""},  // N plans, or nodes and hyperarcs
        {{"replace", chain30, "--part", "p15", "--count"}, "error: interrupted while counting repair plans, after ",
         " of the 4703712233037 disassembly trees"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args.front());
        const Outcome r = run_interrupted(c.args, 200ms);
        EXPECT_EQ(r.status, 130) << r.err;
        EXPECT_EQ(r.err.rfind(c.said, 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.how_far), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("stopped at your request"), std::string::npos) << r.err;
    }
}

TEST_F(Limits, GeneratorsGiveTheSameCounts) {
    const std::string model = write("chain.json", aoplan::testing::chain_product(12));
    std::string first;
    for (const std::string g : {"fast", "connected", "naive"}) {
        const Outcome r = run("count " + model + " --json --generator " + g);
        EXPECT_EQ(r.status, 0) << r.err;
        if (first.empty()) first = r.out;
        EXPECT_EQ(r.out, first);
    }
    const Outcome bad = run("count " + model + " --generator quick");
    EXPECT_EQ(bad.status, 2);
}

TEST_F(Limits, ThreadCountsGiveTheSameOutput) {
    // Counting runs on --threads threads; its output must not depend on them. The counts are
    // DESIGN §8's: complete 11 (2047 nodes, 86,526 hyperarcs), chain 70 (more than 64 parts).
    const std::string complete = write("complete.json", aoplan::testing::complete_product(11));
    const std::string chain = write("chain.json", aoplan::testing::chain_product(70));
    const std::pair<std::string, std::string> cases[] = {
        {"count " + complete + " --json", R"("nodes":2047,"hyperarcs":86526)"},
        {"count " + chain + " --json --mode disassembly", R"("nodes":2485,"hyperarcs":57155)"}};
    for (const auto& [command, counts] : cases) {
        SCOPED_TRACE(command);
        std::string first;
        for (const std::string threads : {"1", "2", "3"}) {
            const Outcome r = run(command + " --threads " + threads);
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
