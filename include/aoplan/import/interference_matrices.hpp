#pragma once
// Liaison and interference matrices, the standard input of the assembly-sequence-planning
// literature, to a model (DESIGN §10), and a model back to matrices.
//
// In the matrix of axis x, entry (i, j) says whether part i translated along +x collides with
// part j; the relation for -x is its transpose. With the `blocked` convention 1 means it
// collides, with `free` 1 means it does not (diagonal entries are ignored either way). The
// liaison matrix is symmetric; a 1 is a contact.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/import/csv_matrix.hpp"
#include "aoplan/model/model.hpp"

namespace aoplan::import {

enum class MatrixConvention { blocked, free };

struct MatrixSources {
    CsvMatrix liaisons;
    std::array<std::optional<CsvMatrix>, 3> axes;  // x, y, z
    std::vector<std::string> names;                // from a names file; empty when none
    std::string names_file;                        // for messages
    MatrixConvention convention = MatrixConvention::blocked;
};

// The model: parts named by the names file, else by the labels of the headers (which must
// agree between files), else p0, p1, …; directions ±x, ±y, ±z for the axes given (the six
// axes when none is given); a contact for each liaison, with the directions along which its
// first part is free; a blocking entry for each other pair that collides somewhere.
[[nodiscard]] Model model_from_matrices(const MatrixSources& sources);

// The matrices of a model, in the `blocked` convention: for each axis whose two directions the
// model has (by vector), blocked(i, j, +axis); absent otherwise. Throws InputError when the
// model has a direction that is not an axis (it cannot be written as matrices).
struct ModelMatrices {
    std::vector<std::string> names;
    std::size_t size = 0;
    std::vector<std::uint8_t> liaisons;
    std::array<std::optional<std::vector<std::uint8_t>>, 3> axes;
};
[[nodiscard]] ModelMatrices matrices_from_model(const Model& model);

// blocked[d][i * n + j]: part i translated along direction d collides with part j, as the
// model's contacts and blocking entries say (DESIGN §3).
[[nodiscard]] std::vector<std::vector<std::uint8_t>> blocking_relation(const Model& model);

}  // namespace aoplan::import
