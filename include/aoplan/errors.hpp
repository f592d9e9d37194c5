#pragma once
// Typed errors thrown by the library. The command line maps them to exit statuses; nothing
// below it prints or exits.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace aoplan {

// Bad input: a malformed or contradictory model or resources file, an unknown part, an
// impossible request. Carries the file and the place in it (a JSON pointer, or line:column).
class InputError : public std::runtime_error {
public:
    InputError(std::string file, std::string place, const std::string& what)
        : std::runtime_error(format(file, place, what)), file_(std::move(file)), place_(std::move(place)) {}

    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] const std::string& place() const { return place_; }

private:
    static std::string format(const std::string& file, const std::string& place, const std::string& what) {
        std::string out = file.empty() ? std::string("input") : file;
        if (!place.empty()) out += ": " + place;
        return out + ": " + what;
    }
    std::string file_;
    std::string place_;
};

// A limit of the run was reached before the work was done: the node limit, the time limit, a
// memory estimate, or an interruption. Says how far it got; the command line exits with 3, or
// with 130 for an interruption (DESIGN §5), never with the 1 of "no plan exists".
class LimitExceeded : public std::runtime_error {
public:
    enum class Kind { nodes, time, memory, interrupted };
    LimitExceeded(Kind kind, const std::string& what, std::size_t nodes, std::size_t hyperarcs, double seconds)
        : std::runtime_error(what), kind_(kind), nodes_(nodes), hyperarcs_(hyperarcs), seconds_(seconds) {}

    [[nodiscard]] Kind kind() const { return kind_; }
    [[nodiscard]] std::size_t nodes() const { return nodes_; }
    [[nodiscard]] std::size_t hyperarcs() const { return hyperarcs_; }
    [[nodiscard]] double seconds() const { return seconds_; }

private:
    Kind kind_;
    std::size_t nodes_;
    std::size_t hyperarcs_;
    double seconds_;
};

}  // namespace aoplan
