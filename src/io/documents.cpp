#include "aoplan/io/documents.hpp"

#include <iterator>

#include <fmt/format.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/diagnosis.hpp"
#include "aoplan/version.hpp"

namespace aoplan {

using nlohmann::json;

namespace {

// The names of schemas/check.schema.json, in the order of StockKind.
const char* stock_kind_name(StockKind k) {
    static constexpr const char* names[] = {"part", "part_type", "attachment_type"};
    static_assert(std::size(names) == static_cast<std::size_t>(StockKind::attachment_type) + 1);
    return names[static_cast<std::size_t>(k)];
}

template <class Ranking>
json ranking_document(const Model& model, const json* part, Criterion criterion, bool best, const Ranking& ranking) {
    json doc = json::object();
    doc["aoplan_version"] = aoplan::version;
    doc["schema"] = best ? schema_id::best : schema_id::top;
    if (part) doc["part"] = *part;
    doc["criterion"] = to_string(criterion);
    doc["proven_optimal"] = ranking.proven_optimal;
    if (best) {
        if (ranking.plans.empty()) {
            doc["cost"] = nullptr;
            doc["breakdown"] = nullptr;
            doc["plan"] = nullptr;
        } else {
            doc["cost"] = ranking.plans.front().cost.total;
            doc["breakdown"] = to_json(ranking.plans.front().cost);
            doc["plan"] = to_json(model, ranking.plans.front().plan);
        }
    } else {
        doc["plans"] = json::array();
        for (const auto& p : ranking.plans)
            doc["plans"].push_back({{"cost", p.cost.total}, {"breakdown", to_json(p.cost)}, {"plan", to_json(model, p.plan)}});
    }
    return doc;
}

}  // namespace

std::vector<JsonField> document_envelope(const char* schema) {
    return {json_string("aoplan_version", aoplan::version), json_string("schema", schema)};
}

std::string count_document(Mode mode, const GraphCounts& counts) {
    std::vector<JsonField> fields = document_envelope(schema_id::count);
    fields.insert(fields.end(), {json_string("mode", to_string(mode)), json_count("nodes", counts.nodes),
                                 json_count("hyperarcs", counts.hyperarcs), json_count("trees", counts.trees),
                                 json_count("sequences", counts.sequences)});
    return json_object(fields);
}

std::string repair_count_document(const Model& model, const PartSet& faulty, const RepairCounts& counts) {
    std::vector<JsonField> fields = document_envelope(schema_id::repair_count);
    fields.insert(fields.end(), {json_value("part", faulty_json(model, faulty)),
                                 json_count("disassembly_trees", counts.disassembly_trees), json_count("plans", counts.plans),
                                 json_count("sequences", counts.sequences)});
    return json_object(fields);
}

json check_document(const std::string& file, const Model& m, const std::vector<Warning>& warnings) {
    std::size_t permanent = 0;
    for (const Attachment& a : m.attachments) permanent += a.permanent ? 1 : 0;
    json directions = json::array();
    for (const Direction& d : m.directions) directions.push_back({{"name", d.name}, {"vector", d.vector}});
    json stock = json::array();
    for (const StockItem& item : m.stock) stock.push_back({{"name", item.name}, {"kind", stock_kind_name(item.kind)}, {"count", item.count}});
    json found = json::array();
    for (const Warning& w : warnings) found.push_back({{"place", w.place}, {"message", w.message}});
    return {{"aoplan_version", aoplan::version},
            {"schema", schema_id::check},
            {"file", file},
            {"valid", true},
            {"name", m.name},
            {"parts", m.part_ids()},
            {"directions", directions},
            {"contacts", m.contacts.size()},
            {"blocking", m.blocking.size()},
            {"attachments", m.attachments.size()},
            {"permanent_attachments", permanent},
            {"tasks", m.tasks.size()},
            {"unstable", m.unstable.size()},
            {"spares", m.ids(m.spares)},
            {"spare_modules", m.spare_modules.size()},
            {"stock", stock},
            {"gravity", m.gravity ? json(m.directions[*m.gravity].name) : json(nullptr)},
            {"fixture", m.fixture ? json(m.parts[*m.fixture].id) : json(nullptr)},
            {"resources", m.resources ? to_json(*m.resources) : json(nullptr)},
            {"warnings", found}};
}

json ranking_document(const Model& model, Criterion criterion, bool best, const FullPlanRanking& ranking) {
    return ranking_document(model, nullptr, criterion, best, ranking);
}

json ranking_document(const Model& model, const PartSet& faulty, Criterion criterion, bool best,
                      const RepairPlanRanking& ranking) {
    const json part = faulty_json(model, faulty);
    return ranking_document(model, &part, criterion, best, ranking);
}

std::string plan_list_head(Mode mode) {
    std::vector<JsonField> head = document_envelope(schema_id::plans);
    head.push_back(json_string("mode", to_string(mode)));
    return '{' + json_fields(head) + ",\"plans\":[";
}

std::string repair_plan_list_head(const Model& model, const PartSet& faulty) {
    std::vector<JsonField> head = document_envelope(schema_id::repair_plans);
    head.push_back(json_value("part", faulty_json(model, faulty)));
    return '{' + json_fields(head) + ",\"plans\":[";
}

std::string no_full_plan_reason(const Feasibility& feasibility, Mode mode) {
    // The diagnosis expands the graph lazily, from the root down to the dead ends.
    AndOrGraph graph(feasibility, mode);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    return fmt::format("no feasible {} plan for {}:\n{}", to_string(mode), title_of(feasibility.model()),
                       explain_no_solution(space, graph.root()));
}

std::string no_full_plan_reason(const Feasibility& feasibility, Mode mode, const GraphCounts& counts) {
    return fmt::format("no feasible {} plan for {}:\n{}", to_string(mode), title_of(feasibility.model()),
                       explain_dead_ends(feasibility, mode, counts.dead_ends));
}

std::string title_of(const Model& model) { return model.name.empty() ? std::string("the product") : model.name; }

}  // namespace aoplan
