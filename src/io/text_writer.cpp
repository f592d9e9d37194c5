#include "aoplan/io/text_writer.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace aoplan {
namespace {

std::string braces(const Model& model, const PartSet& s) { return model.braced(s); }

// "screws-P (screw)" would say the kind twice.
std::string attachment_text(const Attachment& a) {
    return names_its_type(a) ? a.id : fmt::format("{} ({})", a.id, a.type);
}

}  // namespace

std::string task_text(const Model& model, const TaskStep& step) {
    const TaskDetails& t = step.details;
    const bool assembling = t.mode == Mode::assembly;
    // On the fixture the fixed side is clamped: the moving side is lifted off or brought on.
    std::string line =
        t.on_fixture ? fmt::format("{} {} {} {}", assembling ? "Bring" : "Lift", braces(model, t.moving),
                                   assembling ? "onto" : "off", braces(model, t.fixed))
                     : fmt::format("{} {} {} {}", assembling ? "Join" : "Separate", braces(model, t.moving),
                                   assembling ? "to" : "from", braces(model, t.fixed));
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
            names += (names.empty() ? "" : ", ") + attachment_text(a);
            if (a.single_use) names += assembling ? " with a new one" : " (single use)";
        }
        line += fmt::format(" {} {}.", assembling ? "Fasten" : "Release", names);
    }
    if (!t.requirement.empty()) line += fmt::format(" Needs {}.", describe(t.requirement));
    return line;
}

std::string replacement_text(const Model& model, const RepairPlan& plan, const Replacement& r) {
    const std::string piece = braces(model, r.piece);
    switch (r.kind) {
        case ReplacementKind::spare_part:
            if (r.piece.is_subset_of(plan.faulty)) return fmt::format("Replace {} with its spare.", model.brief_label(r.piece));
            // a consumable part the disassembly destroyed (DESIGN §12)
            return fmt::format("Replace {} with a new one from stock (consumed by the disassembly).", model.brief_label(r.piece));
        case ReplacementKind::spare_module: return fmt::format("Replace the module {} with the spare module.", piece);
        case ReplacementKind::rebuilt_from_spares:
            return fmt::format("Set {} aside; put in spares of {} (assembled below).", piece, model.brief_label(r.piece, ", "));
    }
    return {};
}

namespace {
void write_task(std::ostream& out, const Model& model, const TaskStep& step, std::size_t number) {
    out << fmt::format("  {:>3}. {}\n", number, task_text(model, step));
}
}  // namespace

void write_text(std::ostream& out, const Model& model, const RepairPlan& plan, std::size_t number) {
    std::string parts;
    plan.faulty.for_each([&](PartIndex i) {
        const Part& p = model.parts[i];
        parts += (parts.empty() ? "" : ", ") + p.id;
        // "replace 01 (01)" when the name is the id, as in imported models.
        if (!p.name.empty() && p.name != p.id) parts += fmt::format(" ({})", p.name);
    });
    out << fmt::format("Plan {}: replace {}\n", number, parts);
    std::size_t step = 0;
    out << "  Disassembly\n";
    if (plan.disassembly.empty()) out << "       (none)\n";
    for (const TaskStep& t : plan.disassembly) write_task(out, model, t, ++step);
    out << "  Replacement\n";
    if (plan.replacements.empty()) out << "       (done)\n";
    for (const Replacement& r : plan.replacements)
        out << fmt::format("  {:>3}. {}\n", ++step, replacement_text(model, plan, r));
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

namespace {
std::string times(const std::vector<double>& v) {
    std::string out;
    double total = 0;
    for (double x : v) {
        out += (out.empty() ? "" : " + ") + fmt::format("{:g}", x);
        total += x;
    }
    if (v.size() > 1) out += fmt::format(" = {:g}", total);
    return out.empty() ? "0" : out;
}
}  // namespace

namespace {

// The steps of each lane with their times, numbered as in the work order: the makespan is the
// last end, not the sum of the times above.
void write_schedule(std::ostream& out, const Schedule& s) {
    out << fmt::format("    schedule: independent subassemblies worked on at once, {} lane{}:\n", s.lanes,
                       s.lanes == 1 ? "" : "s");
    std::vector<std::string> lanes(s.lanes);
    std::size_t number = 0;
    for (const auto* part : {&s.disassembly, &s.replacements, &s.reassembly})
        for (const ScheduledTask& t : *part) {
            std::string& lane = lanes[t.lane];
            lane += fmt::format("{}{}. {:g}-{:g} s", lane.empty() ? "" : ", ", ++number, t.start, t.end);
        }
    for (std::size_t k = 0; k < lanes.size(); ++k) out << fmt::format("      lane {}: {}\n", k + 1, lanes[k]);
}

}  // namespace

void write_text(std::ostream& out, const PlanCost& cost, const Costs& costs, bool proven_optimal) {
    const bool counting = cost.criterion == Criterion::tasks;
    const char* unit = counting ? (cost.total == 1 ? " task" : " tasks") : " s";
    out << fmt::format("  Cost ({}): {:g}{}{}\n", to_string(cost.criterion), cost.total, unit,
                       proven_optimal ? "" : "  (not proven optimal: the time limit stopped the search)");
    if (counting) return;
    out << fmt::format("    disassembly: {} s; replacement: {} s; reassembly: {} s\n", times(cost.disassembly_times),
                       times(cost.replacement_costs), times(cost.reassembly_times));
    if (cost.criterion == Criterion::changes)
        out << fmt::format("    tool changes: {} x {:g} s; direction changes: {} x {:g} s\n", cost.tool_changes,
                           costs.tool_change, cost.direction_changes, costs.direction_change);
    if (cost.criterion == Criterion::makespan) write_schedule(out, cost.schedule);
}

}  // namespace aoplan
