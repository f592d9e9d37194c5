#include "aoplan/io/state_loader.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/model/suggest.hpp"
#include "io/json_reader.hpp"

namespace aoplan {
namespace {

using io::json;

class StateParser {
public:
    StateParser(const json& doc, const std::string& file, const Model& model) : doc_(doc), in_(file), model_(model) {}

    RepairState parse() {
        in_.require_object(doc_, "", {"faulty", "bench", "replaced", "seized", "lost_tools", "resources", "failed"});
        RepairState s;
        s.file = in_.file();
        if (!doc_.contains("faulty")) in_.fail("", "missing \"faulty\": the faulty part ids");
        s.faulty = parts(doc_["faulty"], "/faulty");
        if (s.faulty.empty()) in_.fail("/faulty", "no faulty part");
        if (doc_.contains("bench")) bench(s);
        if (doc_.contains("replaced")) s.replaced = in_.require_bool(doc_["replaced"], "/replaced");
        if (doc_.contains("seized")) {
            const json& list = in_.require_array(doc_["seized"], "/seized");
            for (std::size_t k = 0; k < list.size(); ++k) {
                const std::string at = "/seized/" + std::to_string(k);
                const std::string id = in_.require_string(list[k], at);
                const auto& as = model_.attachments;
                auto it = std::find_if(as.begin(), as.end(), [&](const Attachment& a) { return a.id == id; });
                if (it == as.end()) {
                    std::vector<std::string> ids;
                    for (const Attachment& a : as) ids.push_back(a.id);
                    in_.fail(at, fmt::format("unknown attachment \"{}\"{}", id, did_you_mean(id, ids)));
                }
                s.seized.push_back(static_cast<std::size_t>(it - as.begin()));
            }
        }
        if (doc_.contains("lost_tools")) {
            const json& list = in_.require_array(doc_["lost_tools"], "/lost_tools");
            for (std::size_t k = 0; k < list.size(); ++k)
                s.lost_tools.push_back(in_.require_string(list[k], "/lost_tools/" + std::to_string(k)));
        }
        if (doc_.contains("resources")) s.resources = in_.requirement(doc_["resources"], "/resources");
        if (doc_.contains("failed")) failed(s);
        return s;
    }

private:
    PartSet parts(const json& j, const std::string& at) const {
        in_.require_array(j, at);
        PartSet out;
        for (std::size_t k = 0; k < j.size(); ++k) {
            const std::string place = at + "/" + std::to_string(k);
            const auto p = model_.find_part(in_.require_string(j[k], place));
            if (!p) {
                const std::string id = j[k].get<std::string>();
                in_.fail(place, fmt::format("unknown part \"{}\"{}", id, did_you_mean(id, model_.part_ids())));
            }
            if (out.contains(*p)) in_.fail(place, "part \"" + model_.parts[*p].id + "\" listed twice");
            out.insert(*p);
        }
        return out;
    }

    void bench(RepairState& s) const {
        const json& list = in_.require_array(doc_["bench"], "/bench");
        PartSet seen;
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string at = "/bench/" + std::to_string(k);
            PartSet piece = parts(list[k], at);
            if (piece.empty()) in_.fail(at, "an empty piece");
            if (piece.intersects(seen))
                in_.fail(at, "parts " + model_.label(piece & seen, ", ") + " lie in two pieces at once");
            seen |= piece;
            s.bench.push_back(std::move(piece));
        }
        if (seen != model_.all_parts())
            in_.fail("/bench", "the bench does not hold parts " + model_.label(model_.all_parts() - seen, ", ") +
                                   ": list every piece, the untouched ones too");
    }

    void failed(RepairState& s) const {
        const json& list = in_.require_array(doc_["failed"], "/failed");
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string at = "/failed/" + std::to_string(k);
            in_.require_object(list[k], at, {"split", "mode"});
            if (!list[k].contains("split")) in_.fail(at, "missing \"split\"");
            const json& split = list[k]["split"];
            if (!split.is_array() || split.size() != 2) in_.fail(at + "/split", "expected two lists of part ids");
            FailedTask t;
            t.first = parts(split[0], at + "/split/0");
            t.second = parts(split[1], at + "/split/1");
            if (t.first.empty() || t.second.empty() || t.first.intersects(t.second))
                in_.fail(at + "/split", "the two sides must be non-empty and disjoint");
            if (list[k].contains("mode")) {
                const std::string m = in_.require_string(list[k]["mode"], at + "/mode");
                if (m != "assembly" && m != "disassembly") in_.fail(at + "/mode", "expected assembly or disassembly");
                t.mode = m == "assembly" ? Mode::assembly : Mode::disassembly;
            }
            s.failed.push_back(t);
        }
    }

    const json& doc_;
    io::Reader in_;
    const Model& model_;
};

}  // namespace

RepairState parse_state(const std::string& text, const std::string& file, const Model& model) {
    const json doc = io::parse_json(text, file);
    return StateParser(doc, file, model).parse();
}

RepairState load_state(const std::string& path, const Model& model) {
    return parse_state(io::read_file(path), input_name(path), model);
}

}  // namespace aoplan
