// The aoplan command line (DESIGN §5): a thin layer that reads files, runs the library and
// writes results. Exit status: 0 success, 1 no feasible plan, 2 bad input or usage.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "aoplan/and_or_graph.hpp"
#include "aoplan/diagnosis.hpp"
#include "aoplan/errors.hpp"
#include "aoplan/feasibility.hpp"
#include "aoplan/io/dot_writer.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/text_writer.hpp"
#include "aoplan/model_check.hpp"
#include "aoplan/replace_part.hpp"
#include "aoplan/search_space.hpp"
#include "aoplan/tree_counter.hpp"
#include "aoplan/tree_enumerator.hpp"
#include "import_commands.hpp"

namespace {

using namespace aoplan;

constexpr int no_plan = 1;
constexpr int bad_input = 2;

enum class Format { text, json, jsonl };

struct Options {
    std::string model;
    std::string mode = "assembly";
    std::string resources;
    bool json = false;
    bool jsonl = false;
    long long limit = -1;
    std::string part;
    std::string spares;
    bool modules = false;
    bool count = false;
    std::string draw;
    std::string graph_format = "dot";
    std::string output;

    [[nodiscard]] Format format() const { return jsonl ? Format::jsonl : json ? Format::json : Format::text; }
    [[nodiscard]] Mode parsed_mode() const { return mode == "disassembly" ? Mode::disassembly : Mode::assembly; }
    [[nodiscard]] bool within_limit(std::size_t listed) const { return limit < 0 || listed < static_cast<std::size_t>(limit); }
};

// The model and what is compiled from it, with the resources in force: --resources, else the
// model's own.
struct Loaded {
    explicit Loaded(const Options& o)
        : model(load_model(o.model)),
          feasibility(model, o.resources.empty() ? model.resources : std::optional<Resources>(load_resources(o.resources))) {}
    Model model;
    Feasibility feasibility;
};

PartIndex part_named(const Model& model, const std::string& id, const std::string& option) {
    auto p = model.find_part(id);
    if (!p) throw InputError("command line", option, fmt::format("unknown part \"{}\" (the model has {})", id, model.label(model.all_parts(), ", ")));
    return *p;
}

std::string title_of(const Model& model) { return model.name.empty() ? std::string("the product") : model.name; }

// Writes to -o FILE, or standard output.
class Output {
public:
    explicit Output(const std::string& path) {
        if (path.empty() || path == "-") return;
        file_ = std::make_unique<std::ofstream>(path, std::ios::binary);
        if (!*file_) throw InputError(path, "", "cannot write the file");
    }
    std::ostream& stream() { return file_ ? *file_ : std::cout; }

private:
    std::unique_ptr<std::ofstream> file_;
};

// SVG through Graphviz's dot, fed on a pipe.
void write_svg(const std::string& dot_text, const std::string& path) {
    std::string quoted = "'";
    for (char c : path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    quoted += "'";
    const std::string command = path.empty() || path == "-" ? "dot -Tsvg" : "dot -Tsvg -o " + quoted;
    FILE* pipe = popen(command.c_str(), "w");
    if (!pipe) throw InputError("command line", "--format svg", "cannot run Graphviz's dot");
    std::fwrite(dot_text.data(), 1, dot_text.size(), pipe);
    const int status = pclose(pipe);
    if (status != 0)
        throw InputError("command line", "--format svg",
                         "Graphviz's dot failed (is the graphviz package installed?); use --format dot to get the DOT text");
}

void write_drawing(const Model& model, const Drawing& drawing, const std::string& path, bool svg) {
    std::ostringstream dot;
    write_dot(dot, model, drawing);
    if (svg) {
        write_svg(dot.str(), path);
        return;
    }
    Output out(path);
    out.stream() << dot.str();
}

int run_check(const Options& o) {
    Loaded l(o);
    const Model& m = l.model;
    std::size_t permanent = 0;
    for (const Attachment& a : m.attachments) permanent += a.permanent ? 1 : 0;
    std::cout << fmt::format("{}: {} is valid\n", o.model, title_of(m));
    std::cout << fmt::format("  parts: {} ({})\n", m.part_count(), m.label(m.all_parts(), ", "));
    std::cout << fmt::format("  directions: {}\n", m.directions.size());
    std::cout << fmt::format("  connections: {} contacts, {} blocking entries\n", m.contacts.size(), m.blocking.size());
    std::cout << fmt::format("  attachments: {} ({} permanent)\n", m.attachments.size(), permanent);
    std::cout << fmt::format("  task annotations: {}, unstable subassemblies: {}\n", m.tasks.size(), m.unstable.size());
    std::cout << fmt::format("  spares: {}; spare modules: {}\n", m.spares.empty() ? "none" : m.label(m.spares, ", "),
                             m.spare_modules.size());
    std::cout << fmt::format("  resources: {}\n", m.resources ? describe(*m.resources) : std::string("none"));
    for (const Warning& w : model_warnings(l.feasibility)) std::cerr << fmt::format("warning: {}: {}: {}\n", o.model, w.place, w.message);
    return 0;
}

int run_count(const Options& o) {
    Loaded l(o);
    AndOrGraph graph(l.feasibility, o.parsed_mode());
    graph.expand_all();
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    const TreeCounts counts = TreeCounter(space).count(graph.root());
    if (o.json) {
        std::cout << json_object({json_string("mode", o.mode), json_count("nodes", graph.node_count()),
                                  json_count("hyperarcs", graph.hyperarc_count()), json_count("trees", counts.trees),
                                  json_count("sequences", counts.sequences)})
                  << '\n';
    } else {
        std::cout << fmt::format("mode: {}\nnodes: {}\nhyperarcs: {}\ntrees: {}\nsequences: {}\n", o.mode,
                                 graph.node_count(), graph.hyperarc_count(), counts.trees.get_str(),
                                 counts.sequences.get_str());
    }
    if (counts.trees == 0) {
        std::cerr << fmt::format("no feasible {} plan for {}:\n{}", o.mode, title_of(l.model),
                                 explain_no_solution(space, graph.root()));
        return no_plan;
    }
    return 0;
}

int run_plan(const Options& o) {
    Loaded l(o);
    AndOrGraph graph(l.feasibility, o.parsed_mode());
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeEnumerator trees(space, graph.root());
    const Format format = o.format();
    std::ostream& out = std::cout;
    if (format == Format::json) out << "{\"mode\": \"" << o.mode << "\", \"plans\": [";
    std::size_t listed = 0;
    while (o.within_limit(listed)) {
        auto tree = trees.next();
        if (!tree) break;
        const AssemblyPlan plan{graph.mode(), task_steps(*tree, graph)};
        ++listed;
        if (format == Format::text) {
            if (listed > 1) out << '\n';
            write_text(out, l.model, plan, listed);
        } else {
            out << (format == Format::json && listed > 1 ? ", " : "") << to_json(l.model, plan).dump()
                << (format == Format::jsonl ? "\n" : "");
            if (format == Format::jsonl) out.flush();
        }
    }
    if (format == Format::json) out << "]}\n";
    if (listed == 0 && !space.solvable(graph.root())) {
        std::cerr << fmt::format("no feasible {} plan for {}:\n{}", o.mode, title_of(l.model),
                                 explain_no_solution(space, graph.root()));
        return no_plan;
    }
    return 0;
}

int run_replace(const Options& o) {
    Loaded l(o);
    RepairRequest request;
    request.faulty.insert(part_named(l.model, o.part, "--part"));
    std::stringstream spares(o.spares);
    for (std::string id; std::getline(spares, id, ',');)
        if (!id.empty()) request.extra_spares.insert(part_named(l.model, id, "--spares"));
    request.use_modules = o.modules;
    const std::string part = l.model.label(request.faulty, ",");

    if (o.count) {
        ReplacePart repair(l.feasibility, request);
        const RepairCounts c = repair.count();
        if (o.json)
            std::cout << json_object({json_string("part", part), json_count("disassembly_trees", c.disassembly_trees),
                                      json_count("plans", c.plans), json_count("sequences", c.sequences)})
                      << '\n';
        else
            std::cout << fmt::format("part: {}\ndisassembly trees: {}\nplans: {}\nsequences: {}\n", part,
                                     c.disassembly_trees.get_str(), c.plans.get_str(), c.sequences.get_str());
        if (c.plans == 0) {
            std::cerr << "no plan replaces " << part << ": " << repair.why_no_plan();
            return no_plan;
        }
        return 0;
    }

    ReplacePart repair(l.feasibility, request);
    const Format format = o.format();
    std::ostream& out = std::cout;
    if (format == Format::json) out << "{\"part\": " << nlohmann::json(part).dump() << ", \"plans\": [";
    std::size_t listed = 0;
    std::optional<RepairPlan> first;
    while (o.within_limit(listed)) {
        auto plan = repair.next_plan();
        if (!plan) break;
        ++listed;
        if (format == Format::text) {
            if (listed > 1) out << '\n';
            write_text(out, l.model, *plan, listed);
        } else {
            out << (format == Format::json && listed > 1 ? ", " : "") << to_json(l.model, *plan).dump()
                << (format == Format::jsonl ? "\n" : "");
            if (format == Format::jsonl) out.flush();
        }
        if (!first && !o.draw.empty()) first = std::move(plan);
    }
    if (format == Format::json) out << "]}\n";
    // With --limit 0 nothing is listed, but whether a plan exists still decides the status.
    if (listed == 0 && (o.limit != 0 || !repair.next_plan())) {
        std::cerr << "no plan replaces " << part << ": " << repair.why_no_plan();
        return no_plan;
    }
    if (!o.draw.empty() && first) {
        // The whole graph is drawn only while it stays readable; otherwise just the plan.
        AndOrGraph graph(l.feasibility, Mode::assembly);
        if (l.model.part_count() <= 8) graph.expand_all();
        Drawing drawing = graph.node_count() > 1 ? drawing_of(graph, "") : Drawing{};
        drawing.title = fmt::format("replace {} in {}: plan 1", part, title_of(l.model));
        highlight(drawing, first->disassembly, "disassembly", "firebrick");
        highlight(drawing, first->reassembly, "reassembly", "royalblue");
        const bool svg = o.draw.size() < 4 || o.draw.substr(o.draw.size() - 4) != ".dot";
        write_drawing(l.model, drawing, o.draw, svg);
    }
    return 0;
}

int run_graph(const Options& o) {
    Loaded l(o);
    AndOrGraph graph(l.feasibility, o.parsed_mode());
    graph.expand_all();
    if (o.graph_format == "json") {
        Output out(o.output);
        write_graph_json(out.stream(), graph);
        return 0;
    }
    const Drawing drawing =
        drawing_of(graph, fmt::format("AND/OR graph of {} ({})", title_of(l.model), to_string(graph.mode())));
    write_drawing(l.model, drawing, o.output, o.graph_format == "svg");
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"aoplan: assembly, disassembly and repair plans from AND/OR graphs"};
    app.require_subcommand(1);
    Options o;

    auto model_arg = [&](CLI::App* c) { c->add_option("MODEL", o.model, "model file (JSON)")->required(); };
    auto mode_opt = [&](CLI::App* c) {
        c->add_option("--mode", o.mode, "assembly or disassembly")->check(CLI::IsMember({"assembly", "disassembly"}));
    };
    auto resources_opt = [&](CLI::App* c) {
        c->add_option("--resources", o.resources, "resources file (default: the model's resources)");
    };
    auto output_format = [&](CLI::App* c, bool lines) {
        auto* j = c->add_flag("--json", o.json, "one JSON document");
        if (lines) c->add_flag("--jsonl", o.jsonl, "one JSON plan per line, streamed")->excludes(j);
    };

    auto* count = app.add_subcommand("count", "count nodes, hyperarcs, solution trees and sequences");
    model_arg(count);
    mode_opt(count);
    resources_opt(count);
    output_format(count, false);

    auto* plan = app.add_subcommand("plan", "list full assembly or disassembly plans");
    model_arg(plan);
    mode_opt(plan);
    resources_opt(plan);
    plan->add_option("--limit", o.limit, "stop after N plans")->check(CLI::NonNegativeNumber);
    output_format(plan, true);

    auto* replace = app.add_subcommand("replace", "plan the replacement of a faulty part (REPLACE-PART)");
    model_arg(replace);
    replace->add_option("--part", o.part, "the faulty part")->required();
    replace->add_option("--spares", o.spares, "more spared parts, comma separated");
    replace->add_flag("--modules", o.modules, "stop at spared subassemblies and spare modules");
    resources_opt(replace);
    replace->add_flag("--count", o.count, "count plans instead of listing them");
    replace->add_option("--limit", o.limit, "stop after N plans")->check(CLI::NonNegativeNumber);
    replace->add_option("--draw", o.draw, "draw the first plan on the AND/OR graph (SVG, or DOT if FILE ends in .dot)");
    output_format(replace, true);

    auto* graph = app.add_subcommand("graph", "draw or export the AND/OR graph");
    model_arg(graph);
    mode_opt(graph);
    resources_opt(graph);
    graph->add_option("--format", o.graph_format, "dot, json or svg")->check(CLI::IsMember({"dot", "json", "svg"}));
    graph->add_option("-o,--output", o.output, "output file (default: standard output)");

    auto* check = app.add_subcommand("check", "validate a model and summarise it");
    model_arg(check);

    auto run_import = add_import_commands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return bad_input;
    }

    try {
        if (int rc = run_import(); rc >= 0) return rc;
        if (*count) return run_count(o);
        if (*plan) return run_plan(o);
        if (*replace) return run_replace(o);
        if (*graph) return run_graph(o);
        if (*check) return run_check(o);
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << '\n';
        return bad_input;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory: the graph is too large for this machine\n";
        return no_plan;
    }
    return bad_input;
}
