#include "aoplan/repair/sequence_search.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <set>
#include <unordered_map>

#include "aoplan/search/tree_ranker.hpp"

namespace aoplan {
namespace {

constexpr std::size_t no_arc = static_cast<std::size_t>(-1);

// What `changes` compares between neighbouring tasks: the tool set and the moving direction.
struct Tag {
    bool any = false;
    int tools = -1;
    int direction = -1;  // -1: the task has no free direction (declared feasible)
};

double change_cost(const Tag& a, const Tag& b, const Costs& c) {
    if (!a.any || !b.any) return 0;
    double x = a.tools != b.tools ? c.tool_change : 0;
    if (a.direction >= 0 && b.direction >= 0 && a.direction != b.direction) x += c.direction_change;
    return x;
}

// One top-down search: a graph seen through its goals, and a lower bound per node (the least
// time of its subtrees, with `join` added per task during repair disassembly).
struct Stage {
    Stage(AndOrGraph& g, SearchSpace& s, Mode m, const CostModel& costs, double join)
        : graph(g), space(s), mode(m),
          bound(s, [&costs, m, join](const PartSet& a, const PartSet& b) { return costs.task_time(a, b, m) + join; },
                Combine::sum) {}
    AndOrGraph& graph;
    SearchSpace& space;
    Mode mode;
    TreeRanker bound;
};

// Reassembly from the pieces one disassembly and one choice of replacements leave.
struct Reassembly {
    Reassembly(const Feasibility& f, std::vector<PartSet> pieces, const CostModel& costs)
        : graph(f, Mode::assembly, Pieces(f.part_count(), std::move(pieces))),
          goals(graph.pieces()),
          space(graph, goals),
          stage(graph, space, Mode::assembly, costs, 0) {}
    AndOrGraph graph;
    PieceGoals goals;
    SearchSpace space;
    Stage stage;
};

// How one finished disassembly goes on: the replacements chosen, and the reassembly they lead
// to (shared by every choice that leaves the same pieces).
struct Transition {
    std::shared_ptr<const Disassembly> disassembly;
    std::vector<ReplacementKind> choice;
    int context = -1;
};

struct State {
    double g = 0;
    int context = -1;     // -1: the first stage; otherwise the reassembly being built
    int transition = -1;  // reassembly: the disassembly and replacements it follows
    std::vector<NodeId> open;
    std::vector<std::size_t> chosen;        // hyperarcs chosen in this stage, sorted
    std::vector<std::size_t> first_chosen;  // the first stage's, once it is done
    Tag near;      // the task at the growing end: last in time (first stage), earliest (reassembly)
    Tag junction;  // reassembly: the last disassembly task, which the first reassembly task follows
    int parent = -1;
    std::size_t arc = no_arc;
    int direction = -1;
    bool complete = false;
};

struct Queued {
    double f, g;
    std::size_t id;
    bool operator>(const Queued& o) const {
        if (f != o.f) return f > o.f;
        if (g != o.g) return g < o.g;  // deeper first among equals
        return id > o.id;
    }
};

template <class T>
void append(std::string& key, const std::vector<T>& v) {
    for (const T& x : v) key += std::to_string(x) + ",";
    key += "|";
}

// The search itself, over one or two stages. `repair` is null for full plans.
class Search {
public:
    Search(const Feasibility& f, const CostModel& costs, ReplacePart* repair, Stage& first, Mode mode)
        : f_(f), costs_(costs), repair_(repair), first_(first), mode_(mode) {}

    double upper_bound = std::numeric_limits<double>::infinity();  // prune plans dearer than this
    std::size_t states = 0;
    bool stopped = false;

    // The goal states, cheapest first, at most k distinct plans.
    std::vector<std::size_t> run(std::vector<NodeId> roots, std::size_t bench_pieces, std::size_t k, const Deadline& deadline) {
        bench_pieces_ = bench_pieces;
        if (repair_ && !repair_->request().replaced) {
            const double pieces = repair_->request().use_modules ? 1.0 : static_cast<double>(repair_->request().faulty.size());
            replacement_bound_ = pieces * costs_.costs().replace;
        }
        State start;
        std::vector<NodeId> either;
        for (NodeId r : roots)
            if (!first_.space.is_goal(r)) (first_.space.may_stop(r) ? either : start.open).push_back(r);
        std::sort(start.open.begin(), start.open.end());
        push_each_way(std::move(start), either);
        std::vector<std::size_t> found;
        std::set<std::string> plans_found;
        while (!heap_.empty() && found.size() < k) {
            ++states;
            if (deadline.passed()) {  // each state: one expansion can take milliseconds
                stopped = true;
                break;
            }
            const Queued q = heap_.top();
            heap_.pop();
            const State s = states_[q.id];  // copy: expansion appends to states_
            if (s.complete) {
                if (plans_found.insert(identity(s)).second) found.push_back(q.id);
                continue;
            }
            auto best = best_g_.find(key(s));
            if (best != best_g_.end() && best->second < s.g) continue;
            try {
                expand(s, q.id);
            } catch (const LimitExceeded& e) {
                // A graph reached the same deadline while it was expanded (the graph stays
                // consistent): the plans found so far are the answer. Other limits stop the command.
                if (e.kind() != LimitExceeded::Kind::time) throw;
                stopped = true;
                break;
            }
        }
        return found;
    }

