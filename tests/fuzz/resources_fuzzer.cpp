// The resources reader (parse_resources, what load_resources runs on the file's text).

#include "aoplan/io/model_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = aoplan::fuzz::text_of(data, size);
    aoplan::fuzz::expect_input_errors([&] { (void)aoplan::parse_resources(text, "fuzz.json"); });
    return 0;
}
