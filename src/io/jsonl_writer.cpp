#include "aoplan/io/jsonl_writer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

namespace aoplan {

void append_json_string(std::string& out, std::string_view s) {
    // The escapes of nlohmann::json::dump (without ensure_ascii): the short forms where JSON has
    // them, \u00xx in lower-case hex for the other control characters, every other byte as is.
    static constexpr char hex[] = "0123456789abcdef";
    out += '"';
    std::size_t run = 0;  // start of the bytes not yet copied
    for (std::size_t k = 0; k < s.size(); ++k) {
        const auto c = static_cast<unsigned char>(s[k]);
        if (c >= 0x20 && c != '"' && c != '\\') continue;
        out.append(s.data() + run, k - run);
        run = k + 1;
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                out += "\\u00";
                out += hex[c >> 4];
                out += hex[c & 0xF];
        }
    }
    out.append(s.data() + run, s.size() - run);
    out += '"';
}

namespace {

std::vector<std::string> quoted(std::size_t n, auto&& text_of) {
    std::vector<std::string> out(n);
    for (std::size_t k = 0; k < n; ++k) append_json_string(out[k], text_of(k));
    return out;
}

}  // namespace

void append_json_number(std::string& out, double value) {
    // What nlohmann::json's serializer does for a double (dump_float), without a document and
    // an output adapter for each number: its own Grisu2 conversion, null for what JSON cannot
    // write.
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    std::array<char, 64> digits{};
    char* end = nlohmann::detail::to_chars(digits.data(), digits.data() + digits.size(), value);
    out.append(digits.data(), static_cast<std::size_t>(end - digits.data()));
}

void append_json_integer(std::string& out, std::size_t value) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    out.append(digits, end);
}

JsonlWriter::JsonlWriter(const Model& model)
    : model_(model),
      part_ids_(quoted(model.parts.size(), [&](std::size_t k) -> const std::string& { return model.parts[k].id; })),
      directions_(quoted(model.directions.size(), [&](std::size_t k) -> const std::string& { return model.directions[k].name; })),
      attachments_(quoted(model.attachments.size(), [&](std::size_t k) -> const std::string& { return model.attachments[k].id; })) {}

void JsonlWriter::append_parts(std::string& out, const PartSet& parts) const {
    out += '[';
    bool first = true;
    parts.for_each([&](PartIndex i) {
        if (!first) out += ',';
        first = false;
        out += part_ids_[i];
    });
    out += ']';
}

void JsonlWriter::append_faulty(std::string& out, const PartSet& faulty) const {
    if (faulty.size() == 1)
        out += part_ids_[faulty.lowest()];
    else
        append_parts(out, faulty);
}

void JsonlWriter::append_task(std::string& out, const TaskStep& step) const { append_task(out, step, nullptr); }

void JsonlWriter::append_graph_arc(std::string& out, const TaskStep& step, const GraphArc& arc) const {
    append_task(out, step, &arc);
}

void JsonlWriter::append_task(std::string& out, const TaskStep& step, const GraphArc* arc) const {
    // The keys in the order nlohmann::json keeps them (sorted): declared_feasible, directions,
    // fastens (assembly), fixed, mode, moving, node, releases (disassembly), requires; a graph's
    // hyperarc has children first, parent in place of node, time last, and each direction's
    // vector beside its name.
    const TaskDetails& t = step.details;
    const bool assembly = t.mode == Mode::assembly;
    out += '{';
    if (arc) {
        out += "\"children\":[";
        append_json_integer(out, arc->first);
        out += ',';
        append_json_integer(out, arc->second);
        out += "],";
    }
    out += t.declared_feasible ? "\"declared_feasible\":true,\"directions\":[" : "\"declared_feasible\":false,\"directions\":[";
    for (std::size_t k = 0; k < t.directions.size(); ++k) {
        if (k) out += ',';
        if (arc) {
            out += "{\"name\":";
            out += directions_[t.directions[k]];
            out += ",\"vector\":[";
            const auto& v = model_.directions[t.directions[k]].vector;
            for (std::size_t j = 0; j < v.size(); ++j) {
                if (j) out += ',';
                append_json_number(out, v[j]);
            }
            out += "]}";
        } else {
            out += directions_[t.directions[k]];
        }
    }
    const auto attachments = [&] {
        out += '[';
        for (std::size_t k = 0; k < t.attachments.size(); ++k) {
            if (k) out += ',';
            out += attachments_[t.attachments[k]];
        }
        out += ']';
    };
    out += "],";
    if (assembly) {
        out += "\"fastens\":";
        attachments();
        out += ',';
    }
    out += "\"fixed\":";
    append_parts(out, t.fixed);
    out += assembly ? ",\"mode\":\"assembly\",\"moving\":" : ",\"mode\":\"disassembly\",\"moving\":";
    append_parts(out, t.moving);
    if (arc) {
        out += ",\"parent\":";
        append_json_integer(out, arc->parent);
    } else {
        out += ",\"node\":";
        append_parts(out, step.node);
    }
    if (!assembly) {
        out += ",\"releases\":";
        attachments();
    }
    out += ",\"requires\":";
    append_requirement(out, t.requirement);
    if (arc) {
        out += ",\"time\":";
        append_json_number(out, arc->time);
    }
    out += '}';
}

