#pragma once
// The pieces that subassemblies are made of: a partition of the product. For full plans each
// part is its own piece; for reassembly the pieces are what lies on the bench (removed
// subassemblies, the replacement). Splits never cut a piece, so the AND/OR graph of a
// reassembly has only unions of pieces as nodes (DESIGN §7).

#include <vector>

#include "aoplan/model/part_set.hpp"

namespace aoplan {

class Pieces {
public:
    // Every part its own piece.
    static Pieces singletons(std::size_t part_count);
    // `pieces` must be disjoint and cover parts 0..part_count-1.
    Pieces(std::size_t part_count, std::vector<PartSet> pieces);

    [[nodiscard]] const std::vector<PartSet>& all() const { return pieces_; }
    [[nodiscard]] const PartSet& piece_of(PartIndex part) const { return pieces_[piece_index_[part]]; }
    [[nodiscard]] bool is_piece(const PartSet& s) const {
        const PartIndex p = s.lowest();
        return p != PartSet::npos && piece_of(p) == s;
    }

private:
    std::vector<PartSet> pieces_;
    std::vector<std::size_t> piece_index_;
};

}  // namespace aoplan
