#pragma once
// The splits of a subassembly S into two admissible halves (DESIGN §3 rule 1), never cutting a
// piece. Each unordered split is produced once: the half that holds the lowest part of S is
// grown as a connected set, one frontier piece at a time, taken or excluded; each connected
// set is reached by exactly one path, so the work is proportional to the connected sets
// holding that part, not to the 2^|S| subsets (the "connected subgraph" enumeration of
// DPccp). The other half is then tested for connectivity.

#include <utility>
#include <vector>

#include "aoplan/feasibility.hpp"
#include "aoplan/pieces.hpp"

namespace aoplan {

struct Split {
    PartSet first;   // holds the lowest part of the split subassembly
    PartSet second;
};

class SplitEnumerator {
public:
    SplitEnumerator(const Feasibility& feasibility, const Pieces& pieces) : feasibility_(feasibility), pieces_(pieces) {}

    // All splits of `s` into two admissible unions of pieces, in a deterministic order.
    [[nodiscard]] std::vector<Split> admissible_splits(const PartSet& s) const;

private:
    void grow(const PartSet& s, const PartSet& taken, const PartSet& excluded, const PartSet& reach,
              std::vector<Split>& out) const;

    const Feasibility& feasibility_;
    const Pieces& pieces_;
};

}  // namespace aoplan