    const State& state(std::size_t id) const { return states_[id]; }
    const Transition& transition(int t) const { return transitions_[static_cast<std::size_t>(t)]; }
    Stage& stage_of(const State& s) { return s.context < 0 ? first_ : contexts_[static_cast<std::size_t>(s.context)]->stage; }

private:
    int tools_id(const std::set<std::string>& tools) {
        return tool_sets_.emplace(tools, static_cast<int>(tool_sets_.size())).first->second;
    }

    std::string key(const State& s) const {
        std::string k = std::to_string(s.transition) + "#";
        append(k, s.open);
        append(k, s.chosen);
        append(k, s.first_chosen);
        k += std::to_string(s.near.any) + "," + std::to_string(s.near.tools) + "," + std::to_string(s.near.direction) + ";";
        k += std::to_string(s.junction.any) + "," + std::to_string(s.junction.tools) + "," + std::to_string(s.junction.direction);
        return k;
    }
    std::string identity(const State& s) const {
        std::string k = std::to_string(s.transition) + "#";
        append(k, s.chosen);
        append(k, s.first_chosen);
        return k;
    }

    double bound(const State& s) {
        Stage& st = stage_of(s);
        double h = 0;
        for (NodeId n : s.open) h += *st.bound.cost(n, 0);
        if (s.context < 0 && repair_) {
            // Every piece the bench will hold has to go back: one cheapest join each.
            const double pieces = static_cast<double>(bench_pieces_ + s.chosen.size());
            h += (pieces - 1) * costs_.costs().task[Mode::assembly] + replacement_bound_;
        }
        return h;
    }

    // Pushes s with each optional goal of `either` as a tip or as a node still to split.
    void push_each_way(State s, const std::vector<NodeId>& either) {
        for (std::size_t way = 0; way < (std::size_t{1} << either.size()); ++way) {
            State t = s;
            for (std::size_t k = 0; k < either.size(); ++k)
                if ((way >> k & 1) != 0) t.open.insert(std::upper_bound(t.open.begin(), t.open.end(), either[k]), either[k]);
            push(std::move(t));
        }
    }

    void push(State s) {
        const double f = s.complete ? s.g : s.g + bound(s);
        if (f > upper_bound + 1e-9) return;
        if (!s.complete) {
            auto [it, inserted] = best_g_.emplace(key(s), s.g);
            if (!inserted) {
                if (it->second <= s.g) return;
                it->second = s.g;
            }
        }
        states_.push_back(std::move(s));
        heap_.push({f, states_.back().g, states_.size() - 1});
    }

    void expand(const State& s, std::size_t id) {
        Stage& st = stage_of(s);
        if (s.open.empty()) {
            if (s.context < 0 && repair_) {
                begin_reassembly(s, id);
            } else {
                State done = s;
                done.parent = static_cast<int>(id);
                done.arc = no_arc;
                done.g += change_cost(s.junction, s.near, costs_.costs());
                done.complete = true;
                push(std::move(done));
            }
            return;
        }
        for (NodeId n : s.open) {
            const ArcRange arcs = st.graph.hyperarcs(n);
            for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
                const Hyperarc h = st.graph.hyperarc(a);
                if (!st.space.solvable(h.first) || !st.space.solvable(h.second)) continue;
                const PartSet& x = st.graph.parts(h.first);
                const PartSet& y = st.graph.parts(h.second);
                const TaskDetails d = f_.details(x, y, st.mode);
                const double time = costs_.task_time(x, y, st.mode);
                const int tools = tools_id(d.requirement.tools);
                std::vector<int> directions;
                for (auto dir : d.directions) directions.push_back(static_cast<int>(dir));
                if (directions.empty()) directions.push_back(-1);
                State next = s;
                next.open.erase(std::find(next.open.begin(), next.open.end(), n));
                std::vector<NodeId> either;
                for (NodeId c : {h.first, h.second})
                    if (!st.space.is_goal(c)) {
                        if (st.space.may_stop(c)) either.push_back(c);
                        else next.open.insert(std::upper_bound(next.open.begin(), next.open.end(), c), c);
                    }
                next.chosen.insert(std::upper_bound(next.chosen.begin(), next.chosen.end(), a), a);
                next.parent = static_cast<int>(id);
                next.arc = a;
                for (int dir : directions) {
                    State t = next;
                    const Tag tag{true, tools, dir};
                    t.g = s.g + time + change_cost(s.near, tag, costs_.costs());
                    t.near = tag;
                    t.direction = dir;
                    push_each_way(std::move(t), either);
                }
            }
        }
    }

