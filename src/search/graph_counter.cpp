#include "aoplan/search/graph_counter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "search/counting.hpp"
#include "search/dense_counter.hpp"
#include "search/parallel_counter.hpp"

namespace aoplan {
namespace {

using detail::GmpNumbers;
using detail::Overflow;
using detail::TaskTest;
using detail::Wide;
using detail::WideNumbers;
using detail::Word;
using detail::split_graph;


// Node tables: set -> node id.
using detail::HashTable;

template <class Set, class Hash = std::hash<Set>>
class SetTable {
public:
    std::pair<std::uint32_t, bool> insert(const Set& s, std::uint32_t next) {
        auto [it, inserted] = map_.emplace(s, next);
        return {it->second, inserted};
    }
    void erase(const Set& s) { map_.erase(s); }
    [[nodiscard]] std::uint32_t find(const Set& s) const { return map_.at(s); }  // of a set inserted

private:
    std::unordered_map<Set, std::uint32_t, Hash> map_;
};

template <class Set, class Table, class Numbers>
class Pass {
    using Number = typename Numbers::Number;

public:
    // `leaders` holds one part of each piece (every part, for full plans): a node's pieces are
    // its leaders, and every tree of a node of k pieces has k - 1 tasks.
    // `reports`: calls the settings' progress callback (the pass over a bench does not: it may
    // run on any thread, and its caller reports for it).
    Pass(const Feasibility& f, Mode mode, const detail::SplitGraph<Set>& g, const Set& leaders, std::size_t pieces, Table table,
         bool reports)
        : reports_(reports),
          settings_(f.graph_settings()),
          graph_(g),
          leaders_(leaders),
          test_(f, mode),
          algorithm_(detail::algorithm_of(f.graph_settings().generator)),
          table_(std::move(table)),
          parts_count_(f.part_count()),
          interleavings_(pieces),
          started_(std::chrono::steady_clock::now()),
          next_progress_(started_ + std::chrono::seconds(1)) {
        buffers_.resize(parts_count_ + 2);
    }

    GraphCounts run(const Set& root) {
        const std::uint32_t r = intern(root);
        root_ = r;
        tally(r, 0);
        GraphCounts out{parts_.size(), hyperarcs_, Numbers::to_count(trees_[r]), Numbers::to_count(sequences_[r]), {}};
        if (Numbers::zero(trees_[r])) out.dead_ends = dead_ends(r);
        return out;
    }

private:
    [[noreturn]] void stop(LimitExceeded::Kind kind, const std::string& why) const {
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        throw LimitExceeded(kind,
                            fmt::format("{} after {} nodes and {} hyperarcs in {:.1f} s", why, parts_.size(), hyperarcs_, seconds),
                            parts_.size(), hyperarcs_, seconds);
    }
    void poll() {
        if (settings_.stop.interrupted()) stop(LimitExceeded::Kind::interrupted, "interrupted");
        if (settings_.stop.out_of_time()) stop(LimitExceeded::Kind::time, "the time limit was reached");
        if (settings_.memory_limit != 0 && parts_.size() * counted_node_bytes > settings_.memory_limit)
            stop(LimitExceeded::Kind::memory, fmt::format("the memory limit ({} MB) was reached", settings_.memory_limit >> 20));
        if (settings_.progress && reports_) {
            const auto now = std::chrono::steady_clock::now();
            if (now >= next_progress_) {
                next_progress_ = now + std::chrono::milliseconds(250);
                settings_.progress({parts_.size(), hyperarcs_, std::chrono::duration<double>(now - started_).count(), {}});
            }
        }
    }

    // The dead ends nearest the root, one along each of its tasks (their tasks are still in
    // buffers_[0]), by the links tally() left: each node without a tree points to the child
    // without a tree that is nearest a dead end.
    std::vector<PartSet> dead_ends(std::uint32_t root) const {
        auto end_of = [&](std::uint32_t id) {
            while (link_[id] != no_link) id = link_[id];
            return id;
        };
        std::vector<std::uint32_t> ends;
        if (link_[root] == no_link) {
            ends.push_back(root);
        } else {
            std::vector<std::pair<std::uint32_t, std::uint32_t>> found;  // (distance, dead end)
            for (const auto& [a, b] : buffers_[0]) {
                const std::uint32_t ia = find(a), ib = find(b);
                std::uint32_t via = Numbers::zero(trees_[ia]) ? ia : ib;
                if (Numbers::zero(trees_[ia]) && Numbers::zero(trees_[ib]) && distance_[ib] < distance_[ia]) via = ib;
                found.emplace_back(distance_[via], end_of(via));
            }
            std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
            for (const auto& f : found)
                if (std::find(ends.begin(), ends.end(), f.second) == ends.end()) ends.push_back(f.second);
        }
        if (ends.size() > GraphCounts::max_dead_ends) ends.resize(GraphCounts::max_dead_ends);
        std::vector<PartSet> out;
        for (const std::uint32_t id : ends) out.push_back(to_part_set(parts_[id]));
        return out;
    }
    std::uint32_t find(const Set& s) const { return table_.find(s); }
    static PartSet to_part_set(const Set& s) {
        if constexpr (std::is_same_v<Set, PartSet>) return s;
        else return detail::to_part_set(s);
    }

