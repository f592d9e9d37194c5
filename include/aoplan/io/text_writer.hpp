#pragma once
// Plans as work orders for people: numbered tasks saying what is separated from what, which
// side moves along which direction, which attachments are released or fastened, what is needed.

#include <ostream>

#include "aoplan/model/model.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/plans/plan.hpp"

namespace aoplan {

void write_text(std::ostream& out, const Model& model, const RepairPlan& plan, std::size_t number);
void write_text(std::ostream& out, const Model& model, const AssemblyPlan& plan, std::size_t number);
// "Cost (time): 23 s" and its breakdown: task times, replacements, tool and direction changes.
void write_text(std::ostream& out, const PlanCost& cost, const Costs& costs, bool proven_optimal);

}  // namespace aoplan
