#include "aoplan/feasibility/feasibility.hpp"

#include <cstdint>

#include <fmt/format.h>

#include "feasibility/stability.hpp"

namespace aoplan {
namespace {

std::size_t index(Mode m) { return m == Mode::assembly ? 0 : 1; }

}  // namespace

Feasibility::Feasibility(const Model& model, std::optional<Resources> resources)
    : model_(model), resources_(std::move(resources)) {
    const std::size_t n = model.part_count();
    adjacency_.assign(n, PartSet{});
    blockers_.assign(model.directions.size(), std::vector<PartSet>(n));
    auto connect = [&](PartIndex a, PartIndex b) {
        adjacency_[a].insert(b);
        adjacency_[b].insert(a);
    };
    auto block = [&](PartIndex i, PartIndex j, DirectionIndex d) {
        blockers_[d][i].insert(j);
        blockers_[model.opposite[d]][j].insert(i);
    };
    for (const Contact& c : model.contacts) {
        connect(c.first, c.second);
        if (!c.free) continue;
        for (DirectionIndex d = 0; d < model.directions.size(); ++d) {
            bool free = false;
            for (auto f : *c.free) free = free || f == d;
            if (!free) block(c.first, c.second, d);
        }
    }
    for (const Blocking& b : model.blocking)
        for (auto d : b.directions) block(b.part, b.by, d);
    for (const Attachment& a : model.attachments) {
        PartSet s;
        for (auto p : a.parts) s.insert(p);
        for (auto p : a.parts)
            for (auto q : a.parts)
                if (p != q) connect(p, q);
        attachment_parts_.push_back(std::move(s));
        for (Mode m : {Mode::assembly, Mode::disassembly})
            attachment_fits_[index(m)].push_back(!resources_ || fits(a.requirements[m], *resources_));
    }
    unstable_.insert(model.unstable.begin(), model.unstable.end());
    if (model.gravity) {
        held_by_ = blockers_[*model.gravity];
        holds_ = blockers_[model.opposite[*model.gravity]];
        for (const PartSet& a : attachment_parts_)
            a.for_each([&](PartIndex p) {
                held_by_[p] |= a - PartSet::single(p);
                holds_[p] |= a - PartSet::single(p);
            });
    }
    for (std::size_t k = 0; k < model.tasks.size(); ++k)
        annotations_[model.tasks[k].first | model.tasks[k].second].push_back(k);
}

bool Feasibility::is_task(const PartSet& a, const PartSet& b, Mode mode) const { return judge(a, b, mode).is_task(); }

void Feasibility::forbid(const PartSet& a, const PartSet& b, Mode mode) { forbidden_[a | b].emplace_back(a, mode); }

PartSet Feasibility::component(const PartSet& s, PartIndex seed) const {
    PartSet reached = PartSet::single(seed);
    PartSet frontier = reached;
    while (!frontier.empty()) {
        PartSet next;
        frontier.for_each([&](PartIndex i) { next |= adjacency_[i]; });
        next &= s;
        next -= reached;
        reached |= next;
        frontier = std::move(next);
    }
    return reached;
}

bool Feasibility::connected(const PartSet& s) const { return !s.empty() && component(s, s.lowest()) == s; }

std::size_t Feasibility::components(const PartSet& s) const {
    std::size_t n = 0;
    for (PartSet rest = s; !rest.empty(); ++n) rest -= component(rest, rest.lowest());
    return n;
}

bool Feasibility::admissible(const PartSet& s) const {
    if (s.size() == 1) return true;
    return connected(s) && !unstable(s) && (s == model_.all_parts() || stable(s));
}

PartSet Feasibility::falling(const PartSet& s) const {
    if (!has_gravity()) return {};
    return detail::falling(held_by_, holds_, model_.fixture, s);
}

bool Feasibility::first_moves(const PartSet& a, const PartSet& b) const {
    if (model_.fixture) {
        if (b.contains(*model_.fixture)) return true;
        if (a.contains(*model_.fixture)) return false;
    }
    return a.size() != b.size() ? a.size() < b.size() : !a.contains((a | b).lowest());
}

const TaskAnnotation* Feasibility::annotation(const PartSet& a, const PartSet& b) const {
    if (annotations_.empty()) return nullptr;
    auto it = annotations_.find(a | b);
    if (it == annotations_.end()) return nullptr;
    for (auto k : it->second) {
        const TaskAnnotation& t = model_.tasks[k];
        if (t.first == a || t.first == b) return &t;
    }
    return nullptr;
}

std::vector<DirectionIndex> Feasibility::free_directions(const PartSet& moving, const PartSet& fixed) const {
    std::vector<DirectionIndex> out;
    for (DirectionIndex d = 0; d < blockers_.size(); ++d) {
        PartSet hit;
        moving.for_each([&](PartIndex i) { hit |= blockers_[d][i]; });
        if (!hit.intersects(fixed)) out.push_back(d);
    }
    return out;
}

std::optional<std::pair<PartIndex, PartIndex>> Feasibility::blocker(const PartSet& moving, const PartSet& fixed,
                                                                    DirectionIndex d) const {
    std::optional<std::pair<PartIndex, PartIndex>> found;
    moving.for_each([&](PartIndex i) {
        if (found) return;
        const PartSet hit = blockers_[d][i] & fixed;
        if (!hit.empty()) found = std::make_pair(i, hit.lowest());
    });
    return found;
}

std::vector<std::size_t> Feasibility::crossing_attachments(const PartSet& a, const PartSet& b) const {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < attachment_parts_.size(); ++k)
        if (attachment_parts_[k].intersects(a) && attachment_parts_[k].intersects(b)) out.push_back(k);
    return out;
}

