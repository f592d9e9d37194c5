#pragma once
// What the counting passes over the full graph share (src/graph_counter.cpp, one thread;
// src/parallel_counter.cpp, several): the two kinds of exact numbers, the interleaving counts
// and the split graph of the whole product. Internal to the library (src/detail).

#include <cstdint>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include "aoplan/feasibility.hpp"
#include "aoplan/tree_counter.hpp"
#include "detail/split_algorithms.hpp"
#include "detail/task_test.hpp"

namespace aoplan::detail {

__extension__ typedef unsigned __int128 Wide;

struct Overflow {};  // a 128-bit count overflowed: count again with GMP

// Number kinds: 128-bit with overflow checks, or GMP.
struct WideNumbers {
    using Number = Wide;
    static void one(Number& x) { x = 1; }
    static bool zero(const Number& x) { return x == 0; }
    static void add_product(Number& acc, const Number& a, const Number& b) {
        Number p;
        if (__builtin_mul_overflow(a, b, &p) || __builtin_add_overflow(acc, p, &acc)) throw Overflow{};
    }
    static void add_product(Number& acc, const Number& a, const Number& b, const Number& c, Number&) {
        Number p, q;
        if (__builtin_mul_overflow(a, b, &p) || __builtin_mul_overflow(p, c, &q) || __builtin_add_overflow(acc, q, &acc))
            throw Overflow{};
    }
    static Count to_count(const Number& x) {
        Count hi(static_cast<unsigned long>(static_cast<std::uint64_t>(x >> 64)));
        Count lo(static_cast<unsigned long>(static_cast<std::uint64_t>(x)));
        return (hi << 64) + lo;
    }
};

struct GmpNumbers {
    using Number = Count;
    static void one(Number& x) { x = 1; }
    static bool zero(const Number& x) { return x == 0; }
    static void add_product(Number& acc, const Number& a, const Number& b) {
        mpz_addmul(acc.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
    }
    static void add_product(Number& acc, const Number& a, const Number& b, const Number& c, Number& scratch) {
        mpz_mul(scratch.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
        mpz_addmul(acc.get_mpz_t(), scratch.get_mpz_t(), c.get_mpz_t());
    }
    static Count to_count(const Number& x) { return x; }
    static Number binomial(std::size_t n, std::size_t k) {
        Count c;
        mpz_bin_uiui(c.get_mpz_t(), n, k);
        return c;
    }
};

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
        for (std::size_t a = 0; a <= size; ++a)
            for (std::size_t b = 0; a + b <= size; ++b) table_[a * width_ + b] = binomial_of(a + b, a);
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
    static Number binomial_of(std::size_t n, std::size_t k) {
        if constexpr (std::is_same_v<Number, Wide>) {
            // The multiplicative formula with overflow checks: exact while it fits.
            Number c = 1;
            for (std::size_t i = 1; i <= k; ++i) {
                Number p;
                if (__builtin_mul_overflow(c, static_cast<Number>(n - k + i), &p)) return 0;  // 0: does not fit
                c = p / i;
            }
            return c;
        } else {
            return Numbers::binomial(n, k);
        }
    }
    std::vector<Number> table_;
    std::size_t width_ = 0;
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
