#pragma once
// Plans as work orders for people: numbered tasks saying what is separated from what, which
// side moves along which direction, which attachments are released or fastened, what is needed.

#include <ostream>
#include <string>

#include "aoplan/model/model.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/plans/plan.hpp"

namespace aoplan {

// One task of a work order, as a sentence: "Separate {a} from {b c}: move {a} along +x. ...".
[[nodiscard]] std::string task_text(const Model& model, const TaskStep& step);
// One replacement of a repair plan, as a sentence: "Replace b with its spare."
[[nodiscard]] std::string replacement_text(const Model& model, const RepairPlan& plan, const Replacement& r);

void write_text(std::ostream& out, const Model& model, const RepairPlan& plan, std::size_t number);
void write_text(std::ostream& out, const Model& model, const AssemblyPlan& plan, std::size_t number);
// "Cost (time): 23 s" and its breakdown: task times, replacements, tool and direction changes.
void write_text(std::ostream& out, const PlanCost& cost, const Costs& costs, bool proven_optimal);

}  // namespace aoplan