    void begin_reassembly(const State& s, std::size_t id) {
        std::vector<SolutionTree> trees;
        std::set<std::size_t> chosen(s.chosen.begin(), s.chosen.end());
        for (NodeId r : repair_->disassembly_roots()) trees.push_back(tree_from(r, chosen));
        auto d = std::make_shared<const Disassembly>(repair_->disassembly_of(std::move(trees)));
        for (const std::vector<ReplacementKind>& choice : repair_->choices(*d)) {
            const double replacing = costs_.replacement_cost(repair_->replacements(*d, choice), Criterion::time);
            std::vector<PartSet> pieces = repair_->reassembly_pieces(*d, choice);
            std::sort(pieces.begin(), pieces.end());
            std::string pieces_key;
            for (const PartSet& p : pieces) pieces_key += std::to_string(p.hash()) + ":" + f_.model().label(p, ".") + ";";
            auto [it, inserted] = context_index_.emplace(pieces_key, static_cast<int>(contexts_.size()));
            if (inserted) contexts_.push_back(std::make_unique<Reassembly>(f_, pieces, costs_));
            Reassembly& r = *contexts_[static_cast<std::size_t>(it->second)];
            if (r.space.solvable(r.graph.root())) {
                // The same disassembly (its set of tasks) and choice is one transition, whatever
                // the order the tasks were found in: plans are told apart by it.
                std::string transition_key;
                append(transition_key, s.chosen);
                for (ReplacementKind kind : choice) transition_key += std::to_string(static_cast<int>(kind)) + ",";
                auto [tr, fresh] = transition_index_.emplace(transition_key, static_cast<int>(transitions_.size()));
                if (fresh) transitions_.push_back({d, choice, it->second});
                State t;
                t.g = s.g + replacing;
                t.context = it->second;
                t.transition = tr->second;
                if (!r.space.is_goal(r.graph.root())) t.open.push_back(r.graph.root());
                t.first_chosen = s.chosen;
                t.junction = s.near;
                t.parent = static_cast<int>(id);
                push(std::move(t));
            }
        }
    }

    SolutionTree tree_from(NodeId root, const std::set<std::size_t>& chosen) {
        SolutionTree t;
        std::map<NodeId, std::size_t> arc_of;
        for (std::size_t a : chosen) arc_of[first_.graph.hyperarc(a).parent] = a;
        // Preorder: vertex, then first half, then second half.
        std::function<void(NodeId)> build = [&](NodeId n) {
            const std::size_t v = t.vertices.size();
            t.vertices.push_back({n, SolutionTree::tip, -1, -1});
            auto it = arc_of.find(n);
            if (it == arc_of.end()) return;
            const Hyperarc h = first_.graph.hyperarc(it->second);
            t.vertices[v].arc = it->second;
            t.vertices[v].first = static_cast<int>(t.vertices.size());
            build(h.first);
            t.vertices[v].second = static_cast<int>(t.vertices.size());
            build(h.second);
        };
        build(root);
        return t;
    }

    const Feasibility& f_;
    const CostModel& costs_;
    ReplacePart* repair_;
    Stage& first_;
    Mode mode_;
    std::size_t bench_pieces_ = 1;
    double replacement_bound_ = 0;
    std::vector<State> states_;
    std::priority_queue<Queued, std::vector<Queued>, std::greater<>> heap_;
    std::unordered_map<std::string, double> best_g_;
    std::map<std::set<std::string>, int> tool_sets_;
    std::vector<std::unique_ptr<Reassembly>> contexts_;
    std::vector<Transition> transitions_;
    std::unordered_map<std::string, int> transition_index_;
    std::unordered_map<std::string, int> context_index_;
};

// The steps from the start to a goal state, split by stage, each in time order.
struct Steps {
    std::vector<TaskStep> first;
    std::vector<TaskStep> second;
};

TaskStep step_of(const AndOrGraph& g, const Feasibility& f, std::size_t arc, int direction) {
    const Hyperarc& h = g.hyperarc(arc);
    TaskStep step{g.parts(h.parent), f.details(g.parts(h.first), g.parts(h.second), g.mode())};
    auto& dirs = step.details.directions;
    auto it = std::find(dirs.begin(), dirs.end(), static_cast<DirectionIndex>(direction));
    if (direction >= 0 && it != dirs.end()) std::rotate(dirs.begin(), it, it + 1);  // the chosen one first
    return step;
}

Steps steps_to(Search& search, std::size_t goal, const Feasibility& f) {
    Steps out;
    for (int id = static_cast<int>(goal); id >= 0; id = search.state(static_cast<std::size_t>(id)).parent) {
        const State& s = search.state(static_cast<std::size_t>(id));
        if (s.arc == no_arc) continue;
        Stage& st = search.stage_of(s);
        (s.context < 0 ? out.first : out.second).push_back(step_of(st.graph, f, s.arc, s.direction));
    }
    // Collected goal-first: the first stage was built forward in time, reassembly backward.
    std::reverse(out.first.begin(), out.first.end());
    return out;
}

}  // namespace

