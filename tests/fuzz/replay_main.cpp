// The normal build's stand-in for libFuzzer's main: runs the harness once on every file of the
// folders (or the files) given, so that ctest replays the regression corpus of tests/fuzz/corpus
// with g++, in the Release and the sanitizer builds. An InputError is caught in the harness;
// any other exception is reported here with the input's name and fails the run, and a crash
// fails it by itself (the name of the input was printed just before).

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    std::vector<fs::path> inputs;
    for (int k = 1; k < argc; ++k) {
        const fs::path given = argv[k];
        if (fs::is_directory(given)) {
            for (const auto& entry : fs::recursive_directory_iterator(given))
                if (entry.is_regular_file()) inputs.push_back(entry.path());
        } else if (fs::is_regular_file(given)) {
            inputs.push_back(given);
        } else {
            std::fprintf(stderr, "%s: no such file or folder\n", given.c_str());
            return 1;
        }
    }
    std::sort(inputs.begin(), inputs.end());
    if (inputs.empty()) {
        std::fprintf(stderr, "no inputs to replay: an empty corpus tests nothing\n");
        return 1;
    }
    for (const fs::path& input : inputs) {
        std::fprintf(stderr, "%s\n", input.c_str());
        std::ifstream in(input, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try {
            (void)LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: escaped with an exception that is not an InputError: %s\n", input.c_str(), e.what());
            return 1;
        } catch (...) {
            std::fprintf(stderr, "%s: escaped with an exception that is not an InputError\n", input.c_str());
            return 1;
        }
    }
    std::printf("%zu inputs replayed, none crashed\n", inputs.size());
    return 0;
}
