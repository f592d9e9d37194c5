// Best and k-best plans (docs/BEST_PLANS.md) against the baseline of enumerating every plan and
// taking the least, in the same process. Products: complete products of n parts (every split
// feasible, the hardest case for repair) with deterministic task times, and the satellite.

#include <benchmark/benchmark.h>

#include <limits>
#include <string>

#include <fmt/format.h>

#include "aoplan/io/model_loader.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/sequence_search.hpp"

namespace {

using namespace aoplan;

// Complete product of n parts, each pair screwed together with a screw whose times and tool
// depend on the pair, so that criteria disagree.
std::string complete_with_times(std::size_t n) {
    std::string parts, contacts, attachments;
    for (std::size_t i = 0; i < n; ++i) parts += fmt::format("{}{{\"id\": \"p{}\"}}", i ? ", " : "", i);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j, ++k) {
            contacts += fmt::format("{}{{\"parts\": [\"p{}\", \"p{}\"]}}", k ? ", " : "", i, j);
            attachments += fmt::format(
                "{}{{\"id\": \"s{}\", \"parts\": [\"p{}\", \"p{}\"], \"requires\": {{\"disassembly\": {{\"tools\": [\"t{}\"]}}}}, "
                "\"time\": {{\"disassembly\": {}, \"assembly\": {}}}}}",
                k ? ", " : "", k, i, j, (i + j) % 3, (i * 7 + j * 3) % 5, (i * 3 + j * 5) % 4);
        }
    return fmt::format(
        R"({{"parts": [{}], "contacts": [{}], "attachments": [{}], "costs": {{"replace": 10, "tool_change": 3, "direction_change": 1}}}})",
        parts, contacts, attachments);
}

struct Product {
    explicit Product(std::size_t n) : model(parse_model(complete_with_times(n), "bench")), feasibility(model, std::nullopt), costs(feasibility) {}
    Model model;
    Feasibility feasibility;
    CostModel costs;
};

Criterion criterion_of(std::int64_t c) { return static_cast<Criterion>(c); }

// The baseline: every plan, costed, the least kept.
void BM_EnumerateAllAndMin(benchmark::State& state) {
    const Product p(static_cast<std::size_t>(state.range(0)));
    const Criterion c = criterion_of(state.range(1));
    std::size_t plans = 0;
    double best = 0;
    for (auto _ : state) {
        ReplacePart repair(p.feasibility, repair_of(PartSet::single(0)));
        best = std::numeric_limits<double>::infinity();
        plans = 0;
        while (auto plan = repair.next_plan()) {
            ++plans;
            best = std::min(best, evaluate(*plan, c, p.costs).total);
        }
        benchmark::DoNotOptimize(best);
    }
    state.counters["plans"] = static_cast<double>(plans);
    state.counters["best"] = best;
    state.SetLabel(to_string(c));
}

void BM_Best(benchmark::State& state) {
    const Product p(static_cast<std::size_t>(state.range(0)));
    const Criterion c = criterion_of(state.range(1));
    const std::size_t k = static_cast<std::size_t>(state.range(2));
    double last = 0;
    for (auto _ : state) {
        ReplacePart repair(p.feasibility, repair_of(PartSet::single(0)));
        if (c == Criterion::changes) {
            const auto r = best_repair_sequences(repair, p.costs, k, Deadline());
            last = r.plans.back().cost.total;
        } else {
            RepairRanker ranker(repair, p.costs, c);
            for (std::size_t i = 0; i < k; ++i) last = ranker.next()->cost.total;
        }
        benchmark::DoNotOptimize(last);
    }
    state.counters["kth_cost"] = last;
    state.SetLabel(fmt::format("{} k={}", to_string(c), k));
}

void criteria(benchmark::internal::Benchmark* b, bool with_k) {
    for (std::int64_t n : {5, 6})
        for (std::int64_t c = 0; c < 4; ++c) {
            if (with_k) {
                b->Args({n, c, 1});
                if (c != 3 || n < 6) b->Args({n, c, 10});  // top 10 under changes on 6 parts: see PERFORMANCE.md
            } else {
                b->Args({n, c});
            }
        }
}

BENCHMARK(BM_EnumerateAllAndMin)->Apply([](auto* b) { criteria(b, false); })->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Best)->Apply([](auto* b) { criteria(b, true); })->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
