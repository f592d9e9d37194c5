#include "aoplan/io/json_writer.hpp"

#include <string>

#include "aoplan/io/jsonl_writer.hpp"

namespace aoplan {

using nlohmann::json;

json to_json(const Requirement& r) {
    json out = json::object();
    if (!r.tools.empty()) out["tools"] = r.tools;
    for (const auto& [name, value] : r.quantities) out[name] = value;
    return out;
}

json to_json(const Model& model, const TaskStep& step) {
    const TaskDetails& t = step.details;
    json directions = json::array();
    for (auto d : t.directions) directions.push_back(model.directions[d].name);
    json attachments = json::array();
    for (auto k : t.attachments) attachments.push_back(model.attachments[k].id);
    return {{"mode", to_string(t.mode)},
            {"node", model.ids(step.node)},
            {"moving", model.ids(t.moving)},
            {"fixed", model.ids(t.fixed)},
            {"directions", directions},
            {"declared_feasible", t.declared_feasible},
            {t.mode == Mode::assembly ? "fastens" : "releases", attachments},
            {"requires", to_json(t.requirement)}};
}

namespace {
json tasks_json(const Model& model, const std::vector<TaskStep>& steps) {
    json out = json::array();
    for (const TaskStep& s : steps) out.push_back(to_json(model, s));
    return out;
}
}  // namespace

json faulty_json(const Model& model, const PartSet& faulty) {
    if (faulty.size() == 1) return model.parts[faulty.lowest()].id;
    return model.ids(faulty);
}

json to_json(const Model& model, const RepairPlan& plan) {
    json removed = json::array();
    for (const PartSet& p : plan.removed)
        if (!p.empty()) removed.push_back(model.ids(p));
    json replacements = json::array();
    for (const Replacement& r : plan.replacements)
        replacements.push_back({{"kind", to_string(r.kind)}, {"piece", model.ids(r.piece)}});
    return {{"part", faulty_json(model, plan.faulty)},
            {"disassembly", tasks_json(model, plan.disassembly)},
            {"removed", removed},
            {"replacements", replacements},
            {"reassembly", tasks_json(model, plan.reassembly)}};
}

json to_json(const Model& model, const AssemblyPlan& plan) {
    return {{"mode", to_string(plan.mode)}, {"tasks", tasks_json(model, plan.tasks)}};
}

json to_json(const Schedule& s) {
    auto tasks = [](const std::vector<ScheduledTask>& v) {
        json out = json::array();
        for (const ScheduledTask& t : v) out.push_back({{"start", t.start}, {"end", t.end}, {"lane", t.lane + 1}});
        return out;
    };
    return {{"makespan", s.makespan},
            {"lanes", s.lanes},
            {"disassembly", tasks(s.disassembly)},
            {"replacement", tasks(s.replacements)},
            {"reassembly", tasks(s.reassembly)}};
}

json to_json(const PlanCost& c) {
    json out = {{"criterion", to_string(c.criterion)},
                {"total", c.total},
                {"disassembly", c.disassembly_times},
                {"replacement", c.replacement_costs},
                {"reassembly", c.reassembly_times},
                {"critical_path", c.critical_path},
                {"schedule", to_json(c.schedule)}};
    if (c.criterion == Criterion::changes) {
        out["tool_changes"] = c.tool_changes;
        out["direction_changes"] = c.direction_changes;
    }
    return out;
}

JsonField json_string(const std::string& key, const std::string& value) { return {key, json(value).dump()}; }
JsonField json_count(const std::string& key, const Count& value) { return {key, value.get_str()}; }
JsonField json_value(const std::string& key, const json& value) { return {key, value.dump()}; }

std::string json_fields(const std::vector<JsonField>& fields) {
    std::string out;
    for (std::size_t k = 0; k < fields.size(); ++k) {
        if (k) out += ',';
        out += json(fields[k].first).dump();
        out += ':';
        out += fields[k].second;
    }
    return out;
}

std::string json_object(const std::vector<JsonField>& fields) {
    std::string out = "{";
    out += json_fields(fields);
    out += '}';
    return out;
}

void write_graph_json(std::ostream& out, const AndOrGraph& graph, const CostModel& costs, const std::vector<JsonField>& head) {
    // Written as text straight into a buffer (as --jsonl lines are), the bytes nlohmann::json's
    // dump of each node and hyperarc object would give (keys sorted): a graph of millions of
    // hyperarcs is written in about the time it took to build.
    const Model& model = graph.model();
    const Mode mode = graph.mode();
    const JsonlWriter writer(model);
    std::vector<JsonField> fields = head;
    fields.push_back(json_string("model", model.name));
    fields.push_back(json_string("mode", to_string(mode)));
    std::string text = '{' + json_fields(fields) + ",\"nodes\":[";
    constexpr std::size_t chunk = std::size_t{1} << 20;
    auto flush_if_full = [&] {
        if (text.size() < chunk) return;
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        text.clear();
    };
    for (NodeId n = 0; n < graph.node_count(); ++n) {
        text += n ? ",{\"id\":" : "{\"id\":";
        text += std::to_string(n);
        text += ",\"parts\":";
        writer.append_parts(text, graph.parts(n));
        text += '}';
        flush_if_full();
    }
    text += "],\"hyperarcs\":[";
    for (std::size_t k = 0; k < graph.hyperarc_count(); ++k) {
        const Hyperarc& h = graph.hyperarc(k);
        const PartSet& first = graph.parts(h.first);
        const PartSet& second = graph.parts(h.second);
        // The task a plan through this hyperarc lists, less its node (the parent's parts), with
        // each direction's vector beside its name: a consumer need not read the model again.
        const TaskStep step{graph.parts(h.parent), graph.feasibility().details(first, second, mode)};
        if (k) text += ',';
        writer.append_graph_arc(text, step, {h.parent, h.first, h.second, costs.task_time(first, second, mode)});
        flush_if_full();
    }
    text += "]}\n";
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace aoplan
