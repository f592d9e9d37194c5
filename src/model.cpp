#include "aoplan/model.hpp"

namespace aoplan {

const char* to_string(Mode m) { return m == Mode::assembly ? "assembly" : "disassembly"; }

std::optional<PartIndex> Model::find_part(const std::string& id) const {
    for (PartIndex i = 0; i < parts.size(); ++i)
        if (parts[i].id == id) return i;
    return std::nullopt;
}

std::optional<DirectionIndex> Model::find_direction(const std::string& direction) const {
    for (DirectionIndex d = 0; d < directions.size(); ++d)
        if (directions[d].name == direction) return d;
    return std::nullopt;
}

std::string Model::label(const PartSet& s, const char* separator) const {
    std::string out;
    s.for_each([&](PartIndex i) {
        if (!out.empty()) out += separator;
        out += parts[i].id;
    });
    return out;
}

std::vector<std::string> Model::ids(const PartSet& s) const {
    std::vector<std::string> out;
    s.for_each([&](PartIndex i) { out.push_back(parts[i].id); });
    return out;
}

}  // namespace aoplan
