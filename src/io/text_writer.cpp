#include "aoplan/io/text_writer.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace aoplan {
namespace {

std::string braces(const Model& model, const PartSet& s) { return "{" + model.label(s) + "}"; }

void write_task(std::ostream& out, const Model& model, const TaskStep& step, std::size_t number) {
    const TaskDetails& t = step.details;
    const bool assembling = t.mode == Mode::assembly;
    std::string line = fmt::format("  {:>3}. {} {} {} {}", number, assembling ? "Join" : "Separate",
                                   braces(model, t.moving), assembling ? "to" : "from", braces(model, t.fixed));
    if (!t.directions.empty()) {
        line += fmt::format(": move {} along {}", braces(model, t.moving), model.directions[t.directions[0]].name);
        if (t.directions.size() > 1) {
            std::string also;
            for (std::size_t k = 1; k < t.directions.size(); ++k)
                also += (k > 1 ? ", " : "") + model.directions[t.directions[k]].name;
            line += " (or " + also + ")";
        }
    } else if (t.declared_feasible) {
        line += ": declared feasible by the model";
    }
    line += ".";
    if (!t.attachments.empty()) {
        std::string names;
        for (auto k : t.attachments) {
            const Attachment& a = model.attachments[k];
            names += (names.empty() ? "" : ", ") + a.id + (a.type.empty() ? "" : " (" + a.type + ")");
        }
        line += fmt::format(" {} {}.", assembling ? "Fasten" : "Release", names);
    }
    if (!t.requirement.empty()) line += fmt::format(" Needs {}.", describe(t.requirement));
    out << line << '\n';
}

}  // namespace

void write_text(std::ostream& out, const Model& model, const RepairPlan& plan, std::size_t number) {
    const std::string& part = model.parts[plan.faulty].id;
    out << fmt::format("Plan {}: replace {}{}\n", number, part,
                       model.parts[plan.faulty].name.empty() ? "" : " (" + model.parts[plan.faulty].name + ")");
    std::size_t step = 0;
    out << "  Disassembly\n";
    if (plan.disassembly.empty()) out << "       (none)\n";
    for (const TaskStep& t : plan.disassembly) write_task(out, model, t, ++step);
    out << "  Replacement\n";
    const std::string piece = braces(model, plan.replacement.piece);
    switch (plan.replacement.kind) {
        case ReplacementKind::spare_part:
            out << fmt::format("  {:>3}. Replace {} with its spare.\n", ++step, part);
            break;
        case ReplacementKind::spare_module:
            out << fmt::format("  {:>3}. Replace the module {} with the spare module.\n", ++step, piece);
            break;
        case ReplacementKind::rebuilt_from_spares:
            out << fmt::format("  {:>3}. Set {} aside; put in spares of {} (assembled below).\n", ++step, piece,
                               model.label(plan.replacement.piece, ", "));
            break;
    }
    out << "  Reassembly\n";
    if (plan.reassembly.empty()) out << "       (none)\n";
    for (const TaskStep& t : plan.reassembly) write_task(out, model, t, ++step);
}

void write_text(std::ostream& out, const Model& model, const AssemblyPlan& plan, std::size_t number) {
    out << fmt::format("Plan {}: {} of {}\n", number, to_string(plan.mode),
                       model.name.empty() ? "the product" : model.name);
    std::size_t step = 0;
    if (plan.tasks.empty()) out << "       (no tasks: the product is a single part)\n";
    for (const TaskStep& t : plan.tasks) write_task(out, model, t, ++step);
}

}  // namespace aoplan
