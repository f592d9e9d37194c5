#include "aoplan/report/report_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/io/html_text.hpp"
#include "aoplan/io/text_writer.hpp"
#include "aoplan/version.hpp"
#include "aoplan/report/mesh_thinning.hpp"
#include "report_assets.hpp"

namespace aoplan {

namespace {

using nlohmann::json;

json indices(const PartSet& s) {
    json out = json::array();
    s.for_each([&](PartIndex i) { out.push_back(i); });
    return out;
}


// The page reads the numbers as typed arrays, which are little-endian on every browser's host.
std::vector<unsigned char> little_endian(const std::vector<std::uint32_t>& values, int bytes) {
    std::vector<unsigned char> out;
    out.reserve(values.size() * bytes);
    for (std::uint32_t v : values)
        for (int b = 0; b < bytes; ++b) out.push_back(static_cast<unsigned char>(v >> (8 * b)));
    return out;
}

std::string base64(const std::vector<unsigned char>& data) {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const unsigned char* p = data.data();
    const std::size_t bytes = data.size();
    std::string out;
    out.reserve((bytes + 2) / 3 * 4);
    for (std::size_t k = 0; k < bytes; k += 3) {
        const unsigned v = (p[k] << 16) | ((k + 1 < bytes ? p[k + 1] : 0) << 8) | (k + 2 < bytes ? p[k + 2] : 0);
        out += alphabet[(v >> 18) & 63];
        out += alphabet[(v >> 12) & 63];
        out += k + 1 < bytes ? alphabet[(v >> 6) & 63] : '=';
        out += k + 2 < bytes ? alphabet[v & 63] : '=';
    }
    return out;
}

// One step of the work order as the page shows it, with its time in the schedule.
json step_json(const Model& model, const TaskStep& step, const char* phase, double time, const ScheduledTask& when) {
    const TaskDetails& t = step.details;
    json out = {{"phase", phase},
                {"text", task_text(model, step)},
                {"node", indices(step.node)},
                {"moving", indices(t.moving)},
                {"fixed", indices(t.fixed)},
                {"on_fixture", t.on_fixture},
                {"time", time},
                {"start", when.start},
                {"end", when.end},
                {"lane", when.lane}};
    json directions = json::array();
    for (DirectionIndex d : t.directions) directions.push_back(model.directions[d].name);
    out["directions"] = directions;
    if (!t.directions.empty()) {
        const Direction& d = model.directions[t.directions.front()];
        out["vector"] = d.vector;
    }
    json attachments = json::array();
    for (std::size_t k : t.attachments) {
        const Attachment& a = model.attachments[k];
        attachments.push_back({{"id", a.id}, {"type", a.type}, {"single_use", a.single_use}});
    }
    out["attachments"] = attachments;
    out["tools"] = t.requirement.tools;
    json quantities = json::object();
    for (const auto& [name, value] : t.requirement.quantities) quantities[name] = value;
    out["quantities"] = quantities;
    return out;
}

// The part of the AND/OR graph the page shows: the plan's hyperarcs, then every hyperarc of the
// plan's nodes, then of the nodes one step away, while the budget lasts. Nodes are numbered in
// the order met; a node is "expanded" when all its hyperarcs are listed.
class GraphExcerpt {
public:
    GraphExcerpt(const Feasibility& feasibility, Mode mode, std::size_t budget)
        : graph_(feasibility, mode), budget_(budget) {}

    // The plan's task as a hyperarc; returns its index.
    std::size_t add_task(const TaskStep& step) {
        const PartSet& a = step.details.moving;
        const PartSet& b = step.details.fixed;
        const bool a_first = a.lowest() < b.lowest();
        return add_arc(node(step.node), node(a_first ? a : b), node(a_first ? b : a));
    }

    // Expands the plan's nodes, then those one step away, within the budget.
    void expand_around() {
        std::vector<std::size_t> level;
        for (std::size_t n = 0; n < nodes_.size(); ++n) level.push_back(n);
        for (int depth = 0; depth < 2 && !level.empty(); ++depth) {
            std::vector<std::size_t> next;
            for (std::size_t n : level) {
                if (expanded_[n] || nodes_[n].size() < 2) continue;
                const std::size_t arcs_before = arcs_.size();
                if (!expand(n, depth == 0)) return;
                for (std::size_t k = arcs_before; k < arcs_.size(); ++k)
                    for (std::size_t child : {arcs_[k][1], arcs_[k][2]})
                        if (!expanded_[child]) next.push_back(child);
            }
            level = std::move(next);
        }
    }

