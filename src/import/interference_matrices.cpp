#include "aoplan/import/interference_matrices.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/import/direction_set.hpp"

namespace aoplan::import {
namespace {

// The part ids, and where they came from for messages.
std::vector<std::string> part_ids(const MatrixSources& s) {
    const std::size_t n = s.liaisons.size;
    if (!s.names.empty()) {
        if (s.names.size() != n)
            throw InputError(s.names_file, "", fmt::format("{} names for {} parts (the liaison matrix is {} by {})", s.names.size(), n, n, n));
        std::set<std::string> seen;
        for (const std::string& name : s.names)
            if (!seen.insert(name).second) throw InputError(s.names_file, "", fmt::format("the name \"{}\" is given twice", name));
        return s.names;
    }
    // The first file with names among its labels gives the ids; indices only fix the order.
    const CsvMatrix* named = nullptr;
    if (!s.liaisons.labels.empty() && !s.liaisons.labels_are_indices) named = &s.liaisons;
    for (const auto& a : s.axes)
        if (!named && a && !a->labels.empty() && !a->labels_are_indices) named = &*a;
    std::vector<std::string> ids;
    if (named) {
        ids = named->labels;
        std::set<std::string> seen;
        for (const std::string& id : ids)
            if (!seen.insert(id).second) throw InputError(named->file, "header", fmt::format("the part \"{}\" is named twice", id));
    } else {
        for (std::size_t k = 0; k < n; ++k) ids.push_back(fmt::format("p{}", k));
    }
    return ids;
}

// Labels of every file must agree with the ids (names), or count the parts in order (indices).
void check_labels(const CsvMatrix& m, const std::vector<std::string>& ids) {
    if (m.labels.empty()) return;
    if (m.labels_are_indices) {
        const std::size_t base = m.labels[0] == "1" ? 1 : 0;
        for (std::size_t k = 0; k < m.labels.size(); ++k)
            if (m.labels[k] != std::to_string(base + k))
                throw InputError(m.file, "header",
                                 fmt::format("the part indices must count up from 0 or 1 in order; found \"{}\" in place {}", m.labels[k], k + 1));
        return;
    }
    for (std::size_t k = 0; k < ids.size(); ++k)
        if (m.labels[k] != ids[k])
            throw InputError(m.file, "header",
                             fmt::format("part {} is \"{}\" here but \"{}\" elsewhere: every file must list the same parts in the same order",
                                         k + 1, m.labels[k], ids[k]));
}

}  // namespace

Model model_from_matrices(const MatrixSources& s) {
    const CsvMatrix& L = s.liaisons;
    const std::size_t n = L.size;
    for (std::size_t a = 0; a < 3; ++a)
        if (s.axes[a] && s.axes[a]->size != n)
            throw InputError(s.axes[a]->file, "",
                             fmt::format("a {0} by {0} matrix, but the liaison matrix ({1}) is {2} by {2}: every file must have the same parts",
                                         s.axes[a]->size, L.file, n));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            if (L(i, j) != L(j, i))
                throw InputError(L.file, L.place(i, j),
                                 fmt::format("the liaison matrix is not symmetric: entry ({0}, {1}) is {2} but ({1}, {0}) at {3} is {4}",
                                             i + 1, j + 1, L(i, j) ? 1 : 0, L.place(j, i), L(j, i) ? 1 : 0));

    const std::vector<std::string> ids = part_ids(s);
    check_labels(L, ids);
    for (const auto& a : s.axes)
        if (a) check_labels(*a, ids);

    Model m;
    for (const std::string& id : ids) {
        Part p;
        p.id = id;
        m.parts.push_back(std::move(p));
    }
    // One direction pair per axis given, +axis then -axis.
    const std::vector<Direction> all = axis_directions();
    std::vector<std::size_t> axes;  // which axes, in x y z order
    for (std::size_t a = 0; a < 3; ++a)
        if (s.axes[a]) axes.push_back(a);
    if (axes.empty()) {
        m.directions = all;
    } else {
        for (std::size_t a : axes) {
            m.directions.push_back(all[2 * a]);
            m.directions.push_back(all[2 * a + 1]);
        }
    }
    m.opposite = opposites(m.directions);

    // blocked(i, j, +a) = X(i, j); blocked(i, j, -a) = X(j, i); `free` flips every entry.
    auto blocked = [&](std::size_t i, std::size_t j, DirectionIndex d) {
        const CsvMatrix& X = *s.axes[axes[d / 2]];
        const bool entry = d % 2 == 0 ? X(i, j) : X(j, i);
        return s.convention == MatrixConvention::blocked ? entry : !entry;
    };
    for (PartIndex i = 0; i < n; ++i)
        for (PartIndex j = i + 1; j < n; ++j) {
            std::vector<DirectionIndex> free, stuck;
            for (DirectionIndex d = 0; d < (axes.empty() ? 0 : m.directions.size()); ++d)
                (blocked(i, j, d) ? stuck : free).push_back(d);
            if (L(i, j)) {
                Contact c{i, j, std::nullopt};
                if (!axes.empty()) c.free = free;
                m.contacts.push_back(c);
            } else if (!stuck.empty()) {
                m.blocking.push_back({i, j, stuck});
            }
        }
    return m;
}

std::vector<std::vector<std::uint8_t>> blocking_relation(const Model& m) {
    const std::size_t n = m.part_count();
    std::vector<std::vector<std::uint8_t>> out(m.directions.size(), std::vector<std::uint8_t>(n * n, 0));
    auto set = [&](PartIndex i, PartIndex j, DirectionIndex d) {
        out[d][i * n + j] = 1;
        out[m.opposite[d]][j * n + i] = 1;
    };
    for (const Contact& c : m.contacts) {
        if (!c.free) continue;
        for (DirectionIndex d = 0; d < m.directions.size(); ++d) {
            bool listed = false;
            for (DirectionIndex f : *c.free) listed = listed || f == d;
            if (!listed) set(c.first, c.second, d);
        }
    }
    for (const Blocking& b : m.blocking)
        for (DirectionIndex d : b.directions) set(b.part, b.by, d);
    return out;
}

ModelMatrices matrices_from_model(const Model& m) {
    const std::vector<Direction> axes = axis_directions();
    std::array<std::optional<DirectionIndex>, 6> index;
    for (DirectionIndex d = 0; d < m.directions.size(); ++d) {
        bool axis = false;
        for (std::size_t k = 0; k < 6; ++k) {
            double err = 0;
            for (std::size_t c = 0; c < 3; ++c) err += std::abs(m.directions[d].vector[c] - axes[k].vector[c]);
            if (err < 1e-9) {
                index[k] = d;
                axis = true;
            }
        }
        if (!axis)
            throw InputError(m.file, "/directions/" + m.directions[d].name,
                             "the direction is not an axis: interference matrices hold only the x, y and z axes");
    }
    const std::size_t n = m.part_count();
    ModelMatrices out;
    out.size = n;
    for (const Part& p : m.parts) out.names.push_back(p.id);
    out.liaisons.assign(n * n, 0);
    for (const Contact& c : m.contacts) out.liaisons[c.first * n + c.second] = out.liaisons[c.second * n + c.first] = 1;
    const auto relation = blocking_relation(m);
    for (std::size_t a = 0; a < 3; ++a)
        if (index[2 * a] && index[2 * a + 1]) out.axes[a] = relation[*index[2 * a]];
    return out;
}

}  // namespace aoplan::import
