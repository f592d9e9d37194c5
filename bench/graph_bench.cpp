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

#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "aoplan/and_or_graph.hpp"
#include "aoplan/cost_model.hpp"
#include "aoplan/feasibility.hpp"
#include "aoplan/graph_counter.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair_ranker.hpp"
#include "aoplan/replace_part.hpp"
#include "aoplan/search_space.hpp"
#include "aoplan/tree_counter.hpp"
#include "aoplan/tree_enumerator.hpp"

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

// Counting without materialising (what `aoplan count` does).
void count(benchmark::State& state, std::string text, SplitGenerator g) {
    Loaded l(text, g);
    GraphCounts c;
    for (auto _ : state) {
        c = count_full_graph(l.feasibility, Mode::assembly);
        benchmark::DoNotOptimize(c.trees.get_mpz_t());
    }
    state.counters["nodes"] = static_cast<double>(c.nodes);
    state.counters["hyperarcs"] = static_cast<double>(c.hyperarcs);
    state.counters["ns_per_arc"] =
        benchmark::Counter(static_cast<double>(c.hyperarcs) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["peak_MB"] = peak_mb();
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

// Full plans streamed: plans per second (the first 20000).
void stream(benchmark::State& state, std::string text) {
    Loaded l(text, SplitGenerator::fast);
    std::size_t listed = 0;
    for (auto _ : state) {
        AndOrGraph graph(l.feasibility, Mode::assembly);
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        TreeEnumerator trees(space, graph.root());
        for (std::size_t k = 0; k < 20000 && trees.next(); ++k) ++listed;
    }
    state.counters["plans_per_s"] = benchmark::Counter(static_cast<double>(listed), benchmark::Counter::kIsRate);
}

enum class Query { count, first, best, stream };

// Repair of part p1: exact counts, the first plan, the best plan (time criterion), and plans
// streamed (the first 5000).
void repair(benchmark::State& state, std::string text, Query q) {
    Loaded l(text, SplitGenerator::fast);
    const CostModel costs(l.feasibility);
    std::size_t plans = 0;
    for (auto _ : state) {
        ReplacePart r(l.feasibility, repair_of(PartSet::single(1)));
        switch (q) {
            case Query::count: benchmark::DoNotOptimize(r.count().plans.get_mpz_t()); break;
            case Query::first: benchmark::DoNotOptimize(r.next_plan()); break;
            case Query::best: {
                RepairRanker ranker(r, costs, Criterion::time);
                benchmark::DoNotOptimize(ranker.next());
                break;
            }
            case Query::stream:
                for (std::size_t k = 0; k < 5000 && r.next_plan(); ++k) ++plans;
                break;
        }
    }
    if (q == Query::stream) state.counters["plans_per_s"] = benchmark::Counter(static_cast<double>(plans), benchmark::Counter::kIsRate);
}

void add(const std::string& kind, const std::string& name, const std::string& text, SplitGenerator g,
         void (*f)(benchmark::State&, std::string, SplitGenerator)) {
    benchmark::RegisterBenchmark((kind + "/" + name + "/" + name_of(g)).c_str(), f, text, g)
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()
        ->UseRealTime();
}

void register_all() {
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
    for (std::size_t n : {20, 50, 100, 200}) products.push_back({fmt::format("chain{}", n), chain(n), n <= 20, n <= 100, n <= 100});
    for (std::size_t n : {10, 14, 18}) products.push_back({fmt::format("star{}", n), star(n), n <= 14, n <= 14});
    for (std::size_t k : {3, 4, 5}) products.push_back({fmt::format("grid{}x{}", k, k), grid(k, k), k <= 4, k <= 4, k <= 4});
    for (std::size_t n : {20, 40, 60}) products.push_back({fmt::format("random{}", n), random_sparse(n, n), false, n <= 40});
    products.push_back({"layered4x4", layered(4, 4), true, true});
    products.push_back({"layered5x4", layered(5, 4), false, true});
    for (const Product& p : products) {
        add("Count", p.name, p.text, SplitGenerator::fast, count);
        if (p.connected) add("Count", p.name, p.text, SplitGenerator::connected, count);
        if (p.naive) add("Count", p.name, p.text, SplitGenerator::naive, count);
        if (p.build) {
            add("Build", p.name, p.text, SplitGenerator::fast, build);
            add("Build", p.name, p.text, SplitGenerator::connected, build);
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
        for (auto [q, label] : {std::pair{Query::count, "count"}, std::pair{Query::first, "first"}, std::pair{Query::best, "best"},
                                std::pair{Query::stream, "stream"}})
            benchmark::RegisterBenchmark((std::string("Repair/") + r.name + "/" + label).c_str(), repair, r.text, q)
                ->Unit(benchmark::kMillisecond);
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
