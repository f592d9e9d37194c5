// The command line contract of DESIGN §5: output shapes, and exit statuses 0, 1, 2 and 130
// with messages that say what is wrong (status 3, a limit, in limits_test.cpp).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace {

namespace fs = std::filesystem;
using aoplan::testing::Outcome;
using aoplan::testing::slurp;

class Cli : public aoplan::testing::CliFixture {
protected:
    // `aoplan ARGS` is refused as bad input or usage (status 2), with `words` in the message.
    void expect_refused(const std::string& args, const std::string& words) {
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_NE(r.err.find(words), std::string::npos) << args << "\n" << r.err;
    }
};

// A write error is an error: output that could not be written never ends with status 0.
TEST_F(Cli, WriteErrorsOnStandardOutputAreErrors) {
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    for (const std::string& args : {std::string("count ") + example("satellite.json"),
                                    std::string("plan ") + example("four-part.json") + " --jsonl",
                                    std::string("replace ") + example("satellite.json") + " --part M"}) {
        const int raw = std::system((std::string(AOPLAN_CLI) + " " + args + " >/dev/full 2>" + path("err")).c_str());
        EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2) << args;
        EXPECT_NE(slurp(path("err")).find("the output could not be written"), std::string::npos) << args;
    }
}

TEST_F(Cli, CountJsonHasTheContractFields) {
    const Outcome r = run("count " + example("four-part.json") + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    // Every document names the version that wrote it and its schema (schemas/count.schema.json).
    EXPECT_EQ(j["aoplan_version"], AOPLAN_VERSION);
    EXPECT_EQ(j["schema"], "urn:aoplan:count:1");
    j.erase("aoplan_version");
    j.erase("schema");
    EXPECT_EQ(j, nlohmann::json::parse(R"({"mode": "assembly", "nodes": 12, "hyperarcs": 15, "trees": 8, "sequences": 10})"));
}

TEST_F(Cli, CountsBeyondSixtyFourBitsAreExactJsonIntegers) {
    const std::string model = write("chain.json", aoplan::testing::chain_product(30));
    const Outcome r = run("count " + model + " --json --mode disassembly");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"sequences\":8841761993739701954543616000000"), std::string::npos) << r.out;
}

TEST_F(Cli, ReplaceCountJson) {
    const Outcome r = run("replace " + example("four-part.json") + " --part b --count --json");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["schema"], "urn:aoplan:repair-count:1");
    j.erase("aoplan_version");
    j.erase("schema");
    EXPECT_EQ(j, nlohmann::json::parse(R"({"part": "b", "disassembly_trees": 8, "plans": 40, "sequences": 48})"));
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

// The lines of a --jsonl stream, each parsed.
std::vector<nlohmann::json> json_lines(const std::string& text) {
    std::vector<nlohmann::json> out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
    return out;
}

TEST_F(Cli, PlanJsonlPrintsExactlyLimitLinesEachAPlanOfTheJsonDocument) {
    // 10395 trees (DESIGN §8: (2n-3)!! for n = 7), more than the limit.
    const std::string model = write("complete.json", aoplan::testing::complete_product(7));
    const Outcome r = run("plan " + model + " --jsonl --limit 2500");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2500);
    const auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 2500u);
    // The same plans as the one --json document (written through nlohmann::json).
    const Outcome doc = run("plan " + model + " --json --limit 2500");
    ASSERT_EQ(doc.status, 0) << doc.err;
    const auto plans = nlohmann::json::parse(doc.out)["plans"];
    ASSERT_EQ(plans.size(), 2500u);
    for (std::size_t k = 0; k < lines.size(); ++k) {
        EXPECT_EQ(lines[k]["mode"], "assembly");
        EXPECT_EQ(lines[k]["tasks"].size(), 6u);
        ASSERT_EQ(lines[k], plans[k]) << "plan " << k;
    }
    // Through a pipe, byte for byte the same.
    const Outcome piped = run("plan " + model + " --jsonl --limit 2500 | cat");
    EXPECT_EQ(piped.out, r.out);
    // No limit: every plan; --limit 0: none, and success.
    const Outcome all = run("plan " + example("four-part.json") + " --jsonl");
    ASSERT_EQ(all.status, 0) << all.err;
    EXPECT_EQ(json_lines(all.out).size(), 8u);
    const Outcome none = run("plan " + model + " --jsonl --limit 0");
    EXPECT_EQ(none.status, 0) << none.err;
    EXPECT_EQ(none.out, "");
}

