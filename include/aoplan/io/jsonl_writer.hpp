#pragma once
// Plans as JSON text written straight into a character buffer, for `--jsonl` streams: no JSON
// tree per plan. The text is the same, byte for byte, as `to_json(model, plan).dump()` of
// json_writer.hpp (compact, keys in the same order, strings escaped the same way), which the
// tests check; what repeats is prepared once: each part id, direction name and attachment id
// escaped, and, for plans given as trees of a graph, each hyperarc's task as a whole.
//
// Strings are taken to be UTF-8, as the model loader guarantees; bytes at or above 0x80 are
// copied as they are.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/model/model.hpp"
#include "aoplan/plans/plan.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

// Appends `s` to `out` as a JSON string, quotes included.
void append_json_string(std::string& out, std::string_view s);
// Appends a number as nlohmann::json::dump writes it: the shortest text that reads back as the
// same double ("4.0" for whole values), null for NaN and infinities.
void append_json_number(std::string& out, double value);
// Appends an integer.
void append_json_integer(std::string& out, std::size_t value);

class JsonlWriter {
public:
    // Keeps a reference to the model, which must outlive the writer.
    explicit JsonlWriter(const Model& model);

    // Each appends one plan as one line: its JSON text and '\n'.
    void append_line(std::string& out, const AssemblyPlan& plan) const;
    void append_line(std::string& out, const RepairPlan& plan) const;

    // Appends one task as a JSON object (no newline).
    void append_task(std::string& out, const TaskStep& step) const;
    // A hyperarc of a graph as write_graph_json (json_writer.hpp) writes it: the task of `step`
    // without its node, with its parent, children, time and each direction's vector.
    struct GraphArc {
        NodeId parent = 0;
        NodeId first = 0;
        NodeId second = 0;
        double time = 0;
    };
    void append_graph_arc(std::string& out, const TaskStep& step, const GraphArc& arc) const;
    // The faulty part's id, or an array of ids when there are several (as faulty_json).
    void append_faulty(std::string& out, const PartSet& faulty) const;
    // Part ids in index order, as a JSON array.
    void append_parts(std::string& out, const PartSet& parts) const;
    // Tools and quantities as one object, as to_json(Requirement) of json_writer.hpp.
    void append_requirement(std::string& out, const Requirement& requirement) const;
    // [{"kind": ..., "piece": [...]}, ...]
    void append_replacements(std::string& out, const std::vector<Replacement>& replacements) const;

    // A repair plan's line in two parts, around its reassembly tasks (comma separated):
    // `{"disassembly":[...],"part":...,"reassembly":[` and `],"removed":[...],...}` (no '\n').
    void append_repair_head(std::string& out, const PartSet& faulty, const std::vector<TaskStep>& disassembly) const;
    void append_repair_tail(std::string& out, const std::vector<PartSet>& removed,
                            const std::vector<Replacement>& replacements) const;

    [[nodiscard]] const Model& model() const { return model_; }

private:
    void append_tasks(std::string& out, const std::vector<TaskStep>& steps) const;  // comma separated
    void append_task(std::string& out, const TaskStep& step, const GraphArc* arc) const;

    const Model& model_;
    std::vector<std::string> part_ids_;    // escaped, quoted
    std::vector<std::string> directions_;  // escaped, quoted
    std::vector<std::string> attachments_; // escaped, quoted
};

// Full plans given as solution trees of one graph: the line of
// `AssemblyPlan{graph.mode(), task_steps(tree, graph)}`, with each hyperarc's task written once
// and kept (up to `cache_bytes` of text in all; past that, tasks are written afresh each time).
// Consecutive trees of an enumeration share most of their tasks, so the writer keeps the
// previous tree's task list as text and rewrites only the tasks between the longest common
// start and end of the two lists (in the order written). Keeps references to the writer and
// the graph, which must outlive it.
class TreeJsonlWriter {
public:
    static constexpr std::size_t default_cache_bytes = std::size_t{64} << 20;

    TreeJsonlWriter(const JsonlWriter& writer, const AndOrGraph& graph, std::size_t cache_bytes = default_cache_bytes);

    void append_line(std::string& out, const SolutionTree& tree);
    // The tree's tasks in the order of task_steps, comma separated.
    void append_tasks(std::string& out, const SolutionTree& tree);

private:
    void append_task(std::string& out, std::size_t arc);
    bool cache(std::size_t arc);  // false if its text is not kept (the cache is full)
    void collect_arcs(const SolutionTree& tree);  // into next_arcs_, in task order
    void rewrite_all();                           // text_ and starts_ from next_arcs_, task by task
    void open_left(std::size_t room);             // moves the text so that `room` bytes fit before it

    const JsonlWriter& writer_;
    const AndOrGraph& graph_;
    std::size_t cache_bytes_;
    std::string prefix_;  // {"mode":"...","tasks":[
    // Task text of hyperarc k: tasks_.substr(where_[k].first, where_[k].second); length 0 while
    // not written yet.
    std::string tasks_;
    std::vector<std::pair<std::size_t, std::size_t>> where_;
    // The previous tree's tasks: their hyperarcs in task order, their text (comma separated:
    // text_[begin_, end_), with room on both sides) and where each task's text starts in text_,
    // its comma included (one more: the end).
    std::vector<std::size_t> arcs_;
    std::string text_;
    std::size_t begin_ = 0;
    std::size_t end_ = 0;
    std::vector<std::size_t> starts_{0};
    std::vector<std::size_t> next_arcs_;  // the tasks of the tree being written
    std::vector<std::size_t> stack_;      // for collect_arcs
};

// Repair plans of one ReplacePart's stream, as its next_plan_parts gives them: the line of the
// RepairPlan that next_plan would give. The parts around the reassembly tasks are written once per reassembly
// search, and each reassembly hyperarc's task once per search (as TreeJsonlWriter).
class RepairJsonlWriter {
public:
    // Keeps a reference to the writer, which must outlive it.
    explicit RepairJsonlWriter(const JsonlWriter& writer) : writer_(writer) {}

    void append_line(std::string& out, const RepairPlanParts& plan);

private:
    const JsonlWriter& writer_;
    std::optional<std::size_t> search_;  // the reassembly search head_, tail_ and tasks_ are for
    std::string head_;
    std::string tail_;
    std::optional<TreeJsonlWriter> tasks_;
};

}  // namespace aoplan
