#pragma once
// The split enumerators behind SplitEnumerator and GraphCounter, written once over three set
// types: a machine word (products of up to 64 parts), four words (Bits4, up to 256) and
// PartSet (any size). Internal to the library.
//
// All three produce the same splits of a node S (a connected union of pieces) into two
// connected unions of pieces {C, R}, C holding the lowest part of S; only the work differs:
//   naive      every union of the pieces of S that holds the lowest piece, both sides tested for
//              connectivity: 2^(pieces-1) candidates;
//   connected  C grown as a connected set (DPccp's enumeration of connected subgraphs), R then
//              tested: work proportional to the connected sets holding the lowest piece;
//   fast       C grown only while R can still be made connected (the idea of MinCutBranch,
//              Fender and Moerkotte): every call of `state` emits a split. Taking a piece v
//              from a connected R leaves components that all touch v, so the search for them
//              starts at v's neighbours and stops once it holds them all: a connected R - v
//              costs a few set operations on a chain or ring and one round of the search on a
//              dense product, not a walk over R. Only when R - v falls apart are its
//              components walked (the last one only until it holds v's remaining neighbours).
// The emitted C is always connected; `emit(C, R)` receives both sides.

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "aoplan/feasibility/graph_settings.hpp"
#include "aoplan/model/part_set.hpp"

namespace aoplan::detail {

using Word = std::uint64_t;

// Set operations with one spelling for both types.
inline bool none(Word w) { return w == 0; }
inline Word minus(Word a, Word b) { return a & ~b; }
inline bool subset(Word a, Word b) { return (a & ~b) == 0; }
inline PartIndex lowest(Word w) { return static_cast<PartIndex>(std::countr_zero(w)); }
template <class F>
void each(Word w, F&& f) {
    for (; w != 0; w &= w - 1) f(static_cast<PartIndex>(std::countr_zero(w)));
}
inline std::size_t count(Word w) { return static_cast<std::size_t>(std::popcount(w)); }

inline bool none(const PartSet& s) { return s.empty(); }
inline PartSet minus(const PartSet& a, const PartSet& b) { return a - b; }
inline bool subset(const PartSet& a, const PartSet& b) { return a.is_subset_of(b); }
inline PartIndex lowest(const PartSet& s) { return s.lowest(); }
template <class F>
void each(const PartSet& s, F&& f) {
    s.for_each(f);
}
inline std::size_t count(const PartSet& s) { return s.size(); }

inline Word to_word(const PartSet& s) {
    Word w = 0;
    s.for_each([&](PartIndex i) { w |= Word{1} << i; });
    return w;
}
inline PartSet to_part_set(Word w) { return PartSet::from_low_word(w); }

// A fixed number of words: products of 65 to 64 W parts, without allocating.
template <std::size_t W>
struct Bits {
    std::array<Word, W> w{};
    Bits& operator|=(const Bits& o) {
        for (std::size_t k = 0; k < W; ++k) w[k] |= o.w[k];
        return *this;
    }
    Bits& operator&=(const Bits& o) {
        for (std::size_t k = 0; k < W; ++k) w[k] &= o.w[k];
        return *this;
    }
    friend Bits operator|(Bits a, const Bits& b) { return a |= b; }
    friend Bits operator&(Bits a, const Bits& b) { return a &= b; }
    friend bool operator==(const Bits&, const Bits&) = default;
};
template <std::size_t W>
bool none(const Bits<W>& s) {
    for (Word x : s.w)
        if (x != 0) return false;
    return true;
}
template <std::size_t W>
Bits<W> minus(Bits<W> a, const Bits<W>& b) {
    for (std::size_t k = 0; k < W; ++k) a.w[k] &= ~b.w[k];
    return a;
}
template <std::size_t W>
bool subset(const Bits<W>& a, const Bits<W>& b) {
    for (std::size_t k = 0; k < W; ++k)
        if ((a.w[k] & ~b.w[k]) != 0) return false;
    return true;
}
template <std::size_t W>
PartIndex lowest(const Bits<W>& s) {
    for (std::size_t k = 0; k < W; ++k)
        if (s.w[k] != 0) return 64 * k + static_cast<PartIndex>(std::countr_zero(s.w[k]));
    return PartSet::npos;
}
template <std::size_t W, class F>
void each(const Bits<W>& s, F&& f) {
    for (std::size_t k = 0; k < W; ++k)
        for (Word x = s.w[k]; x != 0; x &= x - 1) f(64 * k + static_cast<PartIndex>(std::countr_zero(x)));
}
template <std::size_t W>
std::size_t count(const Bits<W>& s) {
    std::size_t n = 0;
    for (Word x : s.w) n += static_cast<std::size_t>(std::popcount(x));
    return n;
}
template <std::size_t W>
Bits<W> to_bits(const PartSet& s) {
    Bits<W> b;
    s.for_each([&](PartIndex i) { b.w[i / 64] |= Word{1} << (i % 64); });
    return b;
}
template <std::size_t W>
PartSet to_part_set(const Bits<W>& b) {
    PartSet s;
    each(b, [&](PartIndex i) { s.insert(i); });
    return s;
}
template <std::size_t W>
struct BitsHash {
    std::size_t operator()(const Bits<W>& b) const {
        std::uint64_t h = 0;
        for (Word x : b.w) h = (h ^ x) * 0x9E3779B97F4A7C15ULL;
        return static_cast<std::size_t>(h ^ (h >> 31));
    }
};
using Bits4 = Bits<4>;  // up to 256 parts

// The connection graph and the pieces, per part.
template <class Set>
struct SplitGraph {
    std::vector<Set> neighbors;  // [part]
    std::vector<Set> piece;      // [part]: the piece holding it