TEST_F(Cli, ReplaceJsonlLinesArePlansOfTheJsonDocument) {
    const std::string model = write("complete.json", aoplan::testing::complete_product(6));
    for (const std::string args : {" --part p2", " --part p0,p5", " --part p1 --modules --spares p2,p3"}) {
        SCOPED_TRACE(args);
        const Outcome r = run("replace " + model + args + " --jsonl --limit 2000");
        ASSERT_EQ(r.status, 0) << r.err;
        const auto lines = json_lines(r.out);
        const Outcome doc = run("replace " + model + args + " --json --limit 2000");
        ASSERT_EQ(doc.status, 0) << doc.err;
        const auto plans = nlohmann::json::parse(doc.out)["plans"];
        ASSERT_EQ(lines.size(), plans.size());
        EXPECT_EQ(lines.size(), 2000u);
        for (std::size_t k = 0; k < lines.size(); ++k) ASSERT_EQ(lines[k], plans[k]) << "plan " << k;
        // With --draw the stream takes another way through the library: the same lines.
        const Outcome drawn = run("replace " + model + args + " --jsonl --limit 2000 --draw " + path("first.dot"));
        ASSERT_EQ(drawn.status, 0) << drawn.err;
        EXPECT_EQ(drawn.out, r.out);
        EXPECT_NE(slurp(path("first.dot")).find("digraph"), std::string::npos);
    }
}

