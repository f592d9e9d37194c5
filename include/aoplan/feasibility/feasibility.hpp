#pragma once
// The model compiled into bit masks for fast task tests (DESIGN §3): the connection graph,
// per-direction blockers, attachments, annotations, stability, and the resources in force.
// Geometric tests are word operations: the union of the blockers of one side, intersected
// with the other side.

#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "aoplan/feasibility/graph_settings.hpp"
#include "aoplan/model/model.hpp"
#include "aoplan/model/part_set.hpp"
#include "aoplan/model/requirement.hpp"

namespace aoplan {

// Why a split is, or is not, a task.
enum class VerdictKind {
    task,
    not_admissible,
    unstable,  // a side would drop parts under gravity (DESIGN §11)
    annotated_infeasible,
    forbidden,
    blocked,
    permanent,
    covered,  // an attachment to release or make is covered by a part of the node
    resources
};

struct Verdict {
    VerdictKind kind = VerdictKind::task;
    // For `permanent`, `covered` and `resources`: the attachment that stops the task, or npos when the
    // task annotation's own requirement does not fit.
    std::size_t attachment = npos;
    [[nodiscard]] bool is_task() const { return kind == VerdictKind::task; }
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// What a task does, for work orders: the two sides, which one moves and along which
// directions, the attachments it releases (disassembly) or makes (assembly), what it needs.
struct TaskDetails {
    Mode mode = Mode::disassembly;
    PartSet moving;
    PartSet fixed;
    bool on_fixture = false;  // `fixed` holds the fixture part, which never moves
    // Disassembly: the directions along which `moving` can leave `fixed`.
    // Assembly: the directions along which `moving` approaches `fixed` (the opposites).
    std::vector<DirectionIndex> directions;
    bool declared_feasible = false;  // an annotation says feasible: true
    std::vector<std::size_t> attachments;
    Requirement requirement;
};

class Feasibility {
public:
    // `resources`: the resources in force, or none (then every requirement fits). Keeps a
    // reference to the model, which must outlive it.
    Feasibility(const Model& model, std::optional<Resources> resources);

    // Rules a task out in one mode: replanning after it failed (it is not retried).
    void forbid(const PartSet& a, const PartSet& b, Mode mode);

    [[nodiscard]] const Model& model() const { return model_; }
    [[nodiscard]] const std::optional<Resources>& resources() const { return resources_; }
    [[nodiscard]] std::size_t part_count() const { return adjacency_.size(); }

    [[nodiscard]] const PartSet& neighbors(PartIndex i) const { return adjacency_[i]; }
    [[nodiscard]] bool connected(const PartSet& s) const;
    // The connected pieces of s (0 when s is empty).
    [[nodiscard]] std::size_t components(const PartSet& s) const;
    [[nodiscard]] bool unstable(const PartSet& s) const { return unstable_.count(s) != 0; }
    // Connected, not listed unstable, and (the whole product apart) stable; single parts
    // always are.
    [[nodiscard]] bool admissible(const PartSet& s) const;

    // Gravity and the fixture (DESIGN §11). Without gravity every subassembly is stable.
    [[nodiscard]] bool has_gravity() const { return model_.gravity.has_value(); }
    [[nodiscard]] bool stable(const PartSet& s) const { return falling(s).empty(); }
    // A set of parts that falls out of s (empty when s is stable).
    [[nodiscard]] PartSet falling(const PartSet& s) const;
    // Along gravity: the parts that hold part i (it hits them, or shares an attachment), and
    // the parts that i holds; empty without gravity.
    [[nodiscard]] const std::vector<PartSet>& held_by() const { return held_by_; }
    [[nodiscard]] const std::vector<PartSet>& holds() const { return holds_; }
    // The parts covering attachment k (DESIGN §11 covered_by).
    [[nodiscard]] const PartSet& covers(std::size_t k) const { return model_.attachments[k].covered_by; }
    // Which side of the split of a ∪ b moves: the side without the fixture part; elsewhere the
    // smaller side (a robot lifts the lighter piece), on a tie the side without the lowest part.
    [[nodiscard]] bool first_moves(const PartSet& a, const PartSet& b) const;

