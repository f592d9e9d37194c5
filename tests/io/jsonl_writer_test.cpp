// The direct JSON-lines writer against the nlohmann-based writer of json_writer.hpp (built on
// JSON trees, so independent of it): every line parses to the value to_json gives, and is its
// compact dump byte for byte. Plans of the bundled examples, of random products, repair plans,
// requirements with tools and quantities, and ids that need escaping.

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/jsonl_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "reference/random_model.hpp"
#include "support/cli_fixture.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace {

using aoplan::testing::Loaded;
using nlohmann::json;

// One line of the writer against the JSON value it must hold.
void expect_line(const std::string& line, const json& expected) {
    ASSERT_FALSE(line.empty());
    EXPECT_EQ(line.back(), '\n');
    EXPECT_EQ(line.find('\n'), line.size() - 1) << "one line only";
    EXPECT_EQ(json::parse(line), expected) << line;
    EXPECT_EQ(line, expected.dump() + "\n");
}

// A product's full plans in one mode, and the writer of their lines.
struct FullPlans {
    FullPlans(const Loaded& l, aoplan::Mode mode)
        : graph(l.feasibility, mode), space(graph, goals), trees(space, graph.root()), writer(l.model), cached(writer, graph),
          uncached(writer, graph, 0) {}
    aoplan::AndOrGraph graph;
    aoplan::SinglePartGoals goals;
    aoplan::SearchSpace space;
    aoplan::TreeEnumerator trees;
    const aoplan::JsonlWriter writer;
    aoplan::TreeJsonlWriter cached;    // tasks kept
    aoplan::TreeJsonlWriter uncached;  // tasks written afresh each time
};

// Every full plan of the mode (at most `limit`), written three ways: through the JSON tree
// (the reference), from the AssemblyPlan, and from the tree with tasks cached by hyperarc (with
// the cache and without). Returns how many plans were compared.
std::size_t compare_full_plans(const Loaded& l, aoplan::Mode mode, std::size_t limit) {
    using namespace aoplan;
    FullPlans p(l, mode);
    std::size_t n = 0;
    for (; n < limit; ++n) {
        auto tree = p.trees.next();
        if (!tree) break;
        const AssemblyPlan plan{mode, task_steps(*tree, p.graph)};
        const json expected = to_json(l.model, plan);
        std::string line;
        p.writer.append_line(line, plan);
        expect_line(line, expected);
        for (TreeJsonlWriter* w : {&p.cached, &p.uncached}) {
            line.clear();
            w->append_line(line, *tree);
            expect_line(line, expected);
        }
        if (::testing::Test::HasFailure()) break;
    }
    return n;
}

// The repair stream, twice: next_plan through the JSON tree and JsonlWriter, next_plan_parts
// through RepairJsonlWriter; the same plans in the same order.
std::size_t compare_repair_plans(const Loaded& l, const aoplan::RepairRequest& request, std::size_t limit) {
    using namespace aoplan;
    ReplacePart whole(l.feasibility, request);
    ReplacePart parts(l.feasibility, request);
    const JsonlWriter writer(l.model);
    RepairJsonlWriter streamed(writer);
    std::size_t n = 0;
    for (; n < limit; ++n) {
        auto plan = whole.next_plan();
        auto view = parts.next_plan_parts();
        EXPECT_EQ(plan.has_value(), view.has_value());
        if (!plan || !view) break;
        const json expected = to_json(l.model, *plan);
        std::string line;
        writer.append_line(line, *plan);
        expect_line(line, expected);
        line.clear();
        streamed.append_line(line, *view);
        expect_line(line, expected);
        if (::testing::Test::HasFailure()) break;
    }
    return n;
}

Loaded example(const std::string& name) { return Loaded(aoplan::testing::slurp(aoplan::testing::examples_dir() + "/" + name)); }