TEST_F(Cli, InterruptedJsonlStreamEndsWithWholeLinesAndStatus130) {
    // Ctrl-C once the first line has arrived (so the handler is in place), while the reader
    // holds the pipe without reading, so the stream waits on a full pipe; then every line listed
    // must arrive, whole, and the command stop with status 130.
    const std::string model = write("complete.json", aoplan::testing::complete_product(9));
    const std::string fifo = path("fifo"), out = path("out");
    ASSERT_EQ(std::system(("mkfifo " + fifo).c_str()), 0);
    const std::string script = std::string(AOPLAN_CLI) + " plan " + model + " --jsonl --limit 20000 >" + fifo + " 2>" +
                               path("err") + " & pid=$!; exec 3<" + fifo + "; read -r first <&3; echo \"$first\" >" +
                               out + "; kill -INT $pid; sleep 0.3; cat <&3 >>" + out + "; wait $pid; echo $? >" +
                               path("status");
    ASSERT_EQ(std::system(("sh -c '" + script + "'").c_str()), 0);
    EXPECT_EQ(slurp(path("status")), "130\n");
    const std::string err = slurp(path("err"));
    EXPECT_EQ(err.rfind("error: interrupted after ", 0), 0u) << err;
    EXPECT_NE(err.find("stopped at your request"), std::string::npos) << err;
    const std::string text = slurp(out);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    const auto lines = json_lines(text);
    EXPECT_LT(lines.size(), 20000u);
    for (const auto& plan : lines) EXPECT_EQ(plan["tasks"].size(), 8u);
    // Stopped between plans (rather than in a graph expansion): the message counts the lines.
    const std::string said = "error: interrupted after " + std::to_string(lines.size()) + " plan";
    if (err.find(" nodes and ") == std::string::npos) {
        EXPECT_EQ(err.rfind(said, 0), 0u) << err;
    }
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

TEST_F(Cli, PlanDrawingsNumberTheStepsOfTheWorkOrder) {
    // Every step of the work order (text) appears beside its junction in the drawing, with the
    // same number and direction: "N. Separate {..} from {..}: move {..} along D" -> "N. D".
    for (const std::string& args : {"replace " + example("satellite.json") + " --part M --best",
                                    "replace " + example("laptop.json") + " --part fan --best",
                                    "replace " + example("sparse40.json") + " --part p30 --best"}) {
        SCOPED_TRACE(args);
        const Outcome r = run(args + " --draw " + path("plan.dot"));
        ASSERT_EQ(r.status, 0) << r.err;
        const std::string dot = slurp(path("plan.dot"));
        // Read line by line (std::regex makes g++ 12 warn falsely under the sanitizers).
        std::istringstream lines(r.out);
        std::size_t steps = 0;
        for (std::string line; std::getline(lines, line);) {
            const std::size_t dot_at = line.find(". ");
            const std::size_t along = line.find(" along ");
            if (dot_at == std::string::npos || along == std::string::npos || line.find(": move {") == std::string::npos) continue;
            const std::string number = line.substr(line.find_first_not_of(' '), dot_at - line.find_first_not_of(' '));
            const std::size_t from = along + 7;
            const std::string direction = line.substr(from, line.find_first_of(" .", from) - from);
            std::string note = ">";  // appended: g++ 12 warns falsely (-Wrestrict) on ">" + std::string
            note += number;
            note += ". ";
            note += direction;
            EXPECT_NE(dot.find(note), std::string::npos) << line;
            ++steps;
        }
        EXPECT_GE(steps, 2u);
    }
    // Fasteners and tools, as the text says them.
    const Outcome satellite = run("replace " + example("satellite.json") + " --part M --best --draw " + path("plan.dot"));
    ASSERT_EQ(satellite.status, 0) << satellite.err;
    EXPECT_NE(slurp(path("plan.dot")).find("1. +z; screws-P; screwdriver, gripper_opening 300, torque 1.5"), std::string::npos);
    EXPECT_NE(slurp(path("plan.dot")).find("4. -z; bolts-M; hex-4, torque 4.5"), std::string::npos);
}

TEST_F(Cli, WholeGraphDrawingsStopWhereGraphvizWouldTakeMinutes) {
    // The 12-part chain's graph has 286 hyperarcs (C(13,3)): drawn. The 14-part chain's 455
    // are refused at once, with advice, unless --force; a plan over it is drawn without the graph.
    const std::string chain12 = write("chain12.json", aoplan::testing::chain_product(12));
    const std::string chain14 = write("chain14.json", aoplan::testing::chain_product(14));
    Outcome r = run("graph " + chain12 + " -o " + path("g12.dot"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string g12 = slurp(path("g12.dot"));
    EXPECT_NE(g12.find("h285 [shape=point"), std::string::npos);
    EXPECT_EQ(g12.find("h286 [shape=point"), std::string::npos);
    for (const std::string format : {"dot", "svg"}) {
        r = run("graph " + chain14 + " --format " + format + " -o " + path("g14." + format));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("the graph has more than 300 hyperarcs"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("g14." + format)));
    }
    r = run("graph " + chain14 + " --force -o " + path("g14.dot"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(slurp(path("g14.dot")).find("h454 [shape=point"), std::string::npos);
    r = run("replace " + chain14 + " --part p5 --best --draw " + path("plan14.dot"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string plan = slurp(path("plan14.dot"));
    // Only the plan's own two tasks (p0-p4 off, then p5, and back the same ways): two junctions.
    EXPECT_NE(plan.find("h1 [shape=point"), std::string::npos);
    EXPECT_EQ(plan.find("h2 [shape=point"), std::string::npos);
}

TEST_F(Cli, BestAndTopInTheShapesOfDesignNine) {
    Outcome r = run("replace " + example("satellite.json") + " --part M --best --criterion time --json");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["part"], "M");
    EXPECT_EQ(j["criterion"], "time");
    EXPECT_EQ(j["cost"], 219.0);  // worked out in tests/plans/best_plans_test.cpp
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

// Issue 11, "the CLI habits users expect": each was seen failing by a new user.

TEST_F(Cli, MistypedCommandsOptionsAndPartsSuggestTheNearest) {
    const std::string satellite = example("satellite.json");
    Outcome r = run("repalce " + satellite + " --part M");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("error: unknown command \"repalce\" (did you mean \"replace\"?)\n", 0), 0u) << r.err;
    // CLI11 alone would say "--part is required": the typo is the news.
    r = run("replace " + satellite + " --prat M");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("error: unknown option \"--prat\" (did you mean \"--part\"?)\n", 0), 0u) << r.err;
    expect_refused("replace " + satellite + " --part M --mod", "unknown option \"--mod\" (did you mean \"--modules\"?)");
    expect_refused("replace " + satellite + " --part m", "--part: unknown part \"m\" (did you mean \"M\"?)");
    expect_refused("replace " + satellite + " --part M --spares a,B", "--spares: unknown part \"a\" (did you mean \"A\"?)");
    // Nothing near: the parts the model has, abbreviated when there are many.
    expect_refused("replace " + satellite + " --part Q", "unknown part \"Q\" (the model has F, P, M, A, B)");
    expect_refused("replace " + example("sparse40.json") + " --part q",
                   "unknown part \"q\" (the model has 40 parts: p0, p1, p2, p3, p4, p5, \u2026, p38, p39)");
    // State files and models get the same hints.
    const std::string state = write("state.json", R"({"faulty": ["m"]})");
    expect_refused("replan " + satellite + " --state " + state, state + ": /faulty/0: unknown part \"m\" (did you mean \"M\"?)");
    const std::string model = write("m.json", R"({"parts": [{"id": "F"}, {"id": "M"}], "contacts": [{"parts": ["f", "M"]}]})");
    expect_refused("check " + model, model + ": /contacts/0/parts/0: unknown part \"f\" (did you mean \"F\"?)");
}

TEST_F(Cli, VersionAndUsage) {
    Outcome r = run("--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, std::string("aoplan ") + AOPLAN_VERSION + "\n");
    // Alone: the usage on standard output (what was asked for), with the status of a usage error.
    r = run("");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("Usage: aoplan [OPTIONS] SUBCOMMAND"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("replace"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "");
    // The usage names the program, not the path it was run by.
    r = run("replace --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Usage: aoplan replace [OPTIONS] MODEL"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find(AOPLAN_CLI), std::string::npos) << r.out;
}

TEST_F(Cli, DashReadsTheModelFromStandardInput) {
    const std::string four = example("four-part.json");
    Outcome r = run("count - --json <" + four);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, run("count " + four + " --json").out);
    r = run("check - <" + four);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("standard input: four-part product", 0), 0u) << r.out;
    const std::string bad = write("bad.json", R"({"parts": [{"id": "A"}], "contacts": [{"parts": ["A", "Q"]}]})");
    r = run("count - <" + bad);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "error: standard input: /contacts/0/parts/1: unknown part \"Q\"\n");
    r = run("replace " + example("satellite.json") + " --part M --count --resources - <" + example("satellite-weak-robot.json"));
    EXPECT_EQ(r.status, 1) << r.err;  // the weak robot: bolts-M needs torque 5
    EXPECT_NE(r.err.find("torque 5 > 3 available"), std::string::npos) << r.err;
    // Standard input is read once.
    r = run("count - --resources - <" + four);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("MODEL and --resources both read standard input"), std::string::npos) << r.err;
    r = run("replan - --state - <" + four);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("MODEL and --state both read standard input"), std::string::npos) << r.err;
    // The bound on files holds for standard input too.
    if (fs::exists("/dev/zero")) {
        r = run("count - </dev/zero");
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("standard input: larger than 256 MiB"), std::string::npos) << r.err;
    }
    r = run("count " + dir_.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(dir_.string() + ": is a directory, not a file"), std::string::npos) << r.err;
}

