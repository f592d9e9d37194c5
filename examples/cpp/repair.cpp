// Plans the replacement of one faulty part with aoplan's library: what `aoplan replace MODEL
// --part ID --count`, then `aoplan replace MODEL --part ID --limit 1`, print (the package test
// compares the two, tests/package/).
//
//   repair MODEL PART

#include <iostream>
#include <optional>

#include <aoplan/aoplan.hpp>  // the whole core library; or the stage headers it includes

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: repair MODEL PART\n";
        return 2;
    }
    try {
        const aoplan::Model model = aoplan::load_model(argv[1]);
        const std::optional<aoplan::PartIndex> part = model.find_part(argv[2]);
        if (!part) {
            std::cerr << "error: the model has no part " << argv[2] << "\n";
            return 2;
        }
        // The model's own resources, if it has any; the Feasibility keeps a reference to the model.
        const aoplan::Feasibility feasibility(model, model.resources);

        aoplan::ReplacePart counting(feasibility, aoplan::repair_of(aoplan::PartSet::single(*part)));
        const aoplan::RepairCounts counts = counting.count();
        std::cout << "part: " << argv[2] << "\ndisassembly trees: " << counts.disassembly_trees
                  << "\nplans: " << counts.plans << "\nsequences: " << counts.sequences << "\n\n";

        // Counting and listing are two searches, as in the command line; plans stream one at a time.
        aoplan::ReplacePart listing(feasibility, aoplan::repair_of(aoplan::PartSet::single(*part)));
        const std::optional<aoplan::RepairPlan> first = listing.next_plan();
        if (!first) {
            std::cerr << "no plan replaces " << argv[2] << ": " << listing.why_no_plan();
            return 1;
        }
        aoplan::write_text(std::cout, model, *first, 1);
    } catch (const aoplan::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
