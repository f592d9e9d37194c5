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
// - ReferenceRepairPlan (one faulty part or several): the disassembly Tree (disassembly mode),
//   the pieces R1..Rm that hold faulty parts at its tips, each with how it is replaced (sorted by
//   piece), and the reassembly Tree (assembly mode). When there is exactly one such piece the
//   disassembly tree is a chain, and the plan also carries its ordered form: the chain in
//   order, root first, as (piece holding the faulty parts before the task, piece removed by the
//   task) pairs, the piece R, and how R is replaced. Code written for one faulty part may fill
//   only the ordered form; plans compare through general_form(), which derives the rest.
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

#include "aoplan/model/model.hpp"
#include "aoplan/model/part_set.hpp"
#include "aoplan/model/requirement.hpp"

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
// DESIGN §11 stability, trying every base and every subset; true without gravity.
[[nodiscard]] bool stable(const Model& m, Mask s);
// Non-empty, connected, not listed unstable and (the whole product apart) stable; single
// parts always.
[[nodiscard]] bool admissible(const Model& m, Mask s);
// Translating part i along direction d collides with part j.
[[nodiscard]] bool blocked(const Model& m, PartIndex i, PartIndex j, DirectionIndex d);
// The union of the mode's requirements of the attachments with parts on both sides and of the
// annotations of the split.
[[nodiscard]] Requirement task_requirement(const Model& m, Mode mode, Mask s1, Mask s2);
// Every required tool among the resources' tools; every quantity named there and <= it.
[[nodiscard]] bool requirement_fits(const Requirement& need, const Resources& have);
// Rules 1 to 5 for the split of s1 | s2 into {s1, s2}, with DESIGN §11's stability (in rule 1)
// and covers.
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
    // The ordered form, present when exactly one piece holds faulty parts (empty otherwise).
    std::vector<std::pair<Mask, Mask>> disassembly;  // (piece holding f before, removed piece), in order
    Mask replaced = 0;                               // R, the piece holding f at the end
    ReplacementKind replacement = ReplacementKind::spare_part;
    // Both forms.
    Tree reassembly;  // assembly-mode solution tree of the root
    // The general form.
    Tree disassembly_tree;                                           // disassembly-mode solution tree of the root
    std::vector<std::pair<Mask, ReplacementKind>> replaced_pieces;  // (Ri, how), sorted

    // Equality and order are those of general_form(x) (all fields, the general ones derived
    // where only the ordered form was filled).
    friend bool operator==(const ReferenceRepairPlan& x, const ReferenceRepairPlan& y);
    friend bool operator<(const ReferenceRepairPlan& x, const ReferenceRepairPlan& y);
};

// The plan with its general form filled: when replaced_pieces is empty, disassembly_tree is
// derived from the chain ({before -> removed + (before - removed)} per step) and
// replaced_pieces is {(replaced, replacement)}. A plan whose general form is filled is
// returned as it is.
[[nodiscard]] ReferenceRepairPlan general_form(const ReferenceRepairPlan& p);
// "disassembly ...; replace {..} by ...; reassembly ...", for failure messages.
[[nodiscard]] std::string plan_label(const Model& m, const ReferenceRepairPlan& p);

// The tips of a tree of node `root`: the nodes that are not split (the root itself for the
// empty tree), sorted.
[[nodiscard]] std::vector<Mask> tips_of(const Tree& t, Mask root);

struct RepairCounts {
    mpz_class disassembly_trees;
    mpz_class plans;
    mpz_class sequences;
};

// One faulty part, DESIGN §4 literally: spares = model.spares | extra_spares_mask | {faulty};
// every disassembly tree is checked to be a chain (std::logic_error otherwise), and sequences
// count reassembly orders only. Plans carry both forms. These are kept as their own
// implementation, not forwarded to the general one below, so the two can be checked against
// each other.
[[nodiscard]] RepairCounts repair_counts(const Model& m, PartIndex faulty, Mask extra_spares_mask, bool modules,
                                         const std::optional<Resources>& resources);
// Every plan, sorted.
[[nodiscard]] std::vector<ReferenceRepairPlan> repair_plans(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                                            bool modules, const std::optional<Resources>& resources);
// Every disassembly solution tree of the root (each a chain), sorted.
[[nodiscard]] std::vector<Tree> disassembly_trees(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                                  bool modules, const std::optional<Resources>& resources);

// --- repair of several faulty parts ------------------------------------------------------------
//
// The generalisation of DESIGN §4 to a set F of faulty parts:
// disassembly goal nodes are each faulty part alone and every subassembly holding no faulty
// part; with modules every subassembly holding a faulty part whose parts are all spared
// (spares ∪ extra ∪ all faulty parts), and every spare module holding a faulty part, are
// optional goals: a tree may end there or split them further (DESIGN §4).
// Disassembly trees are solution trees of the root in disassembly mode with those goals (now
// real trees, not chains). Tips holding no faulty part are the removed pieces; tips holding
// faulty parts are the pieces R1..Rm to replace. Each Ri gets a replacement option as in
// DESIGN §4 (Ri == {f}: spare part; else spare module if Ri is one, rebuilt from spares if all
// its parts are spared, each distinct); a plan picks one option per Ri (product). Reassembly
// trees: solution trees of the root in assembly mode whose goal nodes are exactly the removed
// pieces plus all replacement pieces. disassembly_trees counts disassembly trees; plans counts
// (disassembly tree, options, reassembly tree); sequences = sum over plans of (linear orders of
// the disassembly tree) × (linear orders of the reassembly tree).
// For a single faulty part this is exactly DESIGN §4 (a chain has one order).
//
// Plans carry the general form, and the ordered form too when m == 1.

