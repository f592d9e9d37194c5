#pragma once
// The bound for counting the complete product of n parts (every pair in contact, nothing
// blocked: every split is a task): what any counting pass must at least do, with nothing else.
// Every subset is an array index, visited in increasing order (children before parents); its
// splits come from the sub-mask loop over the subsets holding its lowest part; trees in 64
// bits and sequences in 128 bits, unchecked. docs/PERFORMANCE.md compares `count_full_graph`
// on one thread with it, in the same process.

#include <cstddef>
#include <cstdint>

namespace aoplan::bench {

__extension__ typedef unsigned __int128 Wide;

struct BoundCounts {
    std::size_t nodes = 0;
    std::size_t hyperarcs = 0;
    std::uint64_t trees = 0;
    Wide sequences = 0;
};

// For n up to 20 (trees fit in 64 bits up to n = 17, sequences in 128 bits up to n = 16: past
// that the numbers wrap, and the time is still the bound's).
BoundCounts count_complete_bound(std::size_t n);

}  // namespace aoplan::bench
