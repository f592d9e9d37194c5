#pragma once
// Goal predicates (GOALP of the paper): which nodes end a solution tree. Changing the goal set
// is what turns the assembly planner into a repair planner (DESIGN §4).

#include <unordered_set>
#include <vector>

#include "aoplan/part_set.hpp"
#include "aoplan/pieces.hpp"

namespace aoplan {

class GoalSet {
public:
    virtual ~GoalSet() = default;
    [[nodiscard]] virtual bool is_goal(const PartSet& s) const = 0;
};

// Full plans: every single part.
class SinglePartGoals final : public GoalSet {
public:
    [[nodiscard]] bool is_goal(const PartSet& s) const override { return s.size() == 1; }
};

// Exactly the given pieces (reassembly from what lies on the bench).
class PieceGoals final : public GoalSet {
public:
    explicit PieceGoals(const Pieces& pieces) : pieces_(pieces) {}
    [[nodiscard]] bool is_goal(const PartSet& s) const override { return pieces_.is_piece(s); }

private:
    const Pieces& pieces_;
};

// Disassembly for repair: each faulty part alone and every subassembly without a faulty part;
// with modules also every subassembly holding one whose parts are all spared, and every spare
// module holding one.
class RepairGoals final : public GoalSet {
public:
    RepairGoals(PartSet faulty, PartSet spared, std::vector<PartSet> modules, bool use_modules);
    [[nodiscard]] bool is_goal(const PartSet& s) const override;

private:
    PartSet faulty_;
    PartSet spared_;
    std::unordered_set<PartSet> modules_;
    bool use_modules_;
};

}  // namespace aoplan
