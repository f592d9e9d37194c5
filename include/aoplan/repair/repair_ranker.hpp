#pragma once
// Repair plans in order of cost under the tree criteria (tasks, time, makespan): the best plan,
// and then the next, lazily, exactly.
//
// A plan's cost is its disassembly's + its replacements' + its reassembly's, and the reassembly
// depends on the pieces the disassembly leaves. So disassembly forests come out of a TreeRanker
// in order of a lower bound on the whole plan (each disassembly task will need at least one
// reassembly join, so it is weighed with the cheapest join added), best-first, so only the
// disassembly nodes a cheap enough forest could pass through are expanded; each forest, once taken,
// opens one stream of reassembly trees per choice of replacements, ranked exactly. A heap over
// the streams and the next forest's bound yields plans in order: no plan comes out before a
// cheaper one could still appear. Ties come in the order they are found.

#include <memory>
#include <optional>
#include <queue>
#include <set>
#include <tuple>
#include <vector>

#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/tree_ranker.hpp"

namespace aoplan {

struct RankedPlan {
    RepairPlan plan;
    PlanCost cost;
};

class RepairRanker {
public:
    // `criterion` must be tasks, time or makespan (changes depends on the order: BestSequence).
    RepairRanker(ReplacePart& repair, const CostModel& costs, Criterion criterion);
    ~RepairRanker();
    RepairRanker(const RepairRanker&) = delete;
    RepairRanker& operator=(const RepairRanker&) = delete;

    // The next cheapest plan, or nothing when all have been given.
    [[nodiscard]] std::optional<RankedPlan> next();

    // Expands every disassembly node that a plan costing up to `cost` could pass through
    // (TreeRanker::take_in), for the replans of a repair in progress, which keep the graph; the
    // plans to come stay the same.
    void take_in(double cost);

private:
    struct Stream;
    struct Entry {
        double key;
        std::size_t order;   // insertion order: ties come out first in, first out
        std::size_t stream;  // index into streams_, or npos for the next forest
        bool operator>(const Entry& o) const { return std::tie(key, order) > std::tie(o.key, o.order); }
    };
    static constexpr std::size_t next_forest = static_cast<std::size_t>(-1);

    [[nodiscard]] double join_bound() const;
    [[nodiscard]] double disassembly_bound(NodeId n, const PartSet& s) const;  // below a non-goal node
    [[nodiscard]] std::optional<double> forest_bound(const std::vector<std::uint32_t>& ranks);
    void queue_forest_frontier();
    void add_forest(double bound, bool exact, std::vector<std::uint32_t> ranks);
    void open_forest(const std::vector<std::uint32_t>& ranks);
    void queue(double key, std::size_t stream);

    ReplacePart& repair_;
    const CostModel& costs_;
    Criterion criterion_;
    Combine combine_;
    TreeRanker disassembly_;
    double replacement_bound_ = 0;  // the least any plan's replacements cost
    double reassembly_bound_ = 0;   // the least the joins of the bench as it is cost

    // Forests as rank tuples, one rank per disassembly root, in order of their bound. A
    // successor waits with its predecessor's bound (no more than its own) until it comes to the
    // front: working out its own may expand more of the graph, and the best plan rarely needs it.
    struct Forest {
        double bound;
        std::size_t order;  // ties first in, first out
        bool exact;         // bound is this forest's own
        std::vector<std::uint32_t> ranks;
        bool operator>(const Forest& o) const { return std::tie(bound, order) > std::tie(o.bound, o.order); }
    };
    std::priority_queue<Forest, std::vector<Forest>, std::greater<>> forests_;
    std::size_t forest_order_ = 0;
    std::set<std::vector<std::uint32_t>> forests_queued_;

    std::vector<std::unique_ptr<Stream>> streams_;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap_;
    std::size_t order_ = 0;
    bool frontier_queued_ = false;
};

}  // namespace aoplan
