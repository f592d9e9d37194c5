// Best and k-best plans against brute force (tests/reference/cost_reference.hpp: every plan
// listed and costed directly, every order and direction tried for `changes`), on small random
// products with random times, tools and directions: the best cost is the minimum, and --top K
// gives the K smallest costs (as a multiset), for every criterion.

#include <algorithm>

#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/sequence_search.hpp"
#include "aoplan/search/tree_ranker.hpp"
#include "reference/brute_force.hpp"
#include "reference/cost_reference.hpp"
#include "reference/random_model.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

namespace ref = reference;

constexpr std::uint64_t kProducts = testing::scaled(150);
constexpr std::size_t kTop = 4;
constexpr std::size_t kMaxPlans = 400;  // brute force costs each plan's orders; keep it small

ref::Criterion reference_criterion(Criterion c) {
    switch (c) {
        case Criterion::tasks: return ref::Criterion::tasks;
        case Criterion::time: return ref::Criterion::time;
        case Criterion::makespan: return ref::Criterion::makespan;
        case Criterion::changes: return ref::Criterion::changes;
    }
    return ref::Criterion::time;
}

std::vector<double> smallest(std::vector<double> v, std::size_t k) {
    std::sort(v.begin(), v.end());
    if (v.size() > k) v.resize(k);
    return v;
}

void expect_costs(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << "rank " << i;
}

constexpr Criterion kCriteria[] = {Criterion::tasks, Criterion::time, Criterion::makespan, Criterion::changes};

// With `physical`, DESIGN §11 too: gravity, a fixture (which decides the moving side, and so
// the `changes` costs) and covers.
ref::RandomModelOptions with_costs(bool physical) {
    ref::RandomModelOptions o;
    o.max_parts = 6;
    o.costs = true;
    if (physical) {
        o.gravity_probability = 0.85;
        o.fixture_probability = 0.8;
        o.cover_probability = 0.3;
        o.free_probability = 0.75;
    }
    return o;
}

class BestPlansVsReference : public ::testing::TestWithParam<bool> {};

TEST_P(BestPlansVsReference, FullPlans) {
    std::size_t compared = 0;
    for (std::uint64_t seed = 0; seed < kProducts; ++seed) {
        const std::string text = ref::random_model_json(seed, with_costs(GetParam()));
        const Model model = parse_model(text, "random.json");
        const Feasibility f(model, model.resources);
        const CostModel costs(f);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            if (ref::full_counts(model, mode, model.resources).trees > kMaxPlans) continue;
            for (Criterion c : kCriteria) {
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << to_string(mode) << " " << to_string(c)
                                                << "\n" << text);
                const auto want = smallest(ref::all_plan_costs(model, mode, model.resources, reference_criterion(c)), kTop);
                std::vector<double> got;
                if (c == Criterion::changes) {
                    const auto best = best_assembly_sequences(f, mode, costs, 1, Deadline());
                    const auto top = best_assembly_sequences(f, mode, costs, kTop, Deadline());
                    if (!best.plans.empty()) {
                        EXPECT_NEAR(best.plans[0].cost.total, top.plans.at(0).cost.total, 1e-9);
                    }
                    for (const auto& p : top.plans) got.push_back(p.cost.total);
                } else {
                    AndOrGraph graph(f, mode);
                    SinglePartGoals goals;
                    SearchSpace space(graph, goals);
                    TreeRanker ranker(space, [&](const PartSet& a, const PartSet& b) { return costs.task_weight(a, b, mode, c); },
                                      c == Criterion::makespan ? Combine::max : Combine::sum);
                    for (std::size_t k = 0; k < kTop && ranker.cost(graph.root(), k); ++k) {
                        got.push_back(*ranker.cost(graph.root(), k));
                        const AssemblyPlan plan{mode, task_steps(ranker.tree(graph.root(), k), graph)};
                        EXPECT_NEAR(evaluate(plan, c, costs).total, got.back(), 1e-9);
                    }
                }
                expect_costs(got, want);
                compared += want.empty() ? 0 : 1;
            }
        }
    }
    EXPECT_GT(compared, kProducts);
}