TEST_F(Cli, OptionsThatWouldBeIgnoredTogetherAreRefused) {
    const std::string replace = "replace " + example("satellite.json") + " --part M ";
    const std::vector<std::pair<std::string, std::vector<std::string>>> conflicts{
        {replace + "--count --jsonl", {"--count", "--jsonl"}},
        {replace + "--count --best", {"--count", "--best"}},
        {replace + "--count --top 2", {"--count", "--top"}},
        {replace + "--count --limit 2", {"--count", "--limit"}},
        {replace + "--count --draw " + path("d.dot"), {"--count", "--draw"}},
        {replace + "--count --criterion tasks", {"--count", "--criterion"}},
        {replace + "--best --limit 2", {"--best", "--limit"}},
        {replace + "--top 2 --limit 1", {"--top", "--limit"}},
        {replace + "--best --jsonl", {"--best", "--jsonl"}},
        {replace + "--top 2 --jsonl", {"--top", "--jsonl"}},
        {"plan " + example("four-part.json") + " --best --limit 2", {"--best", "--limit"}},
        {"plan " + example("four-part.json") + " --top 2 --jsonl", {"--top", "--jsonl"}},
        {"replan " + example("satellite.json") + " --state " + path("s.json") + " --count --jsonl", {"--count", "--jsonl"}},
    };
    for (const auto& [args, names] : conflicts) {
        SCOPED_TRACE(args);
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.out, "");
        for (const std::string& n : names) EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
    }
    // --criterion ranks: alone it would be ignored.
    Outcome r = run("plan " + example("four-part.json") + " --criterion changes --limit 1");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--criterion ranks plans: give --best or --top K"), std::string::npos) << r.err;
    // What goes together still does.
    for (const std::string& args : {replace + "--count --json", replace + "--best --json --criterion tasks",
                                    replace + "--top 2 --json", replace + "--jsonl --limit 2",
                                    replace + "--best --draw " + path("best.dot"), replace + "--count --modules"}) {
        SCOPED_TRACE(args);
        r = run(args);
        EXPECT_EQ(r.status, 0) << r.err;
    }
}

