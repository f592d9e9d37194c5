#include "support/products.hpp"

#include <fmt/format.h>

namespace aoplan::testing {

std::string contact_product(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& contacts,
                            const std::string& extra) {
    std::string parts, cs;
    for (std::size_t i = 0; i < n; ++i) parts += fmt::format("{}{{\"id\": \"p{}\"}}", i ? ", " : "", i);
    for (std::size_t k = 0; k < contacts.size(); ++k)
        cs += fmt::format("{}{{\"parts\": [\"p{}\", \"p{}\"]}}", k ? ", " : "", contacts[k].first, contacts[k].second);
    return fmt::format("{{\"parts\": [{}], \"contacts\": [{}]{}}}", parts, cs, extra);
}

std::string complete_product(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) c.emplace_back(i, j);
    return contact_product(n, c);
}

std::string chain_product(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 0; i + 1 < n; ++i) c.emplace_back(i, i + 1);
    return contact_product(n, c);
}

std::string star_product(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 1; i < n; ++i) c.emplace_back(0, i);
    return contact_product(n, c);
}

std::string four_part_product() {
    return R"({"parts": [{"id": "a"}, {"id": "b"}, {"id": "c"}, {"id": "d"}],
  "contacts": [{"parts": ["a", "b"]}, {"parts": ["a", "c"]}, {"parts": ["b", "c"]},
               {"parts": ["b", "d"]}, {"parts": ["c", "d"]}],
  "tasks": [{"split": [["b"], ["a", "c", "d"]], "feasible": false},
            {"split": [["c"], ["a", "b", "d"]], "feasible": false}]})";
}

std::string examples_dir() { return AOPLAN_EXAMPLES_DIR; }

}  // namespace aoplan::testing
