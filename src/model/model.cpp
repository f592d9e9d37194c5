#include "aoplan/model/model.hpp"

#include <cctype>

#include <fmt/format.h>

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

namespace {

// The ids shown of a long set: enough to recognise it, and its end.
constexpr std::size_t brief_head = 6;
constexpr std::size_t brief_tail = 2;

}  // namespace

std::string Model::brief_label(const PartSet& s, const char* separator) const {
    const std::size_t n = s.size();
    if (n <= brief_parts) return label(s, separator);
    std::string out;
    std::size_t k = 0;
    s.for_each([&](PartIndex i) {
        if (k < brief_head || k >= n - brief_tail) {
            if (!out.empty()) out += separator;
            out += parts[i].id;
        }
        if (k + 1 == brief_head) {
            out += separator;
            out += "\u2026";
        }
        ++k;
    });
    return out;
}

std::string Model::braced(const PartSet& s) const {
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "{" + std::string + "}".
    std::string out = "{";
    out += brief_label(s);
    out += '}';
    if (s.size() > brief_parts) out += fmt::format(" ({} parts)", s.size());
    return out;
}

std::vector<std::string> Model::part_ids() const {
    std::vector<std::string> out;
    out.reserve(parts.size());
    for (const Part& p : parts) out.push_back(p.id);
    return out;
}

bool names_its_type(const Attachment& a) {
    if (a.type.empty()) return true;
    // Lower case, every run of other characters one space, padded: words can then be found whole.
    auto words = [](const std::string& text) {
        std::string out = " ";
        for (char c : text) {
            const auto u = static_cast<unsigned char>(c);
            if (std::isalnum(u)) out += static_cast<char>(std::tolower(u));
            else if (out.back() != ' ') out += ' ';
        }
        if (out.back() != ' ') out += ' ';
        return out;
    };
    const std::string id = words(a.id), type = words(a.type);
    if (type == " ") return false;
    const std::string stem = type.substr(0, type.size() - 1);  // without its last space
    for (const std::string& w : {type, stem + "s ", stem + "es "})
        if (id.find(w) != std::string::npos) return true;
    return false;
}

std::vector<std::string> Model::ids(const PartSet& s) const {
    std::vector<std::string> out;
    s.for_each([&](PartIndex i) { out.push_back(parts[i].id); });
    return out;
}

}  // namespace aoplan
