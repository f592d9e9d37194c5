#include "aoplan/import/csv_matrix.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/model_loader.hpp"
#include "io/json_reader.hpp"

namespace aoplan::import {
namespace {


std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

struct Row {
    std::size_t line = 0;
    std::vector<std::string> fields;
};

char separator_of(const std::string& first_line) {
    for (char c : {',', ';', '\t'})
        if (first_line.find(c) != std::string::npos) return c;
    return ',';
}

// Splits one line into fields; double quotes group (and "" is a quote inside a quoted field).
std::vector<std::string> split(const std::string& line, char sep, const std::string& file, std::size_t number) {
    std::vector<std::string> out;
    std::string field;
    bool quoted = false, was_quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const char c = line[k];
        if (quoted) {
            if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
                field += '"';
                ++k;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"' && trim(field).empty()) {
            quoted = was_quoted = true;
            field.clear();
        } else if (c == sep) {
            out.push_back(was_quoted ? field : trim(field));
            field.clear();
            was_quoted = false;
        } else {
            field += c;
        }
    }
    if (quoted) throw InputError(file, fmt::format("line {}", number), "unterminated quoted field");
    out.push_back(was_quoted ? field : trim(field));
    return out;
}

std::vector<Row> rows_of(const std::string& text_in, const std::string& file) {
    std::string text = text_in;
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte order mark
    if (const std::size_t bad = io::invalid_utf8(text); bad != std::string::npos)
        throw InputError(file, io::line_column(text, bad), "not UTF-8 text (part names must be UTF-8)");
    std::vector<Row> rows;
    std::istringstream in(text);
    std::string line;
    char sep = 0;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        if (trim(line).empty()) continue;
        if (!sep) sep = separator_of(line);
        rows.push_back({number, split(line, sep, file, number)});
    }
    return rows;
}

bool is_bit(const std::string& s) { return s == "0" || s == "1"; }

bool is_integer(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

}  // namespace

std::string CsvMatrix::place(std::size_t i, std::size_t j) const {
    return fmt::format("line {}, field {}", row_lines.at(i), first_field + j);
}

CsvMatrix parse_csv_matrix(const std::string& text, const std::string& file) {
    std::vector<Row> rows = rows_of(text, file);
    if (rows.empty()) throw InputError(file, "", "no matrix: the file is empty");
    CsvMatrix m;
    m.file = file;

    // A first column of names: a row below the first that starts with something other than 0/1.
    bool has_first_column = false;
    for (std::size_t r = 1; r < rows.size(); ++r) has_first_column = has_first_column || !is_bit(rows[r].fields[0]);
    // The header row: a field that is not 0/1 (a name, an index above 1, an empty corner), one
    // field fewer than the next row (no corner above the first column), or one row more than
    // there are columns.
    std::vector<std::string> header;
    bool has_header = false;
    if (rows.size() > 1) {
        const std::size_t columns = rows[1].fields.size();
        has_header = rows[0].fields.size() + 1 == columns || rows.size() == columns + 1;
        for (std::size_t k = has_first_column ? 1 : 0; k < rows[0].fields.size(); ++k)
            has_header = has_header || !is_bit(rows[0].fields[k]);
    }
    if (has_header) {
        header = rows[0].fields;
        rows.erase(rows.begin());
    }
    for (const Row& r : rows)
        if (r.fields.size() != rows[0].fields.size())
            throw InputError(file, fmt::format("line {}", r.line),
                             fmt::format("{} fields, but line {} has {}", r.fields.size(), rows[0].line, rows[0].fields.size()));
    // Below a header, a first column of indices shows in the shape: one column more than rows.
    has_first_column = has_first_column || (has_header && rows[0].fields.size() == rows.size() + 1);
    std::vector<std::string> first_column;
    if (has_first_column) {
        for (Row& r : rows) {
            first_column.push_back(r.fields[0]);
            r.fields.erase(r.fields.begin());
        }
        m.first_field = 2;
    }

    const std::size_t n = rows.size();
    if (rows[0].fields.size() != n)
        throw InputError(file, "", fmt::format("the matrix has {} rows and {} columns; it must be square", n, rows[0].fields.size()));
    if (has_header) {
        // With a first column the header may carry a corner field (empty or a title).
        if (has_first_column && header.size() == n + 1) header.erase(header.begin());
        if (header.size() != n)
            throw InputError(file, fmt::format("line {}", rows[0].line - 1 > 0 ? rows[0].line - 1 : 1),
                             fmt::format("the header names {} parts but the matrix has {} columns", header.size(), n));
    }
    m.size = n;
    m.cells.assign(n * n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        m.row_lines.push_back(rows[i].line);
        for (std::size_t j = 0; j < n; ++j) {
            const std::string& f = rows[i].fields[j];
            if (!is_bit(f))
                throw InputError(file, m.place(i, j), fmt::format("expected 0 or 1, found \"{}\"", f));
            m.cells[i * n + j] = f == "1" ? 1 : 0;
        }
    }

    if (has_header && has_first_column && header != first_column) {
        for (std::size_t k = 0; k < n; ++k)
            if (header[k] != first_column[k])
                throw InputError(file, fmt::format("line {}, field 1", rows[k].line),
                                 fmt::format("row {} is labelled \"{}\" but column {} \"{}\": rows and columns must list the parts in the same order",
                                             k + 1, first_column[k], k + 1, header[k]));
    }
    m.labels = has_header ? header : first_column;
    for (std::size_t k = 0; k < m.labels.size(); ++k)
        if (m.labels[k].empty())
            throw InputError(file, has_header ? "header" : fmt::format("line {}, field 1", rows[k].line),
                             fmt::format("part {} has an empty label", k + 1));
    if (!m.labels.empty()) {
        m.labels_are_indices = true;
        for (const std::string& l : m.labels) m.labels_are_indices = m.labels_are_indices && is_integer(l);
    }
    return m;
}

CsvMatrix read_csv_matrix(const std::string& path) { return parse_csv_matrix(io::read_file(path), input_name(path)); }

std::string csv_text(std::size_t size, const std::vector<std::uint8_t>& cells, const std::vector<std::string>& labels) {
    auto field = [](const std::string& s) {
        if (s.find_first_of(",;\t\"") == std::string::npos && trim(s) == s) return s;
        std::string out = "\"";
        for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
        return out + "\"";
    };
    std::string out;
    if (!labels.empty()) {
        for (const std::string& l : labels) {
            out += ',';
            out += field(l);
        }
        out += '\n';
    }
    for (std::size_t i = 0; i < size; ++i) {
        if (!labels.empty()) {
            out += field(labels[i]);
            out += ',';
        }
        for (std::size_t j = 0; j < size; ++j) {
            if (j > 0) out += ',';
            out += cells[i * size + j] ? '1' : '0';
        }
        out += '\n';
    }
    return out;
}

std::vector<std::string> read_names(const std::string& path) {
    const std::string text = io::read_file(path);
    if (const std::size_t bad = io::invalid_utf8(text); bad != std::string::npos)
        throw InputError(path, io::line_column(text, bad), "not UTF-8 text (part names must be UTF-8)");
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) {
        line = trim(line);
        if (!line.empty()) out.push_back(line);
    }
    if (out.empty()) throw InputError(path, "", "no names: the file is empty");
    return out;
}

}  // namespace aoplan::import
