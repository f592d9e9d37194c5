#pragma once
// REPLACE-PART (figure 3 of the paper, DESIGN §4): every plan that takes the product apart far
// enough to free the faulty part, replaces it, and puts the product back together; streamed
// one plan at a time, and counted exactly.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/and_or_graph.hpp"
#include "aoplan/goal_set.hpp"
#include "aoplan/plan.hpp"
#include "aoplan/search_space.hpp"
#include "aoplan/tree_counter.hpp"
#include "aoplan/tree_enumerator.hpp"

namespace aoplan {

struct RepairRequest {
    PartIndex faulty = 0;
    PartSet extra_spares;      // added to the model's spares (from the command line)
    bool use_modules = false;  // --modules: stop at spared subassemblies and spare modules
};

struct RepairCounts {
    Count disassembly_trees;
    Count plans;
    Count sequences;
};

class ReplacePart {
public:
    ReplacePart(const Feasibility& feasibility, RepairRequest request);
    ~ReplacePart();
    ReplacePart(const ReplacePart&) = delete;
    ReplacePart& operator=(const ReplacePart&) = delete;

    // Parts with a replacement: the model's spares, the extra ones, and the faulty part.
    [[nodiscard]] const PartSet& spared() const { return spared_; }

    [[nodiscard]] RepairCounts count();
    // The next plan, in a fixed order: disassembly trees in enumeration order, then the
    // replacement options (spare part, spare module, rebuilt from spares), then reassembly trees.
    [[nodiscard]] std::optional<RepairPlan> next_plan();
    // Why there is no plan; meaningful when count().plans is zero.
    [[nodiscard]] std::string why_no_plan();

private:
    struct Reassembly;
    struct Chain {
        SolutionTree tree;
        std::vector<PartSet> removed;
        PartSet held;  // R: the piece holding the faulty part
        std::vector<ReplacementKind> options;
    };
    [[nodiscard]] Chain chain_of(SolutionTree tree) const;
    [[nodiscard]] std::vector<PartSet> reassembly_pieces(const Chain& chain, ReplacementKind option) const;
    [[nodiscard]] std::unique_ptr<Reassembly> reassembly(const Chain& chain, ReplacementKind option) const;

    const Feasibility& feasibility_;
    RepairRequest request_;
    PartSet spared_;
    RepairGoals disassembly_goals_;
    AndOrGraph disassembly_graph_;
    SearchSpace disassembly_space_;

    // Streaming state.
    TreeEnumerator chains_;
    std::optional<Chain> chain_;
    std::size_t option_ = 0;
    std::unique_ptr<Reassembly> current_;
};

}  // namespace aoplan
