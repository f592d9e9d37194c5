#include "aoplan/replace_part.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "aoplan/diagnosis.hpp"

namespace aoplan {

// The search for reassembly trees from one set of pieces on the bench.
struct ReplacePart::Reassembly {
    Reassembly(const Feasibility& f, std::vector<PartSet> pieces)
        : graph(f, Mode::assembly, Pieces(f.part_count(), std::move(pieces))),
          goals(graph.pieces()),
          space(graph, goals),
          trees(space, graph.root()) {}
    AndOrGraph graph;
    PieceGoals goals;
    SearchSpace space;
    TreeEnumerator trees;
};

ReplacePart::ReplacePart(const Feasibility& feasibility, RepairRequest request)
    : feasibility_(feasibility),
      request_(std::move(request)),
      spared_(feasibility.model().spares | request_.extra_spares | PartSet::single(request_.faulty)),
      disassembly_goals_(request_.faulty, spared_, feasibility.model().spare_modules, request_.use_modules),
      disassembly_graph_(feasibility, Mode::disassembly),
      disassembly_space_(disassembly_graph_, disassembly_goals_),
      chains_(disassembly_space_, disassembly_graph_.root()) {}

ReplacePart::~ReplacePart() = default;

ReplacePart::Chain ReplacePart::chain_of(SolutionTree tree) const {
    Chain c;
    for (std::size_t k : tree.task_order(Mode::disassembly)) {
        const Hyperarc& h = disassembly_graph_.hyperarc(tree.vertices[k].arc);
        const PartSet& a = disassembly_graph_.parts(h.first);
        const PartSet& b = disassembly_graph_.parts(h.second);
        c.removed.push_back(a.contains(request_.faulty) ? b : a);
    }
    for (NodeId tip : tree.tips())
        if (disassembly_graph_.parts(tip).contains(request_.faulty)) c.held = disassembly_graph_.parts(tip);
    if (c.held.size() == 1) {
        c.options.push_back(ReplacementKind::spare_part);
    } else {
        const auto& modules = feasibility_.model().spare_modules;
        if (std::find(modules.begin(), modules.end(), c.held) != modules.end())
            c.options.push_back(ReplacementKind::spare_module);
        if (c.held.is_subset_of(spared_)) c.options.push_back(ReplacementKind::rebuilt_from_spares);
    }
    c.tree = std::move(tree);
    return c;
}

std::vector<PartSet> ReplacePart::reassembly_pieces(const Chain& chain, ReplacementKind option) const {
    std::vector<PartSet> pieces = chain.removed;
    if (option == ReplacementKind::rebuilt_from_spares)
        chain.held.for_each([&](PartIndex i) { pieces.push_back(PartSet::single(i)); });
    else
        pieces.push_back(chain.held);
    return pieces;
}

std::unique_ptr<ReplacePart::Reassembly> ReplacePart::reassembly(const Chain& chain, ReplacementKind option) const {
    return std::make_unique<Reassembly>(feasibility_, reassembly_pieces(chain, option));
}

RepairCounts ReplacePart::count() {
    RepairCounts out;
    TreeCounter dis(disassembly_space_);
    out.disassembly_trees = dis.count(disassembly_graph_.root()).trees;
    // The reassembly count depends only on the pieces on the bench, and different disassembly
    // orders often leave the same pieces: count each set of pieces once.
    std::map<std::vector<PartSet>, TreeCounts> by_pieces;
    TreeEnumerator chains(disassembly_space_, disassembly_graph_.root());
    while (auto tree = chains.next()) {
        const Chain chain = chain_of(std::move(*tree));
        for (ReplacementKind option : chain.options) {
            std::vector<PartSet> pieces = reassembly_pieces(chain, option);
            std::sort(pieces.begin(), pieces.end());
            auto it = by_pieces.find(pieces);
            if (it == by_pieces.end()) {
                Reassembly r(feasibility_, pieces);
                it = by_pieces.emplace(std::move(pieces), TreeCounter(r.space).count(r.graph.root())).first;
            }
            out.plans += it->second.trees;
            out.sequences += it->second.sequences;
        }
    }
    return out;
}

std::optional<RepairPlan> ReplacePart::next_plan() {
    for (;;) {
        if (current_) {
            if (auto tree = current_->trees.next()) {
                RepairPlan plan;
                plan.faulty = request_.faulty;
                plan.disassembly = task_steps(chain_->tree, disassembly_graph_);
                plan.removed = chain_->removed;
                plan.replacement = {chain_->options[option_], chain_->held};
                plan.reassembly = task_steps(*tree, current_->graph);
                return plan;
            }
            current_.reset();
            if (++option_ < chain_->options.size()) {
                current_ = reassembly(*chain_, chain_->options[option_]);
                continue;
            }
        }
        auto tree = chains_.next();
        if (!tree) return std::nullopt;
        chain_ = chain_of(std::move(*tree));
        option_ = 0;
        current_ = reassembly(*chain_, chain_->options[0]);
    }
}

std::string ReplacePart::why_no_plan() {
    const Model& model = feasibility_.model();
    const std::string& part = model.parts[request_.faulty].id;
    if (!disassembly_space_.solvable(disassembly_graph_.root()))
        return fmt::format("no disassembly frees {}{}:\n{}", part, request_.use_modules ? " or a spared subassembly holding it" : "",
                           explain_no_solution(disassembly_space_, disassembly_graph_.root()));
    TreeEnumerator chains(disassembly_space_, disassembly_graph_.root());
    auto tree = chains.next();
    const Chain chain = chain_of(std::move(*tree));
    Reassembly r(feasibility_, reassembly_pieces(chain, chain.options.front()));
    std::string pieces;
    for (const PartSet& p : r.graph.pieces().all()) pieces += fmt::format(" {{{}}}", model.label(p));
    return fmt::format(
        "{} can be freed, but the product cannot be put back together; for example from the pieces{}:\n{}", part,
        pieces, explain_no_solution(r.space, r.graph.root()));
}

}  // namespace aoplan
