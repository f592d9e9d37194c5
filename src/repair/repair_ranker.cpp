#include "aoplan/repair/repair_ranker.hpp"

#include <algorithm>

namespace aoplan {

// The ranked reassembly trees of one forest and one choice of replacements.
struct RepairRanker::Stream {
    Stream(const Feasibility& f, std::vector<PartSet> pieces, TreeRanker::Weight weight, Combine combine)
        : graph(f, Mode::assembly, Pieces(f.part_count(), std::move(pieces))),
          goals(graph.pieces()),
          space(graph, goals),
          ranker(space, std::move(weight), combine) {}
    AndOrGraph graph;
    PieceGoals goals;
    SearchSpace space;
    TreeRanker ranker;
    std::shared_ptr<const Disassembly> disassembly;
    std::vector<ReplacementKind> choice;
    double base = 0;  // disassembly and replacements
    std::size_t rank = 0;
};

namespace {

Combine combine_for(Criterion c) { return c == Criterion::makespan ? Combine::max : Combine::sum; }

}  // namespace

RepairRanker::RepairRanker(ReplacePart& repair, const CostModel& costs, Criterion criterion)
    : repair_(repair),
      costs_(costs),
      criterion_(criterion),
      combine_(combine_for(criterion)),
      disassembly_(
          repair.disassembly_space(),
          [this](const PartSet& a, const PartSet& b) { return costs_.task_weight(a, b, Mode::disassembly, criterion_) + join_bound(); },
          combine_for(criterion), repair.disassembly_roots(), [this](NodeId n, const PartSet& s) { return disassembly_bound(n, s); },
          &repair.disassembly_weights(criterion)) {
    const RepairRequest& request = repair.request();
    if (!request.replaced) {
        // Each faulty part is replaced in some piece; with modules one piece may hold them all.
        const double pieces = request.use_modules ? 1.0 : static_cast<double>(request.faulty.size());
        replacement_bound_ = criterion == Criterion::tasks ? 0.0 : pieces * costs.costs().replace;
    }
    if (combine_ == Combine::sum)
        reassembly_bound_ = static_cast<double>(request.bench.size() - 1) * costs.least_task_weight(Mode::assembly, criterion);
    std::vector<std::uint32_t> first(repair.disassembly_roots().size(), 0);
    forests_queued_.insert(first);
    if (auto bound = forest_bound(first)) add_forest(*bound, true, std::move(first));
    queue_forest_frontier();
}

RepairRanker::~RepairRanker() = default;

// Under a sum criterion every disassembly task adds at least one reassembly join.
double RepairRanker::join_bound() const {
    return combine_ == Combine::sum ? costs_.least_task_weight(Mode::assembly, criterion_) : 0.0;
}

// Without modules every faulty part ends alone and every other tip lies in one connected
// component of the node without its faulty parts, so a tree of it has at least that many tips
// and one task fewer. Under the critical path only a chain (one faulty part) adds up all its
// tasks; with modules a spared piece may end the tree after one task.
double RepairRanker::disassembly_bound(NodeId n, const PartSet& s) const {
    const double task = costs_.least_task_weight(Mode::disassembly, criterion_) + join_bound();
    const RepairRequest& request = repair_.request();
    const PartSet faulty = s & request.faulty;
    if (request.use_modules || (combine_ == Combine::max && faulty.size() != 1)) return task;
    const std::size_t tips = faulty.size() + repair_.healthy_components(n);
    return task * static_cast<double>(std::max<std::size_t>(tips, 2) - 1);
}

std::optional<double> RepairRanker::forest_bound(const std::vector<std::uint32_t>& ranks) {
    double total = 0;
    for (std::size_t i = 0; i < ranks.size(); ++i) {
        const auto c = disassembly_.cost(repair_.disassembly_roots()[i], ranks[i]);
        if (!c) return std::nullopt;
        total = combine_ == Combine::sum ? total + *c : std::max(total, *c);
    }
    return total;
}

void RepairRanker::queue(double key, std::size_t stream) { heap_.push({key, order_++, stream}); }

void RepairRanker::add_forest(double bound, bool exact, std::vector<std::uint32_t> ranks) {
    forests_.push({bound, forest_order_++, exact, std::move(ranks)});
}

void RepairRanker::queue_forest_frontier() {
    if (forests_.empty()) return;
    queue(forests_.top().bound + replacement_bound_ + reassembly_bound_, next_forest);
}

void RepairRanker::open_forest(const std::vector<std::uint32_t>& ranks) {
    std::vector<SolutionTree> trees;
    for (std::size_t i = 0; i < ranks.size(); ++i) trees.push_back(disassembly_.tree(repair_.disassembly_roots()[i], ranks[i]));
    auto d = std::make_shared<const Disassembly>(repair_.disassembly_of(std::move(trees)));
    const Criterion timing = criterion_ == Criterion::tasks ? Criterion::tasks : Criterion::time;
    RepairPlan partial;
    partial.disassembly = d->steps;
    const double taking_apart = evaluate(partial, criterion_ == Criterion::makespan ? Criterion::makespan : timing, costs_).total;

    for (std::vector<ReplacementKind>& choice : repair_.choices(*d)) {
        const double replacing = costs_.replacement_cost(repair_.replacements(*d, choice), timing);
        auto s = std::make_unique<Stream>(
            repair_.feasibility(), repair_.reassembly_pieces(*d, choice),
            [this](const PartSet& a, const PartSet& b) { return costs_.task_weight(a, b, Mode::assembly, criterion_); },
            combine_);
        s->disassembly = d;
        s->choice = std::move(choice);
        s->base = taking_apart + replacing;
        if (auto c = s->ranker.cost(s->graph.root(), 0)) {
            const double key = s->base + *c;
            streams_.push_back(std::move(s));
            queue(key, streams_.size() - 1);
        }
    }
}

// A plan's cost is at least its forest's bound plus the least replacements and joins (the key
// of the forest in the heap), so a plan costing `cost` passes only through nodes within
// `cost` less those of every root's trees.
void RepairRanker::take_in(double cost) { disassembly_.take_in(cost - replacement_bound_ - reassembly_bound_); }

std::optional<RankedPlan> RepairRanker::next() {
    while (!heap_.empty()) {
        const Entry e = heap_.top();
        heap_.pop();
        if (e.stream == next_forest) {
            Forest f = forests_.top();
            forests_.pop();
            if (!f.exact) {
                // Its own bound now (or none: the roots have no trees of these ranks).
                if (auto bound = forest_bound(f.ranks)) add_forest(*bound, true, std::move(f.ranks));
                queue_forest_frontier();
                continue;
            }
            for (std::size_t i = 0; i < f.ranks.size(); ++i) {
                std::vector<std::uint32_t> succ = f.ranks;
                ++succ[i];
                if (forests_queued_.insert(succ).second) add_forest(f.bound, false, std::move(succ));
            }
            open_forest(f.ranks);
            queue_forest_frontier();
            continue;
        }
        Stream& s = *streams_[e.stream];
        const SolutionTree tree = s.ranker.tree(s.graph.root(), s.rank);
        RankedPlan out{repair_.plan_of(*s.disassembly, s.choice, task_steps(tree, s.graph)), {}};
        out.cost = evaluate(out.plan, criterion_, costs_);
        ++s.rank;
        if (auto c = s.ranker.cost(s.graph.root(), s.rank)) queue(s.base + *c, e.stream);
        return out;
    }
    return std::nullopt;
}

}  // namespace aoplan
