#include "aoplan/io/session_json.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/model/suggest.hpp"
#include "aoplan/version.hpp"
#include "io/json_reader.hpp"

namespace aoplan {
namespace {

using io::json;

PartSet parts_of(const io::Reader& in, const json& j, const std::string& at, const Model& model) {
    in.require_array(j, at);
    PartSet out;
    for (std::size_t k = 0; k < j.size(); ++k) {
        const std::string place = at + "/" + std::to_string(k);
        const std::string id = in.require_string(j[k], place);
        const auto p = model.find_part(id);
        if (!p) in.fail(place, fmt::format("unknown part \"{}\"{}", id, did_you_mean(id, model.part_ids())));
        if (out.contains(*p)) in.fail(place, "part \"" + id + "\" listed twice");
        out.insert(*p);
    }
    if (out.empty()) in.fail(at, "no part");
    return out;
}

Mode mode_of(const io::Reader& in, const json& j, const std::string& at) {
    const std::string m = in.require_string(j, at);
    if (m != "assembly" && m != "disassembly") in.fail(at, fmt::format("expected assembly or disassembly, found \"{}\"", m));
    return m == "assembly" ? Mode::assembly : Mode::disassembly;
}

// A task in the shape of a plan's task (so that a client can send back an element of "next"),
// or of a state's "failed" entry ({"split": [A, B], "mode": ...}).
BenchTask task_of(const io::Reader& in, const json& j, const std::string& at, const Model& model) {
    in.require_object(j, at, {"moving", "fixed", "split", "mode", "node", "directions", "releases", "fastens", "requires",
                              "declared_feasible"});
    BenchTask t;
    if (j.contains("split")) {
        const json& split = j["split"];
        if (!split.is_array() || split.size() != 2) in.fail(at + "/split", "expected two lists of part ids");
        t.moving = parts_of(in, split[0], at + "/split/0", model);
        t.fixed = parts_of(in, split[1], at + "/split/1", model);
    } else {
        if (!j.contains("moving") || !j.contains("fixed"))
            in.fail(at, "a task needs \"moving\" and \"fixed\" (as in a plan), or \"split\"");
        t.moving = parts_of(in, j["moving"], at + "/moving", model);
        t.fixed = parts_of(in, j["fixed"], at + "/fixed", model);
    }
    if (t.moving.intersects(t.fixed)) in.fail(at, "the two sides must be disjoint");
    if (!j.contains("mode")) in.fail(at, "missing \"mode\": assembly or disassembly");
    t.mode = mode_of(in, j["mode"], at + "/mode");
    if (j.contains("node") && parts_of(in, j["node"], at + "/node", model) != (t.moving | t.fixed))
        in.fail(at + "/node", "the node is not the two sides together");
    return t;
}


json task_json(const Model& model, const BenchTask& t) {
    return {{"moving", model.ids(t.moving)}, {"fixed", model.ids(t.fixed)}, {"mode", to_string(t.mode)}};
}


}  // namespace

json parse_request(const std::string& text, const std::string& file) {
    if (const std::size_t bad = io::invalid_utf8(text); bad != std::string::npos)
        throw InputError(file, io::line_column(text, bad), "not UTF-8 text");
    return io::parse_json(text, file);
}

RepairSetup parse_setup(const json& doc, const std::string& file, const Model& model) {
    io::Reader in(file);
    in.require_object(doc, "", {"model", "faulty", "criterion", "modules", "resources"});
    RepairSetup s;
    if (!doc.contains("faulty")) in.fail("", "missing \"faulty\": the faulty part ids");
    const json& faulty = doc["faulty"];
    s.faulty = faulty.is_string() ? parts_of(in, json::array({faulty}), "/faulty", model) : parts_of(in, faulty, "/faulty", model);
    if (doc.contains("criterion")) {
        const std::string c = in.require_string(doc["criterion"], "/criterion");
        const auto parsed = parse_criterion(c);
        if (!parsed) in.fail("/criterion", fmt::format("unknown criterion \"{}\" (tasks, time, makespan or changes)", c));
        s.criterion = *parsed;
    }
    if (doc.contains("modules")) s.use_modules = in.require_bool(doc["modules"], "/modules");
    if (doc.contains("resources")) s.resources = in.requirement(doc["resources"], "/resources");
    return s;
}

RepairEvent parse_event(const json& doc, const std::string& file, const Model& model) {
    io::Reader in(file);
    in.require_object(doc, "", {"done", "failed", "seized", "lost_tools"});
    RepairEvent e;
    e.file = file;
    if (doc.empty()) in.fail("", "an event needs \"done\", \"failed\", \"seized\" or \"lost_tools\"");
    if (doc.contains("done") && doc.size() > 1)
        in.fail("", "\"done\" comes alone: a task done changes nothing else (report failures and findings in their own event)");
    if (doc.contains("done")) {
        const json& done = doc["done"];
        if (done.is_object() && done.contains("replacements")) {
            in.require_object(done, "/done", {"replacements"});
            const json& list = in.require_array(done["replacements"], "/done/replacements");
            if (list.empty()) in.fail("/done/replacements", "no piece");
            for (std::size_t k = 0; k < list.size(); ++k) {
                const std::string at = "/done/replacements/" + std::to_string(k);
                in.require_object(list[k], at, {"kind", "piece"});
                if (!list[k].contains("piece")) in.fail(at, "missing \"piece\"");
                e.replaced_pieces.push_back(parts_of(in, list[k]["piece"], at + "/piece", model));
            }
            e.replacements_done = true;
        } else {
            e.done = task_of(in, done, "/done", model);
        }
    }
    if (doc.contains("failed")) e.failed = task_of(in, doc["failed"], "/failed", model);
    if (doc.contains("seized")) {
        const json& list = in.require_array(doc["seized"], "/seized");
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string at = "/seized/" + std::to_string(k);
            const std::string id = in.require_string(list[k], at);
            const auto& as = model.attachments;
            auto it = std::find_if(as.begin(), as.end(), [&](const Attachment& a) { return a.id == id; });
            if (it == as.end()) {
                std::vector<std::string> ids;
                for (const Attachment& a : as) ids.push_back(a.id);
                in.fail(at, fmt::format("unknown attachment \"{}\"{}", id, did_you_mean(id, ids)));
            }
            e.seized.push_back(static_cast<std::size_t>(it - as.begin()));
        }
    }
    if (doc.contains("lost_tools")) {
        const json& list = in.require_array(doc["lost_tools"], "/lost_tools");
        for (std::size_t k = 0; k < list.size(); ++k) e.lost_tools.push_back(in.require_string(list[k], "/lost_tools/" + std::to_string(k)));
    }
    return e;
}

