#pragma once
// Random small models in the model-file format (DESIGN §2), for comparing the engine with the
// brute-force reference. Deterministic: the same seed and options give the same text on every
// platform (std::mt19937_64 and portable arithmetic on its output, no std::*_distribution).
//
// What is generated: parts "p0".."p<n-1>" (n in [min_parts, max_parts]) with the default six
// axis directions (sometimes written out explicitly); a random spanning tree of contacts (so
// products are connected most of the time; with `disconnect_probability` one tree edge is
// dropped) plus extra contacts, some with random `free` lists; random `blocking`; attachments of
// 2-3 parts, sometimes permanent, with random per-mode requirements (torque, force, tools from a
// small pool); task annotations with disjoint non-empty sides (admissible or not) that say
// feasible true or false, or only add requirements; unstable sets (never a single part, never
// the whole product); spares and spare modules; and sometimes resources. With `costs` (off by
// default, so existing seeds keep their exact models), also DESIGN §9 costs: a `time` on some
// attachments and task annotations and usually a `costs` object (task seconds per mode,
// replace, tool_change, direction_change), all whole seconds from 0 to 4 so that sums are exact
// in double. They come from a second generator: with or without costs, a seed gives the same
// product. The same holds for the DESIGN §11 and §12 keys below.

#include <cstddef>
#include <cstdint>
#include <string>

namespace aoplan::reference {

struct RandomModelOptions {
    std::size_t min_parts = 2;
    std::size_t max_parts = 7;
    double explicit_directions_probability = 0.2;  // write the six directions out
    double disconnect_probability = 0.08;          // drop one edge of the spanning tree
    double extra_contact_probability = 0.3;        // per pair not in the tree
    double free_probability = 0.35;                // a contact gets a `free` list
    bool allow_empty_free = false;                 // `"free": []` (blocked along every direction)
    std::size_t max_blocking = 2;
    std::size_t max_attachments = 3;
    double permanent_probability = 0.2;
    std::size_t max_task_annotations = 3;
    std::size_t max_unstable = 2;
    double spare_probability = 0.4;  // per part
    std::size_t max_spare_modules = 2;
    double resources_probability = 0.4;
    bool costs = false;  // DESIGN §9 times and the costs object (see above)
    // DESIGN §11, from a third generator (off by default, so existing seeds keep their models):
    // `gravity` along a random axis direction, then a `fixture` part, and `covered_by` (parts
    // outside the attachment) on attachments.
    double gravity_probability = 0;
    double fixture_probability = 0.6;
    double cover_probability = 0;
    // DESIGN §12, from a fourth generator (off by default, so existing seeds keep their models):
    // one or two `consumable` parts (two with `two_consumables_probability`), two sharing the
    // type "seal" with `part_type_probability` (then `spares` mostly leaves their ids out); a
    // part type "cell" on 2-3 other parts (and with half that probability a type "leg" on 2
    // more), each type named in `spares` with `type_spare_probability`; `single_use` on
    // attachments that are not permanent (their types are those of all attachments: bolt,
    // screw, clip, weld, glue); and a `stock` object that counts (0 to 2) every name of
    // `spares`, and at random the consumables' ids (rarely those of a typed one, so that most
    // draw from their type's entry), the types `spares` leaves out, and the types of the
    // single-use attachments.
    double part_type_probability = 0;
    double type_spare_probability = 0.5;
    double consumable_probability = 0;
    double two_consumables_probability = 0.4;  // of those products, with 3 parts or more
    double single_use_probability = 0;  // per attachment
    double stock_probability = 0;
};

[[nodiscard]] std::string random_model_json(std::uint64_t seed, const RandomModelOptions& options = {});

}  // namespace aoplan::reference
