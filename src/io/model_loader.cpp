#include "aoplan/io/model_loader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aoplan/errors.hpp"
#include "aoplan/model/suggest.hpp"
#include "io/json_reader.hpp"

namespace aoplan {
namespace {

using json = nlohmann::json;
using io::escape_pointer_token;
using io::parse_json;
using io::read_file;
using io::Reader;

class ModelParser {
public:
    ModelParser(const json& doc, std::string file) : doc_(doc), in_(std::move(file)) { model_.file = in_.file(); }

    Model parse() {
        in_.require_object(doc_, "", {"name", "directions", "parts", "contacts", "blocking", "attachments", "tasks",
                                      "unstable", "gravity", "fixture", "spares", "stock", "spare_modules", "resources",
                                      "costs"});
        if (doc_.contains("name")) model_.name = in_.require_string(doc_["name"], "/name");
        directions();
        parts();
        contacts();
        blocking();
        contradictions();
        attachments();
        tasks();
        unstable();
        setup();
        spares();
        if (doc_.contains("resources")) model_.resources = in_.requirement(doc_["resources"], "/resources");
        costs();
        return std::move(model_);
    }

private:
    void directions() {
        if (!doc_.contains("directions")) {
            const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
            for (int k = 0; k < 6; ++k) {
                Direction d{names[k], {0, 0, 0}};
                d.vector[static_cast<std::size_t>(k / 2)] = k % 2 == 0 ? 1.0 : -1.0;
                model_.directions.push_back(d);
            }
        } else {
            const json& ds = doc_["directions"];
            if (!ds.is_object()) in_.fail("/directions", "expected an object of direction names to [x, y, z] vectors");
            if (ds.empty()) in_.fail("/directions", "no directions");
            for (auto it = ds.begin(); it != ds.end(); ++it) {
                const std::string at = "/directions/" + escape_pointer_token(it.key());
                if (it.key().empty()) in_.fail(at, "empty direction name");
                if (!it->is_array() || it->size() != 3) in_.fail(at, "expected a vector [x, y, z]");
                Direction d{it.key(), {}};
                double norm = 0;
                for (std::size_t k = 0; k < 3; ++k) {
                    d.vector[k] = in_.require_number((*it)[k], at + "/" + std::to_string(k));
                    norm += d.vector[k] * d.vector[k];
                }
                if (norm == 0) in_.fail(at, "zero vector is not a direction");
                norm = std::sqrt(norm);
                for (auto& c : d.vector) c /= norm;
                model_.directions.push_back(d);
            }
        }
        const auto& ds = model_.directions;
        auto same = [](const Direction& a, const Direction& b, double sign) {
            double err = 0;
            for (std::size_t k = 0; k < 3; ++k) err += std::abs(a.vector[k] - sign * b.vector[k]);
            return err < 1e-9;
        };
        model_.opposite.assign(ds.size(), 0);
        for (DirectionIndex a = 0; a < ds.size(); ++a) {
            bool found = false;
            for (DirectionIndex b = 0; b < ds.size(); ++b) {
                if (b != a && same(ds[a], ds[b], 1.0))
                    in_.fail("/directions/" + escape_pointer_token(ds[b].name),
                             "direction \"" + ds[b].name + "\" is the same as \"" + ds[a].name + "\"");
                if (same(ds[a], ds[b], -1.0)) {
                    model_.opposite[a] = b;
                    found = true;
                }
            }
            if (!found)
                in_.fail("/directions/" + escape_pointer_token(ds[a].name),
                         "the direction set is not closed under negation: \"" + ds[a].name + "\" has no opposite");
        }
    }

    void parts() {
        if (!doc_.contains("parts")) in_.fail("", "missing \"parts\"");
        const json& ps = in_.require_array(doc_["parts"], "/parts");
        if (ps.empty()) in_.fail("/parts", "a product needs at least one part");
        for (std::size_t k = 0; k < ps.size(); ++k) {
            const std::string at = "/parts/" + std::to_string(k);
            in_.require_object(ps[k], at, {"id", "name", "mesh", "type", "consumable"});
            if (!ps[k].contains("id")) in_.fail(at, "missing \"id\"");
            Part p;
            p.id = in_.require_string(ps[k]["id"], at + "/id");
            if (p.id.empty()) in_.fail(at + "/id", "empty part id");
            if (ps[k].contains("name")) p.name = in_.require_string(ps[k]["name"], at + "/name");
            if (ps[k].contains("mesh")) p.mesh = in_.require_string(ps[k]["mesh"], at + "/mesh");
            if (ps[k].contains("type")) {
                p.type = in_.require_string(ps[k]["type"], at + "/type");
                if (p.type.empty()) in_.fail(at + "/type", "empty part type");
            }
            if (ps[k].contains("consumable")) p.consumable = in_.require_bool(ps[k]["consumable"], at + "/consumable");
            if (!index_.emplace(p.id, model_.parts.size()).second) in_.fail(at + "/id", "duplicate part id \"" + p.id + "\"");
            model_.parts.push_back(std::move(p));
        }
    }

