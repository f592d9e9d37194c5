#pragma once
// Goal predicates (GOALP of the paper): which nodes end a solution tree. Changing the goal set
// is what turns the assembly planner into a repair planner (DESIGN §4).

#include <unordered_set>
#include <vector>

#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/model/part_set.hpp"

namespace aoplan {

// `is_goal`: a tree must end there (SOLVE-ASSEMBLY's goal nodes, never expanded).
// `may_stop`: an optional goal, asked only of nodes that are not goals: a tree may end there
// or go on through its hyperarcs (DESIGN §4's spared pieces and modules with --modules).
class GoalSet {
public:
    virtual ~GoalSet() = default;
    [[nodiscard]] virtual bool is_goal(const PartSet& s) const = 0;
    [[nodiscard]] virtual bool may_stop(const PartSet&) const { return false; }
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

// A consumable part (DESIGN §12) and the parts it touches: separating it from any of them
// destroys it.
struct Consumable {
    PartIndex part = 0;
    PartSet touching;
};

// Disassembly for repair: goals are each single part and every subassembly without a damaged
// part; with modules every subassembly holding one whose parts are all spared, and every spare
// module holding one, are optional goals. Damaged: the faulty parts, and the consumables a disassembly has separated from a
// part they touch. Which consumables of a piece are destroyed depends on the piece alone (one
// that touches a part outside the piece was separated from it on the way), so this stays a set
// of goal nodes.
class RepairGoals final : public GoalSet {
public:
    RepairGoals(PartSet faulty, PartSet spared, std::vector<PartSet> modules, bool use_modules,
                std::vector<Consumable> consumables = {});
    [[nodiscard]] bool is_goal(const PartSet& s) const override;
    [[nodiscard]] bool may_stop(const PartSet& s) const override;
    // The parts of piece s that must be replaced.
    [[nodiscard]] PartSet damaged(const PartSet& s) const;

private:
    std::vector<Consumable> consumables_;
    PartSet faulty_;
    PartSet spared_;
    std::unordered_set<PartSet> modules_;
    bool use_modules_;
};

}  // namespace aoplan
