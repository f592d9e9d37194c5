// The replan of `bench/service_bench.py` (latency) without HTTP and JSON: a RepairSession of
// one faulty part, the plan's first next task done, then the attachment released by the plan's
// first releasing disassembly task seized; the seized event's RepairSession::apply is timed.
// Beside it, in the same process and taking turns, the same state replanned afresh as `aoplan
// replan --state S --best` does (the model compiled, every graph built), and the two plans'
// costs compared (the run stops if they differ). docs/PERFORMANCE.md, "Service".
//
//   replan_bench [MODEL [PART [RUNS [fresh]]]]   default examples/sparse40.json p30 200
//
// Under `valgrind --tool=callgrind --instr-atstart=no` only the seized events' apply are
// counted (CALLGRIND_START_INSTRUMENTATION around them), one per run; with `fresh`, only the
// fresh replans.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include <fmt/format.h>

#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/plan_ranking.hpp"
#include "aoplan/repair/repair_session.hpp"
#include "aoplan/repair/repair_state.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// The best cost of a fresh replan of the state (what `replan --state --best` computes).
double fresh_cost(const aoplan::Model& model, const aoplan::RepairState& state, aoplan::Criterion criterion) {
    using namespace aoplan;
    const Model now = model_now(model, state);
    Feasibility feasibility(now, resources_now(model.resources, state));
    forbid_failed(feasibility, state);
    ReplacePart repair(feasibility, request_from(state, {}, false));
    const CostModel costs(feasibility);
    const RepairPlanRanking ranking = rank_repair_plans(repair, costs, criterion, 1, Deadline(), 0);
    return ranking.plans.empty() ? -1.0 : ranking.plans.front().cost.total;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace aoplan;
    const std::string path = argc > 1 ? argv[1] : std::string(AOPLAN_EXAMPLES_DIR) + "/sparse40.json";
    const std::string part = argc > 2 ? argv[2] : "p30";
    const int runs = argc > 3 ? std::atoi(argv[3]) : 200;
    const bool count_fresh = argc > 4 && std::string(argv[4]) == "fresh";
    const auto model = std::make_shared<const Model>(load_model(path));
    const auto faulty = model->find_part(part);
    if (!faulty) {
        std::fprintf(stderr, "replan_bench: %s: no part %s\n", path.c_str(), part.c_str());
        return 2;
    }
    RepairSetup setup;
    setup.faulty.insert(*faulty);
    std::vector<double> warm, fresh;
    for (int run = 0; run < runs; ++run) {
        RepairSession session(model, setup);
        RepairEvent done;
        const TaskStep first = session.next().tasks.at(0);
        done.done = BenchTask{first.details.moving, first.details.fixed, first.details.mode};
        session.apply(done);
        RepairEvent seized;
        for (const TaskStep& s : session.outcome().best->plan.disassembly)
            if (!s.details.attachments.empty()) {
                seized.seized = {s.details.attachments.front()};
                break;
            }
        auto t = Clock::now();
        if (!count_fresh) CALLGRIND_START_INSTRUMENTATION;
        session.apply(seized);
        if (!count_fresh) CALLGRIND_STOP_INSTRUMENTATION;
        warm.push_back(ms_since(t));
        if (!session.replanned()) {
            std::fprintf(stderr, "replan_bench: the seizure did not replan\n");
            return 1;
        }
        t = Clock::now();
        if (count_fresh) CALLGRIND_START_INSTRUMENTATION;
        const double cost = fresh_cost(*model, session.state(), setup.criterion);
        if (count_fresh) CALLGRIND_STOP_INSTRUMENTATION;
        fresh.push_back(ms_since(t));
        const double kept = session.outcome().best ? session.outcome().best->cost.total : -1.0;
        if (cost != kept) {
            std::fprintf(stderr, "replan_bench: the session's plan costs %g, a fresh replan's %g\n", kept, cost);
            return 1;
        }
    }
    fmt::print("replan after seized, {} {}, {} runs: session p50 {:.3f} ms p99 {:.3f} ms; fresh replan p50 {:.3f} ms p99 {:.3f} ms; "
               "ratio at the median {:.2f}x\n",
               path.substr(path.find_last_of('/') + 1), part, runs, quantile(warm, 0.5), quantile(warm, 0.99),
               quantile(fresh, 0.5), quantile(fresh, 0.99), quantile(fresh, 0.5) / quantile(warm, 0.5));
    return 0;
}
