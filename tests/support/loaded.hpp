#pragma once
// A model and its compiled feasibility, loaded from JSON text, for tests.

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/io/model_loader.hpp"

namespace aoplan::testing {

struct Loaded {
    explicit Loaded(const std::string& text, std::optional<Resources> resources = std::nullopt)
        : model(parse_model(text, "test.json")), feasibility(model, resources ? resources : model.resources) {}
    Model model;
    Feasibility feasibility;
};

// The parts with these ids, as a set.
inline PartSet parts(const Model& m, std::initializer_list<const char*> ids) {
    PartSet s;
    for (const char* id : ids) s.insert(*m.find_part(id));
    return s;
}

}  // namespace aoplan::testing
