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

std::optional<std::size_t> Model::stock_of(PartIndex p) const {
    std::optional<std::size_t> by_type;
    for (std::size_t k = 0; k < stock.size(); ++k) {
        if (stock[k].kind == StockKind::part && stock[k].name == parts[p].id) return k;
        if (stock[k].kind == StockKind::part_type && !parts[p].type.empty() && stock[k].name == parts[p].type) by_type = k;
    }
    return by_type;
}

std::optional<std::size_t> Model::stock_of_attachment(std::size_t a) const {
    if (!attachments[a].single_use || attachments[a].type.empty()) return std::nullopt;
    for (std::size_t k = 0; k < stock.size(); ++k)
        if (stock[k].kind == StockKind::attachment_type && stock[k].name == attachments[a].type) return k;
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
