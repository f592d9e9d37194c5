// The command line contract of DESIGN §5: output shapes, and exit statuses 0, 1 and 2 with
// messages that say what is wrong.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace {

namespace fs = std::filesystem;
using aoplan::testing::Outcome;
using aoplan::testing::slurp;

class Cli : public aoplan::testing::CliFixture {};

TEST_F(Cli, CountJsonHasTheContractFields) {
    const Outcome r = run("count " + example("four-part.json") + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j, nlohmann::json::parse(R"({"mode": "assembly", "nodes": 12, "hyperarcs": 15, "trees": 8, "sequences": 10})"));
}

TEST_F(Cli, CountsBeyondSixtyFourBitsAreExactJsonIntegers) {
    const std::string model = write("chain.json", aoplan::testing::chain_product(30));
    const Outcome r = run("count " + model + " --json --mode disassembly");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"sequences\": 8841761993739701954543616000000"), std::string::npos) << r.out;
}

TEST_F(Cli, ReplaceCountJson) {
    const Outcome r = run("replace " + example("four-part.json") + " --part b --count --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out),
              nlohmann::json::parse(R"({"part": "b", "disassembly_trees": 8, "plans": 40, "sequences": 48})"));
}

TEST_F(Cli, ReplaceJsonlStreamsOnePlanPerLineAndObeysLimit) {
    Outcome r = run("replace " + example("four-part.json") + " --part b --jsonl");
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    std::size_t n = 0;
    for (std::string line; std::getline(lines, line); ++n) {
        const auto plan = nlohmann::json::parse(line);
        EXPECT_EQ(plan["part"], "b");
        EXPECT_EQ(plan["replacements"][0]["kind"], "spare_part");
        EXPECT_FALSE(plan["disassembly"].empty());
    }
    EXPECT_EQ(n, 40u);
    r = run("replace " + example("four-part.json") + " --part b --json --limit 5");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc["part"], "b");
    EXPECT_EQ(doc["plans"].size(), 5u);
}

TEST_F(Cli, ReplaceTextReadsLikeAWorkOrder) {
    const Outcome r = run("replace " + example("satellite.json") + " --part M --limit 1");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* words : {"Plan 1: replace M", "Disassembly", "Separate {P A} from {F M B}", "along +z",
                              "Release screws-P", "Replace M with its spare", "Reassembly", "Fasten bolts-M",
                              "torque 4.5"})
        EXPECT_NE(r.out.find(words), std::string::npos) << words << "\n" << r.out;
}

TEST_F(Cli, NoPlanExitsOneWithTheReason) {
    const Outcome r = run("replace " + example("satellite.json") + " --part M --resources " +
                      example("satellite-weak-robot.json"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bolts-M"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("torque 5 > 3 available"), std::string::npos) << r.err;
    const Outcome a = run("replace " + example("satellite.json") + " --part A --count");
    EXPECT_EQ(a.status, 1);
    EXPECT_NE(a.err.find("clamp-A"), std::string::npos) << a.err;
    const Outcome full = run("plan " + example("satellite.json") + " --mode disassembly");
    EXPECT_EQ(full.status, 1);
    EXPECT_NE(full.err.find("clamp-A"), std::string::npos) << full.err;
}

TEST_F(Cli, BadInputExitsTwoNamingFileAndPlace) {
    const std::string bad = write("bad.json", R"({"parts": [{"id": "A"}], "contacts": [{"parts": ["A", "Q"]}]})");
    Outcome r = run("count " + bad);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(bad + ": /contacts/0/parts/1: unknown part \"Q\""), std::string::npos) << r.err;
    r = run("replace " + example("satellite.json") + " --part Q");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown part \"Q\""), std::string::npos) << r.err;
    r = run("replace " + example("satellite.json") + " --part M --spares M,Z");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--spares"), std::string::npos) << r.err;
    r = run("count " + (dir_ / "missing.json").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
    r = run("count " + example("four-part.json") + " --mode sideways");
    EXPECT_EQ(r.status, 2);
    r = run("frobnicate");
    EXPECT_EQ(r.status, 2);
    r = run("replace " + example("four-part.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--part"), std::string::npos) << r.err;
}

