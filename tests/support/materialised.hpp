#pragma once
// The counts of a product's whole graph built and stored (AndOrGraph, SinglePartGoals,
// TreeCounter), for tests that hold other ways of counting against it or against closed forms.

#include <cstddef>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/tree_counter.hpp"

namespace aoplan::testing {

struct MaterialisedCounts {
    std::size_t nodes = 0, hyperarcs = 0;
    Count trees, sequences;
};

inline MaterialisedCounts materialised_counts(const Feasibility& f, Mode mode) {
    AndOrGraph graph(f, mode);
    graph.expand_all();
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    const TreeCounts c = TreeCounter(space).count(graph.root());
    return {graph.node_count(), graph.hyperarc_count(), c.trees, c.sequences};
}

}  // namespace aoplan::testing
