#include "aoplan/feasibility/pieces.hpp"

#include <stdexcept>

namespace aoplan {

Pieces Pieces::singletons(std::size_t part_count) {
    std::vector<PartSet> pieces;
    pieces.reserve(part_count);
    for (PartIndex i = 0; i < part_count; ++i) pieces.push_back(PartSet::single(i));
    return Pieces(part_count, std::move(pieces));
}

Pieces::Pieces(std::size_t part_count, std::vector<PartSet> pieces)
    : pieces_(std::move(pieces)), piece_index_(part_count, static_cast<std::size_t>(-1)) {
    for (std::size_t k = 0; k < pieces_.size(); ++k)
        pieces_[k].for_each([&](PartIndex i) {
            if (i >= part_count || piece_index_[i] != static_cast<std::size_t>(-1))
                throw std::logic_error("pieces overlap or name a part outside the product");
            piece_index_[i] = k;
        });
    for (auto k : piece_index_)
        if (k == static_cast<std::size_t>(-1)) throw std::logic_error("pieces do not cover the product");
}

}  // namespace aoplan
