// RepairSession (the warm repair behind `aoplan serve`): a plan it keeps is a best plan from where
// the work stands, checked against a fresh replan of the same state read back from its JSON (the
// path of `aoplan replan --state`); a plan it makes on its kept, narrowed graphs is the very plan
// of that fresh replan; a refused event changes nothing; events survive their JSON.

#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/session_json.hpp"
#include "aoplan/io/state_loader.hpp"
#include "aoplan/repair/plan_ranking.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/repair_session.hpp"
#include "aoplan/repair/repair_state.hpp"
#include "reference/random_model.hpp"

namespace aoplan {
namespace {

std::shared_ptr<const Model> example(const char* name) {
    return std::make_shared<const Model>(load_model(std::string(AOPLAN_EXAMPLES_DIR) + "/" + name));
}

// The best cost from the state, computed afresh: the state written as JSON and read back, as
// `replan --state` reads it; nullopt when there is no plan.
std::optional<double> fresh_best(const Model& model, const RepairState& state, Criterion criterion) {
    const RepairState read = parse_state(to_json(model, state).dump(), "state.json", model);
    const Model now = model_now(model, read);
    Feasibility feasibility(now, resources_now(model.resources, read));
    forbid_failed(feasibility, read);
    ReplacePart repair(feasibility, request_from(read, {}, false));
    const CostModel costs(feasibility);
    RepairRanker ranker(repair, costs, criterion);
    auto best = ranker.next();
    if (!best) return std::nullopt;
    return best->cost.total;
}

// What `aoplan replan --state S --best --json` answers for the session's state, computed as the
// command line does (the state read back from its JSON, the model compiled for it, every graph
// built afresh): the keys of the session's JSON that say the plan.
nlohmann::json fresh_answer(const Model& model, const RepairSession& session) {
    const RepairState read = parse_state(to_json(model, session.state()).dump(), "state.json", model);
    const Model now = model_now(model, read);
    Feasibility feasibility(now, resources_now(session.setup().resources ? session.setup().resources : model.resources, read));
    forbid_failed(feasibility, read);
    ReplacePart repair(feasibility, request_from(read, {}, session.setup().use_modules));
    const CostModel costs(feasibility);
    RepairPlanRanking ranking = rank_repair_plans(repair, costs, session.setup().criterion, 1, Deadline(), 0);
    nlohmann::json doc = nlohmann::json::object();
    if (ranking.plans.empty()) {
        doc["plan"] = nullptr;
        std::string reason = no_repair_plan_reason(now, read.faulty, repair);
        while (!reason.empty() && reason.back() == '\n') reason.pop_back();
        doc["reason"] = reason;
    } else {
        doc["cost"] = ranking.plans.front().cost.total;
        doc["breakdown"] = to_json(ranking.plans.front().cost);
        doc["plan"] = to_json(model, ranking.plans.front().plan);
    }
    return doc;
}

nlohmann::json answer_of(const RepairSession& session) {
    const nlohmann::json all = to_json(session);
    nlohmann::json doc = nlohmann::json::object();
    for (const char* key : {"cost", "breakdown", "plan", "reason"})
        if (all.contains(key)) doc[key] = all[key];
    return doc;
}

BenchTask task_of(const TaskStep& s) { return {s.details.moving, s.details.fixed, s.details.mode}; }

TEST(RepairSession, AKeptPlanIsABestPlanFromWhereTheWorkStands) {
    for (const char* name : {"satellite.json", "sparse40.json"}) {
        const auto model = example(name);
        for (Criterion c : {Criterion::time, Criterion::tasks}) {
            for (PartIndex p = 0; p < model->part_count(); p += 3) {
                RepairSetup setup;
                setup.faulty.insert(p);
                setup.criterion = c;
                RepairSession session(model, setup);
                for (int step = 0; step < 40 && session.outcome().best && !session.complete(); ++step) {
                    const NextTasks next = session.next();
                    RepairEvent e;
                    if (!next.tasks.empty()) {
                        e.done = task_of(next.tasks.front());
                    } else {
                        ASSERT_FALSE(next.replacements.empty());
                        e.replacements_done = true;
                        for (const Replacement& r : next.replacements) e.replaced_pieces.push_back(r.piece);
                    }
                    const double before = session.outcome().best->cost.total;
                    session.apply(e);
                    ASSERT_FALSE(session.replanned()) << "a task of the plan done keeps it under an additive criterion";
                    ASSERT_TRUE(session.outcome().best);
                    const auto fresh = fresh_best(*model, session.state(), c);
                    ASSERT_TRUE(fresh) << name << " part " << p;
                    EXPECT_DOUBLE_EQ(session.outcome().best->cost.total, *fresh) << name << " part " << p << " step " << step;
                    EXPECT_LE(session.outcome().best->cost.total, before);
                }
            }
        }
    }
}

// A random task on the bench as it lies, with two disjoint non-empty sides (as the event parser
// lets through): a split of a piece before the replacements, a join of two pieces after; often
// no task now (the session must refuse it). Nothing when the bench has no such task shape.
std::optional<BenchTask> random_task(const RepairSession& session, std::mt19937_64& rng) {
    std::vector<PartSet> bench = session.state().bench;
    if (bench.empty()) bench.push_back(session.model().all_parts());
    BenchTask t;
    if (!session.state().replaced) {
        const PartSet piece = bench[rng() % bench.size()];
        if (piece.size() < 2) return std::nullopt;
        piece.for_each([&](PartIndex p) { (rng() % 2 ? t.moving : t.fixed).insert(p); });
        if (t.moving.empty() || t.fixed.empty()) {
            t.moving = PartSet::single(piece.lowest());
            t.fixed = piece - t.moving;
        }
        t.mode = Mode::disassembly;
    } else {
        if (bench.size() < 2) return std::nullopt;
        const std::size_t a = rng() % bench.size();
        const std::size_t b = (a + 1 + rng() % (bench.size() - 1)) % bench.size();
        t.moving = bench[a];
        t.fixed = bench[b];
        t.mode = Mode::assembly;
    }
    return t;
}

// Random walks of repairs on many small random products (fixed seeds): tasks of the plan done,
// other tasks done, tasks failed, attachments seized, tools lost, in random order. After every
// event the session takes, a plan it made anew (on the disassembly graph it kept and narrowed)
// must be the very plan of a fresh replan of its state, and a plan it kept must cost what a best
// plan from there costs. An event it refuses must leave it as it was.
TEST(RepairSession, WarmReplansAreTheFreshReplansOfTheirState) {
    reference::RandomModelOptions o;
    o.min_parts = 3;
    o.max_parts = 7;
    o.costs = true;
    o.resources_probability = 0.7;
    o.gravity_probability = 0.2;
    o.cover_probability = 0.2;
    o.consumable_probability = 0.15;
    o.stock_probability = 0.2;
    std::size_t replans = 0, narrowed = 0, refused = 0;
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
        const auto model = std::make_shared<const Model>(parse_model(reference::random_model_json(seed, o), "random.json"));
        std::mt19937_64 rng(seed);
        RepairSetup setup;
        setup.faulty.insert(static_cast<PartIndex>(rng() % model->part_count()));
        if (rng() % 4 == 0) setup.faulty.insert(static_cast<PartIndex>(rng() % model->part_count()));
        const Criterion criteria[] = {Criterion::time, Criterion::tasks, Criterion::makespan, Criterion::changes};
        setup.criterion = criteria[rng() % 4];
        setup.use_modules = rng() % 3 == 0;
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", criterion " << to_string(setup.criterion));
        RepairSession session(model, setup);
        ASSERT_EQ(answer_of(session), fresh_answer(*model, session));
        for (int step = 0; step < 14 && !session.complete(); ++step) {
            RepairEvent e;
            const NextTasks next = session.next();
            const unsigned pick = static_cast<unsigned>(rng() % 10);
            bool narrows = false;
            if (pick < 3 && !next.tasks.empty()) {
                e.done = task_of(next.tasks[rng() % next.tasks.size()]);
            } else if (pick < 3 && !next.replacements.empty()) {
                e.replacements_done = true;
                for (const Replacement& r : next.replacements) e.replaced_pieces.push_back(r.piece);
            } else if (pick < 5) {
                e.done = random_task(session, rng);
                if (!e.done) continue;
            } else if (pick < 7) {
                e.failed = !next.tasks.empty() && rng() % 2 ? task_of(next.tasks[rng() % next.tasks.size()]) : random_task(session, rng);
                if (!e.failed) continue;
                if (rng() % 3 == 0 && !model->attachments.empty()) e.seized.push_back(rng() % model->attachments.size());
                narrows = true;
            } else if (pick < 9) {
                if (model->attachments.empty()) continue;
                e.seized.push_back(rng() % model->attachments.size());
                // Most often one that a task of the plan releases, which makes it replan.
                if (session.outcome().best && rng() % 2)
                    for (const TaskStep& s : session.outcome().best->plan.disassembly)
                        if (!s.details.attachments.empty()) e.seized = {s.details.attachments.front()};
                narrows = true;
            } else {
                const auto in_force = resources_now(setup.resources ? setup.resources : model->resources, session.state());
                if (!in_force || in_force->tools.empty()) continue;
                auto tool = in_force->tools.begin();
                std::advance(tool, static_cast<std::ptrdiff_t>(rng() % in_force->tools.size()));
                e.lost_tools.push_back(*tool);
                narrows = true;
            }
            const std::string before = to_json(session).dump();
            try {
                session.apply(e);
            } catch (const InputError&) {
                ++refused;
                ASSERT_EQ(to_json(session).dump(), before) << "a refused event changes nothing";
                continue;
            }
            const nlohmann::json fresh = fresh_answer(*model, session);
            if (session.replanned()) {
                ++replans;
                if (narrows) ++narrowed;
                ASSERT_EQ(answer_of(session), fresh) << "step " << step << ", event " << to_json(*model, e).dump();
            } else {
                ASSERT_TRUE(session.outcome().best);
                ASSERT_FALSE(fresh["plan"].is_null()) << "step " << step << ", event " << to_json(*model, e).dump();
                EXPECT_DOUBLE_EQ(session.outcome().best->cost.total, fresh["cost"].get<double>()) << "step " << step;
            }
        }
    }
    // The walks did what they are for: many replans after events that narrow the graph.
    EXPECT_GT(replans, 500u);
    EXPECT_GT(narrowed, 200u);
    EXPECT_GT(refused, 100u);
}