    PartIndex part(const json& j, const std::string& at) const {
        const std::string id = in_.require_string(j, at);
        auto it = index_.find(id);
        if (it == index_.end()) in_.fail(at, fmt::format("unknown part \"{}\"{}", id, did_you_mean(id, model_.part_ids())));
        return it->second;
    }

    // A list of distinct part ids.
    PartSet part_list(const json& j, const std::string& at, std::size_t at_least) const {
        in_.require_array(j, at);
        PartSet s;
        for (std::size_t k = 0; k < j.size(); ++k) {
            const PartIndex p = part(j[k], at + "/" + std::to_string(k));
            if (s.contains(p)) in_.fail(at + "/" + std::to_string(k), "part \"" + model_.parts[p].id + "\" listed twice");
            s.insert(p);
        }
        if (s.size() < at_least) in_.fail(at, fmt::format("expected at least {} part{}", at_least, at_least == 1 ? "" : "s"));
        return s;
    }

    DirectionIndex direction(const json& j, const std::string& at) const {
        const std::string name = in_.require_string(j, at);
        auto d = model_.find_direction(name);
        if (!d) {
            std::vector<std::string> names;
            for (const Direction& e : model_.directions) names.push_back(e.name);
            in_.fail(at, fmt::format("unknown direction \"{}\"{}", name, did_you_mean(name, names)));
        }
        return *d;
    }

    std::vector<DirectionIndex> direction_list(const json& j, const std::string& at) const {
        in_.require_array(j, at);
        std::vector<DirectionIndex> out;
        for (std::size_t k = 0; k < j.size(); ++k) {
            const DirectionIndex d = direction(j[k], at + "/" + std::to_string(k));
            for (auto e : out)
                if (e == d) in_.fail(at + "/" + std::to_string(k), "direction \"" + model_.directions[d].name + "\" listed twice");
            out.push_back(d);
        }
        return out;
    }

    // Two parts, distinct, in the given order.
    std::pair<PartIndex, PartIndex> part_pair(const json& j, const std::string& at) const {
        if (!j.is_array() || j.size() != 2) in_.fail(at, "expected two part ids");
        const PartIndex a = part(j[0], at + "/0");
        const PartIndex b = part(j[1], at + "/1");
        if (a == b) in_.fail(at, "a part \"" + model_.parts[a].id + "\" cannot touch or block itself");
        return {a, b};
    }

    void contacts() {
        if (!doc_.contains("contacts")) return;
        const json& cs = in_.require_array(doc_["contacts"], "/contacts");
        std::set<std::pair<PartIndex, PartIndex>> seen;
        for (std::size_t k = 0; k < cs.size(); ++k) {
            const std::string at = "/contacts/" + std::to_string(k);
            in_.require_object(cs[k], at, {"parts", "free"});
            if (!cs[k].contains("parts")) in_.fail(at, "missing \"parts\"");
            Contact c;
            std::tie(c.first, c.second) = part_pair(cs[k]["parts"], at + "/parts");
            if (!seen.insert(std::minmax(c.first, c.second)).second)
                in_.fail(at + "/parts", "a second contact between \"" + model_.parts[c.first].id + "\" and \"" +
                                            model_.parts[c.second].id + "\": give each pair one contact");
            if (cs[k].contains("free")) c.free = direction_list(cs[k]["free"], at + "/free");
            model_.contacts.push_back(std::move(c));
        }
    }

