#pragma once
// The integer functions of DESIGN §8's closed forms, exactly (GMP).

#include "aoplan/search/tree_counter.hpp"

namespace aoplan::testing {

inline Count factorial(unsigned long n) {
    Count f;
    mpz_fac_ui(f.get_mpz_t(), n);
    return f;
}
inline Count power(unsigned long base, unsigned long e) {
    Count p;
    mpz_ui_pow_ui(p.get_mpz_t(), base, e);
    return p;
}
inline Count double_factorial(long n) {  // n!! with (-1)!! = 1
    Count f = 1;
    for (long k = n; k > 1; k -= 2) f *= k;
    return f;
}
inline Count catalan(unsigned long n) {
    Count c;
    mpz_bin_uiui(c.get_mpz_t(), 2 * n, n);
    return c / (n + 1);
}

}  // namespace aoplan::testing