bool Feasibility::attachment_stops(std::size_t k, Mode mode) const {
    const Attachment& at = model_.attachments[k];
    if (mode == Mode::disassembly && (at.permanent || at.seized)) return true;
    return !attachment_fits_[index(mode)][k];
}

Verdict Feasibility::judge(const PartSet& a, const PartSet& b, Mode mode) const {
    if (has_gravity() && (!stable(a) || !stable(b))) return {VerdictKind::unstable};
    const TaskAnnotation* note = annotation(a, b);
    if (note && note->feasible == false) return {VerdictKind::annotated_infeasible};
    if (!forbidden_.empty()) {
        auto it = forbidden_.find(a | b);
        if (it != forbidden_.end())
            for (const auto& [side, m] : it->second)
                if (m == mode && (side == a || side == b)) return {VerdictKind::forbidden};
    }
    if (!(note && note->feasible == true)) {
        bool free = false;
        for (DirectionIndex d = 0; d < blockers_.size() && !free; ++d) {
            PartSet hit;
            a.for_each([&](PartIndex i) { hit |= blockers_[d][i]; });
            free = !hit.intersects(b);
        }
        if (!free) return {VerdictKind::blocked};
    }
    const auto& fit = attachment_fits_[index(mode)];
    for (std::size_t k = 0; k < attachment_parts_.size(); ++k) {
        if (!attachment_parts_[k].intersects(a) || !attachment_parts_[k].intersects(b)) continue;
        const Attachment& at = model_.attachments[k];
        if (mode == Mode::disassembly && (at.permanent || at.seized)) return {VerdictKind::permanent, k};
        if (at.covered_by.intersects(a | b)) return {VerdictKind::covered, k};
        if (!fit[k]) return {VerdictKind::resources, k};
    }
    // Each requirement of the union fits iff every part of it fits, so checking the annotation
    // alone after the attachments is the union rule of DESIGN §3.
    if (note && resources_ && !fits(note->requirements[mode], *resources_)) return {VerdictKind::resources};
    return {VerdictKind::task};
}

TaskDetails Feasibility::details(const PartSet& a, const PartSet& b, Mode mode) const {
    const bool a_moves = first_moves(a, b);
    TaskDetails t;
    t.mode = mode;
    t.moving = a_moves ? a : b;
    t.fixed = a_moves ? b : a;
    t.on_fixture = model_.fixture && t.fixed.contains(*model_.fixture);
    t.directions = free_directions(t.moving, t.fixed);
    if (mode == Mode::assembly)
        for (auto& d : t.directions) d = model_.opposite[d];
    const TaskAnnotation* note = annotation(a, b);
    t.declared_feasible = note && note->feasible == true;
    t.attachments = crossing_attachments(a, b);
    for (auto k : t.attachments) t.requirement |= model_.attachments[k].requirements[mode];
    if (note) t.requirement |= note->requirements[mode];
    return t;
}

std::string Feasibility::explain(const PartSet& a, const PartSet& b, Mode mode) const {
    const Verdict v = judge(a, b, mode);
    const bool assembling = mode == Mode::assembly;
    switch (v.kind) {
        case VerdictKind::task: return {};
        case VerdictKind::not_admissible: return "not two subassemblies";
        case VerdictKind::unstable: {
            const PartSet& side = stable(a) ? b : a;
            return fmt::format("{} would fall out of {}", model_.braced(falling(side)), model_.braced(side));
        }
        case VerdictKind::covered: {
            const Attachment& at = model_.attachments[v.attachment];
            return fmt::format("it must {} {}, which is covered by {}", assembling ? "fasten" : "release", at.id,
                               model_.brief_label(at.covered_by & (a | b), ", "));
        }
        case VerdictKind::annotated_infeasible:
            return fmt::format("the model declares it infeasible ({})", annotation(a, b)->place);
        case VerdictKind::forbidden: return "it failed before and is not retried";
        case VerdictKind::blocked: {
            const bool a_moves = first_moves(a, b);
            const PartSet& moving = a_moves ? a : b;
            const PartSet& fixed = a_moves ? b : a;
            std::string why;
            for (DirectionIndex d = 0; d < blockers_.size(); ++d) {
                auto hit = blocker(moving, fixed, d);
                if (!hit) continue;
                why += fmt::format("{}{} hits {} along {}", why.empty() ? "" : "; ", model_.parts[hit->first].id,
                                   model_.parts[hit->second].id, model_.directions[d].name);
            }
            return fmt::format("blocked in every direction ({})", why);
        }
        case VerdictKind::permanent: {
            const Attachment& at = model_.attachments[v.attachment];
            if (at.seized) return fmt::format("it must release {}, which is seized", at.id);
            if (at.type.empty()) return fmt::format("it would break the permanent attachment {}", at.id);
            // "the permanent glue glue" when the id says the type already.
            return names_its_type(at) ? fmt::format("it would break the permanent {}", at.id)
                                      : fmt::format("it would break the permanent {} {}", at.type, at.id);
        }
        case VerdictKind::resources: {
            if (v.attachment == Verdict::npos) {
                const TaskAnnotation* note = annotation(a, b);
                return fmt::format("the task ({}) needs {}", note->place, misfit(note->requirements[mode], *resources_));
            }
            const Attachment& at = model_.attachments[v.attachment];
            return fmt::format("it must {} {}, which needs {}", assembling ? "fasten" : "release", at.id,
                               misfit(at.requirements[mode], *resources_));
        }
    }
    return {};
}

}  // namespace aoplan
