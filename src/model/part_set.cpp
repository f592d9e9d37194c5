#include "aoplan/model/part_set.hpp"

namespace aoplan {

PartSet PartSet::first(std::size_t n) {
    PartSet s;
    if (n >= 64) {
        s.low_ = ~std::uint64_t{0};
        const std::size_t rest = n - 64;
        s.high_.assign(rest / 64, ~std::uint64_t{0});
        if (rest % 64 != 0) s.high_.push_back((std::uint64_t{1} << (rest % 64)) - 1);
    } else {
        s.low_ = n == 0 ? 0 : (~std::uint64_t{0} >> (64 - n));
    }
    return s;
}

bool operator<(const PartSet& a, const PartSet& b) {
    if (a.high_.size() != b.high_.size()) return a.high_.size() < b.high_.size();
    for (std::size_t w = a.high_.size(); w-- > 0;)
        if (a.high_[w] != b.high_[w]) return a.high_[w] < b.high_[w];
    return a.low_ < b.low_;
}

}  // namespace aoplan
