#pragma once
// When a search must stop: planners receive a termination condition instead of timing
// themselves (as in OMPL).

#include <chrono>
#include <optional>

namespace aoplan {

class Deadline {
public:
    Deadline() = default;  // never
    explicit Deadline(std::chrono::duration<double> budget)
        : at_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(budget)) {}
    [[nodiscard]] bool passed() const { return at_ && std::chrono::steady_clock::now() >= *at_; }
    [[nodiscard]] bool set() const { return at_.has_value(); }

private:
    std::optional<std::chrono::steady_clock::time_point> at_;
};

}  // namespace aoplan
