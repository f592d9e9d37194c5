#pragma once
// A deliberately naive, independent reference for aoplan's counts and plans, written from
// DESIGN §3 and §4 directly. It shares nothing with the engine but the Model data structure:
// no Feasibility, no graph, no aoplan::fits. Everything is a plain loop over all subsets of a
// node and an explicit enumeration of solution trees, so it is only meant for small products
// (at most kMaxParts parts; tree enumeration itself limits real use to about 8 parts).
//
// Subassemblies are std::uint64_t masks: part i of the Model is bit i.
//
// Canonical forms (what the engine's output should be converted to before comparing):
// - Hyperarc: (parent, (a, b)) where {a, b} is the split of parent and a < b as unsigned
//   integers (a is the child with the numerically smaller mask). The same form is used for
//   both modes: in assembly, a and b are the two inputs that are joined into parent.
// - Tree: std::set<Hyperarc>, the hyperarcs chosen at the tree's non-goal nodes. The trivial
//   tree of a goal root is the empty set.
// - ReferenceRepairPlan: the disassembly chain in order, root first, as (piece holding the
//   faulty part before the task, piece removed by the task) pairs; the piece R that holds the
//   faulty part at the end; how R is replaced; and the reassembly Tree (assembly mode).
// Lists returned are sorted ascending (std::set / operator< order), so they can be compared
// with sorted engine output directly.
//
// Decisions the DESIGN leaves implicit, taken literally here:
// - The whole product is always the root node, even when it is not connected or is listed
//   unstable; rule 1 demands admissibility of the two sides only.
// - All annotations whose sides are {S1, S2} apply: any feasible:false removes the task, any
//   feasible:true makes it geometrically feasible, all their requirements are united.
// - An attachment "with parts on both sides" has at least one part in S1 and one in S2 (its
//   other parts may lie outside the node).
// - The `resources` argument is what is in force; std::nullopt means nothing is checked. The
//   functions do not fall back on model.resources: pass it explicitly when that is intended.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gmpxx.h>

#include "aoplan/model.hpp"
#include "aoplan/part_set.hpp"
#include "aoplan/requirement.hpp"

namespace aoplan::reference {

using Mask = std::uint64_t;
using Hyperarc = std::pair<Mask, std::pair<Mask, Mask>>;
using Tree = std::set<Hyperarc>;

// Larger models are refused (std::invalid_argument): the reference loops over 2^n subsets.
inline constexpr std::size_t kMaxParts = 16;

// --- conversions and small helpers -------------------------------------------------------

[[nodiscard]] Mask to_mask(const PartSet& s);      // throws std::invalid_argument past bit 63
[[nodiscard]] Mask part_bit(PartIndex i);          // 1 << i
[[nodiscard]] Mask whole_product(const Model& m);  // all parts
// "a b c": the part ids of the mask in index order.
[[nodiscard]] std::string mask_label(const Model& m, Mask s);
[[nodiscard]] std::string tree_label(const Model& m, const Tree& t);  // "{a b c}->{a}+{b c}; ..."

// --- DESIGN §3, one rule at a time ---------------------------------------------------------

// Connected in the connection graph induced on s (contacts and attachments connect their parts).
[[nodiscard]] bool connected(const Model& m, Mask s);
// Non-empty, connected and not listed unstable; single parts always.
[[nodiscard]] bool admissible(const Model& m, Mask s);
// Translating part i along direction d collides with part j.
[[nodiscard]] bool blocked(const Model& m, PartIndex i, PartIndex j, DirectionIndex d);
// The union of the mode's requirements of the attachments with parts on both sides and of the
// annotations of the split.
[[nodiscard]] Requirement task_requirement(const Model& m, Mode mode, Mask s1, Mask s2);
// Every required tool among the resources' tools; every quantity named there and <= it.
[[nodiscard]] bool requirement_fits(const Requirement& need, const Resources& have);
// Rules 1 to 5 for the split of s1 | s2 into {s1, s2}.
[[nodiscard]] bool is_task(const Model& m, Mode mode, Mask s1, Mask s2, const std::optional<Resources>& resources);
// Every task of node s as (a, b), a < b, in increasing order of a.
[[nodiscard]] std::vector<std::pair<Mask, Mask>> tasks_of(const Model& m, Mode mode, Mask s,
                                                          const std::optional<Resources>& resources);

// The number of linear orders of the tree's tasks that respect it in `mode` (disassembly: a task
// after the task that produced its node; assembly: a task after the tasks that built both its
// inputs). Counted by a DP over subsets of the tasks, not by a formula. The empty tree has 1.
[[nodiscard]] mpz_class linear_orders(const Tree& t, Mode mode);

// --- full plans (goal nodes: the single parts) ----------------------------------------------

struct GraphCounts {
    std::size_t nodes = 0;      // reachable subassemblies, the root and single parts included
    std::size_t hyperarcs = 0;  // unordered splits at reachable nodes
    mpz_class trees;            // solution trees of the root
    mpz_class sequences;        // sum over those trees of linear_orders
};

[[nodiscard]] GraphCounts full_counts(const Model& m, Mode mode, const std::optional<Resources>& resources);
// Every solution tree of the root, sorted.
[[nodiscard]] std::vector<Tree> full_trees(const Model& m, Mode mode, const std::optional<Resources>& resources);
// Every node of the AND/OR graph reachable from the root, sorted.
[[nodiscard]] std::vector<Mask> reachable_nodes(const Model& m, Mode mode, const std::optional<Resources>& resources);

// --- repair (DESIGN §4) -----------------------------------------------------------------------

enum class ReplacementKind {
    spare_part,    // R == {f}: the spare of f
    spare_module,  // R is one of model.spare_modules
    rebuilt,       // R rebuilt from spares of all its parts (reassembly goals: R's single parts)
};

[[nodiscard]] const char* to_string(ReplacementKind k);

struct ReferenceRepairPlan {
    std::vector<std::pair<Mask, Mask>> disassembly;  // (piece holding f before, removed piece), in order
    Mask replaced = 0;                               // R, the piece holding f at the end
    ReplacementKind replacement = ReplacementKind::spare_part;
    Tree reassembly;  // assembly-mode solution tree of the root

    friend bool operator==(const ReferenceRepairPlan&, const ReferenceRepairPlan&) = default;
    friend bool operator<(const ReferenceRepairPlan& x, const ReferenceRepairPlan& y);
};

struct RepairCounts {
    mpz_class disassembly_trees;
    mpz_class plans;
    mpz_class sequences;
};

// spares = model.spares | extra_spares_mask | {faulty}.
[[nodiscard]] RepairCounts repair_counts(const Model& m, PartIndex faulty, Mask extra_spares_mask, bool modules,
                                         const std::optional<Resources>& resources);
// Every plan, sorted.
[[nodiscard]] std::vector<ReferenceRepairPlan> repair_plans(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                                            bool modules, const std::optional<Resources>& resources);
// Every disassembly solution tree of the root (each a chain), sorted.
[[nodiscard]] std::vector<Tree> disassembly_trees(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                                  bool modules, const std::optional<Resources>& resources);

}  // namespace aoplan::reference
