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

}  // namespace aoplan