    void blocking() {
        if (!doc_.contains("blocking")) return;
        const json& bs = in_.require_array(doc_["blocking"], "/blocking");
        for (std::size_t k = 0; k < bs.size(); ++k) {
            const std::string at = "/blocking/" + std::to_string(k);
            in_.require_object(bs[k], at, {"part", "by", "directions"});
            for (const char* key : {"part", "by", "directions"})
                if (!bs[k].contains(key)) in_.fail(at, std::string("missing \"") + key + "\"");
            Blocking b;
            b.part = part(bs[k]["part"], at + "/part");
            b.by = part(bs[k]["by"], at + "/by");
            if (b.part == b.by) in_.fail(at, "a part \"" + model_.parts[b.part].id + "\" cannot block itself");
            b.directions = direction_list(bs[k]["directions"], at + "/directions");
            if (b.directions.empty()) in_.fail(at + "/directions", "no directions");
            model_.blocking.push_back(std::move(b));
        }
    }

    // A contact's `free` list says along which directions its first part may leave the second;
    // a blocking entry that says the opposite is a contradiction, which the loader would
    // otherwise settle silently (blocked wins). Read from either side: "a" blocked by "b" along d
    // is "b" blocked by "a" along -d (DESIGN §2). Blocking entries never contradict each other
    // (they only add), and a blocking entry along a direction that the contact blocks anyway is
    // merely redundant.
    void contradictions() const {
        std::map<std::pair<PartIndex, PartIndex>, std::size_t> contact_of;
        for (std::size_t k = 0; k < model_.contacts.size(); ++k)
            if (model_.contacts[k].free) contact_of[{model_.contacts[k].first, model_.contacts[k].second}] = k;
        if (contact_of.empty()) return;
        auto free_at = [&](std::size_t contact, DirectionIndex d) -> std::optional<std::size_t> {
            const auto& free = *model_.contacts[contact].free;
            for (std::size_t i = 0; i < free.size(); ++i)
                if (free[i] == d) return i;
            return std::nullopt;
        };
        auto id = [&](PartIndex p) { return model_.parts[p].id; };
        auto name = [&](DirectionIndex d) { return model_.directions[d].name; };
        for (std::size_t k = 0; k < model_.blocking.size(); ++k) {
            const Blocking& b = model_.blocking[k];
            for (std::size_t m = 0; m < b.directions.size(); ++m) {
                const DirectionIndex d = b.directions[m];
                const std::string at = fmt::format("/blocking/{}/directions/{}", k, m);
                const std::string said = fmt::format("\"{}\" blocked by \"{}\" along {}", id(b.part), id(b.by), name(d));
                if (auto c = contact_of.find({b.part, b.by}); c != contact_of.end())
                    if (auto i = free_at(c->second, d))
                        in_.fail(at, fmt::format("{} contradicts /contacts/{}/free/{}, where \"{}\" may leave \"{}\" along {}",
                                                 said, c->second, *i, id(b.part), id(b.by), name(d)));
                if (auto c = contact_of.find({b.by, b.part}); c != contact_of.end())
                    if (auto i = free_at(c->second, model_.opposite[d]))
                        in_.fail(at, fmt::format("{} contradicts /contacts/{}/free/{}, where \"{}\" may leave \"{}\" along {} "
                                                 "(and so \"{}\" may leave \"{}\" along {})",
                                                 said, c->second, *i, id(b.by), id(b.part), name(model_.opposite[d]),
                                                 id(b.part), id(b.by), name(d)));
            }
        }
    }

    void attachments() {
        if (!doc_.contains("attachments")) return;
        const json& as = in_.require_array(doc_["attachments"], "/attachments");
        std::unordered_set<std::string> ids;
        for (std::size_t k = 0; k < as.size(); ++k) {
            const std::string at = "/attachments/" + std::to_string(k);
            in_.require_object(as[k], at,
                               {"id", "type", "parts", "permanent", "single_use", "covered_by", "requires", "time"});
            Attachment a;
            a.id = as[k].contains("id") ? in_.require_string(as[k]["id"], at + "/id") : fmt::format("attachment-{}", k);
            if (a.id.empty()) in_.fail(at + "/id", "empty attachment id");
            if (!ids.insert(a.id).second) in_.fail(at + "/id", "duplicate attachment id \"" + a.id + "\"");
            if (as[k].contains("type")) a.type = in_.require_string(as[k]["type"], at + "/type");
            if (!as[k].contains("parts")) in_.fail(at, "missing \"parts\"");
            a.parts = part_list(as[k]["parts"], at + "/parts", 2).indices();
            if (as[k].contains("permanent")) a.permanent = in_.require_bool(as[k]["permanent"], at + "/permanent");
            if (as[k].contains("single_use")) a.single_use = in_.require_bool(as[k]["single_use"], at + "/single_use");
            if (as[k].contains("covered_by")) {
                a.covered_by = part_list(as[k]["covered_by"], at + "/covered_by", 1);
                PartSet own;
                for (auto p : a.parts) own.insert(p);
                if (a.covered_by.intersects(own))
                    in_.fail(at + "/covered_by", "an attachment cannot be covered by its own part " +
                                                     model_.label(a.covered_by & own, ", "));
            }
            if (as[k].contains("requires")) a.requirements = in_.mode_requirements(as[k]["requires"], at + "/requires");
            if (as[k].contains("time")) a.time = in_.mode_times(as[k]["time"], at + "/time");
            model_.attachments.push_back(std::move(a));
        }
    }

