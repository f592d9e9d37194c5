#include "aoplan/repair_ranker.hpp"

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
          [this](const PartSet& a, const PartSet& b) {
              // Under a sum criterion every disassembly task adds at least one reassembly join.
              const double join = combine_ == Combine::sum ? costs_.least_task_weight(Mode::assembly, criterion_) : 0.0;
              return costs_.task_weight(a, b, Mode::disassembly, criterion_) + join;
          },
          combine_for(criterion)) {
    const RepairRequest& request = repair.request();
    if (!request.replaced) {
        // Each faulty part is replaced in some piece; with modules one piece may hold them all.
        const double pieces = request.use_modules ? 1.0 : static_cast<double>(request.faulty.size());
        replacement_bound_ = criterion == Criterion::tasks ? 0.0 : pieces * costs.costs().replace;
    }
    if (combine_ == Combine::sum)
        reassembly_bound_ = static_cast<double>(request.bench.size() - 1) * costs.least_task_weight(Mode::assembly, criterion);
    const std::vector<std::uint32_t> first(repair.disassembly_roots().size(), 0);
    if (auto bound = forest_bound(first)) {
        forests_.emplace(*bound, first);
        forests_queued_.insert(first);
    }
    queue_forest_frontier();
}

RepairRanker::~RepairRanker() = default;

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

void RepairRanker::queue_forest_frontier() {
    if (forests_.empty()) return;
    queue(forests_.top().first + replacement_bound_ + reassembly_bound_, next_forest);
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

std::optional<RankedPlan> RepairRanker::next() {
    while (!heap_.empty()) {
        const Entry e = heap_.top();
        heap_.pop();
        if (e.stream == next_forest) {
            const std::vector<std::uint32_t> ranks = forests_.top().second;
            forests_.pop();
            for (std::size_t i = 0; i < ranks.size(); ++i) {
                std::vector<std::uint32_t> succ = ranks;
                ++succ[i];
                if (!forests_queued_.insert(succ).second) continue;
                if (auto bound = forest_bound(succ)) forests_.emplace(*bound, std::move(succ));
            }
            open_forest(ranks);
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
