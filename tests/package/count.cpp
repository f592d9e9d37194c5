// A one-file consumer of the installed library through pkg-config (package_test.cmake):
//   g++ -std=c++20 count.cpp $(pkg-config --cflags --libs aoplan)
// prints what `aoplan count MODEL` prints, from the library's count_full_graph.

#include <iostream>

#include <aoplan/feasibility/feasibility.hpp>
#include <aoplan/search/graph_counter.hpp>
#include <aoplan/io/model_loader.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: count MODEL\n";
        return 2;
    }
    const aoplan::Model model = aoplan::load_model(argv[1]);
    const aoplan::Feasibility feasibility(model, model.resources);
    const aoplan::GraphCounts c = aoplan::count_full_graph(feasibility, aoplan::Mode::assembly);
    std::cout << "mode: assembly\nnodes: " << c.nodes << "\nhyperarcs: " << c.hyperarcs << "\ntrees: " << c.trees
              << "\nsequences: " << c.sequences << "\n";
}
