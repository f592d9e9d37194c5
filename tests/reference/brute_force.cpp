// The brute-force reference: see brute_force.hpp. Written for obviousness, not speed. The only
// shortcut is remembering a node's task list and a node's trees while one enumeration runs.

#include "brute_force.hpp"

#include <algorithm>
#include <bit>
#include <functional>
#include <map>
#include <stdexcept>
#include <tuple>

namespace aoplan::reference {

// ---------------------------------------------------------------------------------------------
// Conversions

Mask part_bit(PartIndex i) {
    if (i >= 64) throw std::invalid_argument("reference: part index " + std::to_string(i) + " past 63");
    return Mask{1} << i;
}

Mask to_mask(const PartSet& s) {
    Mask out = 0;
    s.for_each([&](PartIndex i) { out |= part_bit(i); });
    return out;
}

namespace {

void check_size(const Model& m) {
    if (m.parts.size() > kMaxParts)
        throw std::invalid_argument("reference: " + std::to_string(m.parts.size()) + " parts, at most " +
                                    std::to_string(kMaxParts));
}

bool has(Mask s, PartIndex i) { return (s & part_bit(i)) != 0; }

// The reassembly goal nodes a replaced piece gives (DESIGN §4): the piece itself, or each of its
// parts when it is rebuilt from spares.
void add_goals(std::set<Mask>& goals, Mask piece, ReplacementKind kind, std::size_t parts) {
    if (kind != ReplacementKind::rebuilt) {
        goals.insert(piece);
        return;
    }
    for (PartIndex i = 0; i < parts; ++i)
        if (has(piece, i)) goals.insert(part_bit(i));
}

// Calls f(choice) for every choice of one option per piece (choice[k] indexes options[k]), as
// an odometer turns; every piece must have an option.
template <class F>
void for_each_choice(const std::vector<std::vector<ReplacementKind>>& options, F&& f) {
    std::vector<std::size_t> choice(options.size(), 0);
    while (true) {
        f(static_cast<const std::vector<std::size_t>&>(choice));
        std::size_t k = 0;
        while (k < options.size() && ++choice[k] == options[k].size()) choice[k++] = 0;
        if (k == options.size()) return;
    }
}

bool both_sides(const std::vector<PartIndex>& parts, Mask s1, Mask s2) {
    bool in1 = false;
    bool in2 = false;
    for (PartIndex p : parts) {
        if (has(s1, p)) in1 = true;
        if (has(s2, p)) in2 = true;
    }
    return in1 && in2;
}

// Annotations whose sides are exactly {s1, s2}, in either order.
std::vector<const TaskAnnotation*> annotations_of(const Model& m, Mask s1, Mask s2) {
    std::vector<const TaskAnnotation*> out;
    for (const TaskAnnotation& a : m.tasks) {
        const Mask f = to_mask(a.first);
        const Mask s = to_mask(a.second);
        if ((f == s1 && s == s2) || (f == s2 && s == s1)) out.push_back(&a);
    }
    return out;
}

void unite(Requirement& into, const Requirement& r) {
    for (const std::string& t : r.tools) into.tools.insert(t);
    for (const auto& [name, value] : r.quantities) {
        auto it = into.quantities.find(name);
        if (it == into.quantities.end())
            into.quantities[name] = value;
        else if (value > it->second)
            it->second = value;
    }
}

}  // namespace

Mask whole_product(const Model& m) {
    check_size(m);
    Mask all = 0;
    for (PartIndex i = 0; i < m.parts.size(); ++i) all |= part_bit(i);
    return all;
}

std::string mask_label(const Model& m, Mask s) {
    std::string out;
    for (PartIndex i = 0; i < m.parts.size(); ++i) {
        if (!has(s, i)) continue;
        if (!out.empty()) out += ' ';
        out += m.parts[i].id;
    }
    return out;
}

std::string tree_label(const Model& m, const Tree& t) {
    std::string out;
    for (const auto& [parent, children] : t) {
        if (!out.empty()) out += "; ";
        // Appended piece by piece (g++ 12 warns falsely, -Wrestrict, on "{" + std::string at -O3).
        out += '{';
        out += mask_label(m, parent);
        out += "}->{";
        out += mask_label(m, children.first);
        out += "}+{";
        out += mask_label(m, children.second);
        out += '}';
    }
    return out.empty() ? std::string("(trivial)") : out;
}

// ---------------------------------------------------------------------------------------------
// DESIGN §3

bool connected(const Model& m, Mask s) {
    if (s == 0) return false;
    Mask reached = part_bit(static_cast<PartIndex>(std::countr_zero(s)));
    bool grew = true;
    while (grew) {
        grew = false;
        for (const Contact& c : m.contacts) {
            if (!has(s, c.first) || !has(s, c.second)) continue;
            if (has(reached, c.first) != has(reached, c.second)) {
                reached |= part_bit(c.first) | part_bit(c.second);
                grew = true;
            }
        }
        for (const Attachment& a : m.attachments) {
            // Pairwise: every two of its parts inside s are joined.
            Mask inside = 0;
            for (PartIndex p : a.parts)
                if (has(s, p)) inside |= part_bit(p);
            if ((inside & reached) != 0 && (inside & ~reached) != 0) {
                reached |= inside;
                grew = true;
            }
        }
    }
    return reached == s;
}

bool admissible(const Model& m, Mask s) {
    if (s == 0) return false;
    if (std::popcount(s) == 1) return true;
    if (!connected(m, s)) return false;
    for (const PartSet& u : m.unstable)
        if (to_mask(u) == s) return false;
    return s == whole_product(m) || stable(m, s);
}

bool blocked(const Model& m, PartIndex i, PartIndex j, DirectionIndex d) {
    for (const Contact& c : m.contacts) {
        if (!c.free) continue;  // no free list: constrains no motion
        const std::vector<DirectionIndex>& free = *c.free;
        // `first` is blocked by `second` along every direction not listed...
        if (c.first == i && c.second == j && std::find(free.begin(), free.end(), d) == free.end()) return true;
        // ...and so `second` is blocked by `first` along the negations of those.
        if (c.second == i && c.first == j) {
            for (DirectionIndex e = 0; e < m.directions.size(); ++e) {
                if (std::find(free.begin(), free.end(), e) != free.end()) continue;
                if (m.opposite.at(e) == d) return true;
            }
        }
    }
    for (const Blocking& b : m.blocking) {
        for (DirectionIndex e : b.directions) {
            if (b.part == i && b.by == j && e == d) return true;
            if (b.by == i && b.part == j && m.opposite.at(e) == d) return true;
        }
    }
    return false;
}

Requirement task_requirement(const Model& m, Mode mode, Mask s1, Mask s2) {
    Requirement need;
    for (const Attachment& a : m.attachments)
        if (both_sides(a.parts, s1, s2)) unite(need, a.requirements[mode]);
    for (const TaskAnnotation* a : annotations_of(m, s1, s2)) unite(need, a->requirements[mode]);
    return need;
}

bool requirement_fits(const Requirement& need, const Resources& have) {
    for (const std::string& t : need.tools)
        if (have.tools.count(t) == 0) return false;
    for (const auto& [name, value] : need.quantities) {
        auto it = have.quantities.find(name);
        if (it == have.quantities.end()) return false;
        if (value > it->second) return false;
    }
    return true;
}

namespace {

// S1 can be translated away from S2 along d: no i in S1, j in S2 with blocked(i, j, d).
bool moves_away(const Model& m, Mask s1, Mask s2, DirectionIndex d) {
    for (PartIndex i = 0; i < m.parts.size(); ++i) {
        if (!has(s1, i)) continue;
        for (PartIndex j = 0; j < m.parts.size(); ++j) {
            if (!has(s2, j)) continue;
            if (blocked(m, i, j, d)) return false;
        }
    }
    return true;
}

}  // namespace

// DESIGN §11 word for word: some base b (the fixture when s holds it) such that no non-empty
// X ⊆ s∖{b} falls, X falling when no attachment has parts in both X and s∖X and X can be
// translated along gravity away from s∖X. Every X is tried, for every base.
bool stable(const Model& m, Mask s) {
    if (!m.gravity || std::popcount(s) <= 1) return true;
    const DirectionIndex g = *m.gravity;
    for (PartIndex b = 0; b < m.parts.size(); ++b) {
        if (!has(s, b)) continue;
        if (m.fixture && has(s, *m.fixture) && b != *m.fixture) continue;
        const Mask others = s & ~part_bit(b);
        bool something_falls = false;
        for (Mask x = others; x != 0 && !something_falls; x = (x - 1) & others) {
            bool held = false;
            for (const Attachment& a : m.attachments) held = held || both_sides(a.parts, x, s & ~x);
            something_falls = !held && moves_away(m, x, s & ~x, g);
        }
        if (!something_falls) return true;
    }
    return false;
}

bool is_task(const Model& m, Mode mode, Mask s1, Mask s2, const std::optional<Resources>& resources) {
    // 1. disjoint, non-empty, both admissible.
    if (s1 == 0 || s2 == 0 || (s1 & s2) != 0) return false;
    if (!admissible(m, s1) || !admissible(m, s2)) return false;
    const std::vector<const TaskAnnotation*> notes = annotations_of(m, s1, s2);
    // 2. no annotation says feasible: false.
    for (const TaskAnnotation* a : notes)
        if (a->feasible.has_value() && !*a->feasible) return false;
    // 3. geometric.
    bool declared = false;
    for (const TaskAnnotation* a : notes)
        if (a->feasible.has_value() && *a->feasible) declared = true;
    if (!declared) {
        bool some_direction = false;
        for (DirectionIndex d = 0; d < m.directions.size(); ++d)
            if (moves_away(m, s1, s2, d) || moves_away(m, s2, s1, d)) some_direction = true;
        if (!some_direction) return false;
    }
    // 4. mechanical.
    if (mode == Mode::disassembly) {
        for (const Attachment& a : m.attachments)
            if (a.permanent && both_sides(a.parts, s1, s2)) return false;
    }
    // DESIGN §11: an attachment to release or make must not be covered by a part of the node.
    for (const Attachment& a : m.attachments)
        if (both_sides(a.parts, s1, s2) && (to_mask(a.covered_by) & (s1 | s2)) != 0) return false;
    // 5. resources.
    if (resources.has_value() && !requirement_fits(task_requirement(m, mode, s1, s2), *resources)) return false;
    return true;
}

std::vector<std::pair<Mask, Mask>> tasks_of(const Model& m, Mode mode, Mask s,
                                            const std::optional<Resources>& resources) {
    check_size(m);
    std::vector<std::pair<Mask, Mask>> out;
    // Every subset `sub` of s, each unordered pair once (sub < its complement).
    for (Mask sub = 0; sub <= s; ++sub) {
        if ((sub & ~s) != 0) continue;
        const Mask rest = s & ~sub;
        if (sub == 0 || rest == 0 || !(sub < rest)) continue;
        if (is_task(m, mode, sub, rest, resources)) out.emplace_back(sub, rest);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Linear orders

mpz_class linear_orders(const Tree& t, Mode mode) {
    const std::vector<Hyperarc> tasks(t.begin(), t.end());
    const std::size_t k = tasks.size();
    if (k > 20) throw std::invalid_argument("reference: tree too large for linear_orders");
    // before[x] = the tasks that must come before task x.
    std::vector<std::vector<std::size_t>> before(k);
    for (std::size_t x = 0; x < k; ++x) {
        for (std::size_t y = 0; y < k; ++y) {
            if (x == y) continue;
            const Mask px = tasks[x].first;
            const Mask py = tasks[y].first;
            const auto& cx = tasks[x].second;
            const auto& cy = tasks[y].second;
            if (mode == Mode::disassembly) {
                // x splits a node that y produced.
                if (cy.first == px || cy.second == px) before[x].push_back(y);
            } else {
                // y built one of x's inputs.
                if (cx.first == py || cx.second == py) before[x].push_back(y);
            }
        }
    }
    // ways[done] = the number of ways to order the tasks not in `done`, given `done` happened.
    const std::size_t states = std::size_t{1} << k;
    std::vector<mpz_class> ways(states, 0);
    ways[states - 1] = 1;
    for (std::size_t done = states - 1; done-- > 0;) {
        mpz_class total = 0;
        for (std::size_t x = 0; x < k; ++x) {
            if ((done >> x) & 1U) continue;
            bool ready = true;
            for (std::size_t y : before[x])
                if (((done >> y) & 1U) == 0) ready = false;
            if (ready) total += ways[done | (std::size_t{1} << x)];
        }
        ways[done] = total;
    }
    return ways[0];
}

// ---------------------------------------------------------------------------------------------
// Solution trees

namespace {

// One enumeration in one mode: remembers each node's tasks (they depend on nothing else).
class Graph {
public:
    Graph(const Model& m, Mode mode, const std::optional<Resources>& resources)
        : model_(m), mode_(mode), resources_(resources) {
        check_size(m);
    }

    const std::vector<std::pair<Mask, Mask>>& tasks(Mask s) {
        auto it = tasks_.find(s);
        if (it == tasks_.end()) it = tasks_.emplace(s, tasks_of(model_, mode_, s, resources_)).first;
        return it->second;
    }

    // SOLVE-ASSEMBLY: every solution tree of node s for the goal predicate; a node for which
    // `optional` holds (and `goal` does not) has its trivial tree and the trees through its
    // tasks (DESIGN §4: with --modules a spared piece may end the tree or be opened further).
    std::vector<Tree> solve(Mask s, const std::function<bool(Mask)>& goal,
                            const std::function<bool(Mask)>& optional = [](Mask) { return false; }) {
        std::map<Mask, std::vector<Tree>> memo;
        return solve(s, goal, optional, memo);
    }

private:
    // The trees of s, remembered in `memo` for these predicates (std::map keeps references valid).
    const std::vector<Tree>& solve(Mask s, const std::function<bool(Mask)>& goal, const std::function<bool(Mask)>& optional,
                                   std::map<Mask, std::vector<Tree>>& memo) {
        if (auto it = memo.find(s); it != memo.end()) return it->second;
        std::vector<Tree> out;
        if (goal(s)) {
            out.emplace_back();  // the trivial tree {s}
        } else {
            if (optional(s)) out.emplace_back();
            for (const auto& [a, b] : tasks(s)) {
                const std::vector<Tree>& left = solve(a, goal, optional, memo);
                const std::vector<Tree>& right = solve(b, goal, optional, memo);
                for (const Tree& l : left) {
                    for (const Tree& r : right) {
                        Tree t = l;
                        t.insert(r.begin(), r.end());
                        t.insert({s, {a, b}});
                        out.push_back(std::move(t));
                    }
                }
            }
        }
        return memo[s] = std::move(out);
    }

    const Model& model_;
    Mode mode_;
    std::optional<Resources> resources_;
    std::map<Mask, std::vector<std::pair<Mask, Mask>>> tasks_;
};

bool single_part(Mask s) { return std::popcount(s) == 1; }

}  // namespace

std::vector<Mask> reachable_nodes(const Model& m, Mode mode, const std::optional<Resources>& resources) {
    Graph g(m, mode, resources);
    std::set<Mask> seen{whole_product(m)};
    std::vector<Mask> todo{whole_product(m)};
    while (!todo.empty()) {
        const Mask s = todo.back();
        todo.pop_back();
        for (const auto& [a, b] : g.tasks(s)) {
            for (Mask c : {a, b})
                if (seen.insert(c).second) todo.push_back(c);
        }
    }
    return {seen.begin(), seen.end()};
}

std::vector<Tree> full_trees(const Model& m, Mode mode, const std::optional<Resources>& resources) {
    Graph g(m, mode, resources);
    std::vector<Tree> trees = g.solve(whole_product(m), single_part);
    std::sort(trees.begin(), trees.end());
    return trees;
}

GraphCounts full_counts(const Model& m, Mode mode, const std::optional<Resources>& resources) {
    GraphCounts out;
    const std::vector<Mask> nodes = reachable_nodes(m, mode, resources);
    out.nodes = nodes.size();
    for (Mask s : nodes) out.hyperarcs += tasks_of(m, mode, s, resources).size();
    const std::vector<Tree> trees = full_trees(m, mode, resources);
    out.trees = static_cast<unsigned long>(trees.size());
    out.sequences = 0;
    for (const Tree& t : trees) out.sequences += linear_orders(t, mode);
    return out;
}

// ---------------------------------------------------------------------------------------------
// Repair

const char* to_string(ReplacementKind k) {
    switch (k) {
        case ReplacementKind::spare_part: return "spare_part";
        case ReplacementKind::spare_module: return "spare_module";
        case ReplacementKind::rebuilt: return "rebuilt";
    }
    return "?";
}

namespace {

auto key(const ReferenceRepairPlan& p) {
    return std::tie(p.disassembly_tree, p.replaced_pieces, p.reassembly, p.disassembly, p.replaced, p.replacement);
}

}  // namespace

ReferenceRepairPlan general_form(const ReferenceRepairPlan& p) {
    if (!p.replaced_pieces.empty()) return p;
    ReferenceRepairPlan out = p;
    out.disassembly_tree.clear();
    for (const auto& [before, removed] : p.disassembly) {
        const Mask kept = before & ~removed;
        out.disassembly_tree.insert({before, {std::min(removed, kept), std::max(removed, kept)}});
    }
    out.replaced_pieces = {{p.replaced, p.replacement}};
    return out;
}

namespace {

// Compares general forms, copying only plans that need theirs derived.
template <class Compare>
bool compare_general(const ReferenceRepairPlan& x, const ReferenceRepairPlan& y, Compare compare) {
    std::optional<ReferenceRepairPlan> dx;
    std::optional<ReferenceRepairPlan> dy;
    if (x.replaced_pieces.empty()) dx = general_form(x);
    if (y.replaced_pieces.empty()) dy = general_form(y);
    return compare(key(dx ? *dx : x), key(dy ? *dy : y));
}

}  // namespace

bool operator==(const ReferenceRepairPlan& x, const ReferenceRepairPlan& y) {
    return compare_general(x, y, [](const auto& a, const auto& b) { return a == b; });
}

bool operator<(const ReferenceRepairPlan& x, const ReferenceRepairPlan& y) {
    return compare_general(x, y, [](const auto& a, const auto& b) { return a < b; });
}

std::string plan_label(const Model& m, const ReferenceRepairPlan& p) {
    const ReferenceRepairPlan g = general_form(p);
    std::string out = "disassembly " + tree_label(m, g.disassembly_tree) + "; replace";
    for (const auto& [piece, kind] : g.replaced_pieces) {
        out += " {";
        out += mask_label(m, piece);
        out += "} by ";
        out += to_string(kind);
    }
    return out + "; reassembly " + tree_label(m, g.reassembly);
}

std::vector<Mask> tips_of(const Tree& t, Mask root) {
    std::set<Mask> parents;
    std::set<Mask> children{root};
    for (const auto& [parent, split] : t) {
        parents.insert(parent);
        children.insert(split.first);
        children.insert(split.second);
    }
    std::vector<Mask> out;
    for (Mask c : children)
        if (parents.count(c) == 0) out.push_back(c);
    return out;
}

namespace {

struct RepairSetting {
    const Model& model;
    Mask faulty;  // F, one bit or more
    Mask spared;  // model.spares | extra | F
    std::vector<Mask> modules;
    bool use_modules;

    bool is_spare_module(Mask s) const { return std::find(modules.begin(), modules.end(), s) != modules.end(); }

    // Disassembly goal nodes: DESIGN §4 for one faulty part, the header's generalisation for several.
    bool disassembly_goal(Mask s) const {
        if (std::popcount(s) == 1 && (s & faulty) != 0) return true;  // a faulty part alone
        return (s & faulty) == 0;                                     // holds no faulty part
    }
    // Optional goals (DESIGN §4 as changed): with modules, a piece holding a faulty part whose
    // parts are all spared, or that is a spare module, may end the tree or be opened further.
    bool optional_goal(Mask s) const { return use_modules && ((s & ~spared) == 0 || is_spare_module(s)); }

    // The replacement options of a tip holding faulty parts.
    std::vector<ReplacementKind> options(Mask r) const {
        std::vector<ReplacementKind> out;
        if ((r & faulty) == 0) return out;
        if (std::popcount(r) == 1) {
            out.push_back(ReplacementKind::spare_part);
            return out;
        }
        if (!use_modules) return out;
        if (is_spare_module(r)) out.push_back(ReplacementKind::spare_module);
        if ((r & ~spared) == 0) out.push_back(ReplacementKind::rebuilt);
        return out;
    }
};

RepairSetting setting(const Model& m, Mask faulty, Mask extra, bool modules) {
    const Mask all = whole_product(m);  // checks the size
    if (faulty == 0) throw std::invalid_argument("reference: no faulty part");
    if ((faulty & ~all) != 0) throw std::invalid_argument("reference: a faulty part past the product's parts");
    RepairSetting s{m, faulty, to_mask(m.spares) | extra | faulty, {}, modules};
    for (const PartSet& p : m.spare_modules) s.modules.push_back(to_mask(p));
    return s;
}

RepairSetting single_setting(const Model& m, PartIndex faulty, Mask extra, bool modules) {
    check_size(m);
    if (faulty >= m.parts.size()) throw std::invalid_argument("reference: no part " + std::to_string(faulty));
    return setting(m, part_bit(faulty), extra, modules);
}

// Walks a disassembly tree from the root: the chain of (piece holding F, removed piece), and R.
// Throws std::logic_error when the tree is not such a chain.
std::pair<std::vector<std::pair<Mask, Mask>>, Mask> chain_of(const Tree& t, Mask root, Mask faulty) {
    std::map<Mask, std::pair<Mask, Mask>> at;
    for (const auto& [parent, children] : t) at[parent] = children;
    std::vector<std::pair<Mask, Mask>> chain;
    Mask holder = root;
    while (at.count(holder) != 0) {
        const auto [a, b] = at[holder];
        if ((a & faulty) != 0 && (b & faulty) != 0) throw std::logic_error("reference: both sides hold faulty parts");
        const Mask keep = (a & faulty) != 0 ? a : b;
        const Mask removed = (a & faulty) != 0 ? b : a;
        if (at.count(removed) != 0) throw std::logic_error("reference: a removed piece was split further");
        chain.emplace_back(holder, removed);
        holder = keep;
    }
    if (chain.size() != t.size()) throw std::logic_error("reference: disassembly tree is not a chain");
    return {chain, holder};
}

template <class F>
std::size_t for_each_plan(const Model& m, PartIndex faulty, Mask extra, bool modules,
                          const std::optional<Resources>& resources, F&& emit) {
    const RepairSetting rs = single_setting(m, faulty, extra, modules);
    const Mask root = whole_product(m);
    Graph dis(m, Mode::disassembly, resources);
    Graph as(m, Mode::assembly, resources);
    std::vector<Tree> dtrees = dis.solve(root, [&](Mask s) { return rs.disassembly_goal(s); }, [&](Mask s) { return rs.optional_goal(s); });
    std::sort(dtrees.begin(), dtrees.end());
    for (const Tree& dt : dtrees) {
        const auto [chain, r] = chain_of(dt, root, part_bit(faulty));
        std::vector<ReplacementKind> options;
        if (r == part_bit(faulty)) {
            options.push_back(ReplacementKind::spare_part);
        } else {
            if (rs.is_spare_module(r)) options.push_back(ReplacementKind::spare_module);
            if ((r & ~rs.spared) == 0) options.push_back(ReplacementKind::rebuilt);
        }
        for (ReplacementKind kind : options) {
            std::set<Mask> goals;
            for (const auto& step : chain) goals.insert(step.second);
            add_goals(goals, r, kind, m.parts.size());
            const std::vector<Tree> rtrees = as.solve(root, [&](Mask s) { return goals.count(s) != 0; });
            for (const Tree& rt : rtrees) {
                ReferenceRepairPlan p;
                p.disassembly = chain;
                p.replaced = r;
                p.replacement = kind;
                p.reassembly = rt;
                p.disassembly_tree = dt;
                p.replaced_pieces = {{r, kind}};
                emit(p);
            }
        }
    }
    return dtrees.size();
}

}  // namespace

std::vector<Tree> disassembly_trees(const Model& m, PartIndex faulty, Mask extra_spares_mask, bool modules,
                                    const std::optional<Resources>& resources) {
    const RepairSetting rs = single_setting(m, faulty, extra_spares_mask, modules);
    Graph dis(m, Mode::disassembly, resources);
    std::vector<Tree> dtrees = dis.solve(whole_product(m), [&](Mask s) { return rs.disassembly_goal(s); },
                                         [&](Mask s) { return rs.optional_goal(s); });
    std::sort(dtrees.begin(), dtrees.end());
    return dtrees;
}

RepairCounts repair_counts(const Model& m, PartIndex faulty, Mask extra_spares_mask, bool modules,
                           const std::optional<Resources>& resources) {
    RepairCounts out;
    out.plans = 0;
    out.sequences = 0;
    const std::size_t d = for_each_plan(m, faulty, extra_spares_mask, modules, resources,
                                        [&](const ReferenceRepairPlan& p) {
                                            out.plans += 1;
                                            out.sequences += linear_orders(p.reassembly, Mode::assembly);
                                        });
    out.disassembly_trees = static_cast<unsigned long>(d);
    return out;
}

std::vector<ReferenceRepairPlan> repair_plans(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                              bool modules, const std::optional<Resources>& resources) {
    std::vector<ReferenceRepairPlan> out;
    for_each_plan(m, faulty, extra_spares_mask, modules, resources,
                  [&](const ReferenceRepairPlan& p) { out.push_back(p); });
    std::sort(out.begin(), out.end());
    return out;
}

// ---------------------------------------------------------------------------------------------
// Repair of several faulty parts (the generalisation in the header)

namespace {

// Calls emit(plan, disassembly orders) for every plan; returns the number of disassembly trees.
template <class F>
std::size_t for_each_general_plan(const Model& m, Mask faulty, Mask extra, bool modules,
                                  const std::optional<Resources>& resources, F&& emit) {
    const RepairSetting rs = setting(m, faulty, extra, modules);
    const Mask root = whole_product(m);
    Graph dis(m, Mode::disassembly, resources);
    Graph as(m, Mode::assembly, resources);
    std::vector<Tree> dtrees = dis.solve(root, [&](Mask s) { return rs.disassembly_goal(s); }, [&](Mask s) { return rs.optional_goal(s); });
    std::sort(dtrees.begin(), dtrees.end());
    for (const Tree& dt : dtrees) {
        const mpz_class dt_orders = linear_orders(dt, Mode::disassembly);
        std::vector<Mask> removed;
        std::vector<Mask> held;  // R1..Rm, ascending
        for (Mask tip : tips_of(dt, root)) ((tip & faulty) != 0 ? held : removed).push_back(tip);
        std::vector<std::vector<ReplacementKind>> options;
        for (Mask r : held) {
            options.push_back(rs.options(r));
            if (options.back().empty()) throw std::logic_error("reference: a tip holding faulty parts has no option");
        }
        for_each_choice(options, [&](const std::vector<std::size_t>& choice) {
            std::set<Mask> goals(removed.begin(), removed.end());
            std::vector<std::pair<Mask, ReplacementKind>> pieces;
            for (std::size_t k = 0; k < held.size(); ++k) {
                pieces.emplace_back(held[k], options[k][choice[k]]);
                add_goals(goals, held[k], options[k][choice[k]], m.parts.size());
            }
            ReferenceRepairPlan p;
            p.disassembly_tree = dt;
            p.replaced_pieces = pieces;
            if (held.size() == 1) {
                p.disassembly = chain_of(dt, root, faulty).first;
                p.replaced = held[0];
                p.replacement = pieces[0].second;
            }
            const std::vector<Tree> rtrees = as.solve(root, [&](Mask s) { return goals.count(s) != 0; });
            for (const Tree& rt : rtrees) {
                p.reassembly = rt;
                emit(p, dt_orders);
            }
        });
    }
    return dtrees.size();
}

}  // namespace

std::vector<Tree> disassembly_trees(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                                    const std::optional<Resources>& resources) {
    const RepairSetting rs = setting(m, faulty.parts, extra_spares_mask, modules);
    Graph dis(m, Mode::disassembly, resources);
    std::vector<Tree> dtrees = dis.solve(whole_product(m), [&](Mask s) { return rs.disassembly_goal(s); },
                                         [&](Mask s) { return rs.optional_goal(s); });
    std::sort(dtrees.begin(), dtrees.end());
    return dtrees;
}

RepairCounts repair_counts(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                           const std::optional<Resources>& resources) {
    RepairCounts out;
    out.plans = 0;
    out.sequences = 0;
    const std::size_t d = for_each_general_plan(m, faulty.parts, extra_spares_mask, modules, resources,
                                                [&](const ReferenceRepairPlan& p, const mpz_class& dt_orders) {
                                                    out.plans += 1;
                                                    out.sequences += dt_orders * linear_orders(p.reassembly, Mode::assembly);
                                                });
    out.disassembly_trees = static_cast<unsigned long>(d);
    return out;
}

std::vector<ReferenceRepairPlan> repair_plans(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                              bool modules, const std::optional<Resources>& resources) {
    std::vector<ReferenceRepairPlan> out;
    for_each_general_plan(m, faulty.parts, extra_spares_mask, modules, resources,
                          [&](const ReferenceRepairPlan& p, const mpz_class&) { out.push_back(p); });
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<ReplacementKind> replacement_options(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                 bool modules, Mask piece) {
    return setting(m, faulty.parts, extra_spares_mask, modules).options(piece);
}

// ---------------------------------------------------------------------------------------------
// Repair with DESIGN §12 (the rules in the header, one function each)

std::optional<std::size_t> part_stock_entry(const Model& m, PartIndex p) {
    // "the entry of its id, or else of its type": look for the id first, over the whole stock.
    for (std::size_t k = 0; k < m.stock.size(); ++k)
        if (m.stock[k].kind == StockKind::part && m.stock[k].name == m.parts.at(p).id) return k;
    if (m.parts.at(p).type.empty()) return std::nullopt;
    for (std::size_t k = 0; k < m.stock.size(); ++k)
        if (m.stock[k].kind == StockKind::part_type && m.stock[k].name == m.parts[p].type) return k;
    return std::nullopt;
}

std::optional<std::size_t> attachment_stock_entry(const Model& m, std::size_t attachment) {
    const Attachment& a = m.attachments.at(attachment);
    if (!a.single_use || a.type.empty()) return std::nullopt;
    for (std::size_t k = 0; k < m.stock.size(); ++k)
        if (m.stock[k].kind == StockKind::attachment_type && m.stock[k].name == a.type) return k;
    return std::nullopt;
}

namespace {

// Parts c and t share a contact of the model (in either order).
bool touch(const Model& m, PartIndex c, PartIndex t) {
    for (const Contact& k : m.contacts)
        if ((k.first == c && k.second == t) || (k.first == t && k.second == c)) return true;
    return false;
}

}  // namespace

std::vector<Tree> partial_trees(const Model& m, Mode mode, const std::optional<Resources>& resources) {
    // Every node may be a tip: the trivial tree, and each task with each partial tree of its halves.
    Graph g(m, mode, resources);
    std::vector<Tree> out = g.solve(whole_product(m), [](Mask) { return false; }, [](Mask) { return true; });
    std::sort(out.begin(), out.end());
    return out;
}

Mask damaged_parts(const Model& m, Mask faulty, Mask node, const std::vector<std::pair<Mask, Mask>>& path) {
    Mask out = node & faulty;
    for (PartIndex c = 0; c < m.parts.size(); ++c) {
        if (!has(node, c) || !m.parts[c].consumable) continue;
        for (const auto& [x, y] : path)
            for (PartIndex t = 0; t < m.parts.size(); ++t)
                if (touch(m, c, t) && ((has(x, c) && has(y, t)) || (has(y, c) && has(x, t)))) out |= part_bit(c);
    }
    return out;
}

namespace {

struct PhysicalSetting {
    const Model& model;
    Mask faulty;
    Mask extra;
    Mask spared;  // model.spares | extra | faulty
    std::vector<Mask> modules;
    bool use_modules;

    bool is_spare_module(Mask s) const { return std::find(modules.begin(), modules.end(), s) != modules.end(); }
    bool all_spared(Mask s) const { return (s & ~spared) == 0; }
};

PhysicalSetting physical_setting(const Model& m, Mask faulty, Mask extra, bool modules) {
    const Mask all = whole_product(m);  // checks the size
    if (faulty == 0) throw std::invalid_argument("reference: no faulty part");
    if ((faulty & ~all) != 0) throw std::invalid_argument("reference: a faulty part past the product's parts");
    PhysicalSetting s{m, faulty, extra, to_mask(m.spares) | extra | faulty, {}, modules};
    for (const PartSet& p : m.spare_modules) s.modules.push_back(to_mask(p));
    return s;
}

// Walks a partial tree from `node`, the splits of its ancestors in `path`: false as soon as a
// node breaks the rules; the tips reached go to `tips` as (tip, its damaged parts).
bool walk(const PhysicalSetting& ps, const std::map<Mask, std::pair<Mask, Mask>>& split, Mask node,
          std::vector<std::pair<Mask, Mask>>& path, std::vector<std::pair<Mask, Mask>>& tips) {
    const Mask damaged = damaged_parts(ps.model, ps.faulty, node, path);
    auto it = split.find(node);
    if (it == split.end()) {
        const bool stops = damaged == 0 || std::popcount(node) == 1 ||
                           (ps.use_modules && (ps.all_spared(node) || ps.is_spare_module(node)));
        if (stops) tips.emplace_back(node, damaged);
        return stops;
    }
    if (damaged == 0) return false;  // a piece without damaged parts is set aside, never split
    path.push_back(it->second);
    const bool ok = walk(ps, split, it->second.first, path, tips) && walk(ps, split, it->second.second, path, tips);
    path.pop_back();
    return ok;
}

// The replacement options of a tip holding damaged parts, in ReplacementKind order.
std::vector<ReplacementKind> physical_options(const PhysicalSetting& ps, Mask tip) {
    std::vector<ReplacementKind> out;
    if (std::popcount(tip) == 1) {
        if (ps.all_spared(tip)) out.push_back(ReplacementKind::spare_part);
        return out;
    }
    if (!ps.use_modules) return out;  // cannot happen: such a tip is split without modules
    if (ps.is_spare_module(tip)) out.push_back(ReplacementKind::spare_module);
    if (ps.all_spared(tip)) out.push_back(ReplacementKind::rebuilt);
    return out;
}

// What a choice takes from each stock entry, by the header's rule.
std::vector<std::size_t> draws_of(const PhysicalSetting& ps, const Tree& dt,
                                  const std::vector<std::pair<Mask, ReplacementKind>>& pieces) {
    const Model& m = ps.model;
    std::vector<std::size_t> draws(m.stock.size(), 0);
    for (const auto& [piece, kind] : pieces) {
        if (kind == ReplacementKind::spare_module) continue;
        for (PartIndex p = 0; p < m.parts.size(); ++p) {
            if (!has(piece, p) || has(ps.faulty, p) || has(ps.extra, p)) continue;
            if (auto k = part_stock_entry(m, p)) ++draws[*k];
        }
    }
    for (std::size_t a = 0; a < m.attachments.size(); ++a) {
        const auto k = attachment_stock_entry(m, a);
        if (!k) continue;
        bool released = false;
        for (const auto& [node, sides] : dt) released = released || both_sides(m.attachments[a].parts, sides.first, sides.second);
        if (released) ++draws[*k];
    }
    return draws;
}

// The reassembly trees for one set of goal nodes, with the sum of their linear orders.
struct Reassemblies {
    std::vector<Tree> trees;
    mpz_class orders = 0;
};

// The kept disassembly trees, each with its tips (tip, damaged parts), sorted by tree.
std::vector<std::pair<Tree, std::vector<std::pair<Mask, Mask>>>> kept_trees(const PhysicalSetting& ps, Graph& dis) {
    const Mask root = whole_product(ps.model);
    std::vector<Tree> all = dis.solve(root, [](Mask) { return false; }, [](Mask) { return true; });  // partial trees
    std::sort(all.begin(), all.end());
    std::vector<std::pair<Tree, std::vector<std::pair<Mask, Mask>>>> out;
    for (const Tree& t : all) {
        std::map<Mask, std::pair<Mask, Mask>> split;
        for (const auto& [parent, children] : t) split[parent] = children;
        std::vector<std::pair<Mask, Mask>> path;
        std::vector<std::pair<Mask, Mask>> tips;
        if (!walk(ps, split, root, path, tips)) continue;
        std::sort(tips.begin(), tips.end());
        out.emplace_back(t, std::move(tips));
    }
    return out;
}

// Calls emit(disassembly tree, its linear orders, replaced pieces, reassemblies) once per
// (kept tree, choice within the stock); returns the number of kept trees.
template <class F>
std::size_t for_each_physical_choice(const Model& m, Mask faulty, Mask extra, bool modules,
                                     const std::optional<Resources>& resources, F&& emit) {
    const PhysicalSetting ps = physical_setting(m, faulty, extra, modules);
    const Mask root = whole_product(m);
    Graph dis(m, Mode::disassembly, resources);
    Graph as(m, Mode::assembly, resources);
    std::map<std::set<Mask>, Reassemblies> reassemblies;  // by goal nodes
    const auto kept = kept_trees(ps, dis);
    for (const auto& [dt, tips] : kept) {
        const mpz_class dt_orders = linear_orders(dt, Mode::disassembly);
        std::vector<Mask> removed;
        std::vector<Mask> held;
        std::vector<std::vector<ReplacementKind>> options;
        for (const auto& [tip, damaged] : tips) {
            if (damaged == 0) {
                removed.push_back(tip);
            } else {
                held.push_back(tip);
                options.push_back(physical_options(ps, tip));
            }
        }
        if (std::any_of(options.begin(), options.end(), [](const auto& o) { return o.empty(); })) continue;
        for_each_choice(options, [&](const std::vector<std::size_t>& choice) {
            std::vector<std::pair<Mask, ReplacementKind>> pieces;
            for (std::size_t k = 0; k < held.size(); ++k) pieces.emplace_back(held[k], options[k][choice[k]]);
            const std::vector<std::size_t> draws = draws_of(ps, dt, pieces);
            bool within = true;
            for (std::size_t k = 0; k < draws.size(); ++k) within = within && draws[k] <= m.stock[k].count;
            if (within) {
                std::set<Mask> goals(removed.begin(), removed.end());
                for (const auto& [piece, kind] : pieces) add_goals(goals, piece, kind, m.parts.size());
                auto it = reassemblies.find(goals);
                if (it == reassemblies.end()) {
                    Reassemblies r;
                    r.trees = as.solve(root, [&](Mask s) { return goals.count(s) != 0; });
                    for (const Tree& t : r.trees) r.orders += linear_orders(t, Mode::assembly);
                    it = reassemblies.emplace(goals, std::move(r)).first;
                }
                emit(dt, dt_orders, pieces, it->second);
            }
        });
    }
    return kept.size();
}

}  // namespace

std::vector<Tree> physical_disassembly_trees(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                                             const std::optional<Resources>& resources) {
    const PhysicalSetting ps = physical_setting(m, faulty.parts, extra_spares_mask, modules);
    Graph dis(m, Mode::disassembly, resources);
    std::vector<Tree> out;
    for (auto& [t, tips] : kept_trees(ps, dis)) out.push_back(std::move(t));
    return out;
}

RepairCounts physical_repair_counts(const Model& m, FaultyParts faulty, Mask extra_spares_mask, bool modules,
                                    const std::optional<Resources>& resources) {
    RepairCounts out;
    out.plans = 0;
    out.sequences = 0;
    const std::size_t d = for_each_physical_choice(
        m, faulty.parts, extra_spares_mask, modules, resources,
        [&](const Tree&, const mpz_class& dt_orders, const std::vector<std::pair<Mask, ReplacementKind>>&,
            const Reassemblies& r) {
            out.plans += static_cast<unsigned long>(r.trees.size());
            out.sequences += dt_orders * r.orders;
        });
    out.disassembly_trees = static_cast<unsigned long>(d);
    return out;
}

std::vector<ReferenceRepairPlan> physical_repair_plans(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                       bool modules, const std::optional<Resources>& resources) {
    std::vector<ReferenceRepairPlan> out;
    for_each_physical_choice(m, faulty.parts, extra_spares_mask, modules, resources,
                             [&](const Tree& dt, const mpz_class&, const std::vector<std::pair<Mask, ReplacementKind>>& pieces,
                                 const Reassemblies& r) {
                                 for (const Tree& rt : r.trees) {
                                     ReferenceRepairPlan p;
                                     p.disassembly_tree = dt;
                                     p.replaced_pieces = pieces;
                                     p.reassembly = rt;
                                     out.push_back(std::move(p));
                                 }
                             });
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace aoplan::reference
