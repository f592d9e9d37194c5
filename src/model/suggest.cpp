#include "aoplan/model/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

#include <fmt/format.h>

namespace aoplan {
namespace {

std::string lower(const std::string& s) {
    std::string out = s;
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbours each cost one ("repalce" is one edit from "replace", not two).
std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

// One edit in three characters: a typo, not another word.
std::size_t allowed_edits(const std::string& word) {
    return word.size() <= 1 ? 0 : std::max<std::size_t>(1, word.size() / 3);
}

}  // namespace

std::vector<std::string> nearest_words(const std::string& word, const std::vector<std::string>& candidates, std::size_t most) {
    const std::string w = lower(word);
    // Names longer than this are not typed by hand; and the distance table stays small.
    constexpr std::size_t longest = 200;
    if (w.empty() || w.size() > longest) return {};
    // (distance, index); a match ignoring case is at distance 0.
    std::vector<std::pair<std::size_t, std::size_t>> near;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const std::string c = lower(candidates[k]);
        if (c.size() > longest) continue;
        const std::size_t d = edit_distance(w, c);
        if (d <= allowed_edits(w)) near.emplace_back(d, k);
    }
    for (const auto& [d, k] : near) best = std::min(best, d);
    std::vector<std::string> out;
    for (const auto& [d, k] : near)
        if (d == best && out.size() < most) out.push_back(candidates[k]);
    if (!out.empty() || w.size() < 3) return out;
    for (const std::string& c : candidates)
        if (out.size() < most && lower(c).rfind(w, 0) == 0) out.push_back(c);
    return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
    return did_you_mean(nearest_words(word, candidates));
}

std::string did_you_mean(const std::vector<std::string>& near) {
    if (near.empty()) return {};
    std::string list;
    for (std::size_t k = 0; k < near.size(); ++k)
        list += fmt::format("{}\"{}\"", k == 0 ? "" : k + 1 == near.size() ? " or " : ", ", near[k]);
    return fmt::format(" (did you mean {}?)", list);
}

}  // namespace aoplan
