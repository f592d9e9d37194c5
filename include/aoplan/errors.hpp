#pragma once
// Typed errors thrown by the library. The command line maps them to exit statuses; nothing
// below it prints or exits.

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

}  // namespace aoplan