TEST_P(BestPlansVsReference, RepairPlans) {
    std::size_t compared = 0;
    for (std::uint64_t seed = 0; seed < kProducts; ++seed) {
        const std::string text = ref::random_model_json(seed, with_costs(GetParam()));
        const Model model = parse_model(text, "random.json");
        const Feasibility f(model, model.resources);
        const CostModel costs(f);
        for (PartIndex part = 0; part < model.part_count(); ++part) {
            const bool modules = (seed + part) % 2 == 0;
            if (ref::repair_counts(model, part, 0, modules, model.resources).plans > kMaxPlans) continue;
            for (Criterion c : kCriteria) {
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " part p" << part << (modules ? " --modules " : " ")
                                                << to_string(c) << "\n" << text);
                const auto want = smallest(
                    ref::all_plan_costs(model, part, 0, modules, model.resources, reference_criterion(c)), kTop);
                std::vector<double> got;
                ReplacePart repair(f, repair_of(PartSet::single(part), modules));
                if (c == Criterion::changes) {
                    const auto best = best_repair_sequences(repair, costs, 1, Deadline());
                    ReplacePart again(f, repair_of(PartSet::single(part), modules));
                    const auto top = best_repair_sequences(again, costs, kTop, Deadline());
                    for (const auto& p : top.plans) got.push_back(p.cost.total);
                    if (!want.empty()) {
                        ASSERT_EQ(best.plans.size(), 1u);
                        EXPECT_NEAR(best.plans[0].cost.total, want[0], 1e-9);
                    }
                } else {
                    RepairRanker ranker(repair, costs, c);
                    while (got.size() < kTop) {
                        auto p = ranker.next();
                        if (!p) break;
                        got.push_back(p->cost.total);
                    }
                }
                expect_costs(got, want);
                compared += want.empty() ? 0 : 1;
            }
        }
    }
    EXPECT_GT(compared, kProducts);
}

TEST_P(BestPlansVsReference, SeveralFaultyParts) {
    std::size_t compared = 0;
    for (std::uint64_t seed = 0; seed < kProducts; ++seed) {
        const std::string text = ref::random_model_json(seed, with_costs(GetParam()));
        const Model model = parse_model(text, "random.json");
        if (model.part_count() < 3) continue;
        const Feasibility f(model, model.resources);
        const CostModel costs(f);
        const PartSet faulty = PartSet::single(0) | PartSet::single(model.part_count() - 1);
        const ref::FaultyParts mask{ref::to_mask(faulty)};
        for (bool modules : {false, true}) {
            if (ref::repair_counts(model, mask, 0, modules, model.resources).plans > kMaxPlans) continue;
            for (Criterion c : {Criterion::time, Criterion::makespan}) {
                SCOPED_TRACE(::testing::Message() << "seed " << seed << (modules ? " --modules " : " ") << to_string(c)
                                                << "\n" << text);
                const auto want = smallest(
                    ref::all_plan_costs(model, mask, 0, modules, model.resources, reference_criterion(c)), kTop);
                ReplacePart repair(f, repair_of(faulty, modules));
                RepairRanker ranker(repair, costs, c);
                std::vector<double> got;
                while (got.size() < kTop) {
                    auto p = ranker.next();
                    if (!p) break;
                    got.push_back(p->cost.total);
                }
                expect_costs(got, want);
                compared += want.empty() ? 0 : 1;
            }
        }
    }
    EXPECT_GT(compared, kProducts / 3);
}

// DESIGN §4: module goals are optional, so stocking more spares never removes a plan nor raises
// the best cost. Each product's repairs with modules, with and without one more spared part.
TEST(BestPlansMonotone, MoreSparesNeverMakeTheBestPlanWorse) {
    constexpr std::uint64_t products = 150;  // not scaled down under the sanitizers: a second each
    std::size_t compared = 0, cheaper = 0;
    for (std::uint64_t seed = 0; seed < products; ++seed) {
        const std::string text = ref::random_model_json(seed, with_costs(seed % 2 == 1));
        const Model model = parse_model(text, "random.json");
        const Feasibility f(model, model.resources);
        const CostModel costs(f);
        const std::size_t n = model.part_count();
        for (PartIndex part = 0; part < n; ++part) {
            const PartIndex more = (part + 1) % n;
            ReplacePart fewer(f, repair_of(PartSet::single(part), true));
            ReplacePart extra(f, repair_of(PartSet::single(part), true, PartSet::single(more)));
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " part p" << part << " spare p" << more << "\n" << text);
            EXPECT_GE(extra.count().plans, fewer.count().plans);
            auto a = RepairRanker(fewer, costs, Criterion::time).next();
            auto b = RepairRanker(extra, costs, Criterion::time).next();
            if (!a) continue;
            ASSERT_TRUE(b.has_value());
            EXPECT_LE(b->cost.total, a->cost.total + 1e-9);
            ++compared;
            cheaper += b->cost.total < a->cost.total - 1e-9 ? 1 : 0;
        }
    }
    EXPECT_GT(compared, products);
    EXPECT_GT(cheaper, 0u);  // a spare can help
}

INSTANTIATE_TEST_SUITE_P(Setups, BestPlansVsReference, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "UnderGravity" : "Plain"; });

}  // namespace
}  // namespace aoplan