json to_json(const Model& model, const RepairSetup& setup) {
    json doc = {{"faulty", model.ids(setup.faulty)}, {"criterion", to_string(setup.criterion)}, {"modules", setup.use_modules}};
    if (setup.resources) doc["resources"] = to_json(*setup.resources);
    return doc;
}

json to_json(const Model& model, const RepairEvent& event) {
    json doc = json::object();
    if (event.done) doc["done"] = task_json(model, *event.done);
    if (event.replacements_done) {
        json pieces = json::array();
        for (const PartSet& p : event.replaced_pieces) pieces.push_back({{"piece", model.ids(p)}});
        doc["done"] = {{"replacements", pieces}};
    }
    if (event.failed) doc["failed"] = task_json(model, *event.failed);
    if (!event.seized.empty()) {
        json ids = json::array();
        for (std::size_t k : event.seized) ids.push_back(model.attachments[k].id);
        doc["seized"] = ids;
    }
    if (!event.lost_tools.empty()) doc["lost_tools"] = event.lost_tools;
    return doc;
}

json to_json(const Model& model, const RepairState& state) {
    json doc = {{"faulty", model.ids(state.faulty)}};
    if (!state.bench.empty()) {
        json bench = json::array();
        for (const PartSet& p : state.bench) bench.push_back(model.ids(p));
        doc["bench"] = bench;
    }
    doc["replaced"] = state.replaced;
    json seized = json::array();
    for (std::size_t k : state.seized) seized.push_back(model.attachments[k].id);
    doc["seized"] = seized;
    doc["lost_tools"] = state.lost_tools;
    if (state.resources) doc["resources"] = to_json(*state.resources);
    json failed = json::array();
    for (const FailedTask& t : state.failed)  // json::array: two lists of two ids would read as an object
        failed.push_back({{"split", json::array({model.ids(t.first), model.ids(t.second)})}, {"mode", to_string(t.mode)}});
    doc["failed"] = failed;
    return doc;
}

// The model as it is now (seized attachments marked) compiled under the resources now, with
// the failed tasks ruled out: what `replan` builds from a state file.