    std::uint32_t intern(const Set& s) {
        const std::uint32_t next = static_cast<std::uint32_t>(parts_.size());
        auto [id, inserted] = table_.insert(s, next);
        if (inserted) {
            if (settings_.max_nodes != 0 && parts_.size() >= settings_.max_nodes) {
                table_.erase(s);
                stop(LimitExceeded::Kind::nodes, fmt::format("the node limit ({}) was reached", settings_.max_nodes));
            }
            if (parts_.size() >= std::numeric_limits<std::uint32_t>::max() - 1)
                stop(LimitExceeded::Kind::memory, "the graph has more nodes than a 32-bit node id can name");
            parts_.push_back(s);
            trees_.emplace_back();
            sequences_.emplace_back();
            done_.push_back(0);
            link_.push_back(no_link);
            distance_.push_back(0);
        }
        return id;
    }

    void tally(std::uint32_t id, std::size_t depth) {
        if (done_[id]) return;
        const Set s = parts_[id];
        if (detail::count(s & leaders_) == 1) {
            Numbers::one(trees_[id]);
            Numbers::one(sequences_[id]);
            done_[id] = 1;
            return;
        }
        // Splits go to a buffer of this depth, so that the enumeration of this node is over
        // before its children are counted: memory is the splits of the nodes on one path.
        std::vector<std::pair<Set, Set>>& tasks = buffers_[depth];
        tasks.clear();
        auto emit = [&](const Set& a, const Set& b) {
            if ((++polls_ & 0x3FFF) == 0) poll();
            if (test_(a, b)) tasks.emplace_back(a, b);
        };
        detail::splits(graph_, algorithm_, s, emit, id != root_);  // below the root, halves of splits
        hyperarcs_ += tasks.size();
        Number trees{}, sequences{};
        // For the diagnosis, should this node have no tree: the child without a tree nearest a
        // dead end (a node with no task at all is one).
        std::uint32_t nearest = no_link;
        std::uint32_t distance = std::numeric_limits<std::uint32_t>::max();
        auto no_tree = [&](std::uint32_t child) {
            if (distance_[child] < distance) {
                distance = distance_[child];
                nearest = child;
            }
        };
        for (const auto& [a, b] : tasks) {
            const std::uint32_t ia = intern(a);
            const std::uint32_t ib = intern(b);
            tally(ia, depth + 1);
            if (Numbers::zero(trees_[ia])) {
                tally(ib, depth + 1);
                no_tree(ia);
                if (Numbers::zero(trees_[ib])) no_tree(ib);
                continue;
            }
            tally(ib, depth + 1);
            if (Numbers::zero(trees_[ib])) {
                no_tree(ib);
                continue;
            }
            Numbers::add_product(trees, trees_[ia], trees_[ib]);
            const Number c = interleavings_(detail::count(a & leaders_) - 1, detail::count(b & leaders_) - 1);
            Numbers::add_product(sequences, sequences_[ia], sequences_[ib], c, scratch_);
        }
        if (Numbers::zero(trees) && nearest != no_link) {
            link_[id] = nearest;
            distance_[id] = distance + 1;
        }
        trees_[id] = std::move(trees);
        sequences_[id] = std::move(sequences);
        done_[id] = 1;
    }

