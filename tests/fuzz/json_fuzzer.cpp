// The JSON layer under the model, resources and state readers (src/io/json_reader.cpp):
// nlohmann's parser with the duplicate-key check and the places of syntax errors and of
// numbers too large for a double.

#include "fuzz_support.hpp"
#include "io/json_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = aoplan::fuzz::text_of(data, size);
    aoplan::fuzz::expect_input_errors([&] { (void)aoplan::io::parse_json(text, "fuzz.json"); });
    return 0;
}
