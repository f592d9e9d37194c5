#pragma once
// The splits of a subassembly S into two admissible halves (DESIGN §3 rule 1), never cutting a
// piece. Each unordered split is produced once, with `first` holding the lowest part of S.
//
// Three generators give the same splits (as sets; each in its own deterministic order):
// `fast` (the default) grows the half holding the lowest part only while the other half can
// still be made connected, so every step of its search emits a split: work proportional to
// the splits produced, as MinCutBranch (Fender & Moerkotte) in join ordering. `connected`
// grows every connected set holding the lowest part and tests the complement (DPccp's
// enumeration), and `naive` loops over every union of pieces; both are kept as references.
// Sets are machine words up to 64 parts (src/feasibility/split_algorithms.hpp).

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/graph_settings.hpp"
#include "aoplan/feasibility/pieces.hpp"

namespace aoplan {

struct Split {
    PartSet first;   // holds the lowest part of the split subassembly
    PartSet second;
};

class SplitEnumerator {
public:
    SplitEnumerator(const Feasibility& feasibility, const Pieces& pieces, SplitGenerator generator = SplitGenerator::fast);

    // All splits of `s` into two admissible unions of pieces, in a deterministic order.
    [[nodiscard]] std::vector<Split> admissible_splits(const PartSet& s) const;
    // The same splits, in the same order, one call each (nothing is collected).
    void for_each_split(const PartSet& s, const std::function<void(const PartSet&, const PartSet&)>& f) const;
    // Of those, the tasks in `mode` (Feasibility::is_task), in the same order: up to 256 parts
    // tested on words as the splits come, so a split that is no task costs no call.
    void for_each_task(const PartSet& s, Mode mode, const std::function<void(const PartSet&, const PartSet&)>& f) const;

    [[nodiscard]] SplitGenerator generator() const { return generator_; }

    struct Impl;

private:
    const Feasibility& feasibility_;
    SplitGenerator generator_;
    std::shared_ptr<const Impl> impl_;
};

}  // namespace aoplan
