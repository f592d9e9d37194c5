#pragma once
// What a task needs (tools, quantities such as torque or gripper opening) and what a robot has.
// Both are the same shape; a requirement fits resources when every tool is there and every
// quantity is at most the resource of that name (DESIGN §3, rule 5).

#include <map>
#include <set>
#include <string>

namespace aoplan {

struct Requirement {
    std::set<std::string> tools;
    std::map<std::string, double> quantities;

    [[nodiscard]] bool empty() const { return tools.empty() && quantities.empty(); }
    // Union: tools united, each quantity the maximum.
    Requirement& operator|=(const Requirement& other);
    friend bool operator==(const Requirement&, const Requirement&) = default;
};

using Resources = Requirement;

[[nodiscard]] bool fits(const Requirement& need, const Resources& have);

// A short human reason why `need` does not fit `have`, e.g. "torque 4.5 > 3 available";
// empty when it fits.
[[nodiscard]] std::string misfit(const Requirement& need, const Resources& have);

// "hex-4, torque 4.5": for work orders.
[[nodiscard]] std::string describe(const Requirement& r);

}  // namespace aoplan