    // Stability of both sides (DESIGN §11) and rules 2 to 5 of DESIGN §3, with §11's covers,
    // for the split of a ∪ b into a and b, both already known to be connected and not listed
    // unstable: judge's verdict. Graphs and counts test their splits on words instead
    // (SplitEnumerator::for_each_task, src/feasibility/task_test.hpp), which must say the same.
    [[nodiscard]] bool is_task(const PartSet& a, const PartSet& b, Mode mode) const;
    [[nodiscard]] Verdict judge(const PartSet& a, const PartSet& b, Mode mode) const;

    // Directions along which `moving` can be translated away from `fixed`.
    [[nodiscard]] std::vector<DirectionIndex> free_directions(const PartSet& moving, const PartSet& fixed) const;
    // For direction d: a part of `fixed` that `moving` collides with along d, if any.
    [[nodiscard]] std::optional<std::pair<PartIndex, PartIndex>> blocker(const PartSet& moving, const PartSet& fixed,
                                                                         DirectionIndex d) const;
    // Attachments with parts on both sides.
    [[nodiscard]] std::vector<std::size_t> crossing_attachments(const PartSet& a, const PartSet& b) const;
    [[nodiscard]] const TaskAnnotation* annotation(const PartSet& a, const PartSet& b) const;

    // For word-level task tests (split enumeration, counting): the parts part i collides with
    // along d; whether an attachment stops every task crossing it in a mode (permanent or seized
    // in disassembly, or a requirement that does not fit); whether annotations or forbidden
    // tasks exist (then only `judge` decides).
    [[nodiscard]] std::size_t direction_count() const { return blockers_.size(); }
    [[nodiscard]] const PartSet& blockers(DirectionIndex d, PartIndex i) const { return blockers_[d][i]; }
    [[nodiscard]] const std::vector<PartSet>& attachment_parts() const { return attachment_parts_; }
    [[nodiscard]] bool attachment_stops(std::size_t k, Mode mode) const;
    [[nodiscard]] bool has_unstable() const { return !unstable_.empty(); }
    [[nodiscard]] bool has_split_notes() const { return !annotations_.empty() || !forbidden_.empty(); }

    // How graphs built on this feasibility are generated and limited (see graph_settings.hpp).
    void set_graph_settings(GraphSettings settings) { graph_settings_ = std::move(settings); }
    [[nodiscard]] const GraphSettings& graph_settings() const { return graph_settings_; }

    [[nodiscard]] TaskDetails details(const PartSet& a, const PartSet& b, Mode mode) const;
    // A sentence saying why the split is not a task, naming the attachment, requirement or
    // blocking; empty when it is a task.
    [[nodiscard]] std::string explain(const PartSet& a, const PartSet& b, Mode mode) const;

private:
    [[nodiscard]] PartSet component(const PartSet& s, PartIndex seed) const;  // of s, holding seed

    const Model& model_;
    std::optional<Resources> resources_;
    std::vector<PartSet> adjacency_;
    std::vector<std::vector<PartSet>> blockers_;  // [direction][part]: what the part hits along it
    std::vector<PartSet> attachment_parts_;
    std::vector<bool> attachment_fits_[2];  // [mode][attachment]
    std::vector<PartSet> held_by_;
    std::vector<PartSet> holds_;
    std::unordered_set<PartSet> unstable_;
    std::unordered_map<PartSet, std::vector<std::size_t>> annotations_;  // by the split node
    std::unordered_map<PartSet, std::vector<std::pair<PartSet, Mode>>> forbidden_;  // by the split node
    GraphSettings graph_settings_;
};

}  // namespace aoplan