    [[nodiscard]] Set reach(const Set& s) const {  // the union of the neighbours of s's parts
        Set out{};
        each(s, [&](PartIndex i) { out |= neighbors[i]; });
        return out;
    }
    // The connected component of `within` that holds `seed` (seed ⊆ within, non-empty).
    [[nodiscard]] Set component(const Set& within, const Set& seed) const {
        Set reached = seed;
        Set frontier = seed;
        // Stopping once all of `within` is reached saves the last round, a pass over the parts
        // reached in the one before (all of a complete or star-shaped node after one round).
        while (!none(frontier) && !(reached == within)) {
            Set next = reach(frontier);
            next &= within;
            next = minus(next, reached);
            reached |= next;
            frontier = std::move(next);
        }
        return reached;
    }
    [[nodiscard]] bool connected(const Set& s) const {
        if (none(s)) return false;
        return component(s, piece[lowest(s)]) == s;
    }
};

template <class Set, class Emit>
class FastSplits {
public:
    FastSplits(const SplitGraph<Set>& g, const Set& s, Emit& emit) : g_(g), s_(s), emit_(emit) {}

    // S must be connected: every component of S - C0 then touches C0.
    void run() {
        const Set c0 = g_.piece[lowest(s_)];
        if (c0 == s_) return;
        const Set n0 = g_.reach(c0);
        const Set r = minus(s_, c0);
        branch(c0, n0, r, Set{}, n0 & r);
    }

private:
    // The component of `within` holding `seed`. `within` is a union of components of the R - v
    // of the caller, each of which touches `touch` (the neighbours of the piece v just taken, or
    // of C0): once the search holds all of touch ∩ within, nothing else is left to find, so a
    // connected complement is confirmed after walking only as far as those neighbours are
    // apart (a step on a chain) instead of the whole complement.
    [[nodiscard]] Set component(const Set& within, const Set& seed, const Set& touch) const {
        const Set goal = touch & within;
        Set reached = seed;
        Set frontier = seed;
        while (!subset(goal, reached)) {
            Set next = minus(g_.reach(frontier) & within, reached);
            if (none(next)) return reached;
            reached |= next;
            frontier = std::move(next);
        }
        return within;
    }

