// The cost reference: see cost_reference.hpp. Plain loops, explicit orders, nothing clever but
// the direction choice along one fixed sequence (a shortest path, since only consecutive tasks
// interact).

#include "cost_reference.hpp"

#include <algorithm>
#include <bit>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace aoplan::reference {

const char* to_string(Criterion c) {
    switch (c) {
        case Criterion::tasks: return "tasks";
        case Criterion::time: return "time";
        case Criterion::makespan: return "makespan";
        case Criterion::changes: return "changes";
    }
    return "?";
}

namespace {

bool has(Mask s, PartIndex i) { return ((s >> i) & 1U) != 0; }

bool both_sides(const std::vector<PartIndex>& parts, Mask s1, Mask s2) {
    bool in1 = false;
    bool in2 = false;
    for (PartIndex p : parts) {
        if (has(s1, p)) in1 = true;
        if (has(s2, p)) in2 = true;
    }
    return in1 && in2;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// One task

double task_time(const Model& m, Mode mode, const Hyperarc& task) {
    const auto [s1, s2] = task.second;
    double t = m.costs.task[mode];
    for (const Attachment& a : m.attachments)
        if (both_sides(a.parts, s1, s2)) t += a.time[mode];
    for (const TaskAnnotation& a : m.tasks) {
        const Mask f = to_mask(a.first);
        const Mask s = to_mask(a.second);
        if ((f == s1 && s == s2) || (f == s2 && s == s1)) t += a.time[mode];
    }
    return t;
}

std::set<std::string> task_tools(const Model& m, Mode mode, const Hyperarc& task) {
    return task_requirement(m, mode, task.second.first, task.second.second).tools;
}

// DESIGN §11: the side without the fixture part moves; elsewhere the project's rule (the
// smaller side, on a tie the side without the node's lowest part).
Mask moving_side(const Model& m, const Hyperarc& task) {
    const auto [a, b] = task.second;
    if (m.fixture) {
        if ((a >> *m.fixture & 1) != 0) return b;
        if ((b >> *m.fixture & 1) != 0) return a;
    }
    const int na = std::popcount(a);
    const int nb = std::popcount(b);
    if (na != nb) return na < nb ? a : b;
    const Mask lowest = task.first & (~task.first + 1);  // the node's lowest part
    return (a & lowest) != 0 ? b : a;
}

std::vector<DirectionIndex> moving_directions(const Model& m, Mode mode, const Hyperarc& task) {
    const Mask moving = moving_side(m, task);
    const Mask fixed = task.first & ~moving;
    std::vector<DirectionIndex> out;
    for (DirectionIndex d = 0; d < m.directions.size(); ++d) {
        bool free = true;
        for (PartIndex i = 0; i < m.parts.size() && free; ++i) {
            if (!has(moving, i)) continue;
            for (PartIndex j = 0; j < m.parts.size() && free; ++j)
                if (has(fixed, j) && blocked(m, i, j, d)) free = false;
        }
        if (free) out.push_back(mode == Mode::disassembly ? d : m.opposite.at(d));
    }
    std::sort(out.begin(), out.end());
    return out;
}

// ---------------------------------------------------------------------------------------------
// Orders

std::vector<std::vector<Hyperarc>> all_linear_orders(const Tree& t, Mode mode) {
    const std::vector<Hyperarc> tasks(t.begin(), t.end());
    const std::size_t k = tasks.size();
    // must_follow(x, y): task x comes after task y.
    auto must_follow = [&](std::size_t x, std::size_t y) {
        const Hyperarc& tx = tasks[x];
        const Hyperarc& ty = tasks[y];
        if (mode == Mode::disassembly)  // y produced the node x splits
            return ty.second.first == tx.first || ty.second.second == tx.first;
        // y built one of the inputs x joins
        return tx.second.first == ty.first || tx.second.second == ty.first;
    };
    std::vector<std::vector<Hyperarc>> out;
    std::vector<Hyperarc> order;
    std::vector<bool> done(k, false);
    std::function<void()> extend = [&]() {
        if (order.size() == k) {
            out.push_back(order);
            return;
        }
        for (std::size_t x = 0; x < k; ++x) {
            if (done[x]) continue;
            bool ready = true;
            for (std::size_t y = 0; y < k; ++y)
                if (y != x && !done[y] && must_follow(x, y)) ready = false;
            if (!ready) continue;
            done[x] = true;
            order.push_back(tasks[x]);
            extend();
            order.pop_back();
            done[x] = false;
        }
    };
    extend();
    std::sort(out.begin(), out.end());
    return out;
}

// ---------------------------------------------------------------------------------------------
// Changes

namespace {

bool direction_change(const Model& m, const std::optional<DirectionIndex>& a, const std::optional<DirectionIndex>& b) {
    return a.has_value() && b.has_value() && m.directions.at(*a).name != m.directions.at(*b).name;
}

double tool_penalty(const Model& m, const std::vector<Step>& sequence) {
    double out = 0;
    for (std::size_t k = 1; k < sequence.size(); ++k)
        if (task_tools(m, sequence[k - 1].mode, sequence[k - 1].task) != task_tools(m, sequence[k].mode, sequence[k].task))
            out += m.costs.tool_change;
    return out;
}

}  // namespace

double change_penalty(const Model& m, const std::vector<Step>& sequence,
                      const std::vector<std::optional<DirectionIndex>>& directions) {
    if (directions.size() != sequence.size()) throw std::invalid_argument("reference: one direction per step");
    for (std::size_t k = 0; k < sequence.size(); ++k) {
        const std::vector<DirectionIndex> allowed = moving_directions(m, sequence[k].mode, sequence[k].task);
        const bool ok = directions[k].has_value()
                            ? std::find(allowed.begin(), allowed.end(), *directions[k]) != allowed.end()
                            : allowed.empty();
        if (!ok) throw std::invalid_argument("reference: step " + std::to_string(k) + " has a direction it cannot take");
    }
    double out = tool_penalty(m, sequence);
    for (std::size_t k = 1; k < sequence.size(); ++k)
        if (direction_change(m, directions[k - 1], directions[k])) out += m.costs.direction_change;
    return out;
}

ChosenSequence least_change_directions(const Model& m, const std::vector<Step>& sequence) {
    ChosenSequence out;
    out.steps = sequence;
    if (sequence.empty()) return out;
    // best[k][c]: the least direction penalty of steps 0..k with choice c at step k; from[k][c]
    // the choice at step k - 1 that attains it.
    using Choice = std::optional<DirectionIndex>;
    std::vector<std::vector<Choice>> choices;
    for (const Step& s : sequence) {
        std::vector<Choice> c;
        for (DirectionIndex d : moving_directions(m, s.mode, s.task)) c.emplace_back(d);
        if (c.empty()) c.emplace_back(std::nullopt);
        choices.push_back(std::move(c));
    }
    std::vector<std::vector<double>> best(sequence.size());
    std::vector<std::vector<std::size_t>> from(sequence.size());
    best[0].assign(choices[0].size(), 0);
    from[0].assign(choices[0].size(), 0);
    for (std::size_t k = 1; k < sequence.size(); ++k) {
        best[k].assign(choices[k].size(), std::numeric_limits<double>::infinity());
        from[k].assign(choices[k].size(), 0);
        for (std::size_t c = 0; c < choices[k].size(); ++c) {
            for (std::size_t p = 0; p < choices[k - 1].size(); ++p) {
                const double v = best[k - 1][p] +
                                 (direction_change(m, choices[k - 1][p], choices[k][c]) ? m.costs.direction_change : 0);
                if (v < best[k][c]) {
                    best[k][c] = v;
                    from[k][c] = p;
                }
            }
        }
    }
    const std::size_t last = sequence.size() - 1;
    std::size_t c = static_cast<std::size_t>(std::min_element(best[last].begin(), best[last].end()) - best[last].begin());
    out.directions.assign(sequence.size(), std::nullopt);
    for (std::size_t k = last + 1; k-- > 0;) {
        out.directions[k] = choices[k][c];
        c = from[k][c];
    }
    out.penalty = change_penalty(m, out.steps, out.directions);
    return out;
}

namespace {

std::vector<Step> steps_of(const std::vector<Hyperarc>& order, Mode mode) {
    std::vector<Step> out;
    for (const Hyperarc& h : order) out.push_back({h, mode});
    return out;
}

ChosenSequence least_over(const Model& m, const std::vector<std::vector<Hyperarc>>& first, Mode first_mode,
                          const std::vector<std::vector<Hyperarc>>& second, Mode second_mode) {
    if (first.size() * second.size() > kMaxOrderPairs)
        throw std::invalid_argument("reference: " + std::to_string(first.size()) + " x " +
                                    std::to_string(second.size()) + " orders, too many to enumerate");
    std::optional<ChosenSequence> best;
    for (const auto& a : first) {
        for (const auto& b : second) {
            std::vector<Step> sequence = steps_of(a, first_mode);
            for (const Step& s : steps_of(b, second_mode)) sequence.push_back(s);
            ChosenSequence c = least_change_directions(m, sequence);
            if (!best || c.penalty < best->penalty) best = std::move(c);
        }
    }
    return *best;  // both lists hold at least the empty order
}

}  // namespace

ChosenSequence least_change_sequence(const Model& m, const ReferenceRepairPlan& plan) {
    const ReferenceRepairPlan g = general_form(plan);
    return least_over(m, all_linear_orders(g.disassembly_tree, Mode::disassembly), Mode::disassembly,
                      all_linear_orders(g.reassembly, Mode::assembly), Mode::assembly);
}

ChosenSequence least_change_sequence(const Model& m, const Tree& t, Mode mode) {
    return least_over(m, all_linear_orders(t, mode), mode, std::vector<std::vector<Hyperarc>>(1), mode);
}

// ---------------------------------------------------------------------------------------------
// Plans

double replace_cost(const Model& m, const ReferenceRepairPlan& plan) {
    double pieces = 0;
    for (const auto& [piece, kind] : general_form(plan).replaced_pieces)
        pieces += kind == ReplacementKind::rebuilt ? std::popcount(piece) : 1;
    return m.costs.replace * pieces;
}

double longest_path(const Model& m, const Tree& t, Mode mode) {
    double out = 0;
    for (Mask tip : tips_of(t, whole_product(m))) {
        double path = 0;
        for (const Hyperarc& h : t)
            if ((h.first & tip) == tip) path += task_time(m, mode, h);  // the tasks above the tip
        out = std::max(out, path);
    }
    return out;
}

namespace {

double tree_time(const Model& m, const Tree& t, Mode mode) {
    double out = 0;
    for (const Hyperarc& h : t) out += task_time(m, mode, h);
    return out;
}

}  // namespace

double plan_cost(const Model& m, const ReferenceRepairPlan& plan, Criterion c) {
    const ReferenceRepairPlan g = general_form(plan);
    const double time = tree_time(m, g.disassembly_tree, Mode::disassembly) + replace_cost(m, g) +
                        tree_time(m, g.reassembly, Mode::assembly);
    switch (c) {
        case Criterion::tasks: return static_cast<double>(g.disassembly_tree.size() + g.reassembly.size());
        case Criterion::time: return time;
        case Criterion::makespan:
            return longest_path(m, g.disassembly_tree, Mode::disassembly) + replace_cost(m, g) +
                   longest_path(m, g.reassembly, Mode::assembly);
        case Criterion::changes: return time + least_change_sequence(m, g).penalty;
    }
    throw std::invalid_argument("reference: unknown criterion");
}

double plan_cost(const Model& m, const Tree& t, Mode mode, Criterion c) {
    switch (c) {
        case Criterion::tasks: return static_cast<double>(t.size());
        case Criterion::time: return tree_time(m, t, mode);
        case Criterion::makespan: return longest_path(m, t, mode);
        case Criterion::changes: return tree_time(m, t, mode) + least_change_sequence(m, t, mode).penalty;
    }
    throw std::invalid_argument("reference: unknown criterion");
}

namespace {

std::vector<double> costs_of(const Model& m, const std::vector<ReferenceRepairPlan>& plans, Criterion c) {
    std::vector<double> out;
    out.reserve(plans.size());
    for (const ReferenceRepairPlan& p : plans) out.push_back(plan_cost(m, p, c));
    return out;
}

std::vector<CostedRepairPlan> costed(const Model& m, std::vector<ReferenceRepairPlan> plans, Criterion c) {
    std::vector<CostedRepairPlan> out;
    out.reserve(plans.size());
    for (ReferenceRepairPlan& p : plans) {
        const double cost = plan_cost(m, p, c);
        out.push_back({cost, std::move(p)});
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const CostedRepairPlan& x, const CostedRepairPlan& y) { return x.cost < y.cost; });
    return out;
}

}  // namespace

std::vector<double> all_plan_costs(const Model& m, PartIndex faulty, Mask extra_spares_mask, bool modules,
                                   const std::optional<Resources>& resources, Criterion c) {
    return costs_of(m, repair_plans(m, faulty, extra_spares_mask, modules, resources), c);
}

std::vector<double> all_plan_costs(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                                   const std::optional<Resources>& resources, Criterion c) {
    return costs_of(m, repair_plans(m, faulty, extra_spares_mask, modules, resources), c);
}

std::vector<double> all_plan_costs(const Model& m, Mode mode, const std::optional<Resources>& resources,
                                   Criterion c) {
    std::vector<double> out;
    for (const Tree& t : full_trees(m, mode, resources)) out.push_back(plan_cost(m, t, mode, c));
    return out;
}

std::vector<CostedRepairPlan> costed_repair_plans(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                                  bool modules, const std::optional<Resources>& resources,
                                                  Criterion c) {
    return costed(m, repair_plans(m, faulty, extra_spares_mask, modules, resources), c);
}

std::vector<CostedRepairPlan> costed_repair_plans(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                  bool modules, const std::optional<Resources>& resources,
                                                  Criterion c) {
    return costed(m, repair_plans(m, faulty, extra_spares_mask, modules, resources), c);
}

std::vector<CostedTree> costed_full_trees(const Model& m, Mode mode, const std::optional<Resources>& resources,
                                          Criterion c) {
    std::vector<CostedTree> out;
    for (Tree& t : full_trees(m, mode, resources)) {
        const double cost = plan_cost(m, t, mode, c);
        out.push_back({cost, std::move(t)});
    }
    std::stable_sort(out.begin(), out.end(), [](const CostedTree& x, const CostedTree& y) { return x.cost < y.cost; });
    return out;
}

}  // namespace aoplan::reference