TEST(JsonlWriter, EveryPlanOfTheFourPartProduct) {
    const Loaded l = example("four-part.json");
    EXPECT_EQ(compare_full_plans(l, aoplan::Mode::assembly, 1000), 8u);  // DESIGN §8
    EXPECT_EQ(compare_full_plans(l, aoplan::Mode::disassembly, 1000), 8u);
    const std::vector<std::pair<std::string, std::size_t>> repairs{{"a", 23}, {"b", 40}};  // DESIGN §8
    for (const auto& [part, plans] : repairs) {
        SCOPED_TRACE(part);
        EXPECT_EQ(compare_repair_plans(l, aoplan::repair_of(aoplan::PartSet::single(*l.model.find_part(part))), 1000), plans);
    }
}

TEST(JsonlWriter, SatelliteRepairPlans) {
    const Loaded l = example("satellite.json");
    std::size_t total = 0;
    for (aoplan::PartIndex p = 0; p < l.model.part_count(); ++p)
        for (bool modules : {false, true}) {
            SCOPED_TRACE(l.model.parts[p].id + (modules ? " with modules" : ""));
            total += compare_repair_plans(l, aoplan::repair_of(aoplan::PartSet::single(p), modules), 1000);
        }
    // Several faulty parts at once.
    total += compare_repair_plans(l, aoplan::repair_of(aoplan::PartSet::single(0) | aoplan::PartSet::single(2)), 1000);
    EXPECT_GT(total, 0u);
    compare_full_plans(l, aoplan::Mode::assembly, 1000);
    compare_full_plans(l, aoplan::Mode::disassembly, 1000);
}

TEST(JsonlWriter, CompleteProductPlansAndRepairs) {
    // DESIGN §8: (2n-3)!! trees for n = 6; 3103 repair plans of any part for n = 5.
    EXPECT_EQ(compare_full_plans(Loaded(aoplan::testing::complete_product(6)), aoplan::Mode::assembly, 2000), 945u);
    EXPECT_EQ(compare_repair_plans(Loaded(aoplan::testing::complete_product(5)), aoplan::repair_of(aoplan::PartSet::single(2)), 5000),
              3103u);
}

TEST(JsonlWriter, RandomProducts) {
    // Random models carry attachments, requirements (tools and quantities), annotations,
    // unstable sets, spares, modules and resources.
    aoplan::reference::RandomModelOptions options;
    options.costs = true;
    std::size_t plans = 0;
    for (std::uint64_t seed = 0; seed < aoplan::testing::scaled(60); ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Loaded l(aoplan::reference::random_model_json(seed, options));
        plans += compare_full_plans(l, aoplan::Mode::assembly, 100);
        plans += compare_full_plans(l, aoplan::Mode::disassembly, 100);
        for (aoplan::PartIndex p = 0; p < l.model.part_count(); ++p)
            plans += compare_repair_plans(l, aoplan::repair_of(aoplan::PartSet::single(p), p % 2 == 1), 50);
        if (HasFailure()) break;
    }
    EXPECT_GT(plans, 1000u);
}

// TreeJsonlWriter rewrites only the tasks that changed from the previous tree: long streams
// (as `plan --jsonl` writes them, the enumerator's own tree into one buffer that is emptied now
// and then) against JsonlWriter's line of each AssemblyPlan, written whole, byte for byte; with
// the task cache, with none, and with one that fills up during the stream.
std::size_t compare_streamed_full_plans(const Loaded& l, aoplan::Mode mode, std::size_t limit) {
    using namespace aoplan;
    FullPlans p(l, mode);
    TreeJsonlWriter filling(p.writer, p.graph, 3000);
    std::string whole, streamed[3];
    std::size_t n = 0;
    for (; n < limit && p.trees.advance(); ++n) {
        if (n % 97 == 0) {
            whole.clear();
            for (std::string& s : streamed) s.clear();
        }
        p.writer.append_line(whole, AssemblyPlan{mode, task_steps(p.trees.tree(), p.graph)});
        p.cached.append_line(streamed[0], p.trees.tree());
        p.uncached.append_line(streamed[1], p.trees.tree());
        filling.append_line(streamed[2], p.trees.tree());
        for (const std::string& s : streamed) EXPECT_EQ(s, whole) << "plan " << n;
        if (::testing::Test::HasFailure()) break;
    }
    return n;
}

