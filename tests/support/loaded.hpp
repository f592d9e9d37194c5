#pragma once
// A model and its compiled feasibility, loaded from JSON text, for tests.

#include <memory>
#include <optional>
#include <string>

#include "aoplan/feasibility.hpp"
#include "aoplan/io/model_loader.hpp"

namespace aoplan::testing {

struct Loaded {
    explicit Loaded(const std::string& text, std::optional<Resources> resources = std::nullopt)
        : model(parse_model(text, "test.json")), feasibility(model, resources ? resources : model.resources) {}
    Model model;
    Feasibility feasibility;
};

}  // namespace aoplan::testing
