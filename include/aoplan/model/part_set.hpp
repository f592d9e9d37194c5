#pragma once
// A set of parts as a bit set. Part i is bit i. Products of up to 64 parts use one inline word
// and never allocate; larger products keep the words above the first in a vector, so the same
// type serves every size (a 100-part chain is as valid as a 5-part satellite).

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace aoplan {

using PartIndex = std::size_t;

class PartSet {
public:
    PartSet() = default;

    static PartSet single(PartIndex i) {
        PartSet s;
        s.insert(i);
        return s;
    }
    // All parts 0..n-1.
    static PartSet first(std::size_t n);
    // Parts 0 to 63 from a machine word (the inverse of low_word).
    static PartSet from_low_word(std::uint64_t w) {
        PartSet s;
        s.low_ = w;
        return s;
    }

    void insert(PartIndex i) {
        if (i < 64) {
            low_ |= bit(i);
            return;
        }
        const std::size_t w = i / 64 - 1;
        if (high_.size() <= w) high_.resize(w + 1, 0);
        high_[w] |= bit(i % 64);
    }
    void erase(PartIndex i) {
        if (i < 64) {
            low_ &= ~bit(i);
            return;
        }
        const std::size_t w = i / 64 - 1;
        if (w < high_.size()) high_[w] &= ~bit(i % 64);
        trim();
    }
    [[nodiscard]] bool contains(PartIndex i) const {
        if (i < 64) return (low_ & bit(i)) != 0;
        const std::size_t w = i / 64 - 1;
        return w < high_.size() && (high_[w] & bit(i % 64)) != 0;
    }

    [[nodiscard]] bool empty() const { return low_ == 0 && high_.empty(); }
    [[nodiscard]] std::size_t size() const {
        std::size_t n = static_cast<std::size_t>(std::popcount(low_));
        for (auto w : high_) n += static_cast<std::size_t>(std::popcount(w));
        return n;
    }
    // The lowest part, or npos when empty.
    [[nodiscard]] PartIndex lowest() const {
        if (low_ != 0) return static_cast<PartIndex>(std::countr_zero(low_));
        for (std::size_t w = 0; w < high_.size(); ++w)
            if (high_[w] != 0) return 64 * (w + 1) + static_cast<PartIndex>(std::countr_zero(high_[w]));
        return npos;
    }
    [[nodiscard]] bool intersects(const PartSet& o) const {
        if ((low_ & o.low_) != 0) return true;
        const std::size_t n = std::min(high_.size(), o.high_.size());
        for (std::size_t w = 0; w < n; ++w)
            if ((high_[w] & o.high_[w]) != 0) return true;
        return false;
    }
    // How many parts the two sets share (the size of their intersection, without making it).
    [[nodiscard]] std::size_t common(const PartSet& o) const {
        std::size_t n = static_cast<std::size_t>(std::popcount(low_ & o.low_));
        const std::size_t words = std::min(high_.size(), o.high_.size());
        for (std::size_t w = 0; w < words; ++w) n += static_cast<std::size_t>(std::popcount(high_[w] & o.high_[w]));
        return n;
    }
    [[nodiscard]] bool is_subset_of(const PartSet& o) const {
        if ((low_ & ~o.low_) != 0) return false;
        for (std::size_t w = 0; w < high_.size(); ++w) {
            const std::uint64_t other = w < o.high_.size() ? o.high_[w] : 0;
            if ((high_[w] & ~other) != 0) return false;
        }
        return true;
    }

    PartSet& operator|=(const PartSet& o) {
        low_ |= o.low_;
        if (high_.size() < o.high_.size()) high_.resize(o.high_.size(), 0);
        for (std::size_t w = 0; w < o.high_.size(); ++w) high_[w] |= o.high_[w];
        return *this;
    }
    PartSet& operator&=(const PartSet& o) {
        low_ &= o.low_;
        if (high_.size() > o.high_.size()) high_.resize(o.high_.size());
        for (std::size_t w = 0; w < high_.size(); ++w) high_[w] &= o.high_[w];
        trim();
        return *this;
    }
    // Set difference.
    PartSet& operator-=(const PartSet& o) {
        low_ &= ~o.low_;
        const std::size_t n = std::min(high_.size(), o.high_.size());
        for (std::size_t w = 0; w < n; ++w) high_[w] &= ~o.high_[w];
        trim();
        return *this;
    }
    friend PartSet operator|(PartSet a, const PartSet& b) { return a |= b; }
    friend PartSet operator&(PartSet a, const PartSet& b) { return a &= b; }
    friend PartSet operator-(PartSet a, const PartSet& b) { return a -= b; }

    friend bool operator==(const PartSet& a, const PartSet& b) = default;
    // A total order: by the highest differing bit. Used only to make output deterministic.
    friend bool operator<(const PartSet& a, const PartSet& b);

    // Calls f(i) for each part in increasing order.
    template <class F>
    void for_each(F&& f) const {
        for (std::uint64_t w = low_; w != 0; w &= w - 1) f(static_cast<PartIndex>(std::countr_zero(w)));
        for (std::size_t k = 0; k < high_.size(); ++k)
            for (std::uint64_t w = high_[k]; w != 0; w &= w - 1)
                f(64 * (k + 1) + static_cast<PartIndex>(std::countr_zero(w)));
    }
    [[nodiscard]] std::vector<PartIndex> indices() const {
        std::vector<PartIndex> out;
        out.reserve(size());
        for_each([&](PartIndex i) { out.push_back(i); });
        return out;
    }

    // Parts 0 to 63 as a machine word (all of a set of a product of up to 64 parts).
    [[nodiscard]] std::uint64_t low_word() const { return low_; }

    [[nodiscard]] std::size_t hash() const {
        std::uint64_t h = low_ * 0x9E3779B97F4A7C15ULL;
        for (auto w : high_) h = (h ^ (h >> 29) ^ w) * 0xBF58476D1CE4E5B9ULL;
        return static_cast<std::size_t>(h ^ (h >> 32));
    }

    static constexpr PartIndex npos = static_cast<PartIndex>(-1);

private:
    static constexpr std::uint64_t bit(std::size_t i) { return std::uint64_t{1} << i; }
    // Keeps the representation canonical (no trailing zero words), so == and hash need no care.
    void trim() {
        while (!high_.empty() && high_.back() == 0) high_.pop_back();
    }

    std::uint64_t low_ = 0;
    std::vector<std::uint64_t> high_;
};

struct PartSetHash {
    std::size_t operator()(const PartSet& s) const { return s.hash(); }
};

}  // namespace aoplan

template <>
struct std::hash<aoplan::PartSet> {
    std::size_t operator()(const aoplan::PartSet& s) const { return s.hash(); }
};