TEST(JsonlWriter, StreamedPlansOfRandomAndCompleteProducts) {
    aoplan::reference::RandomModelOptions options;
    options.costs = true;
    options.max_parts = 9;
    std::size_t plans = 0;
    for (std::uint64_t seed = 0; seed < aoplan::testing::scaled(40); ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Loaded l(aoplan::reference::random_model_json(seed, options));
        plans += compare_streamed_full_plans(l, aoplan::Mode::assembly, 3000);
        plans += compare_streamed_full_plans(l, aoplan::Mode::disassembly, 3000);
        if (HasFailure()) break;
    }
    EXPECT_GT(plans, 20000u);
    const Loaded complete(aoplan::testing::complete_product(7));
    EXPECT_EQ(compare_streamed_full_plans(complete, aoplan::Mode::assembly, 20000), 10395u);  // 11!!
    EXPECT_EQ(compare_streamed_full_plans(complete, aoplan::Mode::disassembly, 20000), 10395u);
}

// Trees of different sizes in any order (of every node of the graph, shuffled with a fixed
// seed): kept tasks at the start and the end of lists of other lengths, and empty lists.
TEST(JsonlWriter, StreamedTreesOfEveryNodeInRandomOrder) {
    using namespace aoplan;
    const Loaded l(aoplan::testing::complete_product(6));
    for (Mode mode : {Mode::assembly, Mode::disassembly}) {
        AndOrGraph graph(l.feasibility, mode);
        graph.expand_all();
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        std::vector<SolutionTree> trees;
        for (NodeId node = 0; node < graph.node_count(); ++node) {
            TreeEnumerator of_node(space, node);
            while (auto t = of_node.next()) trees.push_back(std::move(*t));
        }
        ASSERT_GT(trees.size(), 1000u);
        std::mt19937_64 rng(14);
        const JsonlWriter writer(l.model);
        TreeJsonlWriter streamed(writer, graph);
        std::string whole, got;
        std::size_t at = 0, previous_tasks = 0, other_length = 0;
        for (std::size_t n = 0; n < 30000; ++n) {
            // Mostly near the last tree in the list (trees that share tasks), now and then a jump.
            at = rng() % 8 == 0 ? rng() % trees.size() : (at + 1 + rng() % 3) % trees.size();
            const SolutionTree& tree = trees[at];
            whole.clear();
            got.clear();
            writer.append_line(whole, AssemblyPlan{mode, task_steps(tree, graph)});
            streamed.append_line(got, tree);
            ASSERT_EQ(got, whole) << "tree " << at;
            other_length += tree.task_count() != previous_tasks ? 1 : 0;
            previous_tasks = tree.task_count();
        }
        EXPECT_GT(other_length, 1000u);
    }
}

// The repair stream the same way: RepairJsonlWriter (its reassembly tasks rewritten where they
// changed) against JsonlWriter's line of each RepairPlan, on many plans in a row.
TEST(JsonlWriter, StreamedRepairPlansOfRandomProducts) {
    using namespace aoplan;
    reference::RandomModelOptions options;
    options.max_parts = 8;
    std::size_t plans = 0;
    for (std::uint64_t seed = 0; seed < aoplan::testing::scaled(30); ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Loaded l(reference::random_model_json(seed, options));
        const JsonlWriter writer(l.model);
        for (PartIndex p = 0; p < l.model.part_count(); ++p) {
            ReplacePart whole(l.feasibility, repair_of(PartSet::single(p), p % 2 == 0));
            ReplacePart parts(l.feasibility, repair_of(PartSet::single(p), p % 2 == 0));
            RepairJsonlWriter streamed(writer);
            std::string expected, got;
            for (std::size_t n = 0; n < 2000; ++n, ++plans) {
                auto plan = whole.next_plan();
                auto view = parts.next_plan_parts();
                ASSERT_EQ(plan.has_value(), view.has_value());
                if (!plan) break;
                writer.append_line(expected, *plan);
                streamed.append_line(got, *view);
                ASSERT_EQ(got, expected) << "part " << p << " plan " << n;
                if (n % 89 == 0) {
                    expected.clear();
                    got.clear();
                }
            }
        }
        if (HasFailure()) break;
    }
    EXPECT_GT(plans, 5000u);
}

