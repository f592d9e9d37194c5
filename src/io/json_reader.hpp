#pragma once
// Reading JSON input files with messages that name the file and the place: line and column for
// syntax errors, a JSON pointer for everything else. Shared by the model, resources and state
// loaders; private to the library.

#include <initializer_list>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aoplan/errors.hpp"
#include "aoplan/model/model.hpp"
#include "aoplan/model/requirement.hpp"
#include "aoplan/model/suggest.hpp"

namespace aoplan::io {

using json = nlohmann::json;

// Text input files (models, resources, states, CSV matrices, names, poses) are refused past this
// size: the largest real ones are a few MiB.
inline constexpr std::size_t max_input_bytes = std::size_t{256} << 20;
// The whole file, or standard input for "-"; an InputError for a directory, an unreadable file or
// one past max_input_bytes.
[[nodiscard]] std::string read_file(const std::string& path);
[[nodiscard]] std::string escape_pointer_token(const std::string& key);
// The offset of the first byte that is not part of well-formed UTF-8, or npos: names become
// JSON strings, which must be UTF-8.
[[nodiscard]] std::size_t invalid_utf8(const std::string& text);
// "line L, column C" of a byte offset.
[[nodiscard]] std::string line_column(const std::string& text, std::size_t byte);
// Parses, refusing repeated keys; syntax errors give line and column.
[[nodiscard]] json parse_json(const std::string& text, const std::string& file);

// Walks a parsed document, keeping the file name for messages. Each function takes the
// value and its JSON pointer.
class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& place, const std::string& what) const {
        throw InputError(file_, place.empty() ? "/" : place, what);
    }

    void require_object(const json& j, const std::string& at, std::initializer_list<const char*> allowed) const {
        if (!j.is_object()) fail(at, "expected an object");
        for (auto it = j.begin(); it != j.end(); ++it) {
            bool known = false;
            for (const char* k : allowed) known = known || it.key() == k;
            if (!known) {
                std::string keys;
                for (const char* k : allowed) keys += (keys.empty() ? "" : ", ") + std::string(k);
                // A near key is almost always the one meant ("contact"); else the whole list.
                std::string hint = did_you_mean(it.key(), std::vector<std::string>(allowed.begin(), allowed.end()));
                if (hint.empty()) hint = fmt::format(" (allowed: {})", keys);
                fail(at + "/" + escape_pointer_token(it.key()), fmt::format("unknown key \"{}\"{}", it.key(), hint));
            }
        }
    }
    const json& require_array(const json& j, const std::string& at) const {
        if (!j.is_array()) fail(at, "expected an array");
        return j;
    }
    std::string require_string(const json& j, const std::string& at) const {
        if (!j.is_string()) fail(at, "expected a string");
        return j.get<std::string>();
    }
    double require_number(const json& j, const std::string& at) const {
        if (!j.is_number()) fail(at, "expected a number");
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(at, "expected a finite number");
        return v;
    }
    bool require_bool(const json& j, const std::string& at) const {
        if (!j.is_boolean()) fail(at, "expected true or false");
        return j.get<bool>();
    }

    Requirement requirement(const json& j, const std::string& at) const {
        if (!j.is_object()) fail(at, "expected an object of tools and quantities");
        Requirement r;
        for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string place = at + "/" + escape_pointer_token(it.key());
            if (it.key() == "tools") {
                require_array(*it, place);
                for (std::size_t k = 0; k < it->size(); ++k) {
                    const std::string tool = require_string((*it)[k], place + "/" + std::to_string(k));
                    if (tool.empty()) fail(place + "/" + std::to_string(k), "empty tool name");
                    if (!r.tools.insert(tool).second) fail(place + "/" + std::to_string(k), "tool \"" + tool + "\" listed twice");
                }
            } else {
                if (it.key().empty()) fail(place, "empty quantity name");
                const double v = require_number(*it, place);
                if (v < 0) fail(place, fmt::format("negative quantity {} {:g}", it.key(), v));
                r.quantities[it.key()] = v;
            }
        }
        return r;
    }

    ModeRequirements mode_requirements(const json& j, const std::string& at) const {
        require_object(j, at, {"assembly", "disassembly"});
        ModeRequirements r;
        if (j.contains("assembly")) r.assembly = requirement(j["assembly"], at + "/assembly");
        if (j.contains("disassembly")) r.disassembly = requirement(j["disassembly"], at + "/disassembly");
        return r;
    }

    double seconds(const json& j, const std::string& at) const {
        const double v = require_number(j, at);
        if (v < 0) fail(at, fmt::format("negative time {:g}", v));
        return v;
    }

    // {"assembly": s, "disassembly": s}, either optional, starting from `defaults`.
    ModeTimes mode_times(const json& j, const std::string& at, ModeTimes defaults = {}) const {
        require_object(j, at, {"assembly", "disassembly"});
        if (j.contains("assembly")) defaults.assembly = seconds(j["assembly"], at + "/assembly");
        if (j.contains("disassembly")) defaults.disassembly = seconds(j["disassembly"], at + "/disassembly");
        return defaults;
    }

    const std::string& file() const { return file_; }

private:
    std::string file_;
};


}  // namespace aoplan::io