TEST_F(Cli, CheckSummarisesAndWarns) {
    const std::string m = write("w.json", R"({"parts": [{"id": "A"}, {"id": "B"}, {"id": "C"}],
        "contacts": [{"parts": ["A", "B"]}],
        "tasks": [{"split": [["A", "C"], ["B"]], "feasible": true}]})");
    const Outcome r = run("check " + m);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("parts: 3"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/tasks/0/split"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not connected"), std::string::npos) << r.err;
}

TEST_F(Cli, GraphDotAndJson) {
    Outcome r = run("graph " + example("four-part.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("digraph"), std::string::npos);
    EXPECT_NE(r.out.find("label=\"a b c d\""), std::string::npos) << r.out;
    r = run("graph " + example("four-part.json") + " --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["nodes"].size(), 12u);
    EXPECT_EQ(j["hyperarcs"].size(), 15u);
}

TEST_F(Cli, SvgThroughGraphviz) {
    if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
    const fs::path svg = dir_ / "g.svg";
    Outcome r = run("graph " + example("satellite.json") + " --format svg -o " + svg.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
    const fs::path plan = dir_ / "plan.svg";
    r = run("replace " + example("satellite.json") + " --part M --limit 1 --draw " + plan.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string drawn = slurp(plan);
    EXPECT_NE(drawn.find("firebrick"), std::string::npos);
    EXPECT_NE(drawn.find("royalblue"), std::string::npos);
}

TEST_F(Cli, BestAndTopInTheShapesOfDesignNine) {
    Outcome r = run("replace " + example("satellite.json") + " --part M --best --criterion time --json");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["part"], "M");
    EXPECT_EQ(j["criterion"], "time");
    EXPECT_EQ(j["cost"], 219.0);  // worked out in tests/best_plans_test.cpp
    EXPECT_EQ(j["plan"]["disassembly"].size(), 2u);
    r = run("replace " + example("satellite.json") + " --part M --top 3 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["plans"].size(), 3u);
    EXPECT_EQ(j["plans"][0]["cost"], 219.0);
    EXPECT_EQ(j["plans"][2]["cost"], 251.0);
    r = run("plan " + example("four-part.json") + " --best --criterion makespan --json");
    ASSERT_EQ(r.status, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j.contains("part"));
    EXPECT_EQ(j["cost"], 2.0);  // two joins in parallel, then the last
    r = run("replace " + example("satellite.json") + " --part M --best --criterion changes");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Cost (changes): 254 s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tool changes: 2 x 15 s"), std::string::npos) << r.out;
    r = run("replace " + example("satellite.json") + " --part M --best --top 2");
    EXPECT_EQ(r.status, 2);  // one or the other
    r = run("replace " + example("satellite.json") + " --part M --best --criterion cheapest");
    EXPECT_EQ(r.status, 2);
}

TEST_F(Cli, ReplanContinuesAndNamesTheSeizedBolt) {
    const std::string fresh = write("fresh.json", R"({"faulty": ["M"]})");
    Outcome a = run("replan " + example("satellite.json") + " --state " + fresh + " --count --json");
    Outcome b = run("replace " + example("satellite.json") + " --part M --count --json");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
    const std::string midway = write("mid.json", R"({"faulty": ["M"], "bench": [["P", "A"], ["F", "M", "B"]]})");
    a = run("replan " + example("satellite.json") + " --state " + midway + " --best --json");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(nlohmann::json::parse(a.out)["cost"], 189.0);  // 219 less the 30 s of taking P+A off
    const std::string seized = write("seized.json", R"({"faulty": ["M"], "bench": [["P", "A"], ["F", "M", "B"]],
                                                        "seized": ["bolts-M"]})");
    a = run("replan " + example("satellite.json") + " --state " + seized + " --best");
    EXPECT_EQ(a.status, 1);
    EXPECT_NE(a.err.find("bolts-M, which is seized"), std::string::npos) << a.err;
    const std::string bad = write("bad.json", R"({"faulty": ["M"], "bench": [["P", "A"]]})");
    a = run("replan " + example("satellite.json") + " --state " + bad);
    EXPECT_EQ(a.status, 2);
    EXPECT_NE(a.err.find(bad + ": /bench"), std::string::npos) << a.err;
}

TEST_F(Cli, SeveralFaultyParts) {
    Outcome r = run("replace " + example("four-part.json") + " --part a,d --count --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["part"], nlohmann::json::parse(R"(["a", "d"])"));
    const Outcome again = run("replace " + example("four-part.json") + " --part a --part d --count --json");
    EXPECT_EQ(again.out, r.out);
}

}  // namespace
