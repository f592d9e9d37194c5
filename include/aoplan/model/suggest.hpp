#pragma once
// "Did you mean" hints for names a person typed: subcommands, options, part ids, directions,
// keys. Pure functions, so that the library's loaders and the command line give the same hints.

#include <cstddef>
#include <string>
#include <vector>

namespace aoplan {

// The candidates nearest to `word`, nearest first, at most `most`: those equal to it ignoring
// case if there are any; else those within a small edit distance (a swap of two neighbouring
// characters is one edit; the distance allowed grows with the word: none for one character, so
// "Q" is not taken for every one-letter id); else, for a word of three characters or more, those
// that start with it ("--mod" for "--modules"). Empty when nothing is near.
[[nodiscard]] std::vector<std::string> nearest_words(const std::string& word, const std::vector<std::string>& candidates,
                                                     std::size_t most = 3);

// " (did you mean \"M\"?)", " (did you mean \"p1\" or \"p2\"?)", or "" when nothing is near:
// to be appended to the message that names the unknown word.
[[nodiscard]] std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// The same text for names already chosen (by nearest_words, or otherwise): "" for none.
[[nodiscard]] std::string did_you_mean(const std::vector<std::string>& nearest);

}  // namespace aoplan
