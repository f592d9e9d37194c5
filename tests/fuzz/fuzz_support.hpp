#pragma once
// What the harnesses share. A harness feeds its bytes to one reader and what follows it; an
// aoplan InputError is the promised outcome for bad input and is swallowed here, anything
// else (another exception, a crash, a sanitizer report, a hang) escapes to libFuzzer, or to
// replay_main.cpp in the normal build, as a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "aoplan/errors.hpp"

// The entry point libFuzzer calls (and replay_main.cpp, for the regression corpus).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace aoplan::fuzz {

[[nodiscard]] inline std::string text_of(const std::uint8_t* data, std::size_t size) {
    return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `body`; an InputError is the expected answer to bad input.
template <class Body>
void expect_input_errors(Body&& body) {
    try {
        body();
    } catch (const InputError&) {
    }
}

// Models past this many parts are only parsed: compiling them (Feasibility) grows with the
// parts squared, and one slow input stalls the fuzzer.
inline constexpr std::size_t max_compiled_parts = 64;

}  // namespace aoplan::fuzz