// write_graph_json writes its text directly; here the document is built as it was before, as
// nlohmann::json objects (to_json of each task, less its node, with parent, children, time and
// the directions' vectors), and dumped: the same bytes.
std::string graph_through_json_trees(const aoplan::AndOrGraph& graph, const aoplan::CostModel& costs) {
    const aoplan::Model& model = graph.model();
    std::string out = "{\"model\":" + json(model.name).dump() + ",\"mode\":\"" + aoplan::to_string(graph.mode()) + "\",\"nodes\":[";
    for (aoplan::NodeId n = 0; n < graph.node_count(); ++n)
    {
        if (n) out += ',';
        out += json{{"id", n}, {"parts", model.ids(graph.parts(n))}}.dump();
    }
    out += "],\"hyperarcs\":[";
    for (std::size_t k = 0; k < graph.hyperarc_count(); ++k) {
        const aoplan::Hyperarc& h = graph.hyperarc(k);
        const aoplan::PartSet& first = graph.parts(h.first);
        const aoplan::PartSet& second = graph.parts(h.second);
        const aoplan::TaskStep step{graph.parts(h.parent), graph.feasibility().details(first, second, graph.mode())};
        json arc = aoplan::to_json(model, step);
        arc.erase("node");
        json directions = json::array();
        for (auto d : step.details.directions)
            directions.push_back({{"name", model.directions[d].name}, {"vector", model.directions[d].vector}});
        arc["directions"] = std::move(directions);
        arc["parent"] = h.parent;
        arc["children"] = {h.first, h.second};
        arc["time"] = costs.task_time(first, second, graph.mode());
        if (k) out += ',';
        out += arc.dump();
    }
    out += "]}\n";
    return out;
}

TEST(JsonlWriter, GraphJsonIsTheDumpOfTheJsonTrees) {
    aoplan::reference::RandomModelOptions options;
    options.costs = true;
    std::size_t arcs = 0;
    for (std::uint64_t seed = 0; seed < aoplan::testing::scaled(40); ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Loaded l(aoplan::reference::random_model_json(seed, options));
        const aoplan::CostModel costs(l.feasibility);
        for (aoplan::Mode mode : {aoplan::Mode::assembly, aoplan::Mode::disassembly}) {
            aoplan::AndOrGraph graph(l.feasibility, mode);
            graph.expand_all();
            std::ostringstream written;
            aoplan::write_graph_json(written, graph, costs, {});
            EXPECT_EQ(written.str(), graph_through_json_trees(graph, costs));
            arcs += graph.hyperarc_count();
        }
        if (HasFailure()) break;
    }
    EXPECT_GT(arcs, 1000u);
}

TEST(JsonlWriter, RequirementsOfTasks) {
    const Loaded l(aoplan::testing::complete_product(3));
    const aoplan::JsonlWriter writer(l.model);
    aoplan::TaskStep step{l.model.all_parts(), {}};
    step.details.moving = aoplan::PartSet::single(0);
    step.details.fixed = aoplan::PartSet::single(1) | aoplan::PartSet::single(2);
    step.details.directions = {0, 3, 5};
    const std::vector<aoplan::Requirement> needs{
        {{}, {}},
        {{"hex-4"}, {}},
        {{"hex-4", "gripper"}, {{"torque", 4.5}}},       // "tools" < "torque"
        {{"a"}, {{"force", 2.0}, {"zeta", 1e-7}, {"gripper_opening", 300}}},
        {{}, {{"torque", 0.1}, {"big", 1e300}}},
        {{"drill"}, {{"tools", 3}}},  // a quantity named "tools" replaces the tools (as to_json)
        {{"t\"ool", "é"}, {{"to", 1}, {"toolsz", 2}, {"tool", -0.5}}},
    };
    for (aoplan::Mode mode : {aoplan::Mode::assembly, aoplan::Mode::disassembly})
        for (bool declared : {false, true})
            for (const aoplan::Requirement& need : needs) {
                step.details.mode = mode;
                step.details.declared_feasible = declared;
                step.details.requirement = need;
                std::string text;
                writer.append_task(text, step);
                const json expected = to_json(l.model, step);
                EXPECT_EQ(json::parse(text), expected) << text;
                EXPECT_EQ(text, expected.dump());
            }
}

