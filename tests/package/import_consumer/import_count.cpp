// A consumer of aoplan::import through the CMake package (package_test.cmake): a model from a
// liaison matrix, then counted, as `aoplan import-matrices` and `aoplan count` would.
//
//   import_count LIAISONS.csv

#include <iostream>

#include <aoplan/feasibility/feasibility.hpp>
#include <aoplan/search/graph_counter.hpp>
#include <aoplan/import/csv_matrix.hpp>
#include <aoplan/import/interference_matrices.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: import_count LIAISONS.csv\n";
        return 2;
    }
    aoplan::import::MatrixSources sources;
    sources.liaisons = aoplan::import::read_csv_matrix(argv[1]);
    const aoplan::Model model = aoplan::import::model_from_matrices(sources);
    const aoplan::Feasibility feasibility(model, model.resources);
    const aoplan::GraphCounts c = aoplan::count_full_graph(feasibility, aoplan::Mode::assembly);
    std::cout << "parts: " << model.part_count() << "\ntrees: " << c.trees << "\n";
}