    void tasks() {
        if (!doc_.contains("tasks")) return;
        const json& ts = in_.require_array(doc_["tasks"], "/tasks");
        std::set<std::pair<PartSet, PartSet>> seen;
        for (std::size_t k = 0; k < ts.size(); ++k) {
            const std::string at = "/tasks/" + std::to_string(k);
            in_.require_object(ts[k], at, {"split", "feasible", "requires", "time"});
            if (!ts[k].contains("split")) in_.fail(at, "missing \"split\"");
            const json& split = ts[k]["split"];
            if (!split.is_array() || split.size() != 2) in_.fail(at + "/split", "expected two lists of part ids");
            TaskAnnotation t;
            t.place = at;
            t.first = part_list(split[0], at + "/split/0", 1);
            t.second = part_list(split[1], at + "/split/1", 1);
            if (t.first.intersects(t.second))
                in_.fail(at + "/split", "the two sides overlap in " + model_.label(t.first & t.second, ", "));
            if (ts[k].contains("feasible")) t.feasible = in_.require_bool(ts[k]["feasible"], at + "/feasible");
            if (ts[k].contains("requires")) t.requirements = in_.mode_requirements(ts[k]["requires"], at + "/requires");
            if (ts[k].contains("time")) t.time = in_.mode_times(ts[k]["time"], at + "/time");
            if (!seen.insert(std::minmax(t.first, t.second)).second)
                in_.fail(at + "/split", "a second annotation of the same split: give each split one annotation");
            model_.tasks.push_back(std::move(t));
        }
    }

    void unstable() {
        if (!doc_.contains("unstable")) return;
        const json& us = in_.require_array(doc_["unstable"], "/unstable");
        const PartSet all = model_.all_parts();
        for (std::size_t k = 0; k < us.size(); ++k) {
            const std::string at = "/unstable/" + std::to_string(k);
            PartSet s = part_list(us[k], at, 1);
            if (s.size() == 1) in_.fail(at, "a single part is always a subassembly; it cannot be unstable");
            if (s == all) in_.fail(at, "the whole product cannot be unstable");
            if (auto same = std::find(model_.unstable.begin(), model_.unstable.end(), s); same != model_.unstable.end())
                in_.fail(at, fmt::format("the same subassembly as /unstable/{}: list each once", same - model_.unstable.begin()));
            model_.unstable.push_back(std::move(s));
        }
    }

    void setup() {
        if (doc_.contains("gravity")) model_.gravity = direction(doc_["gravity"], "/gravity");
        if (doc_.contains("fixture")) model_.fixture = part(doc_["fixture"], "/fixture");
    }

    // A name in `spares` or `stock`: a part id, a part type, or (in `stock`) the type of a
    // single-use attachment; never two of these.
    StockItem stock_kind(const json& j, const std::string& at, bool attachment_types) const {
        const std::string name = in_.require_string(j, at);
        const bool is_part = index_.count(name) != 0;
        bool is_type = false, is_attachment_type = false;
        for (const Part& p : model_.parts) is_type = is_type || p.type == name;
        if (attachment_types)
            for (const Attachment& a : model_.attachments) is_attachment_type = is_attachment_type || (a.single_use && a.type == name);
        if (int(is_part) + int(is_type) + int(is_attachment_type) > 1)
            in_.fail(at, "\"" + name + "\" names more than one of a part id, a part type and a single-use attachment type: rename one of them");
        if (!is_part && !is_type && !is_attachment_type) {
            std::vector<std::string> names = model_.part_ids();
            for (const Part& p : model_.parts)
                if (!p.type.empty()) names.push_back(p.type);
            if (attachment_types)
                for (const Attachment& a : model_.attachments)
                    if (a.single_use && !a.type.empty()) names.push_back(a.type);
            std::sort(names.begin(), names.end());
            names.erase(std::unique(names.begin(), names.end()), names.end());
            in_.fail(at, fmt::format("unknown {} \"{}\"{}",
                                     attachment_types ? "part, part type or single-use attachment type" : "part or part type",
                                     name, did_you_mean(name, names)));
        }
        return {name, is_part ? StockKind::part : is_type ? StockKind::part_type : StockKind::attachment_type, 1};
    }

