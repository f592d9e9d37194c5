#include "aoplan/graph/goal_set.hpp"

namespace aoplan {

RepairGoals::RepairGoals(PartSet faulty, PartSet spared, std::vector<PartSet> modules, bool use_modules,
                         std::vector<Consumable> consumables)
    : consumables_(std::move(consumables)),
      faulty_(std::move(faulty)),
      spared_(std::move(spared)),
      modules_(modules.begin(), modules.end()),
      use_modules_(use_modules) {
    spared_ |= faulty_;
}

PartSet RepairGoals::damaged(const PartSet& s) const {
    PartSet out = s & faulty_;
    for (const Consumable& c : consumables_)
        if (s.contains(c.part) && !c.touching.is_subset_of(s)) out.insert(c.part);
    return out;
}

bool RepairGoals::is_goal(const PartSet& s) const {
    return s.size() == 1 || damaged(s).empty();
}

bool RepairGoals::may_stop(const PartSet& s) const {
    return use_modules_ && (s.is_subset_of(spared_) || modules_.count(s) != 0);
}

}  // namespace aoplan