    [[nodiscard]] json to_json() const {
        json nodes = json::array();
        for (std::size_t n = 0; n < nodes_.size(); ++n)
            nodes.push_back({{"parts", indices(nodes_[n])}, {"expanded", expanded_[n] || nodes_[n].size() < 2}, {"arcs", totals_[n]}});
        json arcs = json::array();
        for (const auto& a : arcs_) arcs.push_back({a[0], a[1], a[2]});
        return {{"nodes", nodes}, {"arcs", arcs}, {"budget", budget_}};
    }

private:
    std::size_t node(const PartSet& s) {
        auto [it, added] = ids_.try_emplace(s, nodes_.size());
        if (added) {
            nodes_.push_back(s);
            expanded_.push_back(false);
            totals_.push_back(0);
        }
        return it->second;
    }
    std::size_t add_arc(std::size_t parent, std::size_t first, std::size_t second) {
        auto [it, added] = arc_ids_.try_emplace(first + (parent << 32), arcs_.size());
        if (added) arcs_.push_back({parent, first, second});
        return it->second;
    }
    // Lists n's hyperarcs, all or none; a plan node's up to the budget. False once the budget
    // is spent.
    bool expand(std::size_t n, bool plan_node) {
        const NodeId g = graph_.node(nodes_[n]);
        const ArcRange range = graph_.hyperarcs(g);
        totals_[n] = range.end - range.begin;
        const std::size_t room = budget_ > arcs_.size() ? budget_ - arcs_.size() : 0;
        if (!plan_node && totals_[n] > room) return true;  // left unexpanded: a smaller one may fit
        for (std::size_t k = range.begin; k < range.end; ++k) {
            if (arcs_.size() >= budget_) return false;
            const Hyperarc& h = graph_.hyperarc(k);
            add_arc(n, node(graph_.parts(h.first)), node(graph_.parts(h.second)));
        }
        expanded_[n] = true;
        return true;
    }

    AndOrGraph graph_;
    std::size_t budget_;
    std::vector<PartSet> nodes_;
    std::vector<bool> expanded_;
    std::vector<std::size_t> totals_;  // hyperarcs the node has in the graph (0: not expanded)
    std::unordered_map<PartSet, std::size_t> ids_;
    std::vector<std::array<std::size_t, 3>> arcs_;
    std::unordered_map<std::size_t, std::size_t> arc_ids_;  // (parent, first half) -> arc
};

// The meshes, thinned to the budget and quantised: 16 bits per coordinate over the bounding
// box of all of them, indices in 16 bits where a part has few vertices; base64 in the JSON.
json meshes_json(std::vector<ReportMesh> meshes, std::size_t max_triangles) {
    const double cell = thin_meshes(meshes, max_triangles);
    std::array<float, 3> lo, hi;
    lo.fill(std::numeric_limits<float>::max());
    hi.fill(std::numeric_limits<float>::lowest());
    for (const ReportMesh& m : meshes)
        for (std::size_t v = 0; v + 2 < m.positions.size(); v += 3)
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], m.positions[v + k]);
                hi[k] = std::max(hi[k], m.positions[v + k]);
            }
    std::array<double, 3> step{};
    for (int k = 0; k < 3; ++k) step[k] = hi[k] > lo[k] ? (double(hi[k]) - lo[k]) / 65535.0 : 1.0;
    json parts = json::array();
    std::size_t triangles = 0;
    for (const ReportMesh& m : meshes) {
        std::vector<std::uint32_t> q(m.positions.size());
        for (std::size_t v = 0; v < q.size(); ++v) {
            const double x = std::round((m.positions[v] - lo[v % 3]) / step[v % 3]);
            q[v] = static_cast<std::uint32_t>(std::clamp(x, 0.0, 65535.0));
        }
        json part = {{"positions", base64(little_endian(q, 2))}};
        const int index_bytes = m.positions.size() / 3 <= 65536 ? 2 : 4;
        part["indices"] = base64(little_endian(m.triangles, index_bytes));
        part["index_bytes"] = index_bytes;
        triangles += m.triangles.size() / 3;
        parts.push_back(part);
    }
    return {{"origin", lo}, {"step", step}, {"parts", parts}, {"triangles", triangles}, {"cell", cell}};
}