    void spared(const StockItem& item) {
        for (PartIndex p = 0; p < model_.parts.size(); ++p)
            if (item.kind == StockKind::part_type ? model_.parts[p].type == item.name
                                                  : item.kind == StockKind::part && model_.parts[p].id == item.name)
                model_.spares.insert(p);
    }

    void spares() {
        std::set<std::string> listed;
        if (doc_.contains("spares")) {
            const json& ss = in_.require_array(doc_["spares"], "/spares");
            for (std::size_t k = 0; k < ss.size(); ++k) {
                const std::string at = "/spares/" + std::to_string(k);
                StockItem item = stock_kind(ss[k], at, false);
                if (!listed.insert(item.name).second) in_.fail(at, "\"" + item.name + "\" listed twice");
                spared(item);
                model_.stock.push_back(std::move(item));
            }
        }
        if (doc_.contains("stock")) {
            // The stock says how many there are; a kind it names is spared even if `spares` does
            // not list it, and a kind with none on hand is not spared at all.
            const json& st = doc_["stock"];
            if (!st.is_object()) in_.fail("/stock", "expected an object of part ids or types to counts");
            model_.stock.clear();
            model_.spares = PartSet{};
            for (auto it = st.begin(); it != st.end(); ++it) {
                const std::string at = "/stock/" + escape_pointer_token(it.key());
                StockItem item = stock_kind(json(it.key()), at, true);
                if (!it->is_number_integer() && !it->is_number_unsigned()) in_.fail(at, "expected a whole number of spares");
                if (it->is_number_integer() && it->get<long long>() < 0) in_.fail(at, "a negative stock");
                item.count = it->get<std::size_t>();
                if (item.count > 0) spared(item);
                model_.stock.push_back(std::move(item));
            }
            for (const std::string& name : listed) {
                bool stocked = false;
                for (const StockItem& item : model_.stock) stocked = stocked || item.name == name;
                if (!stocked)
                    in_.fail("/stock", "\"" + name + "\" is in \"spares\" but not in \"stock\": say how many are on hand");
            }
        }
        if (!doc_.contains("spare_modules")) return;
        const json& ms = in_.require_array(doc_["spare_modules"], "/spare_modules");
        for (std::size_t k = 0; k < ms.size(); ++k) {
            const std::string at = "/spare_modules/" + std::to_string(k);
            PartSet s = part_list(ms[k], at, 1);
            if (s.size() == 1) in_.fail(at, "a spare module of one part is a spare part: list it in \"spares\"");
            const auto& modules = model_.spare_modules;
            if (auto same = std::find(modules.begin(), modules.end(), s); same != modules.end())
                in_.fail(at, fmt::format("the same module as /spare_modules/{}: list each once", same - modules.begin()));
            model_.spare_modules.push_back(std::move(s));
        }
    }

    void costs() {
        if (!doc_.contains("costs")) return;
        const json& c = doc_["costs"];
        in_.require_object(c, "/costs", {"task", "replace", "tool_change", "direction_change"});
        Costs& out = model_.costs;
        if (c.contains("task")) out.task = in_.mode_times(c["task"], "/costs/task", out.task);
        if (c.contains("replace")) out.replace = in_.seconds(c["replace"], "/costs/replace");
        if (c.contains("tool_change")) out.tool_change = in_.seconds(c["tool_change"], "/costs/tool_change");
        if (c.contains("direction_change")) out.direction_change = in_.seconds(c["direction_change"], "/costs/direction_change");
    }

    const json& doc_;
    Reader in_;
    Model model_;
    std::unordered_map<std::string, PartIndex> index_;
};

}  // namespace

Model parse_model(const std::string& text, const std::string& file) {
    const json doc = parse_json(text, file);
    return ModelParser(doc, file).parse();
}

Model load_model(const std::string& path) { return parse_model(read_file(path), input_name(path)); }

Resources parse_resources(const std::string& text, const std::string& file) {
    const json doc = parse_json(text, file);
    return Reader(file).requirement(doc, "");
}

Resources load_resources(const std::string& path) { return parse_resources(read_file(path), input_name(path)); }

}  // namespace aoplan