TEST(JsonlWriter, StringsAreEscapedAsNlohmannJsonDoes) {
    std::vector<std::string> strings{"", "plain", "quote\"d", "back\\slash", "\\\"", "tab\there", "new\nline",
                                     "\b\f\r", "del\x7f", "é", "部品", "\xF0\x9F\x94\xA7 wrench", "/slash"};
    for (int c = 0; c < 0x80; ++c) strings.push_back(std::string("<") + static_cast<char>(c) + ">");
    strings.push_back(std::string("nul\0byte", 8));
    for (const std::string& s : strings) {
        std::string out;
        aoplan::append_json_string(out, s);
        EXPECT_EQ(out, json(s).dump());
        EXPECT_EQ(json::parse(out).get<std::string>(), s);
    }
}

TEST(JsonlWriter, NumbersAreWrittenAsNlohmannJsonDoes) {
    // Whole and fractional values, halves and thirds, tiny and huge ones, negative zero, the
    // limits, what JSON cannot write, and doubles of random bit patterns (fixed seed).
    std::vector<double> values{0.0, -0.0, 1.0, -1.0, 4.0, 0.5, 1.0 / 3, 2.0 / 3, 0.1, 0.2 + 0.1, 1e-7, 1e-300, 5e-324, 1e21, 1e22,
                               123456789012345678.0, 1e308, std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                               std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()};
    std::mt19937_64 rng(7);
    for (int k = 0; k < 20000; ++k) {
        values.push_back(std::bit_cast<double>(rng()));
        values.push_back(static_cast<double>(rng() % 100000) / 8.0);
        values.push_back(static_cast<double>(rng() % 1000000) * 0.001);
    }
    for (const double v : values) {
        std::string out;
        aoplan::append_json_number(out, v);
        ASSERT_EQ(out, json(v).dump()) << v;
    }
    for (const std::size_t v : {std::size_t{0}, std::size_t{7}, std::size_t{1} << 40, std::numeric_limits<std::size_t>::max()}) {
        std::string out;
        aoplan::append_json_integer(out, v);
        EXPECT_EQ(out, json(v).dump());
    }
}

TEST(JsonlWriter, IdsThatNeedEscaping) {
    // Part ids, direction names and attachment ids with quotes, backslashes, control characters
    // and UTF-8 beyond ASCII, through a model file written by nlohmann::json.
    const std::vector<std::string> ids{"qu\"ote", "back\\slash", "ctl\x01\x1f\n\t", "é部品", "\xF0\x9F\x94\xA9"};
    json model = {{"parts", json::array()}, {"contacts", json::array()}, {"attachments", json::array()}};
    for (const std::string& id : ids) model["parts"].push_back({{"id", id}});
    for (std::size_t i = 0; i < ids.size(); ++i)
        for (std::size_t j = i + 1; j < ids.size(); ++j) model["contacts"].push_back({{"parts", {ids[i], ids[j]}}});
    model["attachments"].push_back({{"id", "bolt \"M5\"\\\x02"}, {"type", "bolt"}, {"parts", {ids[0], ids[1]}}});
    model["attachments"].push_back({{"id", "clip ✓"}, {"type", "clip"}, {"parts", {ids[2], ids[3], ids[4]}}});
    model["directions"] = {{"up \"↑\"", {0, 0, 1}}, {"down\\\t", {0, 0, -1}}};
    const Loaded l(model.dump());
    EXPECT_EQ(compare_full_plans(l, aoplan::Mode::assembly, 200), 105u);  // (2n-3)!! for n = 5
    compare_full_plans(l, aoplan::Mode::disassembly, 200);
    EXPECT_EQ(compare_repair_plans(l, aoplan::repair_of(aoplan::PartSet::single(0)), 200), 200u);
    EXPECT_GT(compare_repair_plans(l, aoplan::repair_of(aoplan::PartSet::single(1) | aoplan::PartSet::single(3)), 200), 0u);
}

}  // namespace
