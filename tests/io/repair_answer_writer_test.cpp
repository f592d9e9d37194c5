// RepairAnswerWriter (the text `aoplan serve` answers every event with) against the document of
// to_json(session), built as a JSON tree by nlohmann::json and so independent of it: after every
// event of random repairs on many small random products (fixed seeds), and of whole repairs of
// the bundled examples, the writer that followed the session writes that document's dump, byte
// for byte, with "id" and "model" set. The events are of every kind, refused ones included, so
// that the tasks the writer keeps from one answer to the next meet kept plans, new plans, no plan
// and plans under every criterion.

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aoplan/errors.hpp"
#include "aoplan/io/jsonl_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/session_json.hpp"
#include "aoplan/repair/repair_session.hpp"
#include "aoplan/repair/repair_state.hpp"
#include "reference/random_model.hpp"

namespace aoplan {
namespace {

using nlohmann::json;

// What the service answered before the writer: the tree with the two ids, dumped.
std::string tree_answer(const RepairSession& session, const std::string& id, const std::string& model_id) {
    json doc = to_json(session);
    doc["id"] = id;
    doc["model"] = model_id;
    return doc.dump();
}

BenchTask task_of(const TaskStep& s) { return {s.details.moving, s.details.fixed, s.details.mode}; }

// One random event: mostly a task of "next" done (the plan stands), else the replacements, a
// task done that the plan does not have, a failure, a seizure or a lost tool.
RepairEvent random_event(const RepairSession& session, std::mt19937_64& rng) {
    const Model& model = session.model();
    const NextTasks next = session.next();
    RepairEvent e;
    const unsigned pick = static_cast<unsigned>(rng() % 12);
    if (pick < 6 && !next.tasks.empty()) {
        e.done = task_of(next.tasks[rng() % next.tasks.size()]);
    } else if (pick < 6 && !next.replacements.empty()) {
        e.replacements_done = true;
        for (const Replacement& r : next.replacements) e.replaced_pieces.push_back(r.piece);
    } else if (pick < 8 && session.outcome().best) {
        // Any task of the plan, done now: refused when its piece is not on the bench yet.
        const RepairPlan& plan = session.outcome().best->plan;
        const auto& list = rng() % 2 && !plan.reassembly.empty() ? plan.reassembly : plan.disassembly;
        if (!list.empty()) e.done = task_of(list[rng() % list.size()]);
    } else if (pick < 9 && !next.tasks.empty()) {
        e.failed = task_of(next.tasks[rng() % next.tasks.size()]);
    } else if (pick < 11 && !model.attachments.empty()) {
        e.seized.push_back(rng() % model.attachments.size());
    } else {
        const auto in_force = resources_now(session.setup().resources ? session.setup().resources : model.resources, session.state());
        if (in_force && !in_force->tools.empty()) {
            auto tool = in_force->tools.begin();
            std::advance(tool, static_cast<std::ptrdiff_t>(rng() % in_force->tools.size()));
            e.lost_tools.push_back(*tool);
        } else {
            e.lost_tools.push_back("no-such-tool");  // refused
        }
    }
    return e;
}

TEST(RepairAnswerWriter, WritesTheTreesTextAfterEveryEventOfRandomRepairs) {
    reference::RandomModelOptions o;
    o.min_parts = 3;
    o.max_parts = 7;
    o.costs = true;
    o.resources_probability = 0.7;
    o.consumable_probability = 0.15;
    o.stock_probability = 0.2;
    std::size_t answers = 0, kept = 0, replanned = 0, no_plan = 0, refused = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
        const auto model = std::make_shared<const Model>(parse_model(reference::random_model_json(seed, o), "random.json"));
        std::mt19937_64 rng(seed);
        RepairSetup setup;
        setup.faulty.insert(static_cast<PartIndex>(rng() % model->part_count()));
        if (rng() % 4 == 0) setup.faulty.insert(static_cast<PartIndex>(rng() % model->part_count()));
        const Criterion criteria[] = {Criterion::time, Criterion::tasks, Criterion::makespan, Criterion::changes};
        setup.criterion = criteria[rng() % 4];
        setup.use_modules = rng() % 3 == 0;
        if (model->resources && rng() % 2) {  // the robot's own resources: the state says them
            setup.resources = *model->resources;
            setup.resources->quantities["reach"] = static_cast<double>(rng() % 5) + 0.5;
        }
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", criterion " << to_string(setup.criterion));
        RepairSession session(model, setup);
        const JsonlWriter writer(*model);
        RepairAnswerWriter answer(writer);
        // Ids as the service makes them, and one that needs escaping.
        const std::string id = seed % 7 == 0 ? "r-\"7\"\\\n" : "r-" + std::to_string(seed);
        const std::string model_id = "m-0123456789abcdef";
        ASSERT_EQ(answer.write(session, id, model_id), tree_answer(session, id, model_id));
        for (int step = 0; step < 16 && !session.complete(); ++step) {
            const RepairEvent e = random_event(session, rng);
            try {
                session.apply(e);
                ++(session.replanned() ? replanned : kept);
            } catch (const InputError&) {
                ++refused;
            }
            if (!session.outcome().best) ++no_plan;
            const std::string text = answer.write(session, id, model_id);
            ASSERT_EQ(text, tree_answer(session, id, model_id)) << "step " << step << ", event " << to_json(*model, e).dump();
            ++answers;
            // A second answer without an event (GET /v1/repairs/ID) is the same.
            if (step % 5 == 0) {
                ASSERT_EQ(answer.write(session, id, model_id), text);
            }
        }
    }
    // The walks met what the writer must get right.
    EXPECT_GT(answers, 2000u);
    EXPECT_GT(kept, 500u);
    EXPECT_GT(replanned, 300u);
    EXPECT_GT(no_plan, 100u);
    EXPECT_GT(refused, 100u);
}

// Whole repairs of the bundled examples, each task of "next" done in turn (the plan standing
// at each event, as in the service's throughput bench), and a seizure midway.
TEST(RepairAnswerWriter, WritesTheTreesTextThroughWholeRepairsOfTheExamples) {
    for (const char* name : {"satellite.json", "sparse40.json"}) {
        const auto model = std::make_shared<const Model>(load_model(std::string(AOPLAN_EXAMPLES_DIR) + "/" + name));
        const JsonlWriter writer(*model);
        for (PartIndex p = 0; p < model->part_count(); p += 4) {
            for (Criterion c : {Criterion::time, Criterion::makespan}) {
                RepairSetup setup;
                setup.faulty.insert(p);
                setup.criterion = c;
                RepairSession session(model, setup);
                RepairAnswerWriter answer(writer);
                SCOPED_TRACE(testing::Message() << name << " part " << model->parts[p].id << ", " << to_string(c));
                ASSERT_EQ(answer.write(session, "r-1", "m-1"), tree_answer(session, "r-1", "m-1"));
                for (int step = 0; step < 80 && session.outcome().best && !session.complete(); ++step) {
                    const NextTasks next = session.next();
                    RepairEvent e;
                    if (step == 3 && !model->attachments.empty()) {
                        e.seized.push_back(step % model->attachments.size());
                    } else if (!next.tasks.empty()) {
                        e.done = task_of(next.tasks.back());
                    } else {
                        e.replacements_done = true;
                        for (const Replacement& r : next.replacements) e.replaced_pieces.push_back(r.piece);
                    }
                    session.apply(e);
                    ASSERT_EQ(answer.write(session, "r-1", "m-1"), tree_answer(session, "r-1", "m-1")) << "step " << step;
                }
            }
        }
    }
}

}  // namespace
}  // namespace aoplan
