#pragma once
// What the counting passes over the full graph share (src/search/graph_counter.cpp, one thread;
// src/search/parallel_counter.cpp, several): the interleaving counts and the split graph of the
// whole product (the two kinds of exact numbers are in search/numbers.hpp). Internal to the
// library.

#include <cstdint>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "feasibility/split_algorithms.hpp"
#include "feasibility/task_test.hpp"
#include "search/huge_pages.hpp"
#include "search/numbers.hpp"

namespace aoplan::detail {

// C(a + b, a), the interleavings of a and b tasks: a table for products of up to 124 parts,
// computed beyond with GMP; with 128-bit numbers a value that does not fit throws Overflow.
template <class Numbers>
class Interleavings {
    using Number = typename Numbers::Number;

public:
    explicit Interleavings(std::size_t parts) {
        const std::size_t size = parts <= 124 ? parts : 0;
        width_ = size + 1;
        table_.resize(width_ * width_);
        // By Pascal's rule, C(a + b, a) = C(a + b - 1, a - 1) + C(a + b - 1, a): additions, where
        // a binomial each (by its multiplicative formula, divisions of 128-bit numbers) took
        // about 50 µs more of every count of a 60-part product (random60: 3.2 ms on one thread).
        // With 128-bit numbers, 0 marks a value that does not fit; both terms of a value that
        // fits do.
        for (std::size_t a = 0; a <= size; ++a)
            for (std::size_t b = 0; a + b <= size; ++b) {
                Number& c = table_[a * width_ + b];
                if (a == 0 || b == 0) {
                    c = 1;
                    continue;
                }
                const Number& left = table_[(a - 1) * width_ + b];
                const Number& up = table_[a * width_ + b - 1];
                if constexpr (std::is_same_v<Number, Wide>) {
                    if (left == 0 || up == 0 || __builtin_add_overflow(left, up, &c)) c = 0;
                } else {
                    c = left + up;
                }
            }
    }
    [[nodiscard]] Number operator()(std::size_t a, std::size_t b) const {
        if (a + b < width_) {
            const Number& c = table_[a * width_ + b];
            if constexpr (std::is_same_v<Number, Wide>)
                if (c == 0) throw Overflow{};
            return c;
        }
        if constexpr (std::is_same_v<Number, Wide>) throw Overflow{};
        else return Numbers::binomial(a + b, a);
    }

private:
    std::vector<Number> table_;
    std::size_t width_ = 0;
};

// A node table of the counting passes over words: set -> node id, open addressing (0, the
// empty set, is never a node).
class HashTable {
public:
    HashTable() : keys_(1024, 0), values_(1024, 0) {}
    std::pair<std::uint32_t, bool> insert(Word w, std::uint32_t next) {
        if (2 * (used_ + 1) > keys_.size()) grow();
        std::size_t i = slot(w);
        if (keys_[i] == w) return {values_[i], false};
        keys_[i] = w;
        values_[i] = next;
        ++used_;
        return {next, true};
    }
    void erase(Word) {}  // only before giving up: the table is dropped
    [[nodiscard]] std::uint32_t find(Word w) const { return values_[slot(w)]; }  // of a set inserted

private:
    // Fibonacci hashing: the slot is the top bits of the product, which depend on every bit of
    // the set (the low bits of a product do not depend on the high bits of a part set).
    [[nodiscard]] std::size_t slot(Word w) const {
        const std::size_t mask = keys_.size() - 1;
        std::size_t i = static_cast<std::size_t>((w * 0x9E3779B97F4A7C15ULL) >> shift_);
        while (keys_[i] != 0 && keys_[i] != w) i = (i + 1) & mask;
        return i;
    }
    void grow() {
        LargeVector<Word> keys(keys_.size() * 2, 0);
        LargeVector<std::uint32_t> values(keys.size(), 0);
        --shift_;
        keys.swap(keys_);
        values.swap(values_);
        for (std::size_t k = 0; k < keys.size(); ++k)
            if (keys[k] != 0) {
                const std::size_t i = slot(keys[k]);
                keys_[i] = keys[k];
                values_[i] = values[k];
            }
    }
    LargeVector<Word> keys_;
    LargeVector<std::uint32_t> values_;
    std::size_t used_ = 0;
    unsigned shift_ = 64 - 10;  // 64 - log2 of the size
};

template <class Set>
SplitGraph<Set> split_graph(const Feasibility& f) {
    SplitGraph<Set> g;
    for (PartIndex i = 0; i < f.part_count(); ++i) {
        if constexpr (std::is_same_v<Set, Word>) {
            g.neighbors.push_back(to_word(f.neighbors(i)));
            g.piece.push_back(Word{1} << i);
        } else if constexpr (std::is_same_v<Set, Bits4>) {
            g.neighbors.push_back(to_bits<4>(f.neighbors(i)));
            g.piece.push_back(to_bits<4>(PartSet::single(i)));
        } else {
            g.neighbors.push_back(f.neighbors(i));
            g.piece.push_back(PartSet::single(i));
        }
    }
    return g;
}

}  // namespace aoplan::detail
