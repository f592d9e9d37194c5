#include "aoplan/model/part_lookup.hpp"

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/model/suggest.hpp"

namespace aoplan {

PartIndex part_named(const Model& model, const std::string& id, const std::string& file, const std::string& place) {
    auto p = model.find_part(id);
    if (p) return *p;
    std::string hint = did_you_mean(id, model.part_ids());
    if (hint.empty())
        hint = model.part_count() > Model::brief_parts
                   ? fmt::format(" (the model has {} parts: {})", model.part_count(), model.brief_label(model.all_parts(), ", "))
                   : fmt::format(" (the model has {})", model.label(model.all_parts(), ", "));
    throw InputError(file, place, fmt::format("unknown part \"{}\"{}", id, hint));
}

}  // namespace aoplan