TEST(RepairSession, ARefusedEventChangesNothing) {
    const auto model = example("satellite.json");
    RepairSetup setup;
    setup.faulty.insert(*model->find_part("M"));
    RepairSession session(model, setup);
    session.apply([&] {
        RepairEvent e;
        e.done = task_of(session.next().tasks.front());
        return e;
    }());
    const std::string before = to_json(session).dump();
    const auto part = [&](const char* id) {
        PartSet s;
        s.insert(*model->find_part(id));
        return s;
    };
    std::vector<RepairEvent> refused(4);
    refused[0].done = BenchTask{part("M"), part("F"), Mode::disassembly};  // {F M} is not on the bench
    refused[1].replacements_done = true;                                  // the disassembly is not done
    refused[1].replaced_pieces = {part("M")};
    refused[2].lost_tools = {"hammer"};                                   // not at hand
    refused[3].done = BenchTask{part("M"), part("B"), Mode::assembly};    // the replacements are not in
    for (const RepairEvent& e : refused) {
        EXPECT_THROW(session.apply(e), InputError);
        EXPECT_EQ(to_json(session).dump(), before);
    }
}

TEST(RepairSession, EventsSurviveTheirJson) {
    const auto model = example("satellite.json");
    RepairEvent e;
    PartSet a, b;
    a.insert(*model->find_part("P"));
    a.insert(*model->find_part("A"));
    b.insert(*model->find_part("F"));
    e.failed = BenchTask{a, b, Mode::disassembly};
    e.seized = {0, 2};
    e.lost_tools = {"hex-4"};
    const RepairEvent back = parse_event(to_json(*model, e), "event", *model);
    ASSERT_TRUE(back.failed);
    EXPECT_EQ(back.failed->moving, a);
    EXPECT_EQ(back.failed->fixed, b);
    EXPECT_EQ(back.seized, e.seized);
    EXPECT_EQ(back.lost_tools, e.lost_tools);
    EXPECT_EQ(to_json(*model, back), to_json(*model, e));
}

}  // namespace
}  // namespace aoplan