void JsonlWriter::append_requirement(std::string& out, const Requirement& requirement) const {
    // One object of the quantities and, when there are tools, "tools": keys sorted, and a
    // quantity named "tools" in place of the tools (to_json sets the tools first).
    out += '{';
    const auto& quantities = requirement.quantities;
    bool tools = !requirement.tools.empty() && quantities.count("tools") == 0;
    bool first = true;
    const auto write_tools = [&] {
        if (!first) out += ',';
        first = false;
        out += "\"tools\":[";
        bool first_tool = true;
        for (const std::string& tool : requirement.tools) {
            if (!first_tool) out += ',';
            first_tool = false;
            append_json_string(out, tool);
        }
        out += ']';
        tools = false;
    };
    for (const auto& [name, value] : quantities) {
        if (tools && name > "tools") write_tools();
        if (!first) out += ',';
        first = false;
        append_json_string(out, name);
        out += ':';
        append_json_number(out, value);
    }
    if (tools) write_tools();
    out += '}';
}

void JsonlWriter::append_replacements(std::string& out, const std::vector<Replacement>& replacements) const {
    out += '[';
    for (std::size_t k = 0; k < replacements.size(); ++k) {
        if (k) out += ',';
        out += "{\"kind\":\"";
        out += to_string(replacements[k].kind);
        out += "\",\"piece\":";
        append_parts(out, replacements[k].piece);
        out += '}';
    }
    out += ']';
}

void JsonlWriter::append_tasks(std::string& out, const std::vector<TaskStep>& steps) const {
    for (std::size_t k = 0; k < steps.size(); ++k) {
        if (k) out += ',';
        append_task(out, steps[k]);
    }
}

void JsonlWriter::append_line(std::string& out, const AssemblyPlan& plan) const {
    out += plan.mode == Mode::assembly ? "{\"mode\":\"assembly\",\"tasks\":[" : "{\"mode\":\"disassembly\",\"tasks\":[";
    append_tasks(out, plan.tasks);
    out += "]}\n";
}

void JsonlWriter::append_repair_head(std::string& out, const PartSet& faulty, const std::vector<TaskStep>& disassembly) const {
    // Keys sorted, as to_json(model, RepairPlan) has them.
    out += "{\"disassembly\":[";
    append_tasks(out, disassembly);
    out += "],\"part\":";
    append_faulty(out, faulty);
    out += ",\"reassembly\":[";
}

void JsonlWriter::append_repair_tail(std::string& out, const std::vector<PartSet>& removed,
                                     const std::vector<Replacement>& replacements) const {
    out += "],\"removed\":[";
    bool first = true;
    for (const PartSet& p : removed) {
        if (p.empty()) continue;
        if (!first) out += ',';
        first = false;
        append_parts(out, p);
    }
    out += "],\"replacements\":";
    append_replacements(out, replacements);
    out += '}';
}

void JsonlWriter::append_line(std::string& out, const RepairPlan& plan) const {
    append_repair_head(out, plan.faulty, plan.disassembly);
    append_tasks(out, plan.reassembly);
    append_repair_tail(out, plan.removed, plan.replacements);
    out += '\n';
}

