// Graph generation, counting and repair queries on deterministically generated products
// (docs/PERFORMANCE.md, written by bench/run).
//
//   graph_bench                              everything (a few minutes)
//   graph_bench --benchmark_filter=Count/    one family
//
// Families: complete products (every pair in contact, nothing blocked), chains, stars, grids,
// random sparse products with blocking and attachments, layered stacks (each layer blocks the
// one below along -z). Each benchmark's name is Kind/product/generator; the fast generator
// and its references (connected growth, the plain subset loop) run in the same process, so
// their times compare directly. Counters: nodes, hyperarcs, ns per hyperarc, peak resident
// memory of the process (MB, monotonic), plans per second where plans are streamed.
//
// Also: repair queries of several faulty parts on random sparse products, chains and stars
// (RepairPart/product/part/query); the IKEA pieces that have a full disassembly, imported at
// start from $AOPLAN_IKEA_DIR (default ../shared/data/ikea beside the source tree; skipped when
// absent) as `aoplan import-meshes` imports them (products ikea-Category-name); and the literal
// list-based transcription of the paper's SOLVE-ASSEMBLY (bench/paper_solve_assembly.hpp) against the
// engine's counting and tree enumeration on small products (Paper/product/...), which checks
// that both find the same number of trees and stops the run otherwise.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aoplan/errors.hpp"
#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/mesh_reader.hpp"
#include "aoplan/import/model_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "count_bound.hpp"
#include "paper_solve_assembly.hpp"

