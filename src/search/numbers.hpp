#pragma once
// The two kinds of exact numbers the counting passes use: 128-bit integers that throw Overflow
// when a value does not fit (the fast path: most counts fit), and GMP integers (the slow path,
// taken by counting again). Shared by the full-graph counters (search/counting.hpp) and
// TreeCounter. Internal to the library.

#include <cstddef>
#include <cstdint>

#include "aoplan/search/plan_counts.hpp"

namespace aoplan::detail {

__extension__ typedef unsigned __int128 Wide;

struct Overflow {};  // a 128-bit count overflowed: count again with GMP

struct WideNumbers {
    using Number = Wide;
    static void one(Number& x) { x = 1; }
    static bool zero(const Number& x) { return x == 0; }
    static void add(Number& acc, const Number& x) {
        if (__builtin_add_overflow(acc, x, &acc)) throw Overflow{};
    }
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
    // C(n, k) by the multiplicative formula, or 0 (never a binomial) where an intermediate
    // product does not fit: callers treat 0 as "does not fit". Exact where it answers.
    static Number binomial(std::size_t n, std::size_t k) {
        if (k > n - k) k = n - k;  // fewer steps, smaller intermediates
        Number c = 1;
        for (std::size_t i = 1; i <= k; ++i) {
            Number p;
            if (__builtin_mul_overflow(c, static_cast<Number>(n - k + i), &p)) return 0;
            c = p / i;  // exact: p = i * C(n - k + i, i)
        }
        return c;
    }
};

struct GmpNumbers {
    using Number = Count;
    static void one(Number& x) { x = 1; }
    static bool zero(const Number& x) { return x == 0; }
    static void add(Number& acc, const Number& x) { mpz_add(acc.get_mpz_t(), acc.get_mpz_t(), x.get_mpz_t()); }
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

}  // namespace aoplan::detail
