#include "aoplan/repair/replace_part.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <stop_token>
#include <thread>
#include <unordered_map>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/search/diagnosis.hpp"
#include "aoplan/search/graph_counter.hpp"

namespace aoplan {

// The search for reassembly trees from one set of pieces on the bench.
struct ReplacePart::Reassembly {
    Reassembly(const Feasibility& f, std::vector<PartSet> pieces)
        : graph(f, Mode::assembly, Pieces(f.part_count(), std::move(pieces))),
          goals(graph.pieces()),
          space(graph, goals),
          trees(space, graph.root()) {}
    AndOrGraph graph;
    PieceGoals goals;
    SearchSpace space;
    TreeEnumerator trees;
};

// Every combination of one tree per root, like an odometer (the last root fastest).
struct ReplacePart::Forests {
    Forests(SearchSpace& space, std::vector<NodeId> roots) : space_(space), roots_(std::move(roots)) {}

    std::optional<std::vector<SolutionTree>> next() {
        if (finished_) return std::nullopt;
        if (!started_) {
            started_ = true;
            for (NodeId r : roots_) {
                enumerators_.emplace_back(space_, r);
                auto t = enumerators_.back().next();
                if (!t) return finish();
                trees_.push_back(std::move(*t));
            }
            if (roots_.empty()) finished_ = true;  // the one empty forest
            return trees_;
        }
        for (std::size_t i = roots_.size(); i-- > 0;) {
            if (auto t = enumerators_[i].next()) {
                trees_[i] = std::move(*t);
                for (std::size_t j = i + 1; j < roots_.size(); ++j) {
                    enumerators_[j] = TreeEnumerator(space_, roots_[j]);
                    trees_[j] = *enumerators_[j].next();
                }
                return trees_;
            }
        }
        return finish();
    }

private:
    std::nullopt_t finish() {
        finished_ = true;
        return std::nullopt;
    }
    SearchSpace& space_;
    std::vector<NodeId> roots_;
    std::vector<TreeEnumerator> enumerators_;
    std::vector<SolutionTree> trees_;
    bool started_ = false;
    bool finished_ = false;
};

RepairDisassembly::RepairDisassembly(const Feasibility& feasibility, const RepairRequest& request)
    : faulty(request.faulty),
      extra_spares(request.extra_spares),
      use_modules(request.use_modules),
      spared(feasibility.model().spares | request.extra_spares | request.faulty),
      goals(request.faulty, spared, feasibility.model().spare_modules, request.use_modules, consumables_of(feasibility.model())),
      graph(feasibility, Mode::disassembly),
      space(graph, goals) {
    // The weights follow their hyperarcs as narrowing moves them (the slots left behind are
    // in no node's range, never read again).
    graph.set_moved([this](std::size_t from, std::size_t to, std::size_t count) {
        std::vector<double>& w = task_weights;
        // Weights past the vector's end are not known yet (NaN): neither is a slot they move to.
        const std::size_t known = from < w.size() ? std::min(count, w.size() - from) : 0;
        std::copy(w.begin() + static_cast<std::ptrdiff_t>(from), w.begin() + static_cast<std::ptrdiff_t>(from + known),
                  w.begin() + static_cast<std::ptrdiff_t>(to));
        for (std::size_t k = to + known; k < to + count && k < w.size(); ++k) w[k] = std::numeric_limits<double>::quiet_NaN();
    });
}

bool RepairDisassembly::serves(const Feasibility& feasibility, const RepairRequest& request) const {
    return &graph.feasibility() == &feasibility && faulty == request.faulty && extra_spares == request.extra_spares &&
           use_modules == request.use_modules;
}

void RepairDisassembly::narrow(const Feasibility& now, AndOrGraph::RuledOut ruled_out) {
    graph.narrow(now, std::move(ruled_out));
    space.graph_narrowed();
}

ReplacePart::ReplacePart(const Feasibility& feasibility, RepairRequest request)
    : ReplacePart(feasibility, request, std::make_shared<RepairDisassembly>(feasibility, request)) {}

ReplacePart::ReplacePart(const Feasibility& feasibility, RepairRequest request, std::shared_ptr<RepairDisassembly> disassembly)
    : feasibility_(feasibility), request_(std::move(request)), disassembly_(std::move(disassembly)) {
    if (!disassembly_ || !disassembly_->serves(feasibility, request_))
        throw std::invalid_argument("ReplacePart: the disassembly kept is not of this repair");
    if (request_.bench.empty()) request_.bench.push_back(feasibility.model().all_parts());
    if (!request_.replaced)
        for (const PartSet& piece : request_.bench) {
            const NodeId n = disassembly_->graph.node(piece);
            if (!disassembly_->space.is_goal(n)) roots_.push_back(n);
        }
    forests_ = std::make_unique<Forests>(disassembly_->space, roots_);
}

ReplacePart::~ReplacePart() = default;

std::size_t ReplacePart::healthy_components(NodeId n) {
    std::vector<std::uint32_t>& known = disassembly_->healthy_components;
    if (known.size() <= n)
        known.resize(std::max<std::size_t>(disassembly_->graph.node_count(), n + 1), RepairDisassembly::unknown_components);
    if (known[n] == RepairDisassembly::unknown_components)
        known[n] = static_cast<std::uint32_t>(feasibility_.components(disassembly_->graph.parts(n) - request_.faulty));
    return known[n];
}

std::vector<double>& ReplacePart::disassembly_weights(Criterion c) {
    if (disassembly_->weights_criterion != c) {
        disassembly_->task_weights.clear();
        disassembly_->weights_criterion = c;
    }
    return disassembly_->task_weights;
}

std::vector<Consumable> consumables_of(const Model& model) {
    std::vector<Consumable> out;
    for (PartIndex p = 0; p < model.part_count(); ++p) {
        if (!model.parts[p].consumable) continue;
        Consumable c{p, {}};
        for (const Contact& k : model.contacts) {
            if (k.first == p) c.touching.insert(k.second);
            if (k.second == p) c.touching.insert(k.first);
        }
        out.push_back(std::move(c));
    }
    return out;
}

PartSet ReplacePart::removed_side(const PartSet& a, const PartSet& b) const {
    return damaged(a).empty() ? a : damaged(b).empty() ? b : PartSet{};
}

Disassembly ReplacePart::disassembly_of(std::vector<SolutionTree> trees) const {
    Disassembly d;
    d.roots = roots_;
    for (const SolutionTree& tree : trees) {
        for (TaskStep& step : task_steps(tree, disassembly_->graph)) {
            const PartSet& a = step.details.moving;
            const PartSet& b = step.details.fixed;
            d.removed.push_back(removed_side(a, b));
            d.steps.push_back(std::move(step));
        }
        for (NodeId tip : tree.tips()) d.pieces.push_back(disassembly_->graph.parts(tip));
    }
    complete_bench(d);
    d.trees = std::move(trees);
    return d;
}

void ReplacePart::complete_bench(Disassembly& d) const {
    for (const PartSet& piece : request_.bench) {
        const bool taken_apart = std::any_of(roots_.begin(), roots_.end(),
                                             [&](NodeId r) { return disassembly_->graph.parts(r) == piece; });
        if (!taken_apart) d.pieces.push_back(piece);
    }
    if (!request_.replaced)
        for (const PartSet& p : d.pieces)
            if (!damaged(p).empty()) d.held.push_back(p);
}

std::vector<std::vector<ReplacementKind>> ReplacePart::options(const Disassembly& d) const {
    std::vector<std::vector<ReplacementKind>> out;
    const auto& modules = feasibility_.model().spare_modules;
    for (const PartSet& held : d.held) {
        std::vector<ReplacementKind> o;
        if (held.size() == 1) {
            // A faulty part always has its spare; a destroyed consumable needs one on hand.
            if (held.is_subset_of(disassembly_->spared)) o.push_back(ReplacementKind::spare_part);
        } else {
            if (std::find(modules.begin(), modules.end(), held) != modules.end()) o.push_back(ReplacementKind::spare_module);
            if (held.is_subset_of(disassembly_->spared)) o.push_back(ReplacementKind::rebuilt_from_spares);
        }
        out.push_back(std::move(o));
    }
    return out;
}

bool ReplacePart::released(const Disassembly& d, std::size_t attachment) const {
    const PartSet& parts = feasibility_.attachment_parts()[attachment];
    return std::none_of(d.pieces.begin(), d.pieces.end(), [&](const PartSet& p) { return parts.is_subset_of(p); });
}

std::vector<std::size_t> ReplacePart::drawn(const Disassembly& d, const std::vector<ReplacementKind>& choice) const {
    const Model& model = feasibility_.model();
    std::vector<std::size_t> draws(model.stock.size(), 0);
    for (std::size_t i = 0; i < choice.size(); ++i)
        if (choice[i] != ReplacementKind::spare_module)
            (d.held[i] - request_.faulty - request_.extra_spares).for_each([&](PartIndex p) {
                if (auto k = model.stock_of(p)) ++draws[*k];
            });
    for (std::size_t a = 0; a < model.attachments.size(); ++a)
        if (auto k = model.stock_of_attachment(a); k && released(d, a)) ++draws[*k];
    return draws;
}

bool ReplacePart::within_stock(const std::vector<std::size_t>& draws) const {
    const auto& stock = feasibility_.model().stock;
    for (std::size_t k = 0; k < draws.size(); ++k)
        if (draws[k] > stock[k].count) return false;
    return true;
}

std::vector<std::vector<ReplacementKind>> ReplacePart::choices(const Disassembly& d) const {
    std::vector<std::vector<ReplacementKind>> out = all_choices(d);
    if (feasibility_.model().stock.empty()) return out;
    std::erase_if(out, [&](const std::vector<ReplacementKind>& choice) { return !within_stock(drawn(d, choice)); });
    return out;
}

std::string ReplacePart::stock_shortage(const Disassembly& d) const {
    if (!choices(d).empty()) return {};
    const Model& model = feasibility_.model();
    const auto opts = options(d);
    for (std::size_t i = 0; i < d.held.size(); ++i)
        if (opts[i].empty())
            return fmt::format("{} must be replaced{} and there is no spare for it", model.braced(d.held[i]),
                               (d.held[i] & request_.faulty).empty() ? " (the disassembly destroys it)" : "");
    // Every choice overdraws some entry: name what the first one takes from it.
    const std::vector<ReplacementKind> choice = all_choices(d).front();
    const auto draws = drawn(d, choice);
    for (std::size_t k = 0; k < draws.size(); ++k) {
        if (draws[k] <= model.stock[k].count) continue;
        std::string what;
        auto add = [&](const std::string& w) { what += (what.empty() ? "" : ", ") + w; };
        for (std::size_t i = 0; i < choice.size(); ++i) {
            if (choice[i] == ReplacementKind::spare_module) continue;
            bool uses = false;
            (d.held[i] - request_.faulty - request_.extra_spares).for_each([&](PartIndex p) { uses = uses || model.stock_of(p) == k; });
            if (!uses) continue;
            add(choice[i] == ReplacementKind::rebuilt_from_spares ? fmt::format("rebuilding {} from spares", model.braced(d.held[i]))
                                                                 : "replacing " + model.brief_label(d.held[i]));
        }
        for (std::size_t a = 0; a < model.attachments.size(); ++a)
            if (model.stock_of_attachment(a) == k && released(d, a)) add("making " + model.attachments[a].id + " again");
        return fmt::format("{} needs {} of {}, and the stock holds {}", what, draws[k], model.stock[k].name, model.stock[k].count);
    }
    return "no replacement fits the stock";
}

std::vector<std::vector<ReplacementKind>> ReplacePart::all_choices(const Disassembly& d) const {
    const auto opts = options(d);
    std::vector<std::vector<ReplacementKind>> out{{}};
    for (const auto& piece_options : opts) {
        std::vector<std::vector<ReplacementKind>> longer;
        for (const auto& prefix : out)
            for (ReplacementKind k : piece_options) {
                longer.push_back(prefix);
                longer.back().push_back(k);
            }
        out = std::move(longer);
    }
    return out;
}

std::vector<Replacement> ReplacePart::replacements(const Disassembly& d, const std::vector<ReplacementKind>& choice) const {
    std::vector<Replacement> out;
    for (std::size_t i = 0; i < d.held.size(); ++i) out.push_back({choice[i], d.held[i]});
    return out;
}

std::vector<PartSet> ReplacePart::reassembly_pieces(const Disassembly& d, const std::vector<ReplacementKind>& choice) const {
    std::vector<PartSet> pieces;
    pieces.reserve(d.pieces.size() + 8);
    for (const PartSet& p : d.pieces)
        if (std::find(d.held.begin(), d.held.end(), p) == d.held.end()) pieces.push_back(p);
    for (std::size_t i = 0; i < d.held.size(); ++i) {
        if (choice[i] == ReplacementKind::rebuilt_from_spares)
            d.held[i].for_each([&](PartIndex p) { pieces.push_back(PartSet::single(p)); });
        else
            pieces.push_back(d.held[i]);
    }
    return pieces;
}

RepairPlan ReplacePart::plan_of(const Disassembly& d, const std::vector<ReplacementKind>& choice,
                                std::vector<TaskStep> reassembly) const {
    RepairPlan plan;
    plan.faulty = request_.faulty;
    plan.disassembly = d.steps;
    plan.removed = d.removed;
    plan.replacements = replacements(d, choice);
    plan.reassembly = std::move(reassembly);
    return plan;
}

namespace {

// A point part-way through a disassembly: the nodes still to take apart and the tips reached,
// as graph node ids, each list sorted: [number of open nodes, open..., tips...]. Different
// disassemblies reach the same state in different orders, and what can follow depends on the
// state alone.
using DisassemblyState = std::vector<NodeId>;

struct DisassemblyStateHash {
    std::size_t operator()(const DisassemblyState& s) const {
        std::uint64_t h = 0x9E3779B97F4A7C15ULL;
        for (NodeId n : s) h = (h ^ n) * 0xBF58476D1CE4E5B9ULL;
        return static_cast<std::size_t>(h ^ (h >> 31));
    }
};

// The disassemblies that reach a state: as trees (each taking apart the first open node
// first, one way to order a forest's tasks, so each forest once) and as orders (any open node
// next: every linear order of the forest's tasks).
struct StateCounts {
    Count trees;
    Count orders;
};

struct PiecesHash {
    std::size_t operator()(const std::vector<PartSet>& pieces) const {
        std::uint64_t h = 0x9E3779B97F4A7C15ULL;
        for (const PartSet& p : pieces) h = (h ^ p.hash()) * 0xBF58476D1CE4E5B9ULL;
        return static_cast<std::size_t>(h ^ (h >> 31));
    }
};

// Bytes a state takes in its table, about (the ids, the table entry, two integers): for the
// memory limit.
std::size_t state_bytes(const DisassemblyState& s) { return 160 + sizeof(NodeId) * s.size(); }

}  // namespace

RepairCounts ReplacePart::count() {
    RepairCounts out;
    TreeCounter dis(disassembly_->space);
    out.disassembly_trees = 1;
    for (NodeId r : roots_) out.disassembly_trees *= dis.count(r).trees;
    if (out.disassembly_trees == 0) return out;
    // Plans are counted over the benches the disassemblies leave, each bench once with the
    // number of disassembly trees (and orders) that leave it, never tree by tree: random sparse
    // products of 40 parts have 10^12 disassembly trees but some 10^4 benches. The trees are
    // followed one task at a time, all the states with the same number of tasks together, and
    // disassemblies that reach the same state merge there. The reassembly count depends only
    // on the pieces on the bench: each set of pieces is counted once.
    // Each distinct bench with the disassembly trees and orders that leave it; its own counts
    // are found on the settings' threads while the walk goes on (the benches are independent).
    struct Bench {
        Count trees;
        Count orders;
        TreeCounts counts;
    };
    std::unordered_map<std::vector<PartSet>, Bench, PiecesHash> by_pieces;  // elements never move: passes point at them
    const GraphSettings& settings = feasibility_.graph_settings();
    const TerminationCondition& stop = settings.stop;
    Count done = 0;  // disassembly trees whose bench has been counted
    std::size_t states_seen = 0;
    auto stopped = [&](LimitExceeded::Kind kind, const std::string& why, std::size_t nodes, std::size_t arcs, double seconds) {
        return LimitExceeded(kind,
                             fmt::format("{} while counting repair plans, after {} of the {} disassembly trees ({} "
                                         "different benches, {} states of the disassembly)",
                                         why, done.get_str(), out.disassembly_trees.get_str(), by_pieces.size(),
                                         states_seen),
                             nodes, arcs, seconds);
    };

    // The reassembly counts of the benches, on the settings' threads, while the walk still
    // finds others: the calling thread walks and queues each new bench; helper threads count
    // them (one BenchCounter each, which keeps the task lists of the sets of parts the benches
    // share); once the walk is over every thread counts what is left. A bench whose pieces are
    // not all connected (only a replan's bench can say so) has its graph built on the calling
    // thread at the end.
    using Pass = std::pair<const std::vector<PartSet>*, Bench*>;
    std::vector<Pass> passes;  // [0, taken): taken
    std::size_t taken = 0;
    bool walked = false;
    std::mutex queue_mutex;
    std::condition_variable_any queued;
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    // Whether a pass was taken (else the walk is over, or the counting stopped). A helper that
    // finds the queue empty sleeps until `batch` benches wait: woken for each, it cost more than
    // the small products' benches (grid3x3: 4.1 against 3.2 ms).
    constexpr std::size_t batch = 16;
    auto take = [&](Pass& pass, std::stop_token st, bool wait) {
        std::unique_lock lock(queue_mutex);
        if (wait && taken == passes.size())
            queued.wait(lock, st, [&] { return passes.size() - taken >= batch || walked || failed.load(); });
        if (taken == passes.size() || failed.load() || st.stop_requested()) return false;
        pass = passes[taken++];
        return true;
    };
    auto fail = [&] {
        const std::lock_guard lock(queue_mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
        queued.notify_all();
    };
    auto count_pass = [&](BenchCounter& counter, const Pass& pass) {
        const GraphCounts g = counter.count(Pieces(feasibility_.part_count(), *pass.first));
        pass.second->counts = {g.trees, g.sequences};
    };
    auto help = [&](std::stop_token st) {
        try {
            BenchCounter counter(feasibility_, Mode::assembly);
            for (Pass pass; take(pass, st, true);) count_pass(counter, pass);
        } catch (...) {
            fail();
        }
    };
    BenchCounter counter(feasibility_, Mode::assembly);  // the calling thread's
    std::vector<Pass> disconnected;
    // The helper threads start only once the calling thread has been at it for a while with
    // benches queued: starting and joining them costs tens of microseconds, more than all the
    // benches of a small product take (random20: 35 µs on one thread, 85 µs on two).
    const std::size_t threads = std::max<std::size_t>(settings.threads, 1);
    const auto alone_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1);
    std::vector<std::jthread> helpers;  // after everything they use: destroyed (stopped, joined) first
    auto start_helpers = [&] {
        if (!helpers.empty() || threads < 2 || std::chrono::steady_clock::now() < alone_until) return;
        for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(help);
    };

    // The bench a finished state leaves: its tips and the bench pieces not taken apart.
    auto count_bench = [&](const DisassemblyState& state, const StateCounts& c) {
        Disassembly d;
        for (std::size_t k = 1; k < state.size(); ++k) d.pieces.push_back(disassembly_->graph.parts(state[k]));
        complete_bench(d);
        for (const auto& choice : choices(d)) {
            std::vector<PartSet> pieces = reassembly_pieces(d, choice);
            std::sort(pieces.begin(), pieces.end());
            auto [it, inserted] = by_pieces.try_emplace(std::move(pieces));
            Bench& bench = it->second;
            bench.trees += c.trees;
            bench.orders += c.orders;
            if (!inserted) continue;
            const bool connected = std::all_of(it->first.begin(), it->first.end(), [&](const PartSet& p) {
                return p.size() == 1 || feasibility_.connected(p);
            });
            if (!connected) {
                disconnected.emplace_back(&it->first, &bench);
                continue;
            }
            bool wake = false;
            {
                const std::lock_guard lock(queue_mutex);
                passes.emplace_back(&it->first, &bench);
                wake = passes.size() - taken == batch;
            }
            if (wake) queued.notify_all();
            start_helpers();
        }
        done += c.trees;
    };
    const auto started = std::chrono::steady_clock::now();
    auto next_report = started + std::chrono::seconds(1);
    auto report_progress = [&] {
        if (!settings.progress) return;
        const auto now = std::chrono::steady_clock::now();
        if (now < next_report) return;
        next_report = now + std::chrono::milliseconds(250);
        settings.progress({disassembly_->graph.node_count(), disassembly_->graph.hyperarc_count(),
                           std::chrono::duration<double>(now - started).count(),
                           fmt::format("counting repair plans: {} of the {} disassembly trees, {} benches, {} states", done.get_str(),
                                       out.disassembly_trees.get_str(), by_pieces.size(), states_seen)});
    };

    // After the walk: the calling thread counts with the helpers, then the disconnected benches.
    auto count_benches = [&] {
        {
            const std::lock_guard lock(queue_mutex);
            walked = true;
        }
        queued.notify_all();
        try {
            for (Pass pass; take(pass, {}, false);) {
                report_progress();
                start_helpers();
                count_pass(counter, pass);
            }
        } catch (...) {
            fail();
        }
        for (std::jthread& h : helpers) h.join();
        if (error) std::rethrow_exception(error);
        for (const auto& [pieces, bench] : disconnected) {
            Reassembly r(feasibility_, *pieces);
            bench->counts = TreeCounter(r.space).count(r.graph.root());
        }
        for (const auto& [pieces, bench] : by_pieces) {
            out.plans += bench.trees * bench.counts.trees;
            out.sequences += bench.orders * bench.counts.sequences;
        }
    };

    using Level = std::unordered_map<DisassemblyState, StateCounts, DisassemblyStateHash>;
    // The walk's working lists, kept from task to task (only a new state allocates).
    std::vector<NodeId> open_nodes, tip_nodes, either_nodes, opened, ended;
    DisassemblyState after;
    // Adds the states with these open nodes and tips, each optional goal in `either` taken both
    // ways: as a tip, or open (then it is split). Returns the bytes of the states it created.
    auto place = [&](Level& into, const std::vector<NodeId>& open, const std::vector<NodeId>& tips,
                     const std::vector<NodeId>& either, const StateCounts& c, bool trees) {
        std::size_t bytes = 0;
        for (std::size_t way = 0; way < (std::size_t{1} << either.size()); ++way) {
            opened = open;
            ended = tips;
            for (std::size_t k = 0; k < either.size(); ++k) ((way >> k & 1) != 0 ? opened : ended).push_back(either[k]);
            std::sort(opened.begin(), opened.end());
            std::sort(ended.begin(), ended.end());
            after.assign(1, static_cast<NodeId>(opened.size()));
            after.insert(after.end(), opened.begin(), opened.end());
            after.insert(after.end(), ended.begin(), ended.end());
            auto it = into.find(after);
            if (it == into.end()) {
                it = into.emplace(after, StateCounts{}).first;
                bytes += state_bytes(it->first);
            }
            it->second.orders += c.orders;
            if (trees) it->second.trees += c.trees;
        }
        return bytes;
    };
    Level level;
    {
        std::vector<NodeId> open, either;
        for (NodeId r : roots_) (disassembly_->space.may_stop(r) ? either : open).push_back(r);
        place(level, open, {}, either, StateCounts{1, 1}, true);
    }
    std::size_t level_bytes = 0;
    std::vector<const Level::value_type*> finished;  // the level's states with nothing left open
    std::optional<LimitExceeded> cut;  // a limit met by the count itself, between states
    try {
        while (!level.empty() && !cut && !failed.load()) {
            Level next;
            std::size_t next_bytes = 0;
            for (const auto& entry : level) {
                const auto& [state, c] = entry;
                if (failed.load(std::memory_order_relaxed)) break;  // a bench's count stopped: count_benches says why
                if ((++states_seen & 0x3FF) == 0) {
                    if (stop.interrupted() || stop.out_of_time()) {
                        cut = stopped(stop.interrupted() ? LimitExceeded::Kind::interrupted : LimitExceeded::Kind::time,
                                      stop.interrupted() ? "interrupted" : "the time limit was reached", 0, 0, 0);
                        break;
                    }
                    report_progress();
                }
                const std::size_t open = state[0];
                if (open == 0) {
                    finished.push_back(&entry);
                    continue;
                }
                for (std::size_t i = 0; i < open; ++i) {
                    const ArcRange arcs = disassembly_->graph.hyperarcs(state[1 + i]);
                    for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
                        const Hyperarc h = disassembly_->graph.hyperarc(a);
                        if (!disassembly_->space.solvable(h.first) || !disassembly_->space.solvable(h.second)) continue;
                        // The open nodes without this one, with its halves that are no goals; the tips
                        // with its goal halves; an optional goal either way.
                        open_nodes.clear();
                        either_nodes.clear();
                        tip_nodes.assign(state.begin() + 1 + static_cast<std::ptrdiff_t>(open), state.end());
                        for (std::size_t j = 0; j < open; ++j)
                            if (j != i) open_nodes.push_back(state[1 + j]);
                        for (NodeId half : {h.first, h.second})
                            (disassembly_->space.is_goal(half)     ? tip_nodes
                             : disassembly_->space.may_stop(half) ? either_nodes
                                                                   : open_nodes)
                                .push_back(half);
                        next_bytes += place(next, open_nodes, tip_nodes, either_nodes, c, i == 0);
                    }
                }
                if (settings.memory_limit != 0 && level_bytes + next_bytes > settings.memory_limit) {
                    cut = stopped(LimitExceeded::Kind::memory,
                                  fmt::format("the memory limit ({} MB) was reached", settings.memory_limit >> 20), 0, 0, 0);
                    break;
                }
            }
            // The benches of the finished states, in the order of their tips: benches found one
            // after the other then share most of their nodes, which BenchCounter keeps.
            std::sort(finished.begin(), finished.end(), [](const auto* x, const auto* y) { return x->first < y->first; });
            for (const auto* f : finished) count_bench(f->first, f->second);
            finished.clear();
            level = std::move(next);
            level_bytes = next_bytes;
        }
        if (!cut) count_benches();
    } catch (const LimitExceeded& e) {
        // A graph stopped; its own figures are about that graph only.
        const bool timed = e.kind() == LimitExceeded::Kind::time || e.kind() == LimitExceeded::Kind::interrupted;
        throw stopped(e.kind(), timed ? (stop.interrupted() ? "interrupted" : "the time limit was reached") : e.what(),
                      e.nodes(), e.hyperarcs(), e.seconds());
    }
    if (cut) throw *cut;
    return out;
}

