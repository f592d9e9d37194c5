#pragma once
// How many random products the randomised comparisons use. Under the sanitizers (CI runs the
// suite twice) the brute-force reference is several times slower, so they use a quarter: the
// release run covers the full number.

#include <cstdint>

namespace aoplan::testing {

constexpr std::uint64_t scaled(std::uint64_t products) {
#ifdef AOPLAN_SANITIZED
    return products / 4;
#else
    return products;
#endif
}

}  // namespace aoplan::testing
