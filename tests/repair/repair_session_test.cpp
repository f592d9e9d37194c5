// RepairSession (the warm repair behind `aoplan serve`): a plan it keeps is a best plan from where
// the work stands, checked against a fresh replan of the same state read back from its JSON (the
// path of `aoplan replan --state`); a refused event changes nothing; events survive their JSON.

#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/session_json.hpp"
#include "aoplan/io/state_loader.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/repair_session.hpp"
#include "aoplan/repair/repair_state.hpp"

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
