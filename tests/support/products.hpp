#pragma once
// Model texts of the products whose answers are known in closed form (DESIGN §8).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace aoplan::testing {

// Parts p0..p{n-1}, the given contacts (no free lists: no blocking), nothing else.
std::string contact_product(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& contacts,
                            const std::string& extra = "");
std::string complete_product(std::size_t n);
std::string chain_product(std::size_t n);
std::string star_product(std::size_t n);  // p0 is the hub

// The four-part product of the AND/OR paper: a b c d, contacts ab ac bc bd cd, b|acd and c|abd infeasible.
std::string four_part_product();

// The folder of the bundled examples.
std::string examples_dir();

}  // namespace aoplan::testing
