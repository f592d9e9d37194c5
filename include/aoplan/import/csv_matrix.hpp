#pragma once
// A square 0/1 matrix read from CSV, as CAD plug-ins export liaison and interference matrices:
// an optional header row and an optional first column naming the parts (names, or indices).
// Fields are separated by commas (or semicolons or tabs, whichever the first line uses) and
// may be quoted. Every problem throws InputError naming the file, the line and the field.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aoplan::import {

struct CsvMatrix {
    std::string file;  // for messages
    std::size_t size = 0;
    std::vector<std::uint8_t> cells;  // row-major, size * size, each 0 or 1
    // The part labels of the header row, else of the first column; empty when neither is there.
    std::vector<std::string> labels;
    // The labels are all integers (indices rather than names).
    bool labels_are_indices = false;
    // Where cell (i, j) is, for messages: its line and field (both from 1).
    std::vector<std::size_t> row_lines;
    std::size_t first_field = 1;

    [[nodiscard]] bool operator()(std::size_t i, std::size_t j) const { return cells[i * size + j] != 0; }
    [[nodiscard]] std::string place(std::size_t i, std::size_t j) const;
};

[[nodiscard]] CsvMatrix parse_csv_matrix(const std::string& text, const std::string& file);
[[nodiscard]] CsvMatrix read_csv_matrix(const std::string& path);

// The matrix as CSV with a header row and a first column of labels (none when `labels` is empty).
[[nodiscard]] std::string csv_text(std::size_t size, const std::vector<std::uint8_t>& cells,
                                   const std::vector<std::string>& labels);

// One label a line, blank lines skipped (a names file).
[[nodiscard]] std::vector<std::string> read_names(const std::string& path);

}  // namespace aoplan::import
