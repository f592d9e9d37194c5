// The model reader (parse_model, what load_model runs on the file's text), then what every
// command does next with a model that loads: compile it (Feasibility, with its own resources)
// and look for the warnings of `aoplan check` (model_warnings).

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/model_check.hpp"
#include "aoplan/io/model_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = aoplan::fuzz::text_of(data, size);
    aoplan::fuzz::expect_input_errors([&] {
        const aoplan::Model model = aoplan::parse_model(text, "fuzz.json");
        if (model.part_count() > aoplan::fuzz::max_compiled_parts) return;
        const aoplan::Feasibility feasibility(model, model.resources);
        (void)aoplan::model_warnings(feasibility);
    });
    return 0;
}
