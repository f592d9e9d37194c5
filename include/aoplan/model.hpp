#pragma once
// The product as the model file describes it (DESIGN §2), with part ids and direction names
// resolved to indices. This is plain data: what it implies for tasks is compiled in
// Feasibility.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/part_set.hpp"
#include "aoplan/requirement.hpp"

namespace aoplan {

enum class Mode { assembly, disassembly };

[[nodiscard]] const char* to_string(Mode m);

using DirectionIndex = std::size_t;

struct Direction {
    std::string name;
    std::array<double, 3> vector{};
};

struct Part {
    std::string id;
    std::string name;
    std::string mesh;  // optional: the part's mesh file (written by import-meshes)
};

// Per-mode requirements of an attachment or a task annotation.
struct ModeRequirements {
    Requirement assembly;
    Requirement disassembly;
    [[nodiscard]] const Requirement& operator[](Mode m) const { return m == Mode::assembly ? assembly : disassembly; }
};

// Seconds per mode (DESIGN §9).
struct ModeTimes {
    double assembly = 0;
    double disassembly = 0;
    [[nodiscard]] double operator[](Mode m) const { return m == Mode::assembly ? assembly : disassembly; }
};

// What tasks and changes cost (DESIGN §9). Defaults: 1 s per task in each mode, 0 for the rest.
struct Costs {
    ModeTimes task{1, 1};
    double replace = 0;
    double tool_change = 0;
    double direction_change = 0;
};

struct Contact {
    PartIndex first = 0;
    PartIndex second = 0;
    // When present: the only directions along which `first` may leave `second`.
    std::optional<std::vector<DirectionIndex>> free;
};

struct Blocking {
    PartIndex part = 0;
    PartIndex by = 0;
    std::vector<DirectionIndex> directions;
};

struct Attachment {
    std::string id;
    std::string type;
    std::vector<PartIndex> parts;
    bool permanent = false;
    // Replanning: found seized during the work, so it cannot be released now (never read from a
    // model file).
    bool seized = false;
    ModeRequirements requirements;
    ModeTimes time;
};

struct TaskAnnotation {
    PartSet first;
    PartSet second;
    std::optional<bool> feasible;
    ModeRequirements requirements;
    ModeTimes time;
    std::string place;  // JSON pointer, for warnings
};

struct Model {
    std::string file;  // where it was read from, for messages
    std::string name;
    std::vector<Direction> directions;
    std::vector<DirectionIndex> opposite;  // opposite[d] is the direction -d
    std::vector<Part> parts;
    std::vector<Contact> contacts;
    std::vector<Blocking> blocking;
    std::vector<Attachment> attachments;
    std::vector<TaskAnnotation> tasks;
    std::vector<PartSet> unstable;
    PartSet spares;
    std::vector<PartSet> spare_modules;
    std::optional<Resources> resources;
    Costs costs;

    [[nodiscard]] std::size_t part_count() const { return parts.size(); }
    [[nodiscard]] PartSet all_parts() const { return PartSet::first(parts.size()); }
    [[nodiscard]] std::optional<PartIndex> find_part(const std::string& id) const;
    [[nodiscard]] std::optional<DirectionIndex> find_direction(const std::string& name) const;
    // Part ids in index order, e.g. "F M B"; used wherever a subassembly is shown.
    [[nodiscard]] std::string label(const PartSet& s, const char* separator = " ") const;
    [[nodiscard]] std::vector<std::string> ids(const PartSet& s) const;
};

}  // namespace aoplan