json to_json(const RepairSession& session) {
    const Model& model = session.model();
    const RepairOutcome& outcome = session.outcome();
    json doc = json::object();
    doc["aoplan_version"] = version;
    doc["schema"] = schema_id::repair;
    doc["part"] = faulty_json(model, session.state().faulty);
    doc["criterion"] = to_string(session.setup().criterion);
    doc["modules"] = session.setup().use_modules;
    doc["proven_optimal"] = outcome.proven_optimal;
    if (outcome.best) {
        doc["cost"] = outcome.best->cost.total;
        doc["breakdown"] = to_json(outcome.best->cost);
        doc["plan"] = to_json(model, outcome.best->plan);
    } else {
        doc["plan"] = nullptr;
        doc["reason"] = outcome.no_plan;
    }
    const NextTasks next = session.next();
    json tasks = json::array();
    for (const TaskStep& s : next.tasks) tasks.push_back(to_json(model, s));
    if (!next.replacements.empty()) {
        json list = json::array();
        for (const Replacement& r : next.replacements) list.push_back({{"kind", to_string(r.kind)}, {"piece", model.ids(r.piece)}});
        tasks.push_back({{"replacements", list}});
    }
    doc["next"] = tasks;
    doc["complete"] = session.complete();
    doc["events"] = session.events();
    doc["replanned"] = session.replanned();
    doc["state"] = to_json(model, session.state());
    return doc;
}

namespace {

// Whether two tasks have the same text: what JsonlWriter::append_task writes of them.
bool same_text(const TaskStep& a, const TaskStep& b) {
    const TaskDetails& x = a.details;
    const TaskDetails& y = b.details;
    return a.node == b.node && x.mode == y.mode && x.moving == y.moving && x.fixed == y.fixed && x.directions == y.directions &&
           x.declared_feasible == y.declared_feasible && x.attachments == y.attachments && x.requirement == y.requirement;
}

void append_bool(std::string& out, bool value) { out += value ? "true" : "false"; }

void append_numbers(std::string& out, const std::vector<double>& values) {
    out += '[';
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (k) out += ',';
        append_json_number(out, values[k]);
    }
    out += ']';
}

void append_scheduled(std::string& out, const std::vector<ScheduledTask>& tasks) {
    out += '[';
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        if (k) out += ',';
        out += "{\"end\":";
        append_json_number(out, tasks[k].end);
        out += ",\"lane\":";
        append_json_integer(out, tasks[k].lane + 1);
        out += ",\"start\":";
        append_json_number(out, tasks[k].start);
        out += '}';
    }
    out += ']';
}

}  // namespace

void RepairAnswerWriter::keep_plan_tasks(const RepairPlan& plan) {
    std::vector<KeptTask> now;
    now.reserve(plan.disassembly.size() + plan.reassembly.size());
    // The tasks kept come in the same order as before: each is looked for from past the last
    // one found. A text taken is left empty (no task's text is).
    std::size_t from = 0;
    for (const std::vector<TaskStep>* list : {&plan.disassembly, &plan.reassembly}) {
        for (const TaskStep& step : *list) {
            std::size_t found = kept_.size();
            for (std::size_t k = 0; k < kept_.size() && found == kept_.size(); ++k) {
                const std::size_t j = (from + k) % kept_.size();
                if (!kept_[j].text.empty() && same_text(kept_[j].step, step)) found = j;
            }
            if (found < kept_.size()) {
                now.push_back(std::move(kept_[found]));
                kept_[found].text.clear();
                from = found + 1;
            } else {
                KeptTask task{step, {}};
                writer_.append_task(task.text, step);
                now.push_back(std::move(task));
            }
        }
    }
    kept_ = std::move(now);
}

void RepairAnswerWriter::append_task(std::string& out, const TaskStep& step) const {
    for (const KeptTask& k : kept_)
        if (same_text(k.step, step)) {
            out += k.text;
            return;
        }
    writer_.append_task(out, step);
}

void RepairAnswerWriter::append_kept(std::string& out, std::size_t from, std::size_t to) const {
    for (std::size_t k = from; k < to; ++k) {
        if (k > from) out += ',';
        out += kept_[k].text;
    }
}

// As to_json(PlanCost) of json_writer.hpp: keys sorted, as nlohmann::json keeps them.
void RepairAnswerWriter::append_cost(std::string& out, const PlanCost& c) const {
    const bool changes = c.criterion == Criterion::changes;
    out += "{\"criterion\":";
    append_json_string(out, to_string(c.criterion));
    out += ",\"critical_path\":";
    append_json_number(out, c.critical_path);
    if (changes) {
        out += ",\"direction_changes\":";
        append_json_integer(out, c.direction_changes);
    }
    out += ",\"disassembly\":";
    append_numbers(out, c.disassembly_times);
    out += ",\"reassembly\":";
    append_numbers(out, c.reassembly_times);
    out += ",\"replacement\":";
    append_numbers(out, c.replacement_costs);
    out += ",\"schedule\":{\"disassembly\":";
    append_scheduled(out, c.schedule.disassembly);
    out += ",\"lanes\":";
    append_json_integer(out, c.schedule.lanes);
    out += ",\"makespan\":";
    append_json_number(out, c.schedule.makespan);
    out += ",\"reassembly\":";
    append_scheduled(out, c.schedule.reassembly);
    out += ",\"replacement\":";
    append_scheduled(out, c.schedule.replacements);
    out += '}';
    if (changes) {
        out += ",\"tool_changes\":";
        append_json_integer(out, c.tool_changes);
    }
    out += ",\"total\":";
    append_json_number(out, c.total);
    out += '}';
}

