#include "aoplan/import/model_writer.hpp"

#include <cmath>
#include <sstream>

#include "aoplan/import/direction_set.hpp"

namespace aoplan::import {
namespace {

using ojson = nlohmann::ordered_json;

// A direction's vector, as small integers when it is a multiple of a {-1, 0, 1} vector (the
// axis and cube diagonals), else as stored.
ojson vector_json(const Direction& d) {
    double largest = 0;
    for (double c : d.vector) largest = std::max(largest, std::abs(c));
    ojson out = ojson::array();
    bool unit = largest > 0;
    for (double c : d.vector) {
        const double r = c / largest;
        unit = unit && (std::abs(r) < 1e-12 || std::abs(std::abs(r) - 1) < 1e-12);
    }
    for (double c : d.vector) {
        if (unit) out.push_back(static_cast<int>(std::lround(c / largest)));
        else out.push_back(c);
    }
    return out;
}

ojson ids(const Model& m, const std::vector<PartIndex>& parts) {
    ojson out = ojson::array();
    for (PartIndex p : parts) out.push_back(m.parts[p].id);
    return out;
}

ojson ids(const Model& m, const PartSet& parts) { return ids(m, parts.indices()); }

ojson direction_names(const Model& m, const std::vector<DirectionIndex>& ds) {
    ojson out = ojson::array();
    for (DirectionIndex d : ds) out.push_back(m.directions[d].name);
    return out;
}

ojson requirement_json(const Requirement& r) {
    ojson out = ojson::object();
    if (!r.tools.empty()) out["tools"] = ojson(std::vector<std::string>(r.tools.begin(), r.tools.end()));
    for (const auto& [name, value] : r.quantities) out[name] = value;
    return out;
}

ojson mode_requirements_json(const ModeRequirements& r) {
    ojson out = ojson::object();
    if (!r.disassembly.empty()) out["disassembly"] = requirement_json(r.disassembly);
    if (!r.assembly.empty()) out["assembly"] = requirement_json(r.assembly);
    return out;
}

bool has_requirements(const ModeRequirements& r) { return !r.disassembly.empty() || !r.assembly.empty(); }

ojson mode_times_json(const ModeTimes& t) { return ojson{{"disassembly", t.disassembly}, {"assembly", t.assembly}}; }

bool has_times(const ModeTimes& t) { return t.disassembly != 0 || t.assembly != 0; }

}  // namespace

ojson model_to_json(const Model& m) {
    ojson out = ojson::object();
    if (!m.name.empty()) out["name"] = m.name;
    if (!is_default_direction_set(m.directions)) {
        ojson ds = ojson::object();
        for (const Direction& d : m.directions) ds[d.name] = vector_json(d);
        out["directions"] = ds;
    }
    ojson parts = ojson::array();
    for (const Part& p : m.parts) {
        ojson j{{"id", p.id}};
        if (!p.name.empty()) j["name"] = p.name;
        if (!p.mesh.empty()) j["mesh"] = p.mesh;
        parts.push_back(j);
    }
    out["parts"] = parts;
    if (!m.contacts.empty()) {
        ojson cs = ojson::array();
        for (const Contact& c : m.contacts) {
            ojson j{{"parts", {m.parts[c.first].id, m.parts[c.second].id}}};
            if (c.free) j["free"] = direction_names(m, *c.free);
            cs.push_back(j);
        }
        out["contacts"] = cs;
    }
    if (!m.blocking.empty()) {
        ojson bs = ojson::array();
        for (const Blocking& b : m.blocking)
            bs.push_back({{"part", m.parts[b.part].id}, {"by", m.parts[b.by].id}, {"directions", direction_names(m, b.directions)}});
        out["blocking"] = bs;
    }
    if (!m.attachments.empty()) {
        ojson as = ojson::array();
        for (const Attachment& a : m.attachments) {
            ojson j{{"id", a.id}};
            if (!a.type.empty()) j["type"] = a.type;
            j["parts"] = ids(m, a.parts);
            if (a.permanent) j["permanent"] = true;
            if (has_requirements(a.requirements)) j["requires"] = mode_requirements_json(a.requirements);
            if (has_times(a.time)) j["time"] = mode_times_json(a.time);
            as.push_back(j);
        }
        out["attachments"] = as;
    }
    if (!m.tasks.empty()) {
        ojson ts = ojson::array();
        for (const TaskAnnotation& t : m.tasks) {
            ojson j{{"split", {ids(m, t.first), ids(m, t.second)}}};
            if (t.feasible) j["feasible"] = *t.feasible;
            if (has_requirements(t.requirements)) j["requires"] = mode_requirements_json(t.requirements);
            if (has_times(t.time)) j["time"] = mode_times_json(t.time);
            ts.push_back(j);
        }
        out["tasks"] = ts;
    }
    if (!m.unstable.empty()) {
        ojson us = ojson::array();
        for (const PartSet& s : m.unstable) us.push_back(ids(m, s));
        out["unstable"] = us;
    }
    if (m.gravity) out["gravity"] = m.directions[*m.gravity].name;
    if (m.fixture) out["fixture"] = m.parts[*m.fixture].id;
    if (!m.spares.empty()) out["spares"] = ids(m, m.spares);
    if (!m.spare_modules.empty()) {
        ojson ms = ojson::array();
        for (const PartSet& s : m.spare_modules) ms.push_back(ids(m, s));
        out["spare_modules"] = ms;
    }
    if (m.resources) out["resources"] = requirement_json(*m.resources);
    const Costs defaults;
    const Costs& c = m.costs;
    if (c.task.disassembly != defaults.task.disassembly || c.task.assembly != defaults.task.assembly ||
        c.replace != defaults.replace || c.tool_change != defaults.tool_change ||
        c.direction_change != defaults.direction_change) {
        out["costs"] = ojson{{"task", mode_times_json(c.task)},
                             {"replace", c.replace},
                             {"tool_change", c.tool_change},
                             {"direction_change", c.direction_change}};
    }
    return out;
}

std::string model_text(const Model& m) {
    // Top-level arrays one element a line; everything else compact.
    const ojson doc = model_to_json(m);
    std::ostringstream out;
    out << "{";
    bool first_key = true;
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        out << (first_key ? "\n" : ",\n") << "  " << ojson(it.key()).dump() << ": ";
        first_key = false;
        const bool listed = it->is_array() && !it->empty() && (it.key() == "parts" || it.key() == "contacts" ||
                                                               it.key() == "blocking" || it.key() == "attachments" ||
                                                               it.key() == "tasks" || it.key() == "unstable" ||
                                                               it.key() == "spare_modules");
        if (listed) {
            out << "[";
            for (std::size_t k = 0; k < it->size(); ++k) out << (k == 0 ? "\n" : ",\n") << "    " << (*it)[k].dump();
            out << "\n  ]";
        } else if (it.key() == "directions") {
            out << "{";
            bool first = true;
            for (auto d = it->begin(); d != it->end(); ++d) {
                out << (first ? "\n" : ",\n") << "    " << ojson(d.key()).dump() << ": " << d->dump();
                first = false;
            }
            out << "\n  }";
        } else {
            out << it->dump();
        }
    }
    out << "\n}\n";
    return out.str();
}

}  // namespace aoplan::import
