#pragma once
// REPLACE-PART (figure 3 of the paper, DESIGN §4): every plan that takes the product apart far
// enough to free the faulty parts, replaces them, and puts the product back together; streamed
// one plan at a time, and counted exactly.
//
// Generalised to several faulty parts and to replanning from where the work stands
// (docs/REPAIR.md): the disassembly starts from each piece on the bench that holds a faulty
// part and is not a goal, so it is a forest; each piece holding faulty parts at its tips gets a
// replacement option; reassembly joins all pieces into the product.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/plans/plan.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"

namespace aoplan {

struct RepairRequest {
    PartSet faulty;            // one or more faulty parts
    PartSet extra_spares;      // added to the model's spares (from the command line)
    bool use_modules = false;  // --modules: stop at spared subassemblies and spare modules
    // Replanning: the pieces lying apart now (a partition of the product). Empty: the whole
    // product, untouched.
    std::vector<PartSet> bench;
    // Replanning: the replacements are in; only reassembly of the bench remains.
    bool replaced = false;
};

// The repair of the untouched product.
[[nodiscard]] inline RepairRequest repair_of(PartSet faulty, bool use_modules = false, PartSet extra_spares = {}) {
    RepairRequest r;
    r.faulty = std::move(faulty);
    r.use_modules = use_modules;
    r.extra_spares = std::move(extra_spares);
    return r;
}

struct RepairCounts {
    Count disassembly_trees;
    Count plans;
    Count sequences;
};

// One way to take the product apart: a tree per piece that needed taking apart, in bench order.
struct Disassembly {
    std::vector<NodeId> roots;
    std::vector<SolutionTree> trees;
    std::vector<TaskStep> steps;   // the trees' tasks, one tree after another
    std::vector<PartSet> removed;  // per step, the piece it set aside (or empty)
    std::vector<PartSet> pieces;   // all tips: the bench after the disassembly
    std::vector<PartSet> held;     // the tips holding faulty parts (R1..Rm)
};

// A plan of the stream as the search holds it, valid until the next call: for writers that
// stream plans without copying each into a RepairPlan (its reassembly is the tree's tasks, as
// task_steps gives them). `reassembly_search` numbers the reassembly searches (one per
// disassembly and replacement choice): while it stays the same, so do the graph, the
// disassembly and the replacements, and only the tree changes.
struct RepairPlanParts {
    const PartSet& faulty;
    const Disassembly& disassembly;
    const std::vector<Replacement>& replacements;
    const AndOrGraph& reassembly_graph;
    const SolutionTree& reassembly;
    std::size_t reassembly_search;
};

// The model's consumable parts with the parts each touches (DESIGN §12).
[[nodiscard]] std::vector<Consumable> consumables_of(const Model& model);

// The disassembly side of a repair: the goals its faulty parts and spares make (DESIGN §4), and
// the AND/OR graph of the product in disassembly mode seen through them. Nothing of it depends
// on the bench, so a repair in progress keeps it from one replan to the next (RepairSession)
// and narrows it when an event rules tasks out, instead of building it again.
struct RepairDisassembly {
    RepairDisassembly(const Feasibility& feasibility, const RepairRequest& request);
    RepairDisassembly(const RepairDisassembly&) = delete;
    RepairDisassembly& operator=(const RepairDisassembly&) = delete;

    // Whether it is the disassembly of `request` (the same faulty parts, spares and modules)
    // on `feasibility`.
    [[nodiscard]] bool serves(const Feasibility& feasibility, const RepairRequest& request) const;
    // AndOrGraph::narrow (lazy: each node when a search next asks for it), with the solvable
    // nodes found again.
    void narrow(const Feasibility& now, AndOrGraph::RuledOut ruled_out);

    PartSet faulty;
    PartSet extra_spares;
    bool use_modules;
    PartSet spared;  // the model's spares, the extra ones and the faulty parts
    RepairGoals goals;
    AndOrGraph graph;
    SearchSpace space;
    // Per node id, the connected pieces of its parts without the faulty ones (the best-plan
    // search's lower bounds: ReplacePart::healthy_components; unknown_components until asked
    // for), kept with the graph for the searches of later replans: no event changes the
    // contacts, so they hold through narrow(). A vector by node id, not a table by subassembly
    // (whose hashing cost a one-shot command more than it saved): 4 bytes a node.
    static constexpr std::uint32_t unknown_components = static_cast<std::uint32_t>(-1);
    std::vector<std::uint32_t> healthy_components;
    // By hyperarc index, the best-plan search's weight of the task under `weights_criterion`
    // (RepairRanker; NaN until asked for), moved along as narrowing moves the hyperarcs
    // (AndOrGraph::set_moved): an event changes no task's cost (DESIGN §3), it only rules tasks
    // out.
    std::vector<double> task_weights;
    Criterion weights_criterion = Criterion::time;
};

class ReplacePart {
public:
    ReplacePart(const Feasibility& feasibility, RepairRequest request);
    // With the disassembly graph a replan keeps (it must serve the request on `feasibility`:
    // std::invalid_argument otherwise); searches grow it.
    ReplacePart(const Feasibility& feasibility, RepairRequest request, std::shared_ptr<RepairDisassembly> disassembly);
    ~ReplacePart();
    ReplacePart(const ReplacePart&) = delete;
    ReplacePart& operator=(const ReplacePart&) = delete;