TreeJsonlWriter::TreeJsonlWriter(const JsonlWriter& writer, const AndOrGraph& graph, std::size_t cache_bytes)
    : writer_(writer), graph_(graph), cache_bytes_(cache_bytes) {
    prefix_ = std::string("{\"mode\":\"") + to_string(graph.mode()) + "\",\"tasks\":[";
}

bool TreeJsonlWriter::cache(std::size_t arc) {
    if (arc < where_.size() && where_[arc].second != 0) return true;
    if (tasks_.size() >= cache_bytes_) return false;
    const Hyperarc& h = graph_.hyperarc(arc);
    const TaskStep step{graph_.parts(h.parent),
                        graph_.feasibility().details(graph_.parts(h.first), graph_.parts(h.second), graph_.mode())};
    const std::size_t start = tasks_.size();
    writer_.append_task(tasks_, step);
    if (where_.size() <= arc) where_.resize(arc + 1, {0, 0});
    where_[arc] = {start, tasks_.size() - start};
    return true;
}

void TreeJsonlWriter::append_task(std::string& out, std::size_t arc) {
    if (cache(arc)) {
        out.append(tasks_, where_[arc].first, where_[arc].second);
        return;
    }
    const Hyperarc& h = graph_.hyperarc(arc);
    writer_.append_task(out, TaskStep{graph_.parts(h.parent), graph_.feasibility().details(graph_.parts(h.first),
                                                                                           graph_.parts(h.second), graph_.mode())});
}

// The order of SolutionTree::task_order, walked without its allocations: preorder (the order
// of the vertices) in disassembly; in assembly the postorder (first, second, vertex), which is
// the reverse of the preorder (vertex, second, first).
void TreeJsonlWriter::collect_arcs(const SolutionTree& tree) {
    next_arcs_.clear();
    const SolutionTree::Vertex* v = tree.vertices.data();
    if (graph_.mode() == Mode::disassembly) {
        for (std::size_t k = 0; k < tree.vertices.size(); ++k)
            if (v[k].arc != SolutionTree::tip) next_arcs_.push_back(v[k].arc);
        return;
    }
    if (tree.vertices.empty() || v[0].arc == SolutionTree::tip) return;
    // Every task has two halves and a tip none: a tree of n vertices has (n - 1) / 2 tasks. A
    // walk of (vertex, second, first) from the stack, written from the back of the list, gives
    // the postorder without reversing it.
    const std::size_t tasks = (tree.vertices.size() - 1) / 2;
    next_arcs_.resize(tasks);
    std::size_t* out = next_arcs_.data() + tasks;
    // Each task is on the stack at most once: it never holds more than the tree's tasks.
    if (stack_.size() < tasks + 1) stack_.resize(tasks + 1);
    std::size_t* stack = stack_.data();
    std::size_t top = 0;
    stack[top++] = 0;
    while (top) {
        const SolutionTree::Vertex& task = v[stack[--top]];
        *--out = task.arc;
        const auto first = static_cast<std::size_t>(task.first);
        const auto second = static_cast<std::size_t>(task.second);
        if (v[first].arc != SolutionTree::tip) stack[top++] = first;
        if (v[second].arc != SolutionTree::tip) stack[top++] = second;
    }
}

void TreeJsonlWriter::rewrite_all() {
    text_.clear();
    starts_.clear();
    for (std::size_t k = 0; k < next_arcs_.size(); ++k) {
        starts_.push_back(text_.size());
        if (k) text_ += ',';
        append_task(text_, next_arcs_[k]);
    }
    starts_.push_back(text_.size());
    begin_ = 0;
    end_ = text_.size();
    arcs_.swap(next_arcs_);
}

void TreeJsonlWriter::open_left(std::size_t room) {
    const std::size_t length = end_ - begin_;
    const std::size_t begin = room + length;
    if (text_.size() < begin + 2 * length + room) text_.resize(begin + 2 * length + room);
    std::memmove(text_.data() + begin, text_.data() + begin_, length);
    for (std::size_t& start : starts_) start = start + begin - begin_;  // modulo 2^64
    begin_ = begin;
    end_ = begin + length;
}

