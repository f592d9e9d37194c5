#pragma once
// The engine's plans in the brute-force reference's canonical forms (tests/reference/
// brute_force.hpp), for the tests that compare the two.

#include <algorithm>
#include <vector>

#include "aoplan/plans/plan.hpp"
#include "reference/brute_force.hpp"

namespace aoplan::testing {

inline reference::Hyperarc arc_of(const TaskStep& step) {
    const reference::Mask a = reference::to_mask(step.details.moving), b = reference::to_mask(step.details.fixed);
    return {reference::to_mask(step.node), {std::min(a, b), std::max(a, b)}};
}

inline reference::Tree tree_of(const std::vector<TaskStep>& steps) {
    reference::Tree t;
    for (const TaskStep& s : steps) t.insert(arc_of(s));
    return t;
}

inline reference::ReplacementKind kind_of(ReplacementKind k) {
    switch (k) {
        case ReplacementKind::spare_part: return reference::ReplacementKind::spare_part;
        case ReplacementKind::spare_module: return reference::ReplacementKind::spare_module;
        case ReplacementKind::rebuilt_from_spares: return reference::ReplacementKind::rebuilt;
    }
    return reference::ReplacementKind::spare_part;
}

// The general form only: disassembly tree, replaced pieces (sorted), reassembly tree.
inline reference::ReferenceRepairPlan general_form_of(const RepairPlan& plan) {
    reference::ReferenceRepairPlan r;
    r.disassembly_tree = tree_of(plan.disassembly);
    for (const Replacement& rep : plan.replacements)
        r.replaced_pieces.emplace_back(reference::to_mask(rep.piece), kind_of(rep.kind));
    std::sort(r.replaced_pieces.begin(), r.replaced_pieces.end());
    r.reassembly = tree_of(plan.reassembly);
    return r;
}

}  // namespace aoplan::testing