// The faulty parts as a mask: a type of its own, since PartIndex and Mask are the same integer
// type and the overloads must not be confused. Empty or out-of-range masks are refused
// (std::invalid_argument).
struct FaultyParts {
    Mask parts = 0;
};

[[nodiscard]] RepairCounts repair_counts(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                                         const std::optional<Resources>& resources);
[[nodiscard]] std::vector<ReferenceRepairPlan> repair_plans(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                            bool modules, const std::optional<Resources>& resources);
[[nodiscard]] std::vector<Tree> disassembly_trees(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                  bool modules, const std::optional<Resources>& resources);
// The replacement options of a piece holding faulty parts, in ReplacementKind order (empty when
// the piece is not a disassembly tip the rules above could produce).
[[nodiscard]] std::vector<ReplacementKind> replacement_options(const Model& m, FaultyParts faulty,
                                                               Mask extra_spares_mask, bool modules, Mask piece);

// --- repair with DESIGN §12: part types, stock, consumables, single-use attachments -----------
//
// DESIGN §4 and §12 taken literally, written without the goal sets above:
// - Disassembly trees: every partial solution tree of the root in disassembly mode (each node
//   either a tip or split by one of its tasks, recursively; partial_trees), kept when, walking
//   it from the root, every node split holds a damaged part, and every tip holds no damaged
//   part (a removed piece), or is a single part, or (with modules) holds only spared parts or
//   is a spare module. With modules those last nodes may also be split further (DESIGN §4: the
//   module goals are optional); a node holding no damaged part is never split.
//   Damaged, in a node N: its faulty parts, and each consumable part c of N that some task on
//   the path from the root to N (the tasks that split N's ancestors) separated from a part c
//   touches (a contact of the model): c on one side of the task, that part on the other.
// - Each tip holding damaged parts is replaced: a single part {p} by the spare of p (when p is
//   spared: faulty, in model.spares, or in the extra spares); a larger piece (modules only) by
//   the spare module if it is one, and by rebuilding it from spares if all its parts are
//   spared, each a distinct option. A plan picks one option per such piece; a tree whose piece
//   has no option gives no plan (it is still a disassembly tree).
// - Stock (model.stock, when it has entries): every part of a piece replaced by a spare part or
//   rebuilt, other than the faulty parts and the extra spares, draws one from the entry of its
//   id (StockKind::part), else of its type (StockKind::part_type, the part's type non-empty);
//   a spare module draws nothing; each single-use attachment that some task of the disassembly
//   tree releases (its parts on both sides of the task) draws one from the entry of its type
//   (StockKind::attachment_type) when there is one. A choice whose draws exceed the count of
//   some entry is not a plan. The lookups are the reference's own (part_stock_entry,
//   attachment_stock_entry), not Model::stock_of.
// - Reassembly trees, plans and sequences as in the general function above: goal nodes the
//   removed pieces plus the replacement pieces; sequences = sum over plans of (linear orders of
//   the disassembly tree) × (linear orders of the reassembly tree).
// Plans carry the general form only (the ordered fields are left empty even when one piece is
// replaced): compare them with plans converted the same way.

// Every partial solution tree of the root in `mode` (the trivial tree included), sorted.
[[nodiscard]] std::vector<Tree> partial_trees(const Model& m, Mode mode, const std::optional<Resources>& resources);
// The index in m.stock of the entry a replacement of part p draws from: the entry of its id,
// else the entry of its type; std::nullopt when neither exists.
[[nodiscard]] std::optional<std::size_t> part_stock_entry(const Model& m, PartIndex p);
// The index in m.stock of the entry a single-use attachment made again draws from (the entry
// of its type); std::nullopt when it is not single use, has no type, or the stock has none.
[[nodiscard]] std::optional<std::size_t> attachment_stock_entry(const Model& m, std::size_t attachment);
// The damaged parts of `node` reached through `path` (the splits (a, b) of its ancestors, the
// root's first), by the rule above.
[[nodiscard]] Mask damaged_parts(const Model& m, Mask faulty, Mask node, const std::vector<std::pair<Mask, Mask>>& path);

[[nodiscard]] RepairCounts physical_repair_counts(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                                                  const std::optional<Resources>& resources);
[[nodiscard]] std::vector<ReferenceRepairPlan> physical_repair_plans(const Model& m, FaultyParts faulty,
                                                                     Mask extra_spares_mask, bool modules,
                                                                     const std::optional<Resources>& resources);
// The kept disassembly trees, sorted.
[[nodiscard]] std::vector<Tree> physical_disassembly_trees(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                           bool modules, const std::optional<Resources>& resources);

}  // namespace aoplan::reference
