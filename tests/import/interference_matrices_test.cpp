// Matrix import: the CSV shapes found in the wild, both conventions, the transposes, the
// round trip model -> matrices -> model, and precise errors for bad files.

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/import/csv_matrix.hpp"
#include "aoplan/import/interference_matrices.hpp"
#include "aoplan/import/model_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "import/geometry.hpp"
#include "support/products.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::import;
using aoplan::testing::blocked;
using aoplan::testing::free_of;
using Strings = std::vector<std::string>;

CsvMatrix csv(const std::string& text, const std::string& file = "m.csv") { return parse_csv_matrix(text, file); }

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(CsvMatrix, PlainHeaderAndFirstColumn) {
    const CsvMatrix plain = csv("0,1\n1,0\n");
    EXPECT_EQ(plain.size, 2u);
    EXPECT_TRUE(plain.labels.empty());
    EXPECT_TRUE(plain(0, 1));
    EXPECT_FALSE(plain(0, 0));

    const CsvMatrix both = csv(",a,b,c\na,0,1,0\nb,1,0,1\nc,0,1,0\n");
    EXPECT_EQ(both.labels, (Strings{"a", "b", "c"}));
    EXPECT_TRUE(both(1, 2));
    EXPECT_EQ(both.place(1, 2), "line 3, field 4");

    const CsvMatrix header = csv("a;b\n0;1\n1;0\n");
    EXPECT_EQ(header.labels, (Strings{"a", "b"}));
    const CsvMatrix column = csv("a\t0\t1\nb\t1\t0\n");
    EXPECT_EQ(column.labels, (Strings{"a", "b"}));
    // Indices: a header of 0 and 1 is told from a row by the shape.
    const CsvMatrix indices = csv("0,1\n0,1\n1,0\n");
    EXPECT_EQ(indices.size, 2u);
    EXPECT_TRUE(indices.labels_are_indices);
    const CsvMatrix quoted = csv("\xEF\xBB\xBF,\"leg, left\",top\r\n\"leg, left\",0,1\r\ntop,1,0\r\n");
    EXPECT_EQ(quoted.labels, (Strings{"leg, left", "top"}));
}

TEST(CsvMatrix, Errors) {
    EXPECT_EQ(error_of([] { (void)csv("0,1,0\n1,0,1\n"); }), "m.csv: the matrix has 2 rows and 3 columns; it must be square");
    EXPECT_EQ(error_of([] { (void)csv("0,1\n1,2\n"); }), "m.csv: line 2, field 2: expected 0 or 1, found \"2\"");
    EXPECT_EQ(error_of([] { (void)csv("0,1,1\n1,0,1\n1,1\n"); }), "m.csv: line 3: 2 fields, but line 1 has 3");
    EXPECT_EQ(error_of([] { (void)csv(""); }), "m.csv: no matrix: the file is empty");
    EXPECT_EQ(error_of([] { (void)csv(",a,b\nb,0,1\na,1,0\n"); }),
              "m.csv: line 2, field 1: row 1 is labelled \"b\" but column 1 \"a\": rows and columns must list the parts in the same order");
    EXPECT_EQ(error_of([] { (void)read_csv_matrix("/nonexistent/m.csv"); }), "/nonexistent/m.csv: cannot open the file");
    // Names become JSON strings: bytes that are not UTF-8 are refused where they stand (a Latin-1
    // "é", a lone continuation byte, a truncated sequence, an encoded surrogate).
    EXPECT_EQ(error_of([] { (void)csv(",caf\xE9,b\ncaf\xE9,0,1\nb,1,0\n"); }),
              "m.csv: line 1, column 5: not UTF-8 text (part names must be UTF-8)");
    EXPECT_EQ(error_of([] { (void)csv("0,1\n1,0\n\x80"); }), "m.csv: line 3, column 1: not UTF-8 text (part names must be UTF-8)");
    EXPECT_EQ(error_of([] { (void)csv(",a\xC3\na\xC3,0\n"); }), "m.csv: line 1, column 3: not UTF-8 text (part names must be UTF-8)");
    EXPECT_EQ(error_of([] { (void)csv(",\xED\xA0\x80\n\xED\xA0\x80,0\n"); }),
              "m.csv: line 1, column 2: not UTF-8 text (part names must be UTF-8)");
    // Well-formed UTF-8 names load.
    EXPECT_EQ(csv(",caf\xC3\xA9,\xE2\x9C\x93\ncaf\xC3\xA9,0,1\n\xE2\x9C\x93,1,0\n").labels,
              (std::vector<std::string>{"caf\xC3\xA9", "\xE2\x9C\x93"}));
}