    [[nodiscard]] const RepairRequest& request() const { return request_; }
    [[nodiscard]] const Feasibility& feasibility() const { return feasibility_; }
    // Parts with a replacement: the model's spares, the extra ones, and the faulty parts.
    [[nodiscard]] const PartSet& spared() const { return disassembly_->spared; }
    [[nodiscard]] AndOrGraph& disassembly_graph() { return disassembly_->graph; }
    [[nodiscard]] SearchSpace& disassembly_space() { return disassembly_->space; }
    // The bench pieces that must be taken apart further (graph nodes), in bench order.
    [[nodiscard]] const std::vector<NodeId>& disassembly_roots() const { return roots_; }

    [[nodiscard]] RepairCounts count();
    // The next plan, in a fixed order: disassembly forests in enumeration order, then the
    // replacement options (per piece: spare part, spare module, rebuilt from spares), then
    // reassembly trees.
    [[nodiscard]] std::optional<RepairPlan> next_plan();
    // The same stream as next_plan (either call takes the next plan), the plan by reference.
    [[nodiscard]] std::optional<RepairPlanParts> next_plan_parts();
    // Why there is no plan; meaningful when count().plans is zero.
    [[nodiscard]] std::string why_no_plan();

    // The parts of a plan, for searches that build plans their own way (best plans).
    [[nodiscard]] Disassembly disassembly_of(std::vector<SolutionTree> trees) const;
    // Each held piece's replacement options.
    [[nodiscard]] std::vector<std::vector<ReplacementKind>> options(const Disassembly& d) const;
    // Every choice of one option per held piece, the last piece's varying fastest; choices
    // whose rebuilt pieces together need more spares than the stock holds (DESIGN §12) are
    // left out.
    [[nodiscard]] std::vector<std::vector<ReplacementKind>> choices(const Disassembly& d) const;
    // Why a disassembly's held pieces have no choice within the stock ("rebuilding {lamp c1 c2}
    // from spares needs 2 of AA-cell, and the stock holds 1"); empty when choices(d) is not empty.
    [[nodiscard]] std::string stock_shortage(const Disassembly& d) const;
    // What a choice takes from each stock entry (Model::stock): a spare for each replaced part
    // that is not faulty nor spared by the command line, and a new single-use attachment for
    // each one the bench has released.
    [[nodiscard]] std::vector<std::size_t> drawn(const Disassembly& d, const std::vector<ReplacementKind>& choice) const;
    [[nodiscard]] bool within_stock(const std::vector<std::size_t>& draws) const;
    // Whether the bench of d has the attachment's parts in different pieces.
    [[nodiscard]] bool released(const Disassembly& d, std::size_t attachment) const;
    // The parts of a piece that must be replaced: its faulty parts and its destroyed consumables.
    [[nodiscard]] PartSet damaged(const PartSet& piece) const { return disassembly_->goals.damaged(piece); }
    // The connected pieces of disassembly node n without its faulty parts (the best plan's lower
    // bounds: RepairRanker), memoised with the disassembly graph.
    [[nodiscard]] std::size_t healthy_components(NodeId n);
    // The disassembly tasks' weights under `c` by hyperarc index, kept with the disassembly
    // graph for the searches of later replans (RepairDisassembly::task_weights; emptied when
    // another criterion asks).
    [[nodiscard]] std::vector<double>& disassembly_weights(Criterion c);
    // The side a disassembly task sets aside (no damaged part), or empty when both sides hold one.
    [[nodiscard]] PartSet removed_side(const PartSet& a, const PartSet& b) const;
    [[nodiscard]] std::vector<std::vector<ReplacementKind>> all_choices(const Disassembly& d) const;
    // The replacements a choice makes: one per held piece.
    [[nodiscard]] std::vector<Replacement> replacements(const Disassembly& d,
                                                        const std::vector<ReplacementKind>& choice) const;
    // The pieces reassembly starts from, for one choice of options.
    [[nodiscard]] std::vector<PartSet> reassembly_pieces(const Disassembly& d,
                                                         const std::vector<ReplacementKind>& choice) const;
    [[nodiscard]] RepairPlan plan_of(const Disassembly& d, const std::vector<ReplacementKind>& choice,
                                     std::vector<TaskStep> reassembly) const;

private:
    struct Reassembly;
    struct Forests;

    const Feasibility& feasibility_;
    RepairRequest request_;
    std::shared_ptr<RepairDisassembly> disassembly_;
    std::vector<NodeId> roots_;

    // Streaming state.
    std::unique_ptr<Forests> forests_;
    std::optional<Disassembly> current_disassembly_;
    std::vector<std::vector<ReplacementKind>> choices_;
    std::size_t choice_ = 0;  // index into choices_
    std::unique_ptr<Reassembly> current_;
    std::vector<Replacement> current_replacements_;
    SolutionTree current_tree_;
    std::size_t reassembly_searches_ = 0;

    void start_reassembly();  // for choices_[choice_] of current_disassembly_
    // Adds to a disassembly's tips the bench pieces not taken apart, and finds the held pieces.
    void complete_bench(Disassembly& d) const;
};

}  // namespace aoplan
