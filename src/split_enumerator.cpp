#include "aoplan/split_enumerator.hpp"

namespace aoplan {

std::vector<Split> SplitEnumerator::admissible_splits(const PartSet& s) const {
    std::vector<Split> out;
    const PartIndex low = s.lowest();
    if (low == PartSet::npos) return out;
    const PartSet& start = pieces_.piece_of(low);
    PartSet reach;
    start.for_each([&](PartIndex i) { reach |= feasibility_.neighbors(i); });
    grow(s, start, PartSet{}, reach, out);
    return out;
}

// `taken` is connected and holds the lowest part; `reach` is the union of the neighbours of
// its parts. Recursion depth is at most the number of pieces in s.
void SplitEnumerator::grow(const PartSet& s, const PartSet& taken, const PartSet& excluded, const PartSet& reach,
                           std::vector<Split>& out) const {
    const PartSet frontier = ((reach & s) - taken) - excluded;
    if (frontier.empty()) {
        if (taken == s) return;
        PartSet rest = s - taken;
        if (feasibility_.admissible(rest) && feasibility_.admissible(taken)) out.push_back({taken, std::move(rest)});
        return;
    }
    const PartSet& piece = pieces_.piece_of(frontier.lowest());
    PartSet grown_reach = reach;
    piece.for_each([&](PartIndex i) { grown_reach |= feasibility_.neighbors(i); });
    grow(s, taken | piece, excluded, grown_reach, out);
    grow(s, taken, excluded | piece, reach, out);
}

}  // namespace aoplan