MatrixSources sources(const std::string& liaisons, const std::string& x, const std::string& y, const std::string& z,
                      MatrixConvention convention = MatrixConvention::blocked) {
    MatrixSources s;
    s.liaisons = csv(liaisons, "liaisons.csv");
    if (!x.empty()) s.axes[0] = csv(x, "x.csv");
    if (!y.empty()) s.axes[1] = csv(y, "y.csv");
    if (!z.empty()) s.axes[2] = csv(z, "z.csv");
    s.convention = convention;
    return s;
}

// A on B on C along z, with A and C not touching: A moving -z hits B (and C).
const std::string stack_liaisons = ",A,B,C\nA,0,1,0\nB,1,0,1\nC,0,1,0\n";
const std::string stack_z = ",A,B,C\nA,0,0,0\nB,1,0,0\nC,1,1,0\n";  // i along +z hits j
const std::string zero3 = "0,0,0\n0,0,0\n0,0,0\n";

TEST(InterferenceMatrices, BlockedConventionAndTranspose) {
    const Model m = model_from_matrices(sources(stack_liaisons, zero3, zero3, stack_z));
    ASSERT_EQ(m.part_count(), 3u);
    EXPECT_EQ(m.parts[0].id, "A");
    EXPECT_TRUE(blocked(m, "B", "A", "+z"));
    EXPECT_TRUE(blocked(m, "A", "B", "-z"));  // the transpose
    EXPECT_FALSE(blocked(m, "A", "B", "+z"));
    EXPECT_TRUE(blocked(m, "C", "A", "+z"));
    EXPECT_EQ(free_of(m, "A", "B"), (Strings{"+x", "-x", "+y", "-y", "+z"}));
    EXPECT_EQ(m.contacts.size(), 2u);
    ASSERT_EQ(m.blocking.size(), 1u);  // A and C do not touch
    EXPECT_EQ(m.blocking[0].part, 0u);
    EXPECT_EQ(m.blocking[0].by, 2u);
}

TEST(InterferenceMatrices, FreeConventionGivesTheSameModel) {
    auto flip = [](const std::string& text) {
        std::string out = text;
        // Flip the 0/1 cells of a labelled 3x3 matrix (labels are letters); diagonal 1s are usual.
        for (char& c : out) c = c == '0' ? '1' : c == '1' ? '0' : c;
        return out;
    };
    const Model a = model_from_matrices(sources(stack_liaisons, zero3, zero3, stack_z));
    const Model b = model_from_matrices(sources(stack_liaisons, flip(zero3), flip(zero3), flip(stack_z), MatrixConvention::free));
    EXPECT_EQ(model_text(a), model_text(b));
}

TEST(InterferenceMatrices, SubsetOfAxesGivesThoseDirections) {
    const Model m = model_from_matrices(sources(stack_liaisons, "", "", stack_z));
    ASSERT_EQ(m.directions.size(), 2u);
    EXPECT_EQ(m.directions[0].name, "+z");
    EXPECT_EQ(m.directions[1].name, "-z");
    // Only liaisons: contacts that constrain nothing, in the default directions.
    const Model l = model_from_matrices(sources(stack_liaisons, "", "", ""));
    EXPECT_EQ(l.directions.size(), 6u);
    EXPECT_FALSE(l.contacts[0].free.has_value());
}

TEST(InterferenceMatrices, NamesFileHeadersOrIndices) {
    MatrixSources s = sources("0,1\n1,0\n", "", "", "0,0\n1,0\n");
    EXPECT_EQ(model_from_matrices(s).parts[1].id, "p1");
    s.names = {"base", "lid"};
    EXPECT_EQ(model_from_matrices(s).parts[1].id, "lid");
    // Index headers keep p0, p1, ... and must count in order.
    EXPECT_EQ(model_from_matrices(sources(",0,1\n0,0,1\n1,1,0\n", "", "", "")).parts[0].id, "p0");
    EXPECT_EQ(error_of([] { (void)model_from_matrices(sources(",1,0\n1,0,1\n0,1,0\n", "", "", "")); }),
              "liaisons.csv: header: the part indices must count up from 0 or 1 in order; found \"0\" in place 2");
}