std::optional<RepairPlan> ReplacePart::next_plan() {
    auto parts = next_plan_parts();
    if (!parts) return std::nullopt;
    return plan_of(parts->disassembly, choices_[choice_], task_steps(parts->reassembly, parts->reassembly_graph));
}

std::optional<RepairPlanParts> ReplacePart::next_plan_parts() {
    for (;;) {
        if (current_) {
            if (auto tree = current_->trees.next()) {
                current_tree_ = std::move(*tree);
                return RepairPlanParts{request_.faulty,  *current_disassembly_, current_replacements_,
                                       current_->graph,  current_tree_,         reassembly_searches_};
            }
            current_.reset();
            if (++choice_ < choices_.size()) {
                start_reassembly();
                continue;
            }
        }
        auto trees = forests_->next();
        if (!trees) return std::nullopt;
        current_disassembly_ = disassembly_of(std::move(*trees));
        choices_ = choices(*current_disassembly_);
        choice_ = 0;
        // A disassembly whose pieces have no replacement within the stock gives no plan.
        if (!choices_.empty()) start_reassembly();
    }
}

void ReplacePart::start_reassembly() {
    current_ = std::make_unique<Reassembly>(feasibility_, reassembly_pieces(*current_disassembly_, choices_[choice_]));
    current_replacements_ = replacements(*current_disassembly_, choices_[choice_]);
    ++reassembly_searches_;
}

std::string ReplacePart::why_no_plan() {
    const Model& model = feasibility_.model();
    const std::string parts = model.brief_label(request_.faulty, ", ");
    for (NodeId r : roots_)
        if (!disassembly_->space.solvable(r))
            return fmt::format("no disassembly frees {}{}:\n{}", parts,
                               request_.use_modules ? " (or a spared subassembly holding it)" : "",
                               explain_no_solution(disassembly_->space, r));
    Forests forests(disassembly_->space, roots_);
    auto trees = forests.next();
    if (!trees) return "no disassembly exists\n";
    const Disassembly d = disassembly_of(std::move(*trees));
    const auto possible = choices(d);
    if (possible.empty()) return fmt::format("{} can be freed, but {}\n", parts, stock_shortage(d));
    Reassembly r(feasibility_, reassembly_pieces(d, possible.front()));
    std::string pieces;
    for (const PartSet& p : r.graph.pieces().all()) pieces += fmt::format(" {}", model.braced(p));
    return fmt::format(
        "{} can be freed, but the product cannot be put back together; for example from the pieces{}:\n{}", parts,
        pieces, explain_no_solution(r.space, r.graph.root()));
}

}  // namespace aoplan
