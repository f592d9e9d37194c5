#pragma once
// Stability of a subassembly under gravity (DESIGN §11), on bit sets: what Feasibility and the
// word-level task test (task_test.hpp) both use. Internal to the library.
//
// In S with base b, a set X ⊆ S∖{b} falls when nothing holds it: no part of X collides with a
// part of S∖X when moved along gravity, and no attachment has parts in both. Read that as a
// directed graph on S, i → j when j holds i (i hits j along gravity, or they share an
// attachment): X falls exactly when no edge leaves it. The smallest such set holding a part i
// is everything i reaches, so a falling X avoiding b exists iff some part does not reach b.
// S is stable with base b iff every part of S reaches b, found by one backward search from b.
//
// Without a fixture any base will do. A base reached by every part lies in the graph's only
// sink component, found by walking: from a candidate c, if some part does not reach c, the
// parts c reaches but that do not reach c form a strictly smaller closed set to take the next
// candidate from; when there are none, c's own closed set is a sink that the rest does not
// reach, and S is unstable. Each round costs one or two searches; most nodes take one.

#include <optional>
#include <vector>

#include "feasibility/split_algorithms.hpp"

namespace aoplan::detail {

inline Word single_of(PartIndex i, Word) { return Word{1} << i; }
template <std::size_t W>
Bits<W> single_of(PartIndex i, const Bits<W>&) {
    Bits<W> b;
    b.w[i / 64] = Word{1} << (i % 64);
    return b;
}
inline PartSet single_of(PartIndex i, const PartSet&) { return PartSet::single(i); }

// The parts of s from which `start` is reached along `edges` (`holds`: a backward search) or
// that `start` reaches (`held_by`: forward).
template <class Set>
[[nodiscard]] Set closure(const std::vector<Set>& edges, const Set& s, PartIndex start) {
    Set reached = single_of(start, s);
    Set frontier = reached;
    while (!none(frontier)) {
        Set next{};
        each(frontier, [&](PartIndex i) { next |= edges[i]; });
        next = minus(next & s, reached);
        reached |= next;
        frontier = next;
    }
    return reached;
}

// Empty when s is stable; else a set that falls out of s (for any base, or for the fixture
// when s holds it). held_by[i]: the parts that hold i (it hits them along gravity, or is
// attached to them); holds[j]: the parts that j holds.
template <class Set>
[[nodiscard]] Set falling(const std::vector<Set>& held_by, const std::vector<Set>& holds,
                          const std::optional<PartIndex>& fixture, const Set& s) {
    if (count(s) <= 1) return Set{};
    if (fixture && !none(single_of(*fixture, s) & s)) return minus(s, closure(holds, s, *fixture));
    PartIndex c = lowest(s);
    for (;;) {
        const Set reaching = closure(holds, s, c);
        if (reaching == s) return Set{};
        const Set candidates = minus(closure(held_by, s, c), reaching);
        if (none(candidates)) return minus(s, reaching);
        c = lowest(candidates);
    }
}

}  // namespace aoplan::detail
