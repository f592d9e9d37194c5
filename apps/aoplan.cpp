// The aoplan command line (DESIGN §5): a thin layer that reads files, runs the library and
// writes results. Exit status: 0 success, 1 no feasible plan, 2 bad input or usage, 3 stopped
// at a limit before the answer was known, 130 interrupted (Ctrl-C).

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "aoplan/deadline.hpp"
#include "aoplan/errors.hpp"
#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/model_check.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/io/documents.hpp"
#include "aoplan/io/dot_writer.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/jsonl_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/state_loader.hpp"
#include "aoplan/io/text_writer.hpp"
#include "aoplan/model/part_lookup.hpp"
#include "aoplan/model/suggest.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/plan_ranking.hpp"
#include "aoplan/repair/repair_state.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/report/report_writer.hpp"
#include "aoplan/search/diagnosis.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "aoplan/version.hpp"
#include "import_commands.hpp"
#include "limits.hpp"
#include "line_stream.hpp"
#include "output_file.hpp"
#include "serve_options.hpp"
#include "suggest.hpp"

namespace {

using namespace aoplan;

// Exit statuses (DESIGN §5). A script must be able to tell "no plan exists" from "ran out of
// budget": `no_plan` only when it is known that no feasible plan exists.
constexpr int no_plan = 1;
constexpr int bad_input = 2;
constexpr int stopped_at_limit = 3;  // --max-nodes, --time-limit, --max-memory (or its estimate), out of memory
constexpr int interrupted = 130;     // Ctrl-C: 128 + SIGINT, what a shell reports for a job killed by it

int status_of(const LimitExceeded& e) { return e.kind() == LimitExceeded::Kind::interrupted ? interrupted : stopped_at_limit; }

enum class Format { text, json, jsonl };

struct Options {
    std::string model;
    std::string mode = "assembly";
    std::string resources;
    bool json = false;
    bool jsonl = false;
    long long limit = -1;
    std::vector<std::string> parts;
    std::string spares;
    bool modules = false;
    bool count = false;
    std::string draw;
    std::string graph_format = "dot";
    std::string output;
    std::string state;
    std::string criterion = "time";
    bool best = false;
    long long top = 0;
    bool force = false;  // graph: draw however large
    bool mode_given = false;  // report: --mode was given (a full plan, not a repair)
    bool no_3d = false;       // report: no 3D view, even with meshes
    double time_limit = 0;  // seconds; 0: none
    std::string generator = "fast";
    std::size_t max_nodes = 0;  // 0: none
    double max_memory_mb = 0;   // 0: four fifths of the machine's memory
    std::size_t threads = 0;    // 0: every core

    [[nodiscard]] bool ranking() const { return best || top > 0; }
    [[nodiscard]] std::size_t wanted() const { return best ? 1 : static_cast<std::size_t>(top); }
    [[nodiscard]] Deadline deadline() const {
        return time_limit > 0 ? Deadline(std::chrono::duration<double>(time_limit)) : Deadline();
    }

    // Graph building: the split generator and the limits. The changes search keeps the same
    // deadline for its own steps, and when a graph stops at it, returns the best plan found.
    [[nodiscard]] GraphSettings graph_settings() const {
        return cli::graph_settings(generator, max_nodes, time_limit, max_memory_mb, threads);
    }