    // C connected, holding the lowest part, NC its neighbours; R = S - C non-empty, possibly
    // disconnected, each of its components touching `touch`; X ⊆ R is excluded from C. The
    // final complement lies in one component of R: the one holding X, or, when X is empty, any
    // of them; the other components join C (each touches C, since S is connected). NC is only
    // ever read inside R, and the components that join C have no neighbour in the one kept, so
    // their neighbours are not added (that was a pass over every part they hold).
    void branch(const Set& c, const Set& nc, const Set& r, const Set& x, const Set& touch) {
        // The search from a neighbour of v stops early when R is connected (the common case);
        // otherwise the component it walked is reused below.
        const Set first = component(r, g_.piece[lowest(touch)], touch);
        if (first == r) {
            state(c, nc, r, x);
            return;
        }
        if (!none(x)) {
            const Set& seed = g_.piece[lowest(x)];
            const Set k = subset(seed, first) ? first : component(minus(r, first), seed, touch);
            if (!subset(x, k)) return;  // X is split: no complement can hold it
            state(c | minus(r, k), nc, k, x);
            return;
        }
        // Every component, in the order of their lowest parts.
        Set rest = r;
        while (!none(rest)) {
            const Set& seed = g_.piece[lowest(rest)];
            const Set k = subset(seed, first) ? first : component(minus(rest, first), seed, touch);
            rest = minus(rest, k);
            state(c | minus(r, k), nc, k, x);
        }
    }
    // C and R = S - C both connected: a split. Then every larger C that keeps X out, by the
    // first frontier piece it takes.
    void state(const Set& c, const Set& nc, const Set& r, const Set& x) {
        emit_(c, r);
        Set frontier = minus(nc & r, x);
        Set excluded = x;
        while (!none(frontier)) {
            const Set& v = g_.piece[lowest(frontier)];
            frontier = minus(frontier, v);
            const Set r2 = minus(r, v);
            if (!none(r2)) {
                const Set nv = g_.reach(v);
                branch(c | v, nc | nv, r2, excluded, nv & r2);
            }
            excluded |= v;
        }
    }

    const SplitGraph<Set>& g_;
    const Set& s_;
    Emit& emit_;
};

// C grown as a connected set, one frontier piece at a time (taken, or excluded for good); R
// tested afterwards. The algorithm aoplan had first, kept as a reference.
template <class Set, class Emit>
void connected_splits(const SplitGraph<Set>& g, const Set& s, const Set& taken, const Set& excluded,
                      const Set& reach, Emit& emit) {
    const Set frontier = minus(minus(reach & s, taken), excluded);
    if (none(frontier)) {
        if (taken == s) return;
        const Set rest = minus(s, taken);
        if (g.connected(rest)) emit(taken, rest);
        return;
    }
    const Set& piece = g.piece[lowest(frontier)];
    connected_splits(g, s, taken | piece, excluded, reach | g.reach(piece), emit);
    connected_splits(g, s, taken, excluded | piece, reach, emit);
}

// Every union of the pieces of S holding the lowest one: the plain subset loop.
template <class Set, class Emit>
void naive_splits(const SplitGraph<Set>& g, const Set& s, Emit& emit) {
    std::vector<Set> pieces;
    Set left = s;
    while (!none(left)) {
        const Set& p = g.piece[lowest(left)];
        pieces.push_back(p);
        left = minus(left, p);
    }
    if (pieces.size() < 2 || pieces.size() > 63) {
        if (pieces.size() > 63) {  // 2^62 subsets would never finish; the connected growth gives the same splits
            connected_splits(g, s, pieces[0], Set{}, g.reach(pieces[0]), emit);
        }
        return;
    }
    const std::uint64_t subsets = std::uint64_t{1} << (pieces.size() - 1);
    for (std::uint64_t m = 0; m < subsets; ++m) {
        Set c = pieces[0];
        for (std::size_t k = 1; k < pieces.size(); ++k)
            if ((m >> (k - 1)) & 1) c |= pieces[k];
        if (c == s) continue;
        const Set r = minus(s, c);
        if (g.connected(c) && g.connected(r)) emit(c, r);
    }
}

enum class Algorithm { naive, connected, fast };

inline Algorithm algorithm_of(SplitGenerator g) {
    switch (g) {
        case SplitGenerator::naive: return Algorithm::naive;
        case SplitGenerator::connected: return Algorithm::connected;
        case SplitGenerator::fast: return Algorithm::fast;
    }
    return Algorithm::fast;
}

// `connected`: S is known to be connected (every half a split gave), which saves the check.
template <class Set, class Emit>
void splits(const SplitGraph<Set>& g, Algorithm a, const Set& s, Emit& emit, bool connected = false) {
    if (none(s)) return;
    switch (a) {
        case Algorithm::naive: naive_splits(g, s, emit); return;
        case Algorithm::connected: {
            const Set& start = g.piece[lowest(s)];
            connected_splits(g, s, start, Set{}, g.reach(start), emit);
            return;
        }
        case Algorithm::fast:
            // A disconnected node (only ever a root: the whole product) has at most one split,
            // its two components; the fast search assumes a connected node.
            if (!connected && !g.connected(s)) {
                const Set& start = g.piece[lowest(s)];
                connected_splits(g, s, start, Set{}, g.reach(start), emit);
                return;
            }
            FastSplits<Set, Emit>(g, s, emit).run();
            return;
    }
}

}  // namespace aoplan::detail