void TreeJsonlWriter::append_tasks(std::string& out, const SolutionTree& tree) {
    collect_arcs(tree);
    const std::vector<std::size_t>& old = arcs_;
    const std::vector<std::size_t>& now = next_arcs_;
    // The tasks kept: `same_start` at the start, `same_end` at the end. The text of a task
    // holds the comma before it, so one kept at the end must stay at the start of the list, or
    // stay off it.
    std::size_t same_start = 0;
    const std::size_t shorter = std::min(old.size(), now.size());
    while (same_start < shorter && old[same_start] == now[same_start]) ++same_start;
    std::size_t same_end = 0;
    while (same_start + same_end < shorter && old[old.size() - 1 - same_end] == now[now.size() - 1 - same_end]) ++same_end;
    if (same_start == 0 && same_end > 0 && (old.size() == same_end) != (now.size() == same_end)) --same_end;
    // The new tasks between them, from the kept texts; past the cache, the whole list afresh.
    const std::size_t changed_end = now.size() - same_end;
    std::size_t bytes = 0;
    for (std::size_t k = same_start; k < changed_end; ++k) {
        if (!cache(now[k])) {
            rewrite_all();
            out += text_;
            return;
        }
        bytes += where_[now[k]].second + (k ? 1 : 0);
    }
    // starts_ gets the new task list's entries: those of the kept end move to their new index.
    const std::size_t old_kept = old.size() - same_end;
    std::size_t from = starts_[same_start];
    std::size_t old_to = starts_[old_kept];
    if (changed_end > old_kept) {
        starts_.resize(now.size() + 1);
        std::move_backward(starts_.begin() + static_cast<std::ptrdiff_t>(old_kept),
                           starts_.begin() + static_cast<std::ptrdiff_t>(old.size() + 1), starts_.end());
    } else if (changed_end < old_kept) {
        std::move(starts_.begin() + static_cast<std::ptrdiff_t>(old_kept), starts_.begin() + static_cast<std::ptrdiff_t>(old.size() + 1),
                  starts_.begin() + static_cast<std::ptrdiff_t>(changed_end));
        starts_.resize(now.size() + 1);
    }
    // The shorter of the kept start and the kept end moves to make room for the new tasks (in
    // assembly the tasks that change most often come first, in disassembly last).
    const std::size_t head = from - begin_;
    const std::size_t tail = end_ - old_to;
    const std::size_t removed = old_to - from;
    std::size_t at = from;
    if (head <= tail) {
        if (begin_ + removed < bytes) {
            open_left(std::max<std::size_t>(bytes, 4096));
            from = begin_ + head;
            old_to = from + removed;
        }
        const std::size_t begin = begin_ + removed - bytes;
        std::memmove(text_.data() + begin, text_.data() + begin_, head);
        for (std::size_t k = 0; k < same_start; ++k) starts_[k] = starts_[k] + begin - begin_;  // modulo 2^64
        begin_ = begin;
        at = begin + head;
    } else {
        if (from + bytes + tail > text_.size()) text_.resize(2 * (from + bytes + tail));
        std::memmove(text_.data() + from + bytes, text_.data() + old_to, tail);
        for (std::size_t k = changed_end; k <= now.size(); ++k) starts_[k] = starts_[k] + from + bytes - old_to;  // modulo 2^64
        end_ = from + bytes + tail;
    }
    char* to = text_.data() + at;
    for (std::size_t k = same_start; k < changed_end; ++k) {
        starts_[k] = static_cast<std::size_t>(to - text_.data());
        if (k) *to++ = ',';
        const auto [start, length] = where_[now[k]];
        std::memcpy(to, tasks_.data() + start, length);
        to += length;
    }
    arcs_.swap(next_arcs_);
    out.append(text_, begin_, end_ - begin_);
}

void TreeJsonlWriter::append_line(std::string& out, const SolutionTree& tree) {
    out += prefix_;
    append_tasks(out, tree);
    out += "]}\n";
}

void RepairJsonlWriter::append_line(std::string& out, const RepairPlanParts& plan) {
    if (search_ != plan.reassembly_search) {
        search_ = plan.reassembly_search;
        head_.clear();
        writer_.append_repair_head(head_, plan.faulty, plan.disassembly.steps);
        tail_.clear();
        writer_.append_repair_tail(tail_, plan.disassembly.removed, plan.replacements);
        tail_ += '\n';
        tasks_.reset();
        tasks_.emplace(writer_, plan.reassembly_graph);
    }
    out += head_;
    tasks_->append_tasks(out, plan.reassembly);
    out += tail_;
}

}  // namespace aoplan