namespace {

using namespace aoplan;
using Edges = std::vector<std::pair<std::size_t, std::size_t>>;

struct Extra {
    std::vector<std::string> blocking;     // JSON objects
    std::vector<std::string> attachments;  // JSON objects
};

std::string product(std::size_t n, const Edges& contacts, const Extra& extra = {}) {
    std::string parts, cs, bs, as;
    for (std::size_t i = 0; i < n; ++i) parts += fmt::format("{}{{\"id\": \"p{}\"}}", i ? ", " : "", i);
    for (std::size_t k = 0; k < contacts.size(); ++k)
        cs += fmt::format("{}{{\"parts\": [\"p{}\", \"p{}\"]}}", k ? ", " : "", contacts[k].first, contacts[k].second);
    for (std::size_t k = 0; k < extra.blocking.size(); ++k) bs += (k ? ", " : "") + extra.blocking[k];
    for (std::size_t k = 0; k < extra.attachments.size(); ++k) as += (k ? ", " : "") + extra.attachments[k];
    return fmt::format(R"({{"parts": [{}], "contacts": [{}], "blocking": [{}], "attachments": [{}]}})", parts, cs, bs, as);
}

std::string complete(std::size_t n) {
    Edges e;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) e.emplace_back(i, j);
    return product(n, e);
}
// A chain whose lowest part sits in the middle: the case the connected growth pays for.
std::string chain(std::size_t n) {
    std::vector<std::size_t> order;
    for (std::size_t i = 1; i <= n / 2; ++i) order.push_back(i);
    order.push_back(0);
    for (std::size_t i = n / 2 + 1; i < n; ++i) order.push_back(i);
    Edges e;
    for (std::size_t i = 0; i + 1 < n; ++i) e.emplace_back(order[i], order[i + 1]);
    return product(n, e);
}
std::string star(std::size_t n) {
    Edges e;
    for (std::size_t i = 1; i < n; ++i) e.emplace_back(0, i);
    return product(n, e);
}
std::string grid(std::size_t rows, std::size_t cols) {
    Edges e;
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c) {
            if (c + 1 < cols) e.emplace_back(r * cols + c, r * cols + c + 1);
            if (r + 1 < rows) e.emplace_back(r * cols + c, (r + 1) * cols + c);
        }
    return product(rows * cols, e);
}
// A random narrow spanning tree (each part hangs on one of the two before it) plus ~n/6 short extra contacts, blocking along random axes, and 2-part
// attachments on some contacts (a few permanent). Fixed seed.
std::string random_sparse(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Edges e;
    for (std::size_t i = 1; i < n; ++i) e.emplace_back(i - 1 - rng() % std::min<std::size_t>(i, 2), i);  // narrow: few connected sets
    for (std::size_t k = 0; k < n / 6; ++k) {
        const std::size_t a = rng() % n, b = std::min(n - 1, a + 2 + rng() % 2);
        if (a != b) e.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    static const char* axes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    Extra x;
    for (std::size_t k = 0; k < 3 * n; ++k) {
        const std::size_t a = rng() % n, b = rng() % n;
        const std::size_t d = rng() % 6, d2 = (d + 1 + rng() % 5) % 6;  // two different axes
        if (a != b)
            x.blocking.push_back(fmt::format(R"({{"part": "p{}", "by": "p{}", "directions": ["{}", "{}"]}})", a, b, axes[d], axes[d2]));
    }
    for (std::size_t k = 0; k < e.size(); k += 3)
        x.attachments.push_back(fmt::format(R"({{"id": "a{}", "parts": ["p{}", "p{}"], "permanent": {}}})", k, e[k].first,
                                            e[k].second, rng() % 8 == 0 ? "true" : "false"));
    return product(n, e, x);
}
// `layers` layers of `width` parts: each part touches its neighbours in the layer and the part
// below it; a part is blocked along -z by the part below (stacked, so it leaves upwards).
std::string layered(std::size_t layers, std::size_t width) {
    Edges e;
    Extra x;
    for (std::size_t l = 0; l < layers; ++l)
        for (std::size_t w = 0; w < width; ++w) {
            const std::size_t p = l * width + w;
            if (w + 1 < width) e.emplace_back(p, p + 1);
            if (l > 0) {
                e.emplace_back(p - width, p);
                x.blocking.push_back(fmt::format(R"({{"part": "p{}", "by": "p{}", "directions": ["-z"]}})", p, p - width));
            }
        }
    return product(layers * width, e, x);
}

// `layered`, standing on a base plate p0 under the whole bottom layer (blocked along -z by it):
// under gravity -z with p0 clamped, a part stands on the one below it.
std::string layered_on_base(std::size_t layers, std::size_t width) {
    Edges e;
    Extra x;
    for (std::size_t l = 0; l < layers; ++l)
        for (std::size_t w = 0; w < width; ++w) {
            const std::size_t p = 1 + l * width + w;
            const std::size_t below = l == 0 ? 0 : p - width;
            if (w + 1 < width) e.emplace_back(p, p + 1);
            e.emplace_back(below, p);
            x.blocking.push_back(fmt::format(R"({{"part": "p{}", "by": "p{}", "directions": ["-z"]}})", p, below));
        }
    return product(1 + layers * width, e, x);
}

double peak_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

struct Loaded {
    explicit Loaded(const std::string& text, SplitGenerator g) : model(parse_model(text, "bench.json")), feasibility(model, std::nullopt) {
        GraphSettings s;
        s.generator = g;
        feasibility.set_graph_settings(s);
    }
    Model model;
    Feasibility feasibility;
};

const char* name_of(SplitGenerator g) {
    switch (g) {
        case SplitGenerator::naive: return "naive";
        case SplitGenerator::connected: return "connected";
        case SplitGenerator::fast: return "fast";
    }
    return "?";
}

// Counting without materialising (what `aoplan count` does), on `threads` threads.
void count_on(benchmark::State& state, const std::string& text, SplitGenerator g, std::size_t threads) {
    Loaded l(text, g);
    GraphSettings settings = l.feasibility.graph_settings();
    settings.threads = threads;
    l.feasibility.set_graph_settings(settings);
    GraphCounts c;
    for (auto _ : state) {
        c = count_full_graph(l.feasibility, Mode::assembly);
        benchmark::DoNotOptimize(c.trees.get_mpz_t());
    }
    state.counters["nodes"] = static_cast<double>(c.nodes);
    state.counters["hyperarcs"] = static_cast<double>(c.hyperarcs);
    state.counters["trees"] = c.trees.get_d();
    state.counters["parts"] = static_cast<double>(l.feasibility.part_count());
    state.counters["threads"] = static_cast<double>(threads);
    state.counters["ns_per_arc"] =
        benchmark::Counter(static_cast<double>(c.hyperarcs) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["peak_MB"] = peak_mb();
}
void count(benchmark::State& state, std::string text, SplitGenerator g) { count_on(state, text, g, 1); }

// The bound program (count_bound.hpp) on the complete product of n parts; it must find the
// engine's numbers (the run stops otherwise) where they fit its unchecked words (n <= 16).
void bound(benchmark::State& state, std::size_t n) {
    aoplan::bench::BoundCounts c;
    for (auto _ : state) {
        c = aoplan::bench::count_complete_bound(n);
        benchmark::DoNotOptimize(c.trees);
    }
    Loaded l(complete(n), SplitGenerator::fast);
    const GraphCounts e = count_full_graph(l.feasibility, Mode::assembly);
    auto wide = [](aoplan::bench::Wide x) -> Count {
        return (Count(static_cast<unsigned long>(static_cast<std::uint64_t>(x >> 64))) << 64) +
               Count(static_cast<unsigned long>(static_cast<std::uint64_t>(x)));
    };
    if (n <= 16 && (c.nodes != e.nodes || c.hyperarcs != e.hyperarcs || Count(static_cast<unsigned long>(c.trees)) != e.trees ||
                    wide(c.sequences) != e.sequences)) {
        std::fprintf(stderr, "graph_bench: the bound program's counts of complete%zu differ from the engine's\n", n);
        std::exit(1);
    }
    state.counters["nodes"] = static_cast<double>(c.nodes);
    state.counters["hyperarcs"] = static_cast<double>(c.hyperarcs);
    state.counters["ns_per_arc"] =
        benchmark::Counter(static_cast<double>(c.hyperarcs) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Building the whole AND/OR graph (what plan, graph and replace build on) and counting it.
void build(benchmark::State& state, std::string text, SplitGenerator g) {
    Loaded l(text, g);
    std::size_t nodes = 0, arcs = 0;
    for (auto _ : state) {
        AndOrGraph graph(l.feasibility, Mode::assembly);
        graph.expand_all();
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        const TreeCounts c = TreeCounter(space).count(graph.root());
        benchmark::DoNotOptimize(c.trees.get_mpz_t());
        nodes = graph.node_count();
        arcs = graph.hyperarc_count();
    }
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["hyperarcs"] = static_cast<double>(arcs);
    state.counters["ns_per_arc"] =
        benchmark::Counter(static_cast<double>(arcs) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["peak_MB"] = peak_mb();
}

// Counting on 1 and 2 threads in the same process (the counts are the same for any number:
// tests/search/threads_test.cpp).
void threaded(benchmark::State& state, std::string text, std::size_t threads) {
    count_on(state, text, SplitGenerator::fast, threads);
}

// Full plans from a fresh lazy graph, up to `limit` of them (TreeEnumerator): how many.
std::size_t enumerate_trees(const Loaded& l, std::size_t limit) {
    AndOrGraph graph(l.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeEnumerator trees(space, graph.root());
    std::size_t listed = 0;
    while (listed < limit && trees.next()) ++listed;
    return listed;
}

// Full plans streamed: plans per second (the first 20000).
void stream(benchmark::State& state, std::string text) {
    Loaded l(text, SplitGenerator::fast);
    std::size_t listed = 0;
    for (auto _ : state) listed += enumerate_trees(l, 20000);
    state.counters["plans_per_s"] = benchmark::Counter(static_cast<double>(listed), benchmark::Counter::kIsRate);
}

enum class Query { count, first, best, stream, disassembly };

const char* name_of(Query q) {
    switch (q) {
        case Query::count: return "count";
        case Query::first: return "first";
        case Query::best: return "best";
        case Query::stream: return "stream";
        case Query::disassembly: return "disassembly";
    }
    return "?";
}

// A repair count still running after this long is stopped and not measured: it follows the
// disassembly state by state, and products whose benches are many (long chains: every way of
// cutting each side into runs) have too many states.
constexpr double count_budget_s = 30;

// Repair of one part, from scratch each time: exact counts, the first plan, the best plan
// (time criterion), plans streamed (the first 5000), and the disassembly trees alone counted
// (one TreeCounter pass: the part of the count that needs no enumeration).
void repair(benchmark::State& state, std::string text, PartIndex part, Query q) {
    Loaded l(text, SplitGenerator::fast);
    const CostModel costs(l.feasibility);
    std::size_t plans = 0;
    RepairCounts counts;
    for (auto _ : state) {
        if (q == Query::count) {
            GraphSettings s = l.feasibility.graph_settings();
            s.stop = TerminationCondition(Deadline(std::chrono::duration<double>(count_budget_s)), nullptr);
            s.threads = 2;  // the benches are counted on both cores (as `aoplan replace --count` does)
            l.feasibility.set_graph_settings(s);
        }
        ReplacePart r(l.feasibility, repair_of(PartSet::single(part)));
        switch (q) {
            case Query::count:
                try {
                    counts = r.count();
                } catch (const LimitExceeded&) {
                    state.SkipWithError(fmt::format("not measured: over {:g} s", count_budget_s).c_str());
                    return;
                }
                benchmark::DoNotOptimize(counts.plans.get_mpz_t());
                break;
            case Query::first: benchmark::DoNotOptimize(r.next_plan()); break;
            case Query::best: {
                RepairRanker ranker(r, costs, Criterion::time);
                benchmark::DoNotOptimize(ranker.next());
                break;
            }
            case Query::stream:
                for (std::size_t k = 0; k < 5000 && r.next_plan(); ++k) ++plans;
                break;
            case Query::disassembly: {
                TreeCounter counter(r.disassembly_space());
                counts.disassembly_trees = 1;
                for (NodeId root : r.disassembly_roots()) counts.disassembly_trees *= counter.count(root).trees;
                benchmark::DoNotOptimize(counts.disassembly_trees.get_mpz_t());
                break;
            }
        }
    }
    if (q == Query::count || q == Query::disassembly) state.counters["disassembly_trees"] = counts.disassembly_trees.get_d();
    if (q == Query::count) state.counters["plans"] = counts.plans.get_d();
    if (q == Query::stream) state.counters["plans_per_s"] = benchmark::Counter(static_cast<double>(plans), benchmark::Counter::kIsRate);
    state.counters["peak_MB"] = peak_mb();
}

// The paper baseline must find the engine's trees; a difference stops the whole run.
void check_trees(const Loaded& l, std::size_t trees, const char* who) {
    const Count expected = count_full_graph(l.feasibility, Mode::assembly).trees;
    if (Count(trees) != expected) {
        std::fprintf(stderr, "graph_bench: %s found %zu trees, the engine counts %s\n", who, trees, expected.get_str().c_str());
        std::exit(EXIT_FAILURE);
    }
}

// The literal transcription of SOLVE-ASSEMBLY / SOLVE-TASK: the list of every solution tree of
// the whole product (the list's destruction is not timed).
void paper_solve(benchmark::State& state, std::string text) {
    Loaded l(text, SplitGenerator::fast);
    SinglePartGoals goals;
    const PartSet whole = PartSet::first(l.feasibility.part_count());
    paper::TreeList trees;
    std::size_t calls = 0;
    for (auto _ : state) {
        state.PauseTiming();
        trees.clear();
        state.ResumeTiming();
        paper::SolveAssembly solve(l.feasibility, goals);
        trees = solve.solve_assembly(whole, Mode::assembly);
        calls = solve.calls();
        benchmark::DoNotOptimize(trees.size());
    }
    check_trees(l, trees.size(), "the paper's SOLVE-ASSEMBLY");
    state.counters["trees"] = static_cast<double>(trees.size());
    state.counters["calls"] = static_cast<double>(calls);
    state.counters["peak_MB"] = peak_mb();
}

// The engine's enumeration of every tree (lazy graph, TreeEnumerator).
void engine_enumerate(benchmark::State& state, std::string text) {
    Loaded l(text, SplitGenerator::fast);
    std::size_t trees = 0;
    for (auto _ : state) trees = enumerate_trees(l, static_cast<std::size_t>(-1));
    check_trees(l, trees, "TreeEnumerator");
    state.counters["trees"] = static_cast<double>(trees);
}

void add(const std::string& kind, const std::string& name, const std::string& text, SplitGenerator g,
         void (*f)(benchmark::State&, std::string, SplitGenerator), const std::string& label = "") {
    benchmark::RegisterBenchmark((kind + "/" + name + "/" + (label.empty() ? name_of(g) : label)).c_str(), f, text, g)
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()
        ->UseRealTime();
}

// `count_too`: also the exact repair count (not for long chains: see count_budget_s).
void add_repairs(const std::string& name, const std::string& text, const std::vector<PartIndex>& parts, bool count_too = true) {
    for (PartIndex p : parts)
        for (Query q : {Query::disassembly, Query::count, Query::first, Query::best, Query::stream}) {
            if (q == Query::count && !count_too) continue;
            benchmark::RegisterBenchmark(fmt::format("RepairPart/{}/p{}/{}", name, p, name_of(q)).c_str(), repair, text, p, q)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        }
}

// Faulty parts chosen deterministically: up to `k` parts that have a repair plan, taken from
// p0, p1 and the parts a quarter, half, three quarters of the way and at the end, then from
// the others in index order (on the sparse products most parts cannot be freed at all).
std::vector<PartIndex> faulty_parts(const std::string& text, std::size_t k = 5) {
    const Loaded l(text, SplitGenerator::fast);
    const std::size_t n = l.feasibility.part_count();
    std::vector<PartIndex> order{0, 1, n / 4, n / 2, 3 * n / 4, n - 1};
    for (PartIndex p = 0; p < n; ++p) order.push_back(p);
    std::vector<PartIndex> parts;
    for (PartIndex p : order) {
        if (parts.size() == k) break;
        if (p >= n || std::find(parts.begin(), parts.end(), p) != parts.end()) continue;
        ReplacePart r(l.feasibility, repair_of(PartSet::single(p)));
        if (r.next_plan()) parts.push_back(p);
    }
    std::sort(parts.begin(), parts.end());
    return parts;
}

struct IkeaPiece {
    std::string name;  // Category-name
    std::string text;  // the model file import-meshes writes
    std::size_t parts = 0;
};

// A few IKEA pieces with a full disassembly along the axes (docs/IMPORT.md), imported as
// `aoplan import-meshes DIR` does (default tolerance, six directions). Missing data: none.
std::vector<IkeaPiece> ikea_pieces() {
    namespace fs = std::filesystem;
    const char* env = std::getenv("AOPLAN_IKEA_DIR");
    const fs::path dir = env && *env ? fs::path(env) : fs::path(AOPLAN_IKEA_DIR);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        std::fprintf(stderr, "graph_bench: no IKEA models at %s (set AOPLAN_IKEA_DIR); their rows are skipped\n", dir.c_str());
        return {};
    }
    std::vector<IkeaPiece> pieces;
    for (const char* piece : {"Desk/fredrik", "Table/klingsbo_1", "Chair/agam", "Chair/ragrund", "Table/tornviken"}) {
        const fs::path path = dir / piece;
        if (!fs::is_directory(path, ec)) {
            std::fprintf(stderr, "graph_bench: %s missing, skipped\n", path.c_str());
            continue;
        }
        try {
            import::MeshImportOptions options;
            options.name = path.filename().string();
            const import::MeshImport imported = import::import_mesh_files(import::mesh_files({path.string()}), options);
            IkeaPiece p{std::string(piece), import::model_text(imported.model), imported.model.part_count()};
            std::replace(p.name.begin(), p.name.end(), '/', '-');
            const Loaded l(p.text, SplitGenerator::fast);
            if (count_full_graph(l.feasibility, Mode::disassembly).trees == 0) {
                std::fprintf(stderr, "graph_bench: %s has no full disassembly, skipped\n", piece);
                continue;
            }
            pieces.push_back(std::move(p));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "graph_bench: %s not imported (%s), skipped\n", piece, e.what());
        }
    }
    return pieces;
}

void add_threaded(const std::string& name, const std::string& text) {
    for (std::size_t threads : {1, 2})
        benchmark::RegisterBenchmark(fmt::format("Threads/{}/count-{}", name, threads).c_str(), threaded, text, threads)
            ->Unit(benchmark::kMillisecond)
            ->MeasureProcessCPUTime()
            ->UseRealTime()
            // With --benchmark_repetitions: on a shared machine the least time is the one least disturbed.
            ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

// The same product clamped by p0 with gravity -z (DESIGN §11): what stability costs.
std::string with_gravity(const std::string& text) { return R"({"gravity": "-z", "fixture": "p0", )" + text.substr(1); }

// The product with every contact also an attachment (none permanent): every connected set then
// stands under gravity, so the graph is the plain one and the ratio is the stability test's own
// cost, with nothing pruned to pay for it.
std::string glued(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    nlohmann::json& attachments = j["attachments"];
    std::size_t k = 0;
    for (const auto& c : j["contacts"]) attachments.push_back({{"id", fmt::format("glue{}", k++)}, {"parts", c["parts"]}});
    return j.dump();
}

void add_setup(const std::string& name, const std::string& text, bool build_too) {
    for (bool gravity : {false, true}) {
        const std::string label = gravity ? "gravity" : "plain";
        const std::string t = gravity ? with_gravity(text) : text;
        add("Setup", name, t, SplitGenerator::fast, count, "count-" + label);
        if (build_too) add("Setup", name, t, SplitGenerator::fast, build, "build-" + label);
    }
}

void register_all() {
    // Gravity prunes: a part must stand on the one below it, or be held.
    add_setup("layered4x4-on-base", layered_on_base(4, 4), true);
    add_setup("layered5x4-on-base", layered_on_base(5, 4), true);
    add_setup("random40", random_sparse(40, 40), true);
    // Gravity prunes nothing (every contact glued): the stability test's own cost.
    add_setup("layered5x4-glued", glued(layered(5, 4)), true);
    add_setup("random40-glued", glued(random_sparse(40, 40)), true);
    add_setup("grid4x4-glued", glued(grid(4, 4)), true);
    add_setup("chain100-glued", glued(chain(100)), true);
    add_setup("complete14-glued", glued(complete(14)), true);
    for (std::size_t n : {14, 16, 18}) add_threaded(fmt::format("complete{}", n), complete(n));
    for (std::size_t n : {12, 14, 16})
        benchmark::RegisterBenchmark(fmt::format("Bound/complete{}", n).c_str(), bound, n)->Unit(benchmark::kMillisecond)->UseRealTime();
    add_threaded("grid5x5", grid(5, 5));
    for (std::size_t n : {40, 50, 60}) add_threaded(fmt::format("random{}", n), random_sparse(n, n));
    add_threaded("chain200", chain(200));
    struct Product {
        std::string name;
        std::string text;
        bool naive;            // the subset loop is affordable
        bool build;            // materialising the graph is affordable
        bool connected = true; // the connected growth is affordable
    };
    std::vector<Product> products;
    for (std::size_t n : {10, 12, 14, 16}) products.push_back({fmt::format("complete{}", n), complete(n), n <= 14, n <= 14});
    products.push_back({"complete18", complete(18), false, false, false});
    for (std::size_t n : {20, 50, 100, 150, 200})
        products.push_back({fmt::format("chain{}", n), chain(n), n <= 20, true, n <= 100});
    for (std::size_t n : {10, 14, 18, 20}) products.push_back({fmt::format("star{}", n), star(n), n <= 14, n <= 18, n <= 18});
    for (std::size_t k : {3, 4, 5}) products.push_back({fmt::format("grid{}x{}", k, k), grid(k, k), k <= 4, k <= 4, k <= 4});
    for (std::size_t n : {20, 30, 40, 50, 60})
        products.push_back({fmt::format("random{}", n), random_sparse(n, n), false, n <= 40, n != 50});
    products.push_back({"layered4x4", layered(4, 4), true, true});
    products.push_back({"layered5x4", layered(5, 4), false, true});
    for (const IkeaPiece& p : ikea_pieces()) products.push_back({"ikea-" + p.name, p.text, true, true});
    for (const Product& p : products) {
        add("Count", p.name, p.text, SplitGenerator::fast, count);
        if (p.connected) add("Count", p.name, p.text, SplitGenerator::connected, count);
        if (p.naive) add("Count", p.name, p.text, SplitGenerator::naive, count);
        if (p.build) {
            add("Build", p.name, p.text, SplitGenerator::fast, build);
            if (p.connected) add("Build", p.name, p.text, SplitGenerator::connected, build);
        }
        if (p.name.starts_with("ikea-")) {
            add_repairs(p.name, p.text, faulty_parts(p.text));
        }
    }
    for (const char* name : {"complete10", "grid4x4"}) {
        const std::string text = std::string(name) == "complete10" ? complete(10) : grid(4, 4);
        benchmark::RegisterBenchmark((std::string("Stream/") + name).c_str(), stream, text)->Unit(benchmark::kMillisecond);
    }
    struct Repair {
        std::string name, text;
    };
    for (const Repair& r : {Repair{"complete7", complete(7)}, Repair{"grid3x3", grid(3, 3)}, Repair{"chain12", chain(12)},
                            Repair{"layered3x3", layered(3, 3)}}) {
        for (Query q : {Query::count, Query::first, Query::best, Query::stream})
            benchmark::RegisterBenchmark((std::string("Repair/") + r.name + "/" + name_of(q)).c_str(), repair, r.text, PartIndex{1}, q)
                ->Unit(benchmark::kMillisecond);
    }
    // Repair of several faulty parts: random sparse products, long chains, stars.
    for (std::size_t n : {20, 30, 40, 50, 60}) {
        const std::string text = random_sparse(n, n);
        add_repairs(fmt::format("random{}", n), text, faulty_parts(text));
    }
    for (std::size_t n : {100, 150, 200}) add_repairs(fmt::format("chain{}", n), chain(n), faulty_parts(chain(n), 3), false);
    for (std::size_t n : {10, 14}) add_repairs(fmt::format("star{}", n), star(n), faulty_parts(star(n), 3));

    // The paper's SOLVE-ASSEMBLY, transcribed literally, against the engine.
    struct Small {
        std::string name, text;
    };
    std::vector<Small> small;
    for (std::size_t n : {6, 7, 8}) small.push_back({fmt::format("complete{}", n), complete(n)});
    for (std::size_t n : {8, 10, 12}) small.push_back({fmt::format("chain{}", n), chain(n)});
    for (std::size_t n : {10, 12, 14}) {
        // Many of random_sparse's small products have no tree at all, and some too many for the
        // paper's lists (random_sparse(14, 14): 1.1 million trees, 34 s, 4.4 GB): the first seed
        // from n on whose product has 100 to 100,000 trees.
        for (std::uint64_t seed = n; seed < n + 1000; ++seed) {
            std::string text = random_sparse(n, seed);
            const Count trees = count_full_graph(Loaded(text, SplitGenerator::fast).feasibility, Mode::assembly).trees;
            if (trees >= 100 && trees <= 100000) {
                small.push_back({fmt::format("random{}s{}", n, seed), std::move(text)});
                break;
            }
        }
    }
    small.push_back({"grid3x3", grid(3, 3)});
    for (const Small& s : small) {
        benchmark::RegisterBenchmark(("Paper/" + s.name + "/paper").c_str(), paper_solve, s.text)->Unit(benchmark::kMillisecond)->UseRealTime();
        add("Paper", s.name, s.text, SplitGenerator::fast, count, "count");
        add("Paper", s.name, s.text, SplitGenerator::fast, build, "build");
        benchmark::RegisterBenchmark(("Paper/" + s.name + "/enumerate").c_str(), engine_enumerate, s.text)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