    [[nodiscard]] Format format() const { return jsonl ? Format::jsonl : json ? Format::json : Format::text; }
    [[nodiscard]] Mode parsed_mode() const { return mode == "disassembly" ? Mode::disassembly : Mode::assembly; }
    [[nodiscard]] bool within_limit(std::size_t listed) const { return limit < 0 || listed < static_cast<std::size_t>(limit); }
};

// The model and what is compiled from it, with the resources in force: --resources, else the
// model's own.
struct Loaded {
    explicit Loaded(const Options& o)
        : model(load_model(o.model)),
          feasibility(model, o.resources.empty() ? model.resources : std::optional<Resources>(load_resources(o.resources))) {
        feasibility.set_graph_settings(o.graph_settings());
    }
    Loaded(Model m, std::optional<Resources> resources) : model(std::move(m)), feasibility(model, std::move(resources)) {}
    Model model;
    Feasibility feasibility;
};

PartIndex part_named(const Model& model, const std::string& id, const std::string& option) {
    return aoplan::part_named(model, id, "command line", option);
}

// Standard input can be read once: two inputs named "-" would leave the second empty.
void one_standard_input(const Options& o) {
    std::vector<std::string> named;
    if (o.model == "-") named.push_back("MODEL");
    if (o.resources == "-") named.push_back("--resources");
    if (o.state == "-") named.push_back("--state");
    if (named.size() > 1)
        throw InputError("command line", "", fmt::format("{} and {} both read standard input (\"-\"): give one of them a file",
                                                         named[0], named[1]));
}

// SVG through Graphviz's dot, fed on a pipe; dot writes the file (the temporary one, until the
// drawing is complete) or standard output.
void write_svg(const std::string& dot_text, cli::OutputFile& out) {
    std::string command = "dot -Tsvg";
    if (!out.to_stdout()) {
        std::string quoted = "'";
        for (char c : out.write_path()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        command += fmt::format(" -o {}'", quoted);
    }
    std::cout.flush();  // what came before the drawing stays before it
    FILE* pipe = popen(command.c_str(), "w");
    if (!pipe) throw InputError("command line", "--format svg", "cannot run Graphviz's dot");
    const bool fed = std::fwrite(dot_text.data(), 1, dot_text.size(), pipe) == dot_text.size();
    const int status = pclose(pipe);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)  // the shell's "command not found"
        throw InputError("command line", "--format svg",
                         "cannot run Graphviz's dot (is the graphviz package installed?); --format dot gives the DOT text");
    if (status != 0 || !fed)
        throw InputError(out.to_stdout() ? std::string("standard output") : out.target(), "",
                         "Graphviz's dot could not draw or write the drawing (its message is above)");
    out.commit();
}

void write_drawing(const Model& model, const Drawing& drawing, cli::OutputFile& out, bool svg) {
    std::ostringstream dot;
    write_dot(dot, model, drawing);
    if (svg) {
        write_svg(dot.str(), out);
        return;
    }
    out.stream() << dot.str();
    out.commit();
}

// The files a command reads, which its -o or --draw may not name.
std::vector<std::string> inputs_of(const Options& o) { return {o.model, o.resources, o.state}; }

// Ranked plans (--best, --top K) in the shapes of DESIGN §9: the document, or the text.
template <class Ranking>
void write_ranked(const Options& o, const Model& model, const Ranking& ranking, const nlohmann::json& document) {
    if (o.json) {
        std::cout << document.dump() << '\n';
        return;
    }
    const auto& plans = ranking.plans;
    for (std::size_t k = 0; k < plans.size(); ++k) {
        if (k) std::cout << '\n';
        write_text(std::cout, model, plans[k].plan, k + 1);
        write_text(std::cout, plans[k].cost, model.costs, ranking.proven_optimal);
    }
    if (!o.best && plans.size() < o.wanted())
        std::cout << fmt::format("\n({} plan{} {})\n", plans.size(), plans.size() == 1 ? "" : "s",
                                 ranking.proven_optimal ? "in all" : "found before the time limit");
}

// The whole AND/OR graph, when it has at most max_drawn_hyperarcs; built under a node cap (a
// graph with that many hyperarcs has at most that many nodes besides its single parts), so
// that a large product is found out at once.
std::optional<Drawing> drawable_graph(const Feasibility& feasibility, Mode mode, std::string title) {
    Feasibility capped = feasibility;
    GraphSettings settings = feasibility.graph_settings();
    const std::size_t cap = max_drawn_hyperarcs + feasibility.part_count() + 1;
    const bool own_cap = settings.max_nodes == 0 || settings.max_nodes > cap;
    if (own_cap) settings.max_nodes = cap;
    capped.set_graph_settings(settings);
    AndOrGraph graph(capped, mode);
    try {
        graph.expand_all();
    } catch (const LimitExceeded& e) {
        if (e.kind() == LimitExceeded::Kind::nodes && own_cap) return std::nullopt;
        throw;
    }
    if (graph.hyperarc_count() > max_drawn_hyperarcs) return std::nullopt;
    return drawing_of(graph, std::move(title));
}

// The plan's trees over the AND/OR graph: the whole graph only while it stays readable.
void draw_plan(const Loaded& l, const RepairPlan& plan, cli::OutputFile& out) {
    Drawing drawing = drawable_graph(l.feasibility, Mode::assembly, "").value_or(Drawing{});
    drawing.title = fmt::format("replace {} in {}", l.model.label(plan.faulty, ", "), title_of(l.model));
    // Numbered as in the work order: the disassembly, the replacements, the reassembly.
    highlight(drawing, l.model, plan.disassembly, 1, "disassembly", "firebrick");
    highlight(drawing, l.model, plan.reassembly, plan.disassembly.size() + plan.replacements.size() + 1, "reassembly",
              "royalblue");
    const std::string& path = out.target();
    const bool svg = path.size() < 4 || path.substr(path.size() - 4) != ".dot";
    write_drawing(l.model, drawing, out, svg);
}

int run_check(const Options& o) {
    Loaded l(o);
    const Model& m = l.model;
    std::size_t permanent = 0;
    for (const Attachment& a : m.attachments) permanent += a.permanent ? 1 : 0;
    const std::vector<Warning> warnings = model_warnings(l.feasibility);
    // Standard error says the same whatever the format: the warnings are for people there.
    for (const Warning& w : warnings) std::cerr << fmt::format("warning: {}: {}: {}\n", input_name(o.model), w.place, w.message);
    if (o.json) {
        std::cout << check_document(input_name(o.model), m, warnings).dump() << '\n';
        return 0;
    }
    std::cout << fmt::format("{}: {} is valid\n", input_name(o.model), title_of(m));
    std::cout << fmt::format("  parts: {} ({})\n", m.part_count(), m.brief_label(m.all_parts(), ", "));
    std::cout << fmt::format("  directions: {}\n", m.directions.size());
    std::cout << fmt::format("  connections: {} contacts, {} blocking entries\n", m.contacts.size(), m.blocking.size());
    std::cout << fmt::format("  attachments: {} ({} permanent)\n", m.attachments.size(), permanent);
    std::cout << fmt::format("  task annotations: {}, unstable subassemblies: {}\n", m.tasks.size(), m.unstable.size());
    std::cout << fmt::format("  spares: {}; spare modules: {}\n", m.spares.empty() ? "none" : m.brief_label(m.spares, ", "),
                             m.spare_modules.size());
    bool plain_stock = true;
    std::string stock;
    for (const StockItem& item : m.stock) {
        plain_stock = plain_stock && item.kind == StockKind::part && item.count == 1;
        stock += fmt::format("{}{} {}", stock.empty() ? "" : ", ", item.name, item.count);
    }
    if (!plain_stock) std::cout << fmt::format("  stock: {}\n", stock);
    if (m.gravity || m.fixture)
        std::cout << fmt::format("  set-up: gravity {}, fixture {}\n", m.gravity ? m.directions[*m.gravity].name : "none",
                                 m.fixture ? m.parts[*m.fixture].id : "none");
    std::cout << fmt::format("  resources: {}\n", m.resources ? describe(*m.resources) : std::string("none"));
    return 0;
}

int run_count(const Options& o) {
    Loaded l(o);
    // One pass that keeps per node only its counts, never the hyperarcs (DESIGN §7).
    const GraphCounts counts = count_full_graph(l.feasibility, o.parsed_mode());
    cli::end_progress();
    if (o.json) {
        std::cout << count_document(o.parsed_mode(), counts) << '\n';
    } else {
        std::cout << fmt::format("mode: {}\nnodes: {}\nhyperarcs: {}\ntrees: {}\nsequences: {}\n", o.mode,
                                 counts.nodes, counts.hyperarcs, counts.trees.get_str(), counts.sequences.get_str());
    }
    if (counts.trees == 0) {
        // The counting pass found the dead ends; only their splits are looked at again.
        std::cerr << no_full_plan_reason(l.feasibility, o.parsed_mode(), counts);
        return no_plan;
    }
    return 0;
}

int rank_full_plans(const Options& o, const Loaded& l) {
    const Criterion c = *parse_criterion(o.criterion);
    const FullPlanRanking ranking = rank_full_plans(l.feasibility, o.parsed_mode(), c, o.wanted(), o.deadline(), o.time_limit);
    if (ranking.plans.empty()) {
        std::cerr << no_full_plan_reason(l.feasibility, o.parsed_mode());
        return no_plan;
    }
    write_ranked(o, l.model, ranking, ranking_document(l.model, c, o.best, ranking));
    return 0;
}

// Listing plans: the first Ctrl-C, or the time limit, stops the list with what was listed (the
// graph's own polls stop it only while nodes are still being expanded). `--limit N` is no
// limit of this kind: it is what was asked for, and ends the list with success. Nor does a
// list go on once standard output fails (a full disk, or a reader that is gone while SIGPIPE
// is ignored): nobody would see the rest.
void stop_at_limits(const Feasibility& feasibility, std::size_t listed, bool output_ok) {
    if (!output_ok)
        throw InputError("standard output", "",
                         fmt::format("could not be written after {} plan{} (a full disk, or a reader that is gone); the list stops here",
                                     listed, listed == 1 ? "" : "s"));
    stop_listing_at_limits(feasibility.graph_settings(), listed);
}

// --jsonl streams (DESIGN §5): each plan written straight into large buffered chunks of
// standard output (see line_stream.hpp).
std::size_t stream_full_plans(const Options& o, const Model& model, const AndOrGraph& graph, TreeEnumerator& trees) {
    const JsonlWriter writer(model);
    TreeJsonlWriter lines(writer, graph);
    cli::LineStream out(std::cout);
    std::size_t listed = 0;
    while (o.within_limit(listed)) {
        stop_at_limits(graph.feasibility(), listed, out.good());
        if (!trees.advance()) break;  // the enumerator's own tree: no copy, no allocation per plan
        out.add([&](std::string& buffer) { lines.append_line(buffer, trees.tree()); });
        ++listed;
    }
    return listed;
}

int run_plan(const Options& o) {
    Loaded l(o);
    if (o.ranking()) return rank_full_plans(o, l);
    AndOrGraph graph(l.feasibility, o.parsed_mode());
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeEnumerator trees(space, graph.root());
    const Format format = o.format();
    std::ostream& out = std::cout;
    if (format == Format::json) out << plan_list_head(o.parsed_mode());
    std::size_t listed = 0;
    if (format == Format::jsonl) listed = stream_full_plans(o, l.model, graph, trees);
    while (format != Format::jsonl && o.within_limit(listed)) {
        stop_at_limits(l.feasibility, listed, out.good());
        auto tree = trees.next();
        if (!tree) break;
        const AssemblyPlan plan{graph.mode(), task_steps(*tree, graph)};
        ++listed;
        if (format == Format::text) {
            if (listed > 1) out << '\n';
            write_text(out, l.model, plan, listed);
        } else {
            out << (listed > 1 ? "," : "") << to_json(l.model, plan).dump();
        }
    }
    if (format == Format::json) out << plan_list_tail << '\n';
    if (listed == 0 && !space.solvable(graph.root())) {
        std::cerr << no_full_plan_reason(l.feasibility, o.parsed_mode());
        return no_plan;
    }
    return 0;
}

PartSet part_list(const Model& model, const std::string& ids, const std::string& option) {
    PartSet out;
    std::stringstream list(ids);
    for (std::string id; std::getline(list, id, ',');)
        if (!id.empty()) out.insert(part_named(model, id, option));
    return out;
}

int run_repair(const Options& o, const Loaded& l, const RepairRequest& request);

int run_replace(const Options& o) {
    Loaded l(o);
    RepairRequest request;
    for (const std::string& id : o.parts) request.faulty.insert(part_named(l.model, id, "--part"));
    if (request.faulty.empty()) throw InputError("command line", "--part", "no faulty part given");
    request.extra_spares = part_list(l.model, o.spares, "--spares");
    request.use_modules = o.modules;
    return run_repair(o, l, request);
}

int run_replan(const Options& o) {
    const Model original = load_model(o.model);
    const RepairState state = load_state(o.state, original);
    std::optional<Resources> in_force =
        o.resources.empty() ? original.resources : std::optional<Resources>(load_resources(o.resources));
    Loaded l(model_now(original, state), resources_now(in_force, state));
    l.feasibility.set_graph_settings(o.graph_settings());
    forbid_failed(l.feasibility, state);
    return run_repair(o, l, request_from(state, part_list(l.model, o.spares, "--spares"), o.modules));
}

std::size_t stream_repair_plans(const Options& o, const Loaded& l, ReplacePart& repair, std::optional<RepairPlan>& first) {
    const JsonlWriter writer(l.model);
    RepairJsonlWriter lines(writer);
    cli::LineStream out(std::cout);
    std::size_t listed = 0;
    while (o.within_limit(listed)) {
        stop_at_limits(l.feasibility, listed, out.good());
        if (!o.draw.empty()) {  // the first plan is kept whole, for the drawing
            auto plan = repair.next_plan();
            if (!plan) break;
            out.add([&](std::string& buffer) { writer.append_line(buffer, *plan); });
            if (!first) first = std::move(plan);
        } else {
            auto plan = repair.next_plan_parts();
            if (!plan) break;
            out.add([&](std::string& buffer) { lines.append_line(buffer, *plan); });
        }
        ++listed;
    }
    return listed;
}


int run_repair(const Options& o, const Loaded& l, const RepairRequest& request) {
    const std::string part = l.model.brief_label(request.faulty, ",");
    // Opened first, so that a --draw naming an input is refused before the search.
    std::optional<cli::OutputFile> drawing;
    if (!o.draw.empty()) drawing.emplace(o.draw, inputs_of(o));

    if (o.count) {
        ReplacePart repair(l.feasibility, request);
        const RepairCounts c = repair.count();
        cli::end_progress();
        if (o.json) {
            std::cout << repair_count_document(l.model, request.faulty, c) << '\n';
        } else
            std::cout << fmt::format("part: {}\ndisassembly trees: {}\nplans: {}\nsequences: {}\n", part,
                                     c.disassembly_trees.get_str(), c.plans.get_str(), c.sequences.get_str());
        if (c.plans == 0) {
            std::cerr << no_repair_plan_reason(l.model, request.faulty, repair);
            return no_plan;
        }
        return 0;
    }

    ReplacePart repair(l.feasibility, request);
    if (o.ranking()) {
        const Criterion c = *parse_criterion(o.criterion);
        const RepairPlanRanking ranking =
            rank_repair_plans(repair, CostModel(l.feasibility), c, o.wanted(), o.deadline(), o.time_limit);
        if (ranking.plans.empty()) {
            std::cerr << no_repair_plan_reason(l.model, request.faulty, repair);
            return no_plan;
        }
        write_ranked(o, l.model, ranking, ranking_document(l.model, request.faulty, c, o.best, ranking));
        if (drawing) draw_plan(l, ranking.plans.front().plan, *drawing);
        return 0;
    }
    const Format format = o.format();
    std::ostream& out = std::cout;
    if (format == Format::json) out << repair_plan_list_head(l.model, request.faulty);
    std::size_t listed = 0;
    std::optional<RepairPlan> first;
    if (format == Format::jsonl) listed = stream_repair_plans(o, l, repair, first);
    while (format != Format::jsonl && o.within_limit(listed)) {
        stop_at_limits(l.feasibility, listed, out.good());
        auto plan = repair.next_plan();
        if (!plan) break;
        ++listed;
        if (format == Format::text) {
            if (listed > 1) out << '\n';
            write_text(out, l.model, *plan, listed);
        } else {
            out << (listed > 1 ? "," : "") << to_json(l.model, *plan).dump();
        }
        if (!first && !o.draw.empty()) first = std::move(plan);
    }
    if (format == Format::json) out << plan_list_tail << '\n';
    // With --limit 0 nothing is listed, but whether a plan exists still decides the status.
    if (listed == 0 && (o.limit != 0 || !repair.next_plan())) {
        std::cerr << no_repair_plan_reason(l.model, request.faulty, repair);
        return no_plan;
    }
    if (drawing && first) draw_plan(l, *first, *drawing);
    return 0;
}

// three.js and its orbit controls, as Debian's libjs-three installs them (docs/DECISIONS.md,
// "The repair report"): read when a report with meshes is written.
std::string three_js_text() {
    const std::string dir = AOPLAN_THREE_JS_DIR;
    std::string text;
    for (const char* file : {"/three.min.js", "/examples/js/controls/OrbitControls.js"}) {
        std::ifstream in(dir + file, std::ios::binary);
        if (!in)
            throw InputError(dir + file, "",
                             "cannot read three.js, which the 3D view of the report needs (is the libjs-three package "
                             "installed?); --no-3d writes the report without it");
        text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        text += '\n';
    }
    return text;
}

// `report`: the best plan under --criterion (default time) of a repair (--part) or of a full
// plan (--mode), as one HTML page (report/report_writer.hpp). With meshes, in `aoplan-import`
// only (report_meshes hands the command over from `aoplan`).
int run_report(const Options& o, const ReportMeshReader& read_meshes) {
    if (!o.parts.empty() && o.mode_given)
        throw InputError("command line", "--mode", "a report is of a repair (--part) or of a full plan (--mode), not both");
    if (o.parts.empty() && !o.mode_given)
        throw InputError("command line", "--part", "give the faulty part (--part ID) or a full plan's mode (--mode assembly|disassembly)");
    Loaded l(o);
    ReportOptions options;
    options.criterion = *parse_criterion(o.criterion);
    if (!o.no_3d) {
        options.meshes = read_meshes(l.model, o.model);
        if (!options.meshes.empty()) options.three_js = three_js_text();
    }
    cli::OutputFile out(o.output, inputs_of(o));
    ReportSummary summary;
    if (!o.parts.empty()) {
        RepairRequest request;
        for (const std::string& id : o.parts) request.faulty.insert(part_named(l.model, id, "--part"));
        request.extra_spares = part_list(l.model, o.spares, "--spares");
        request.use_modules = o.modules;
        ReplacePart repair(l.feasibility, request);
        const RepairPlanRanking ranking =
            rank_repair_plans(repair, CostModel(l.feasibility), options.criterion, 1, o.deadline(), o.time_limit);
        if (ranking.plans.empty()) {
            std::cerr << no_repair_plan_reason(l.model, request.faulty, repair);
            return no_plan;
        }
        options.title = fmt::format("Replace {} in {}", l.model.brief_label(request.faulty, ", "), title_of(l.model));
        options.cost = ranking.plans.front().cost.total;
        options.proven_optimal = ranking.proven_optimal;
        summary = write_report(out.stream(), l.feasibility, ranking.plans.front().plan, options);
    } else {
        const FullPlanRanking ranking =
            rank_full_plans(l.feasibility, o.parsed_mode(), options.criterion, 1, o.deadline(), o.time_limit);
        if (ranking.plans.empty()) {
            std::cerr << no_full_plan_reason(l.feasibility, o.parsed_mode());
            return no_plan;
        }
        options.title = fmt::format("{} of {}", o.parsed_mode() == Mode::assembly ? "Assembly" : "Disassembly", title_of(l.model));
        options.cost = ranking.plans.front().cost.total;
        options.proven_optimal = ranking.proven_optimal;
        summary = write_report(out.stream(), l.feasibility, ranking.plans.front().plan, options);
    }
    cli::end_progress();
    out.commit();
    std::string line = fmt::format("{}: {}: {} steps; the graph around the plan: {} nodes, {} hyperarcs", o.output, options.title,
                                   summary.steps, summary.graph_nodes, summary.graph_hyperarcs);
    if (summary.mesh_parts > 0)
        line += fmt::format("; 3D view: {} meshes, {} triangles{}", summary.mesh_parts, summary.triangles,
                            summary.thinning_cell > 0 ? fmt::format(" (thinned on a grid of {:.3g})", summary.thinning_cell) : "");
    std::cout << line << '\n';
    return 0;
}

int run_graph(const Options& o) {
    Loaded l(o);
    cli::OutputFile out(o.output, inputs_of(o));
    const std::string title = fmt::format("AND/OR graph of {} ({})", title_of(l.model), to_string(o.parsed_mode()));
    if (o.graph_format != "json" && !o.force) {
        std::optional<Drawing> drawing = drawable_graph(l.feasibility, o.parsed_mode(), title);
        if (!drawing)
            throw InputError("command line", "--format " + o.graph_format,
                             fmt::format("the graph has more than {} hyperarcs: Graphviz would take minutes to lay it out, and "
                                         "nobody could read the drawing. Draw one plan over it instead (replace --part ID --draw "
                                         "FILE), count it (count), export it (--format json), or draw it anyway (--force)",
                                         max_drawn_hyperarcs));
        write_drawing(l.model, *drawing, out, o.graph_format == "svg");
        return 0;
    }
    check_memory_estimate(l.feasibility, o.parsed_mode(), graph_node_bytes, graph_hyperarc_bytes);
    AndOrGraph graph(l.feasibility, o.parsed_mode());
    graph.expand_all();
    cli::end_progress();
    if (o.graph_format == "json") {
        write_graph_json(out.stream(), graph, CostModel(l.feasibility), document_envelope(schema_id::graph));
        out.commit();
        return 0;
    }
    const Drawing drawing = drawing_of(graph, title);
    write_drawing(l.model, drawing, out, o.graph_format == "svg");
    return 0;
}

}  // namespace