// As to_json(model, RepairState) above.
void RepairAnswerWriter::append_state(std::string& out, const Model& model, const RepairState& state) const {
    out += '{';
    if (!state.bench.empty()) {
        out += "\"bench\":[";
        for (std::size_t k = 0; k < state.bench.size(); ++k) {
            if (k) out += ',';
            writer_.append_parts(out, state.bench[k]);
        }
        out += "],";
    }
    out += "\"failed\":[";
    for (std::size_t k = 0; k < state.failed.size(); ++k) {
        const FailedTask& t = state.failed[k];
        if (k) out += ',';
        out += "{\"mode\":";
        append_json_string(out, to_string(t.mode));
        out += ",\"split\":[";
        writer_.append_parts(out, t.first);
        out += ',';
        writer_.append_parts(out, t.second);
        out += "]}";
    }
    out += "],\"faulty\":";
    writer_.append_parts(out, state.faulty);
    out += ",\"lost_tools\":[";
    for (std::size_t k = 0; k < state.lost_tools.size(); ++k) {
        if (k) out += ',';
        append_json_string(out, state.lost_tools[k]);
    }
    out += "],\"replaced\":";
    append_bool(out, state.replaced);
    if (state.resources) {
        out += ",\"resources\":";
        writer_.append_requirement(out, *state.resources);
    }
    out += ",\"seized\":[";
    for (std::size_t k = 0; k < state.seized.size(); ++k) {
        if (k) out += ',';
        append_json_string(out, model.attachments[state.seized[k]].id);
    }
    out += "]}";
}

// The keys of to_json(session), and "id" and "model", in the order nlohmann::json keeps them
// (sorted).
std::string RepairAnswerWriter::write(const RepairSession& session, std::string_view id, std::string_view model_id) {
    const Model& model = session.model();
    const RepairOutcome& outcome = session.outcome();
    if (outcome.best)
        keep_plan_tasks(outcome.best->plan);
    else
        kept_.clear();
    std::string out;
    out.reserve(last_size_ + last_size_ / 8);
    out += "{\"aoplan_version\":";
    append_json_string(out, version);
    if (outcome.best) {
        out += ",\"breakdown\":";
        append_cost(out, outcome.best->cost);
    }
    out += ",\"complete\":";
    append_bool(out, session.complete());
    if (outcome.best) {
        out += ",\"cost\":";
        append_json_number(out, outcome.best->cost.total);
    }
    out += ",\"criterion\":";
    append_json_string(out, to_string(session.setup().criterion));
    out += ",\"events\":";
    append_json_integer(out, session.events());
    out += ",\"id\":";
    append_json_string(out, id);
    out += ",\"model\":";
    append_json_string(out, model_id);
    out += ",\"modules\":";
    append_bool(out, session.setup().use_modules);
    out += ",\"next\":[";
    const NextTasks next = session.next();
    for (std::size_t k = 0; k < next.tasks.size(); ++k) {
        if (k) out += ',';
        append_task(out, next.tasks[k]);
    }
    if (!next.replacements.empty()) {
        if (!next.tasks.empty()) out += ',';
        out += "{\"replacements\":";
        writer_.append_replacements(out, next.replacements);
        out += '}';
    }
    out += "],\"part\":";
    writer_.append_faulty(out, session.state().faulty);
    out += ",\"plan\":";
    if (outcome.best) {
        const RepairPlan& plan = outcome.best->plan;
        // As JsonlWriter::append_line(RepairPlan), the tasks from kept_.
        out += "{\"disassembly\":[";
        append_kept(out, 0, plan.disassembly.size());
        out += "],\"part\":";
        writer_.append_faulty(out, plan.faulty);
        out += ",\"reassembly\":[";
        append_kept(out, plan.disassembly.size(), kept_.size());
        writer_.append_repair_tail(out, plan.removed, plan.replacements);
    } else {
        out += "null";
    }
    out += ",\"proven_optimal\":";
    append_bool(out, outcome.proven_optimal);
    if (!outcome.best) {
        out += ",\"reason\":";
        append_json_string(out, outcome.no_plan);
    }
    out += ",\"replanned\":";
    append_bool(out, session.replanned());
    out += ",\"schema\":";
    append_json_string(out, schema_id::repair);
    out += ",\"state\":";
    append_state(out, model, session.state());
    out += '}';
    last_size_ = out.size();
    return out;
}

}  // namespace aoplan
