#include "count_bound.hpp"

#include <vector>

namespace aoplan::bench {

BoundCounts count_complete_bound(std::size_t n) {
    const std::uint32_t full = (std::uint32_t{1} << n) - 1;
    std::vector<std::uint64_t> trees(std::size_t{full} + 1, 0);
    std::vector<Wide> sequences(std::size_t{full} + 1, 0);
    // C(a + b, a) for a + b < n.
    std::vector<Wide> binomial(n * n, 0);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; a + b < n; ++b)
            binomial[a * n + b] = a == 0 || b == 0 ? 1 : binomial[(a - 1) * n + b] + binomial[a * n + b - 1];
    BoundCounts out;
    for (std::uint32_t s = 1; s <= full; ++s) {
        ++out.nodes;
        if ((s & (s - 1)) == 0) {  // one part
            trees[s] = 1;
            sequences[s] = 1;
            continue;
        }
        const std::uint32_t low = s & (0u - s);
        const std::uint32_t rest = s ^ low;
        const std::size_t size = static_cast<std::size_t>(__builtin_popcount(s));
        std::uint64_t t = 0;
        Wide q = 0;
        // a = low | (a sub-mask of rest other than rest itself): each unordered split once.
        for (std::uint32_t sub = (rest - 1) & rest;; sub = (sub - 1) & rest) {
            const std::uint32_t a = low | sub;
            const std::uint32_t b = s ^ a;
            const std::size_t na = static_cast<std::size_t>(__builtin_popcount(a));
            t += trees[a] * trees[b];
            q += sequences[a] * sequences[b] * binomial[(na - 1) * n + (size - na - 1)];
            ++out.hyperarcs;
            if (sub == 0) break;
        }
        trees[s] = t;
        sequences[s] = q;
    }
    out.trees = trees[full];
    out.sequences = sequences[full];
    return out;
}

}  // namespace aoplan::bench
