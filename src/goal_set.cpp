#include "aoplan/goal_set.hpp"

namespace aoplan {

RepairGoals::RepairGoals(PartSet faulty, PartSet spared, std::vector<PartSet> modules, bool use_modules)
    : faulty_(std::move(faulty)), spared_(std::move(spared)), modules_(modules.begin(), modules.end()), use_modules_(use_modules) {
    spared_ |= faulty_;
}

bool RepairGoals::is_goal(const PartSet& s) const {
    if (!s.intersects(faulty_)) return true;
    if (s.size() == 1) return true;
    return use_modules_ && (s.is_subset_of(spared_) || modules_.count(s) != 0);
}

}  // namespace aoplan
