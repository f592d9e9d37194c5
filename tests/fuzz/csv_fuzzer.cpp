// The CSV matrix importer (parse_csv_matrix, what `aoplan import-matrices` runs on each file),
// then the model made of the matrix (as the liaison matrix alone, and as the liaison matrix
// and the x axis's) and its model file, which must load back: write_model in
// apps/import_commands.cpp treats a model it writes and cannot read as a bug, and so does this.

#include <cstdio>
#include <cstdlib>

#include "aoplan/import/csv_matrix.hpp"
#include "aoplan/import/interference_matrices.hpp"
#include "aoplan/import/model_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "fuzz_support.hpp"

namespace {

void import_and_reload(const aoplan::import::MatrixSources& sources) {
    aoplan::fuzz::expect_input_errors([&] {
        const aoplan::Model model = aoplan::import::model_from_matrices(sources);
        const std::string text = aoplan::import::model_text(model);
        try {
            (void)aoplan::parse_model(text, "imported.json");
        } catch (const aoplan::InputError& e) {
            // An InputError here is not the input's fault but the importer's.
            std::fprintf(stderr, "the imported model does not load back: %s\n%s\n", e.what(), text.c_str());
            std::abort();
        }
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = aoplan::fuzz::text_of(data, size);
    aoplan::fuzz::expect_input_errors([&] {
        const aoplan::import::CsvMatrix matrix = aoplan::import::parse_csv_matrix(text, "fuzz.csv");
        if (matrix.size > aoplan::fuzz::max_compiled_parts) return;
        aoplan::import::MatrixSources sources;
        sources.liaisons = matrix;
        import_and_reload(sources);
        sources.axes[0] = matrix;
        import_and_reload(sources);
    });
    return 0;
}
