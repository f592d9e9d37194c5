#include "aoplan/io/json_writer.hpp"

namespace aoplan {

using nlohmann::json;

json to_json(const Model& model, const TaskStep& step) {
    const TaskDetails& t = step.details;
    json directions = json::array();
    for (auto d : t.directions) directions.push_back(model.directions[d].name);
    json attachments = json::array();
    for (auto k : t.attachments) attachments.push_back(model.attachments[k].id);
    json needs = json::object();
    if (!t.requirement.tools.empty()) needs["tools"] = t.requirement.tools;
    for (const auto& [name, value] : t.requirement.quantities) needs[name] = value;
    return {{"mode", to_string(t.mode)},
            {"node", model.ids(step.node)},
            {"moving", model.ids(t.moving)},
            {"fixed", model.ids(t.fixed)},
            {"directions", directions},
            {"declared_feasible", t.declared_feasible},
            {t.mode == Mode::assembly ? "fastens" : "releases", attachments},
            {"requires", needs}};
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

std::string json_object(const std::vector<JsonField>& fields) {
    std::string out = "{";
    for (std::size_t k = 0; k < fields.size(); ++k)
        out += (k ? ", " : "") + json(fields[k].first).dump() + ": " + fields[k].second;
    return out + "}";
}

void write_graph_json(std::ostream& out, const AndOrGraph& graph) {
    const Model& model = graph.model();
    out << "{\"mode\": \"" << to_string(graph.mode()) << "\", \"nodes\": [";
    for (NodeId n = 0; n < graph.node_count(); ++n)
        out << (n ? ", " : "") << json{{"id", n}, {"parts", model.ids(graph.parts(n))}}.dump();
    out << "], \"hyperarcs\": [";
    for (std::size_t k = 0; k < graph.hyperarc_count(); ++k) {
        const Hyperarc& h = graph.hyperarc(k);
        out << (k ? ", " : "") << json{{"parent", h.parent}, {"children", {h.first, h.second}}}.dump();
    }
    out << "]}\n";
}

}  // namespace aoplan