// DESIGN §2: a contact's `free` list says where its first part may go; a blocking entry that
// says it may not is a contradiction, and every command refuses the model, naming both places.
TEST_F(Cli, ContradictoryModelsAreRefusedNamingBothPlaces) {
    const std::string m = write("m.json", R"({"parts": [{"id": "a"}, {"id": "b"}],
        "contacts": [{"parts": ["a", "b"], "free": ["+z"]}],
        "blocking": [{"part": "a", "by": "b", "directions": ["+z"]}]})");
    for (const char* command : {"check ", "count ", "replace --part a "}) {
        SCOPED_TRACE(command);
        const Outcome r = run(command + m);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_NE(r.err.find(m + ": /blocking/0/directions/0: \"a\" blocked by \"b\" along +z contradicts /contacts/0/free/0"),
                  std::string::npos) << r.err;
    }
    // Read from the other side: b blocked by a along -z is a blocked by b along +z.
    const std::string other = write("o.json", R"({"parts": [{"id": "a"}, {"id": "b"}],
        "contacts": [{"parts": ["a", "b"], "free": ["+z"]}],
        "blocking": [{"part": "b", "by": "a", "directions": ["+x", "-z"]}]})");
    const Outcome r = run("check " + other);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/blocking/0/directions/1: \"b\" blocked by \"a\" along -z contradicts /contacts/0/free/0"),
              std::string::npos) << r.err;
}

TEST_F(Cli, TextOutputSaysThingsOnce) {
    // The flashlight's glue is called glue, its thread thread.
    Outcome r = run("replace " + example("flashlight.json") + " --part lens");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("it would break the permanent glue\n"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("glue glue"), std::string::npos) << r.err;
    r = run("replace " + example("flashlight.json") + " --part bat2 --limit 1");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Release thread."), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("(thread)"), std::string::npos) << r.out;
    // An attachment whose id does not say its kind keeps it.
    r = run("replace " + example("laptop.json") + " --part fan --best");
    EXPECT_NE(r.out.find("plug-fan (connector)"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("screws-fan (screw)"), std::string::npos) << r.out;
    // Imported parts are named by their ids: "replace 01 (01)" said it twice.
    const std::string m = write("m.json", R"({"parts": [{"id": "01", "name": "01"}, {"id": "02", "name": "the leg"}],
        "contacts": [{"parts": ["01", "02"]}], "spares": ["02"]})");
    r = run("replace " + m + " --part 01 --part 02 --limit 1");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("Plan 1: replace 01, 02 (the leg)\n", 0), 0u) << r.out;
}

TEST_F(Cli, LongPartListsAreAbbreviatedInTextOnly) {
    Outcome r = run("replace " + example("sparse40.json") + " --part p0 --limit 1");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("1. Separate {p0} from {p1 p2 p3 p4 p5 p6 \u2026 p38 p39} (39 parts): move {p0} along"),
              std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("p20"), std::string::npos) << r.out;
    r = run("replace " + example("sparse40.json") + " --part p0 --limit 1 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["plans"][0]["disassembly"][0]["fixed"].size(), 39u);
    r = run("check " + example("sparse40.json"));
    EXPECT_NE(r.out.find("  parts: 40 (p0, p1, p2, p3, p4, p5, \u2026, p38, p39)\n"), std::string::npos) << r.out;
}

}  // namespace