// Runs one command, mapping the library's typed errors to exit statuses (DESIGN §5).
template <class F>
int run_command(F&& command) {
    try {
        return command();
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << '\n';
        return bad_input;
    } catch (const LimitExceeded& e) {
        cli::end_progress();
        std::cerr << "error: " << cli::describe(e);
        return status_of(e);
    } catch (const std::bad_alloc&) {
        cli::end_progress();
        std::cerr << "error: out of memory: the graph is too large for this machine (a lower --max-memory stops the "
                     "command sooner, saying how far it got)\n";
        return stopped_at_limit;
    }
}

int main(int argc, char** argv) {
    // Named here, or CLI11 shows argv[0] (the build path) in the usage.
    CLI::App app{"aoplan: assembly, disassembly and repair plans from AND/OR graphs", "aoplan"};
    app.require_subcommand(1);
    app.set_version_flag("--version", fmt::format("aoplan {}", aoplan::version), "print the version and exit");
    // Usage errors read like every other error.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return fmt::format("error: {}\nRun with --help for more information.\n", e.what());
    });
    Options o;

    // Limits must be numbers that mean something: CLI11's range checks let "nan" through, and
    // print the largest double in full for "inf".
    const CLI::Validator finite_amount(
        [](std::string& text) {
            double v = 0;
            std::size_t used = 0;
            try {
                v = std::stod(text, &used);
            } catch (const std::out_of_range&) {
                return std::string("the number \"") + text + "\" is too large";
            } catch (const std::exception&) {
                return std::string("expected a number, found \"") + text + "\"";
            }
            if (used != text.size() || !std::isfinite(v) || v < 0)
                return std::string("expected a finite number, 0 or more, found \"") + text + "\"";
            return std::string();
        },
        "NUMBER>=0");
    // Each thread is a real one: more than this is a typo, and would take the machine down.
    static constexpr std::size_t max_threads = 256;
    const CLI::Validator thread_count(
        [](std::string& text) {
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            if (!digits || text.size() > 3 || std::stoul(text) > max_threads)
                return fmt::format("expected a whole number from 0 (every core) to {}, found \"{}\"", max_threads, text);
            return std::string();
        },
        "0-256");
    const CLI::Validator node_count(
        [](std::string& text) {
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            if (!digits || text.size() > 19) return std::string("expected a whole number of nodes, 0 or more, found \"") + text + "\"";
            return std::string();
        },
        "N>=0");

    auto model_arg = [&](CLI::App* c) { c->add_option("MODEL", o.model, "model file (JSON)")->required(); };
    auto mode_opt = [&](CLI::App* c) {
        c->add_option("--mode", o.mode, "assembly or disassembly")->check(CLI::IsMember({"assembly", "disassembly"}));
    };
    auto resources_opt = [&](CLI::App* c) {
        c->add_option("--resources", o.resources, "resources file (default: the model's resources)");
    };
    std::vector<const CLI::Option*> criteria;  // --criterion of each command: it needs --best or --top
    auto ranking_opts = [&](CLI::App* c) {
        criteria.push_back(c->add_option("--criterion", o.criterion, "tasks, time, makespan or changes (default: time)")
                               ->check(CLI::IsMember({"tasks", "time", "makespan", "changes"})));
        auto* best = c->add_flag("--best", o.best, "the plan of least cost, and its cost");
        c->add_option("--top", o.top, "the K cheapest plans, in order")->check(CLI::PositiveNumber)->excludes(best);
        c->add_option("--time-limit", o.time_limit, "seconds the search may take: the changes search then gives the best plan found, any other stops with status 3")
            ->check(finite_amount);
    };
    // Graph building: generator and limits (--time-limit comes with ranking_opts where those are).
    auto limit_opts = [&](CLI::App* c, bool time) {
        c->add_option("--generator", o.generator, "split generator: fast (default), connected or naive (references)")
            ->check(CLI::IsMember({"fast", "connected", "naive"}));
        c->add_option("--max-nodes", o.max_nodes, "stop with status 3 past N nodes of a graph (0: no limit)")->check(node_count);
        c->add_option("--max-memory", o.max_memory_mb, "megabytes a graph may take (default: 4/5 of the machine's)")
            ->check(finite_amount);
        c->add_option("--threads", o.threads, "threads that count the whole graph or a repair's benches (default: every core, at most 256); the output is the same")
            ->check(thread_count);
        if (time)
            c->add_option("--time-limit", o.time_limit, "seconds the command may take (then status 3; 0: no limit)")
                ->check(finite_amount);
    };
    auto output_format = [&](CLI::App* c, bool lines) {
        auto* j = c->add_flag("--json", o.json, "one JSON document");
        if (lines) c->add_flag("--jsonl", o.jsonl, "one JSON plan per line, streamed")->excludes(j);
    };
    // Options that one another would silently ignore are refused together, naming both
    // ("--count excludes --limit"): a count lists nothing, a ranking has its own length, and
    // ranked plans have no stream form. Called once a command has all its options.
    auto refuse_conflicts = [](CLI::App* c) {
        auto pair = [c](const char* a, const char* b) {
            CLI::Option* first = c->get_option_no_throw(a);
            CLI::Option* second = c->get_option_no_throw(b);
            if (first && second) first->excludes(second);
        };
        for (const char* other : {"--limit", "--draw", "--best", "--top", "--criterion", "--jsonl"}) pair("--count", other);
        for (const char* ranking : {"--best", "--top"}) {
            pair(ranking, "--limit");
            pair(ranking, "--jsonl");
        }
    };

    auto* count = app.add_subcommand("count", "count nodes, hyperarcs, solution trees and sequences");
    model_arg(count);
    mode_opt(count);
    resources_opt(count);
    limit_opts(count, true);
    output_format(count, false);

    auto* plan = app.add_subcommand("plan", "list full assembly or disassembly plans");
    model_arg(plan);
    mode_opt(plan);
    resources_opt(plan);
    plan->add_option("--limit", o.limit, "stop after N plans")->check(CLI::NonNegativeNumber);
    ranking_opts(plan);
    limit_opts(plan, false);
    output_format(plan, true);
    refuse_conflicts(plan);

    auto* replace = app.add_subcommand("replace", "plan the replacement of a faulty part (REPLACE-PART)");
    model_arg(replace);
    replace->add_option("--part", o.parts, "the faulty part; repeat it, or separate by commas, for several")
        ->required()
        ->delimiter(',');
    replace->add_option("--spares", o.spares, "more spared parts, comma separated");
    replace->add_flag("--modules", o.modules, "stop at spared subassemblies and spare modules");
    resources_opt(replace);
    replace->add_flag("--count", o.count, "count plans instead of listing them");
    replace->add_option("--limit", o.limit, "stop after N plans")->check(CLI::NonNegativeNumber);
    replace->add_option("--draw", o.draw, "draw the first plan on the AND/OR graph (SVG, or DOT if FILE ends in .dot)");
    ranking_opts(replace);
    limit_opts(replace, false);
    output_format(replace, true);
    refuse_conflicts(replace);

    auto* replan = app.add_subcommand("replan", "continue a repair from where the work stands (a state file)");
    model_arg(replan);
    replan->add_option("--state", o.state, "the state file: bench, faulty parts, what changed")->required();
    replan->add_option("--spares", o.spares, "more spared parts, comma separated");
    replan->add_flag("--modules", o.modules, "stop at spared subassemblies and spare modules");
    resources_opt(replan);
    replan->add_flag("--count", o.count, "count plans instead of listing them");
    replan->add_option("--limit", o.limit, "stop after N plans")->check(CLI::NonNegativeNumber);
    replan->add_option("--draw", o.draw, "draw the first plan on the AND/OR graph");
    ranking_opts(replan);
    limit_opts(replan, false);
    output_format(replan, true);
    refuse_conflicts(replan);

    auto* graph = app.add_subcommand("graph", "draw or export the AND/OR graph");
    model_arg(graph);
    mode_opt(graph);
    resources_opt(graph);
    graph->add_option("--format", o.graph_format, "dot, json or svg")->check(CLI::IsMember({"dot", "json", "svg"}));
    graph->add_option("-o,--output", o.output, "output file (default: standard output)");
    graph->add_flag("--force", o.force, "draw the whole graph however large (Graphviz may take minutes)");
    limit_opts(graph, true);

    auto* report = app.add_subcommand("report", "write the best plan of a repair or of a full plan as one HTML page");
    model_arg(report);
    report->add_option("--part", o.parts, "the faulty part; repeat it, or separate by commas, for several")->delimiter(',');
    auto* report_mode = report->add_option("--mode", o.mode, "a full plan instead of a repair: assembly or disassembly")
                            ->check(CLI::IsMember({"assembly", "disassembly"}));
    report->add_option("--spares", o.spares, "more spared parts, comma separated");
    report->add_flag("--modules", o.modules, "stop at spared subassemblies and spare modules");
    resources_opt(report);
    report->add_option("--criterion", o.criterion, "the plan shown is the cheapest by: tasks, time, makespan or changes (default: time)")
        ->check(CLI::IsMember({"tasks", "time", "makespan", "changes"}));
    report->add_option("--time-limit", o.time_limit, "seconds the search may take: the changes search then gives the best plan found, any other stops with status 3")
        ->check(finite_amount);
    report->add_flag("--no-3d", o.no_3d, "no 3D view, even when the model's parts have meshes");
    report->add_option("-o,--output", o.output, "the HTML file")->required();
    limit_opts(report, false);

    auto* check = app.add_subcommand("check", "validate a model and summarise it");
    model_arg(check);
    output_format(check, false);

    auto run_import = add_import_commands(app, argv);
    auto run_serve = add_serve_command(app, argv);
    const ReportMeshReader read_meshes = report_mesh_reader(argv);
    // `aoplan` alone: the usage, on standard output as git does (it is what was asked for), but
    // with the status of a usage error, since no command ran.
    if (argc <= 1) {
        std::cout << app.help();
        return bad_input;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (const auto word = cli::unknown_word(app, argc, argv)) {
            std::cerr << fmt::format("error: {}\nRun with --help for more information.\n", *word);
            return bad_input;
        }
        app.exit(e);
        return bad_input;
    }
    for (const CLI::Option* c : criteria)
        if (c->count() > 0 && !o.ranking()) {
            std::cerr << "error: --criterion ranks plans: give --best or --top K with it\n";
            return bad_input;
        }

    cli::catch_interrupts();
    const int rc = run_command([&] {
        if (int import_rc = run_import(); import_rc >= 0) return import_rc;
        if (int serve_rc = run_serve(); serve_rc >= 0) return serve_rc;
        one_standard_input(o);
        if (*count) return run_count(o);
        if (*plan) return run_plan(o);
        if (*replace) return run_replace(o);
        if (*replan) return run_replan(o);
        if (*graph) return run_graph(o);
        if (*check) return run_check(o);
        if (*report) {
            o.mode_given = report_mode->count() > 0;
            return run_report(o, read_meshes);
        }
        return bad_input;
    });
    // Every write error is an error: a full disk or a closed reader must not end with success.
    std::cout.flush();
    if (!std::cout) {
        if (rc != bad_input)  // else the command has said so already
            std::cerr << "error: the output could not be written (standard output: a full disk, or a reader that is gone)\n";
        return bad_input;
    }
    return rc;
}
