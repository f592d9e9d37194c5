#pragma once
// The product as the model file describes it (DESIGN §2), with part ids and direction names
// resolved to indices. This is plain data: what it implies for tasks is compiled in
// Feasibility.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/model/part_set.hpp"
#include "aoplan/model/requirement.hpp"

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
    std::string type;  // optional: parts of one type are interchangeable (DESIGN §12)
    bool consumable = false;  // destroyed when a disassembly separates it from a part it touches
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
    // Releasing it is allowed, but making it again takes a new one from stock (DESIGN §12).
    bool single_use = false;
    // Parts that must be off the node before it can be released or made (DESIGN §11).
    PartSet covered_by;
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

// Spares on hand of one part id, one part type, or one type of single-use attachment.
enum class StockKind { part, part_type, attachment_type };

struct StockItem {
    std::string name;
    StockKind kind = StockKind::part;
    std::size_t count = 0;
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
    // The physical set-up (DESIGN §11): the direction parts fall along, and the clamped part.
    std::optional<DirectionIndex> gravity;
    std::optional<PartIndex> fixture;
    // Parts with a replacement on hand: listed in `spares` by id or by type, or with stock.
    PartSet spares;
    // How many replacements of each kind are on hand (DESIGN §12): from `stock`, else one per
    // entry of `spares`. A part draws from the entry of its id, else from that of its type.
    std::vector<StockItem> stock;
    std::vector<PartSet> spare_modules;
    std::optional<Resources> resources;
    Costs costs;

    [[nodiscard]] std::size_t part_count() const { return parts.size(); }
    [[nodiscard]] PartSet all_parts() const { return PartSet::first(parts.size()); }
    [[nodiscard]] std::optional<PartIndex> find_part(const std::string& id) const;
    [[nodiscard]] std::optional<DirectionIndex> find_direction(const std::string& name) const;
    // Part ids in index order, e.g. "F M B"; used wherever a subassembly is shown.
    // The stock entry a replacement of part p draws from (its id's, else its type's), or none.
    [[nodiscard]] std::optional<std::size_t> stock_of(PartIndex p) const;
    // The stock entry a single-use attachment made again draws from (its type's), or none.
    [[nodiscard]] std::optional<std::size_t> stock_of_attachment(std::size_t k) const;
    [[nodiscard]] std::string label(const PartSet& s, const char* separator = " ") const;
    // The same for text a person reads, where a set of 40 parts would hide the rest of the line:
    // past `brief_parts` parts, the first few, "…", the last two and the count, e.g.
    // "{p0 p1 p2 p3 p4 p5 … p38 p39} (38 parts)" (braced) or "p0, p1, …, p39 (38 parts)".
    // Machine-read output (JSON, DOT) always has every id.
    static constexpr std::size_t brief_parts = 12;
    [[nodiscard]] std::string brief_label(const PartSet& s, const char* separator = " ") const;
    [[nodiscard]] std::string braced(const PartSet& s) const;
    [[nodiscard]] std::vector<std::string> ids(const PartSet& s) const;
    // Every part id, in index order: the candidates of "did you mean" hints.
    [[nodiscard]] std::vector<std::string> part_ids() const;
};

// Whether the attachment's id already says its type: "thread" of type thread, "lens-glue" of
// glue, "screws-P" of screw. Text then shows the id alone, not "thread (thread)".
[[nodiscard]] bool names_its_type(const Attachment& a);

}  // namespace aoplan