SequenceSearchResult best_repair_sequences(ReplacePart& repair, const CostModel& costs, std::size_t k,
                                           const Deadline& deadline) {
    SequenceSearchResult result;
    const Feasibility& f = repair.feasibility();
    Stage first(repair.disassembly_graph(), repair.disassembly_space(), Mode::disassembly, costs,
                costs.costs().task[Mode::assembly]);
    Search search(f, costs, &repair, first, Mode::disassembly);
    // A time-optimal plan, in its own order, bounds the search and answers if time runs out.
    std::optional<RankedPlan> incumbent;
    if (k == 1) {
        RepairRanker by_time(repair, costs, Criterion::time);
        if (auto p = by_time.next()) {
            incumbent = RankedPlan{p->plan, evaluate(p->plan, Criterion::changes, costs)};
            search.upper_bound = incumbent->cost.total;
        }
        if (!incumbent) return result;  // no plan at all
    }
    const auto goals = search.run(repair.disassembly_roots(), repair.request().bench.size(), k, deadline);
    result.states = search.states;
    result.proven_optimal = !search.stopped;
    for (std::size_t g : goals) {
        const State& s = search.state(g);
        Steps steps = steps_to(search, g, f);
        const Transition& r = search.transition(s.transition);
        Disassembly d = *r.disassembly;
        d.removed.clear();
        for (const TaskStep& t : steps.first) {
            const PartSet& a = t.details.moving;
            const PartSet& b = t.details.fixed;
            d.removed.push_back(repair.removed_side(a, b));
        }
        d.steps = std::move(steps.first);
        RankedPlan p{repair.plan_of(d, r.choice, std::move(steps.second)), {}};
        p.cost = evaluate(p.plan, Criterion::changes, costs);
        result.plans.push_back(std::move(p));
    }
    if (incumbent && (result.plans.empty() || incumbent->cost.total < result.plans.front().cost.total - 1e-9)) {
        // Nothing strictly cheaper than the incumbent exists (or time ran out): it is the answer.
        result.plans.assign(1, std::move(*incumbent));
    }
    return result;
}

AssemblySequenceResult best_assembly_sequences(const Feasibility& feasibility, Mode mode, const CostModel& costs,
                                               std::size_t k, const Deadline& deadline) {
    AssemblySequenceResult result;
    AndOrGraph graph(feasibility, mode);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    Stage stage(graph, space, mode, costs, 0);
    Search search(feasibility, costs, nullptr, stage, mode);
    std::optional<RankedAssembly> incumbent;
    if (k == 1) {
        // The stage's bound ranks by time already: its best tree is the time-optimal plan, and
        // the search then reuses what it computed.
        TreeRanker& by_time = stage.bound;
        if (!by_time.cost(graph.root(), 0)) return result;
        AssemblyPlan plan{mode, task_steps(by_time.tree(graph.root(), 0), graph)};
        incumbent = RankedAssembly{plan, evaluate(plan, Criterion::changes, costs)};
        search.upper_bound = incumbent->cost.total;
    }
    const auto found = search.run({graph.root()}, 1, k, deadline);
    result.states = search.states;
    result.proven_optimal = !search.stopped;
    for (std::size_t g : found) {
        Steps steps = steps_to(search, g, feasibility);
        // Assembly was built backward from the product: reverse it into time order.
        if (mode == Mode::assembly) std::reverse(steps.first.begin(), steps.first.end());
        AssemblyPlan plan{mode, std::move(steps.first)};
        RankedAssembly r{plan, evaluate(plan, Criterion::changes, costs)};
        result.plans.push_back(std::move(r));
    }
    if (incumbent && (result.plans.empty() || incumbent->cost.total < result.plans.front().cost.total - 1e-9))
        result.plans.assign(1, std::move(*incumbent));
    return result;
}

}  // namespace aoplan