struct Page {
    json data;
    std::string title;
    bool three = false;
};

ReportSummary write_page(std::ostream& out, const Page& page, const ReportOptions& o) {
    std::string data = page.data.dump();
    // In a <script> element, "</script>" or "<!--" in a string would end it: '<' is only ever
    // inside JSON strings, where \u003c means the same.
    std::string safe;
    safe.reserve(data.size());
    for (char c : data) {
        if (c == '<') safe += "\\u003c";
        else safe += c;
    }
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        << "<meta name=\"generator\" content=\"aoplan " << aoplan::version << "\">\n"
        << "<title>" << html_escaped(page.title) << "</title>\n<style>\n"
        << report_assets::css << "</style>\n</head>\n<body>\n"
        << "<script id=\"aoplan-data\" type=\"application/json\">" << safe << "</script>\n";
    if (page.three) out << "<script>\n" << o.three_js << "\n</script>\n";
    out << "<script>\n" << report_assets::js << "</script>\n</body>\n</html>\n";
    ReportSummary summary;
    summary.steps = page.data["steps"].size();
    summary.graph_nodes = page.data["graph"]["nodes"].size();
    summary.graph_hyperarcs = page.data["graph"]["arcs"].size();
    if (page.three) {
        const json& m = page.data["meshes"];
        summary.mesh_parts = m["parts"].size();
        summary.triangles = m["triangles"].get<std::size_t>();
        summary.thinning_cell = m["cell"].get<double>();
    }
    return summary;
}

json head_json(const Feasibility& feasibility, const ReportOptions& o, const PlanCost& timed) {
    const Model& model = feasibility.model();
    json parts = json::array();
    for (const Part& p : model.parts) parts.push_back({{"id", p.id}, {"name", p.name}});
    json directions = json::object();
    for (const Direction& d : model.directions) directions[d.name] = d.vector;
    return {{"aoplan_version", aoplan::version},
            {"title", o.title},
            {"model", model.name},
            {"parts", parts},
            {"directions", directions},
            {"fixture", model.fixture ? json(*model.fixture) : json(nullptr)},
            // Up in the 3D view: against gravity where the model has it.
            {"up", model.gravity ? json({-model.directions[*model.gravity].vector[0], -model.directions[*model.gravity].vector[1],
                                         -model.directions[*model.gravity].vector[2]})
                                 : json(nullptr)},
            {"criterion", to_string(o.criterion)},
            {"cost", o.cost},
            {"proven_optimal", o.proven_optimal},
            {"makespan", timed.schedule.makespan},
            {"lanes", timed.schedule.lanes}};
}

void add_meshes(Page& page, const Model& model, const ReportOptions& o) {
    if (o.meshes.empty() || o.three_js.empty()) {
        page.data["meshes"] = nullptr;
        return;
    }
    if (o.meshes.size() != model.part_count())
        throw std::invalid_argument(fmt::format("write_report: {} meshes for {} parts", o.meshes.size(), model.part_count()));
    // Library callers hand in plain arrays: the quantisation and the thinning index and scale
    // them, so they must be whole, finite and in range (the mesh reader's are).
    for (std::size_t p = 0; p < o.meshes.size(); ++p) {
        const ReportMesh& mesh = o.meshes[p];
        if (mesh.positions.size() % 3 != 0 || mesh.triangles.size() % 3 != 0)
            throw std::invalid_argument(fmt::format("write_report: mesh {}: positions and triangles come in threes", p));
        for (float x : mesh.positions)
            if (!std::isfinite(x)) throw std::invalid_argument(fmt::format("write_report: mesh {}: a coordinate is not finite", p));
        const std::size_t vertices = mesh.positions.size() / 3;
        for (std::uint32_t v : mesh.triangles)
            if (v >= vertices)
                throw std::invalid_argument(fmt::format("write_report: mesh {}: vertex {} of {}", p, v, vertices));
    }
    page.data["meshes"] = meshes_json(o.meshes, o.max_mesh_triangles);
    page.three = true;
}

}  // namespace