    bool reports_;
    const GraphSettings& settings_;
    const detail::SplitGraph<Set>& graph_;
    Set leaders_;
    TaskTest<Set> test_;
    detail::Algorithm algorithm_;
    Table table_;
    std::size_t parts_count_;
    detail::Interleavings<Numbers> interleavings_;
    // By node, in huge pages once large (search/huge_pages.hpp).
    detail::LargeVector<Set> parts_;
    detail::LargeVector<Number> trees_;
    detail::LargeVector<Number> sequences_;
    detail::LargeVector<std::uint8_t> done_;
    static constexpr std::uint32_t no_link = std::numeric_limits<std::uint32_t>::max();
    detail::LargeVector<std::uint32_t> link_;      // [node] without a tree: its child on the way to a dead end
    detail::LargeVector<std::uint32_t> distance_;  // [node] without a tree: tasks from it to that dead end
    std::vector<std::vector<std::pair<Set, Set>>> buffers_;  // [depth]; sized once, never moved
    Number scratch_{};
    std::size_t hyperarcs_ = 0;
    std::uint32_t root_ = 0;
    std::size_t polls_ = 0;
    std::chrono::steady_clock::time_point started_;
    std::chrono::steady_clock::time_point next_progress_;
};

template <class Set, class Table, class Make>
GraphCounts count_with(const Feasibility& f, Mode mode, const detail::SplitGraph<Set>& g, const Set& root, const Set& leaders,
                       std::size_t pieces, Make make_table, bool reports) {
    try {
        return Pass<Set, Table, WideNumbers>(f, mode, g, leaders, pieces, make_table(), reports).run(root);
    } catch (const Overflow&) {
        return Pass<Set, Table, GmpNumbers>(f, mode, g, leaders, pieces, make_table(), reports).run(root);
    }
}

// The split graph of the product over `pieces` (none: every part alone), its whole product and
// one part of each piece.
template <class Set>
struct Over {
    detail::SplitGraph<Set> graph;
    Set whole{};
    Set leaders{};
};
template <class Set>
Over<Set> over(const Feasibility& f, const Pieces* pieces) {
    Over<Set> o{split_graph<Set>(f), {}, {}};
    auto of = [](const PartSet& s) {
        if constexpr (std::is_same_v<Set, Word>) return detail::to_word(s);
        else if constexpr (std::is_same_v<Set, detail::Bits4>) return detail::to_bits<4>(s);
        else return s;
    };
    o.whole = of(PartSet::first(f.part_count()));
    o.leaders = o.whole;
    if (pieces) {
        o.leaders = Set{};
        for (const PartSet& p : pieces->all()) {
            const Set w = of(p);
            p.for_each([&](PartIndex i) { o.graph.piece[i] = w; });
            o.leaders |= of(PartSet::single(p.lowest()));
        }
    }
    return o;
}

// Full plans (pieces null) or plans from the pieces of a bench.
GraphCounts count_graph(const Feasibility& feasibility, Mode mode, const Pieces* pieces) {
    const std::size_t n = feasibility.part_count();
    const std::size_t count = pieces ? pieces->all().size() : n;
    const bool reports = pieces == nullptr;
    if (n <= 64) {
        const Over<Word> o = over<Word>(feasibility, pieces);
        return count_with<Word, HashTable>(feasibility, mode, o.graph, o.whole, o.leaders, count, [] { return HashTable(); }, reports);
    }
    if (n <= 256) {
        const Over<detail::Bits4> o = over<detail::Bits4>(feasibility, pieces);
        return count_with<detail::Bits4, SetTable<detail::Bits4, detail::BitsHash<4>>>(
            feasibility, mode, o.graph, o.whole, o.leaders, count, [] { return SetTable<detail::Bits4, detail::BitsHash<4>>(); }, reports);
    }
    const Over<PartSet> o = over<PartSet>(feasibility, pieces);
    return count_with<PartSet, SetTable<PartSet>>(feasibility, mode, o.graph, o.whole, o.leaders, count,
                                                  [] { return SetTable<PartSet>(); }, reports);
}

}  // namespace

GraphCounts count_full_graph(const Feasibility& feasibility, Mode mode) {
    const std::size_t n = feasibility.part_count();
    if (n == 0) return {1, 0, 0, 0, {}};
    check_memory_estimate(feasibility, mode, counted_node_bytes, 0);
    // Up to 20 parts, the dense pass; a product whose index would not fit the memory limit
    // goes to the depth-first passes and their hash tables, which grow with the nodes found.
    if (detail::dense_counting_fits(feasibility)) return detail::count_full_graph_densely(feasibility, mode);
    if (feasibility.graph_settings().threads > 1)
        return detail::count_full_graph_in_parallel(feasibility, mode, feasibility.graph_settings().threads);
    return count_graph(feasibility, mode, nullptr);
}

GraphCounts count_pieces_graph(const Feasibility& feasibility, Mode mode, const Pieces& pieces) {
    for (const PartSet& p : pieces.all())
        if (p.size() > 1 && !feasibility.connected(p))
            throw std::invalid_argument("count_pieces_graph: a piece is not connected");
    if (pieces.all().size() == 1) return {1, 0, 1, 1, {}};
    return count_graph(feasibility, mode, &pieces);
}

SizeEstimate estimate_full_graph(const Feasibility& feasibility, Mode mode, std::size_t cap) {
    SizeEstimate e;
    const std::size_t n = feasibility.part_count();
    if (n < 2) return e;
    struct Full {};
    auto count_root = [&](const auto& g, const auto& root, const auto& test) {
        std::size_t polls = 0;
        auto emit = [&](const auto& a, const auto& b) {
            if ((++polls & 0xFFFF) == 0) {
                if (feasibility.graph_settings().stop.interrupted() || feasibility.graph_settings().stop.out_of_time()) throw Full{};
            }
            if (!test(a, b)) return;
            if (++e.root_tasks > cap) {
                e.root_tasks = cap;
                e.capped = true;
                throw Full{};
            }
        };
        try {
            detail::splits(g, detail::algorithm_of(SplitGenerator::fast), root, emit);
        } catch (const Full&) {
        }
    };
    if (n <= 64) {
        const auto g = split_graph<Word>(feasibility);
        count_root(g, n == 64 ? ~Word{0} : (Word{1} << n) - 1, TaskTest<Word>(feasibility, mode));
    } else {
        const auto g = split_graph<PartSet>(feasibility);
        count_root(g, PartSet::first(n), TaskTest<PartSet>(feasibility, mode));
    }
    return e;
}

std::size_t loose_parts(const Feasibility& f) {
    // The rules under which one part's removal depends only on that part: no gravity, no list
    // of unstable sets, no task annotations or forbidden splits (DESIGN §3, §11).
    const std::size_t n = f.part_count();
    if (n < 3 || f.has_gravity() || f.has_unstable() || f.has_split_notes()) return 0;
    PartSet fastened;
    for (const PartSet& parts : f.attachment_parts()) fastened |= parts;
    auto loose = [&](PartIndex q) {
        if (fastened.contains(q) || (f.model().fixture && *f.model().fixture == q)) return false;
        for (DirectionIndex d = 0; d < f.direction_count(); ++d)
            if (f.blockers(d, q).empty()) return true;
        return false;
    };
    // A spanning tree grown breadth-first from the part with the most neighbours: its inner
    // parts stay connected whichever leaves are taken away, and every leaf touches one of them.
    PartIndex hub = 0;
    for (PartIndex i = 1; i < n; ++i)
        if (f.neighbors(i).size() > f.neighbors(hub).size()) hub = i;
    std::vector<int> children(n, 0);
    PartSet reached = PartSet::single(hub);
    std::vector<PartIndex> frontier{hub};
    for (std::size_t next = 0; next < frontier.size(); ++next) {
        const PartIndex at = frontier[next];
        f.neighbors(at).for_each([&](PartIndex j) {
            if (reached.contains(j)) return;
            reached.insert(j);
            ++children[at];
            frontier.push_back(j);
        });
    }
    if (reached.size() != n) return 0;  // the product is not in one piece
    std::size_t count = 0;
    for (PartIndex i = 0; i < n; ++i) count += i != hub && children[i] == 0 && loose(i) ? 1 : 0;
    return count;
}

void check_memory_estimate(const Feasibility& feasibility, Mode mode, std::size_t node_bytes, std::size_t arc_bytes) {
    const std::size_t limit = feasibility.graph_settings().memory_limit;
    if (limit == 0) return;
    // Leaves of the tree that can each come off alone along a free direction, fastened to
    // nothing: every combination of them removed is a node, so the graph has at least 2^k.
    // Found in microseconds, where counting the root's tasks one by one would take minutes.
    const std::size_t k = loose_parts(feasibility);
    const double least_nodes = std::ldexp(1.0, static_cast<int>(std::min<std::size_t>(k, 1000)));
    if (least_nodes * static_cast<double>(node_bytes) > static_cast<double>(limit))
        throw LimitExceeded(LimitExceeded::Kind::memory,
                            fmt::format("refused before building: {} parts can each come off alone, in any combination (each is "
                                        "free of every other part along a direction and fastened to none), so the graph has "
                                        "at least 2^{} = {:.3g} nodes and needs more than {:.3g} GB ({} bytes per node), over "
                                        "the {:.2f} GB allowed",
                                        k, k, least_nodes, least_nodes * static_cast<double>(node_bytes) / 1e9, node_bytes,
                                        static_cast<double>(limit) / 1e9),
                            0, 0, 0);
    const std::size_t per_task = 2 * node_bytes + arc_bytes;  // each task of the root has two halves of its own
    const std::size_t cap = limit / per_task + 1;
    const SizeEstimate e = estimate_full_graph(feasibility, mode, cap);
    if (!e.capped) return;
    const double gb = static_cast<double>(e.root_tasks) * static_cast<double>(per_task) / 1e9;
    throw LimitExceeded(LimitExceeded::Kind::memory,
                        fmt::format("refused before building: the whole product alone has more than {} tasks, so the graph "
                                    "has more than {} nodes and needs more than {:.2f} GB ({} bytes per node), over the "
                                    "{:.2f} GB allowed",
                                    e.root_tasks, e.nodes_at_least(), gb, node_bytes, static_cast<double>(limit) / 1e9),
                        0, 0, 0);
}

}  // namespace aoplan
