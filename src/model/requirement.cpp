#include "aoplan/model/requirement.hpp"

#include <fmt/format.h>

namespace aoplan {

Requirement& Requirement::operator|=(const Requirement& other) {
    tools.insert(other.tools.begin(), other.tools.end());
    for (const auto& [name, value] : other.quantities) {
        auto [it, inserted] = quantities.emplace(name, value);
        if (!inserted && it->second < value) it->second = value;
    }
    return *this;
}

bool fits(const Requirement& need, const Resources& have) { return misfit(need, have).empty(); }

std::string misfit(const Requirement& need, const Resources& have) {
    std::string out;
    auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
    for (const auto& tool : need.tools)
        if (have.tools.count(tool) == 0) add(fmt::format("tool {} not available", tool));
    for (const auto& [name, value] : need.quantities) {
        auto it = have.quantities.find(name);
        if (it == have.quantities.end())
            add(fmt::format("{} {:g} needed, none available", name, value));
        else if (value > it->second)
            add(fmt::format("{} {:g} > {:g} available", name, value, it->second));
    }
    return out;
}

std::string describe(const Requirement& r) {
    std::string out;
    auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
    for (const auto& tool : r.tools) add(tool);
    for (const auto& [name, value] : r.quantities) add(fmt::format("{} {:g}", name, value));
    return out;
}

}  // namespace aoplan