ReportSummary write_report(std::ostream& out, const Feasibility& feasibility, const RepairPlan& plan, const ReportOptions& o) {
    const Model& model = feasibility.model();
    const CostModel costs(feasibility);
    const PlanCost timed = evaluate(plan, Criterion::makespan, costs);
    Page page{head_json(feasibility, o, timed), o.title, false};
    page.data["kind"] = "repair";
    page.data["faulty"] = indices(plan.faulty);
    GraphExcerpt graph(feasibility, Mode::assembly, o.max_graph_hyperarcs);
    json steps = json::array();
    json plan_arcs = json::array();
    for (std::size_t k = 0; k < plan.disassembly.size(); ++k) {
        json s = step_json(model, plan.disassembly[k], "disassembly", timed.disassembly_times[k], timed.schedule.disassembly[k]);
        s["aside"] = k < plan.removed.size() ? indices(plan.removed[k]) : json::array();
        s["arc"] = graph.add_task(plan.disassembly[k]);
        plan_arcs.push_back(s["arc"]);
        steps.push_back(std::move(s));
    }
    for (std::size_t k = 0; k < plan.replacements.size(); ++k) {
        const Replacement& r = plan.replacements[k];
        const ScheduledTask& when = timed.schedule.replacements[k];
        steps.push_back({{"phase", "replacement"},
                         {"text", replacement_text(model, plan, r)},
                         {"kind", to_string(r.kind)},
                         {"piece", indices(r.piece)},
                         {"time", timed.replacement_costs[k]},
                         {"start", when.start},
                         {"end", when.end},
                         {"lane", when.lane}});
    }
    json reassembly_arcs = json::array();
    for (std::size_t k = 0; k < plan.reassembly.size(); ++k) {
        json s = step_json(model, plan.reassembly[k], "reassembly", timed.reassembly_times[k], timed.schedule.reassembly[k]);
        s["arc"] = graph.add_task(plan.reassembly[k]);
        reassembly_arcs.push_back(s["arc"]);
        steps.push_back(std::move(s));
    }
    graph.expand_around();
    page.data["steps"] = steps;
    page.data["graph"] = graph.to_json();
    page.data["graph"]["trees"] = {{{"label", "disassembly"}, {"arcs", plan_arcs}},
                                   {{"label", "reassembly"}, {"arcs", reassembly_arcs}}};
    add_meshes(page, model, o);
    return write_page(out, page, o);
}

ReportSummary write_report(std::ostream& out, const Feasibility& feasibility, const AssemblyPlan& plan,
                           const ReportOptions& o) {
    const Model& model = feasibility.model();
    const CostModel costs(feasibility);
    const PlanCost timed = evaluate(plan, Criterion::makespan, costs);
    Page page{head_json(feasibility, o, timed), o.title, false};
    page.data["kind"] = to_string(plan.mode);
    page.data["faulty"] = json::array();
    GraphExcerpt graph(feasibility, plan.mode, o.max_graph_hyperarcs);
    const bool assembling = plan.mode == Mode::assembly;
    const auto& times = assembling ? timed.reassembly_times : timed.disassembly_times;
    const auto& schedule = assembling ? timed.schedule.reassembly : timed.schedule.disassembly;
    json steps = json::array();
    json arcs = json::array();
    for (std::size_t k = 0; k < plan.tasks.size(); ++k) {
        json s = step_json(model, plan.tasks[k], to_string(plan.mode), times[k], schedule[k]);
        s["arc"] = graph.add_task(plan.tasks[k]);
        arcs.push_back(s["arc"]);
        steps.push_back(std::move(s));
    }
    graph.expand_around();
    page.data["steps"] = steps;
    page.data["graph"] = graph.to_json();
    page.data["graph"]["trees"] = {{{"label", to_string(plan.mode)}, {"arcs", arcs}}};
    add_meshes(page, model, o);
    return write_page(out, page, o);
}

}  // namespace aoplan
