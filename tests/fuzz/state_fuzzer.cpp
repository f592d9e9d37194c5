// The repair state reader (parse_state, what load_state runs on the file's text) against the
// satellite example, which has attachments, tools and resources for a state to name; then
// what `aoplan replan` does with a state that loads: the model and resources now, the failed
// tasks forbidden, and the plans that continue from the state counted.

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/state_loader.hpp"
#include "aoplan/repair/repair_state.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "fuzz_support.hpp"

namespace {

// Loaded once: the model is the fixed context of every input, not part of it.
const aoplan::Model& satellite() {
    static const aoplan::Model model = aoplan::load_model(AOPLAN_FUZZ_STATE_MODEL);
    return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = aoplan::fuzz::text_of(data, size);
    const aoplan::Model& original = satellite();
    aoplan::fuzz::expect_input_errors([&] {
        const aoplan::RepairState state = aoplan::parse_state(text, "fuzz.json", original);
        const aoplan::Model now = aoplan::model_now(original, state);
        aoplan::Feasibility feasibility(now, aoplan::resources_now(original.resources, state));
        aoplan::forbid_failed(feasibility, state);
        // Five parts: counting the plans that continue from the state is cheap.
        for (const bool modules : {false, true}) {
            aoplan::ReplacePart replan(feasibility, aoplan::request_from(state, {}, modules));
            if (replan.count().plans == 0) (void)replan.why_no_plan();
        }
    });
    return 0;
}