TEST(InterferenceMatrices, Errors) {
    EXPECT_EQ(error_of([] { (void)model_from_matrices(sources("0,1,0\n0,0,1\n0,1,0\n", "", "", "")); }),
              "liaisons.csv: line 1, field 2: the liaison matrix is not symmetric: entry (1, 2) is 1 but (2, 1) at line 2, field 1 is 0");
    EXPECT_EQ(error_of([] { (void)model_from_matrices(sources(stack_liaisons, "0,0\n0,0\n", "", "")); }),
              "x.csv: a 2 by 2 matrix, but the liaison matrix (liaisons.csv) is 3 by 3: every file must have the same parts");
    EXPECT_EQ(error_of([] { (void)model_from_matrices(sources(stack_liaisons, ",A,C,B\nA,0,0,0\nC,0,0,0\nB,0,0,0\n", "", "")); }),
              "x.csv: header: part 2 is \"C\" here but \"B\" elsewhere: every file must list the same parts in the same order");
    MatrixSources s = sources(stack_liaisons, "", "", "");
    s.names = {"a", "b"};
    s.names_file = "names.txt";
    EXPECT_EQ(error_of([&] { (void)model_from_matrices(s); }), "names.txt: 2 names for 3 parts (the liaison matrix is 3 by 3)");
}

TreeCounts counts(const Model& m, Mode mode, std::size_t& nodes, std::size_t& arcs) {
    Feasibility f(m, std::nullopt);
    AndOrGraph graph(f, mode);
    graph.expand_all();
    nodes = graph.node_count();
    arcs = graph.hyperarc_count();
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    return TreeCounter(space).count(graph.root());
}

// model -> matrices (CSV text) -> model: the same graph and counts.
void round_trip(const Model& original) {
    const ModelMatrices mm = matrices_from_model(original);
    MatrixSources s;
    s.liaisons = csv(csv_text(mm.size, mm.liaisons, mm.names), "liaisons.csv");
    for (std::size_t a = 0; a < 3; ++a)
        if (mm.axes[a]) s.axes[a] = csv(csv_text(mm.size, *mm.axes[a], mm.names), "axis.csv");
    const Model back = parse_model(model_text(model_from_matrices(s)), "back.json");
    for (Mode mode : {Mode::assembly, Mode::disassembly}) {
        std::size_t n1 = 0, a1 = 0, n2 = 0, a2 = 0;
        const TreeCounts c1 = counts(original, mode, n1, a1), c2 = counts(back, mode, n2, a2);
        EXPECT_EQ(n1, n2);
        EXPECT_EQ(a1, a2);
        EXPECT_EQ(c1.trees, c2.trees);
        EXPECT_EQ(c1.sequences, c2.sequences);
    }
    EXPECT_EQ(blocking_relation(original), blocking_relation(back));
}

TEST(InterferenceMatrices, RoundTrip) {
    round_trip(parse_model(aoplan::testing::complete_product(4), "complete.json"));
    round_trip(parse_model(aoplan::testing::chain_product(5), "chain5.json"));
    // The stack, through its written model.
    round_trip(parse_model(model_text(model_from_matrices(sources(stack_liaisons, zero3, zero3, stack_z))), "stack.json"));
    // A product with blocking everywhere: a chain with free lists and blocking entries.
    round_trip(parse_model(R"({"parts": [{"id": "a"}, {"id": "b"}, {"id": "c"}, {"id": "d"}],
        "contacts": [{"parts": ["a", "b"], "free": ["+z", "+x"]}, {"parts": ["b", "c"], "free": ["-y"]},
                     {"parts": ["c", "d"]}, {"parts": ["d", "a"], "free": []}],
        "blocking": [{"part": "a", "by": "c", "directions": ["+y", "-x"]}]})", "chain.json"));
}

TEST(InterferenceMatrices, ExportNeedsAxisDirections) {
    const Model m = parse_model(R"({"directions": {"+d": [1, 1, 0], "-d": [-1, -1, 0]}, "parts": [{"id": "a"}]})", "d.json");
    EXPECT_EQ(error_of([&] { (void)matrices_from_model(m); }),
              "d.json: /directions/+d: the direction is not an axis: interference matrices hold only the x, y and z axes");
}

}  // namespace
