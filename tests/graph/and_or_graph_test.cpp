// AndOrGraph::narrow, which narrows each expanded node lazily, when its hyperarcs are next asked
// for: after any mix of narrowings and questions, every node's hyperarcs are those of a graph
// built afresh under the last feasibility, in the same order, and what is kept by hyperarc index
// beside the graph (set_moved) follows its hyperarcs. Random products (fixed seeds) with
// attachments seized one after another, nodes asked in random order between the seizures.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/io/model_loader.hpp"
#include "reference/random_model.hpp"

namespace aoplan {
namespace {

using Halves = std::vector<std::pair<PartSet, PartSet>>;

Halves halves_of(AndOrGraph& g, NodeId n) {
    Halves out;
    const ArcRange arcs = g.hyperarcs(n);
    for (std::size_t k = arcs.begin; k < arcs.end; ++k) out.emplace_back(g.parts(g.hyperarc(k).first), g.parts(g.hyperarc(k).second));
    return out;
}

// The hyperarcs that seizing `parts` rules out, said either way: as a set no task may part
// (where annotations may rule out more, with the feasibility asked of every node), or by asking
// the feasibility the graph is narrowed to of the nodes that hold two of its parts.
AndOrGraph::RuledOut seizing(PartSet parts, bool annotated, bool as_parted) {
    AndOrGraph::RuledOut r;
    r.task = [](const Feasibility& now, const PartSet& a, const PartSet& b) { return !now.is_task(a, b, Mode::disassembly); };
    if (as_parted) {
        r.parted.push_back(std::move(parts));
        if (!annotated) r.task = nullptr;
    } else {
        r.node = [parts, annotated](const PartSet& node) { return annotated || parts.common(node) >= 2; };
    }
    return r;
}

TEST(AndOrGraph, NarrowedLazilyEveryNodeIsThatOfAFreshGraph) {
    reference::RandomModelOptions o;
    o.min_parts = 3;
    o.max_parts = 8;
    o.max_attachments = 4;
    o.permanent_probability = 0;
    std::size_t narrowed_nodes = 0, moved = 0, compared = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
        SCOPED_TRACE(testing::Message() << "seed " << seed);
        const Model base = parse_model(reference::random_model_json(seed, o), "random.json");
        if (base.attachments.empty()) continue;
        std::mt19937_64 rng(seed);
        // Each model seizes one attachment more than the last; all outlive the graph.
        std::vector<std::unique_ptr<Model>> models;
        std::vector<std::unique_ptr<Feasibility>> feasibilities;
        models.push_back(std::make_unique<Model>(base));
        feasibilities.push_back(std::make_unique<Feasibility>(*models[0], base.resources));
        AndOrGraph graph(*feasibilities[0], Mode::disassembly);
        // Beside the graph, by hyperarc index: each hyperarc's halves, moved as narrowing moves it.
        Halves kept;
        graph.set_moved([&](std::size_t from, std::size_t to, std::size_t count) {
            for (std::size_t k = 0; k < count; ++k) kept.at(to + k) = kept.at(from + k);
            ++moved;
        });
        const auto ask = [&](NodeId n) {
            const ArcRange arcs = graph.hyperarcs(n);
            if (kept.size() < graph.hyperarc_count()) kept.resize(graph.hyperarc_count());
            for (std::size_t k = arcs.begin; k < arcs.end; ++k)
                if (kept[k].first.empty()) kept[k] = {graph.parts(graph.hyperarc(k).first), graph.parts(graph.hyperarc(k).second)};
        };
        // Some of the graph built before the first seizure, all of it in half the products.
        if (rng() % 2) graph.expand_all();
        for (NodeId n = 0; n < graph.node_count() && n < 6; ++n) ask(n);
        const std::size_t seizures = 1 + rng() % std::min<std::size_t>(3, base.attachments.size());
        for (std::size_t s = 0; s < seizures; ++s) {
            auto next = std::make_unique<Model>(*models.back());
            const std::size_t k = rng() % base.attachments.size();
            next->attachments[k].seized = true;
            models.push_back(std::move(next));
            feasibilities.push_back(std::make_unique<Feasibility>(*models.back(), base.resources));
            PartSet parts;
            for (PartIndex p : base.attachments[k].parts) parts.insert(p);
            graph.narrow(*feasibilities.back(), seizing(parts, !base.tasks.empty(), rng() % 2 == 0));
            // A few nodes asked (so narrowed) before the next seizure, the others not.
            for (std::size_t q = 0, n = graph.node_count(); q < n / 3; ++q) {
                ask(static_cast<NodeId>(rng() % graph.node_count()));
                ++narrowed_nodes;
            }
        }
        AndOrGraph fresh(*feasibilities.back(), Mode::disassembly);
        std::vector<NodeId> order(graph.node_count());
        for (NodeId n = 0; n < order.size(); ++n) order[n] = n;
        std::shuffle(order.begin(), order.end(), rng);
        for (NodeId n : order) {
            if (!graph.expanded(n)) continue;  // expands under the last feasibility: nothing to narrow
            const Halves got = halves_of(graph, n);
            ASSERT_EQ(got, halves_of(fresh, fresh.node(graph.parts(n)))) << "node " << n;
            const ArcRange arcs = graph.hyperarcs(n);
            for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
                if (a < kept.size() && !kept[a].first.empty()) {
                    ASSERT_EQ(kept[a], got[a - arcs.begin]) << "what is kept by index did not follow hyperarc " << a;
                }
            }
            ++compared;
        }
    }
    // The products did what they are for: nodes narrowed between seizures, hyperarcs moved.
    EXPECT_GT(narrowed_nodes, 1000u);
    EXPECT_GT(moved, 100u);
    EXPECT_GT(compared, 3000u);
}

}  // namespace
}  // namespace aoplan
