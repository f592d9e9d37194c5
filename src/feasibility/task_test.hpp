#pragma once
// DESIGN §3 rules 1 (unstable) to 5 for a split already known to be two connected halves, on
// bit sets: what the counting passes and the lazy graph (through SplitEnumerator::for_each_task)
// test every split with. Internal to the library.
//
// With words the geometric test is, per direction, the union of the blockers of the smaller
// side intersected with the other (the blocking relation is symmetric under negating the
// direction, so either side may be tested). The blockers are stored by part, all directions
// side by side, so one pass over the smaller side gathers every direction's union at once;
// attachments that stop every crossing task are words too. Annotated or forbidden splits go
// to the feasibility's own judgement, checked at each call since a replan forbids tasks after
// the graphs exist.

#include <array>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "feasibility/split_algorithms.hpp"
#include "feasibility/stability.hpp"

namespace aoplan::detail {

// Sets of up to 256 parts as words: Word and Bits4.
template <class Set>
struct WordSet;
template <>
struct WordSet<Word> {
    static Word from(const PartSet& s) { return to_word(s); }
    using Hash = std::hash<Word>;
};
template <>
struct WordSet<Bits4> {
    static Bits4 from(const PartSet& s) { return to_bits<4>(s); }
    using Hash = BitsHash<4>;
};

template <class Set>
class TaskTest {
public:
    TaskTest(const Feasibility& f, Mode mode) : f_(f), mode_(mode), parts_(f.part_count()), directions_(f.direction_count()) {
        by_part_.assign(parts_ * directions_, Set{});
        for (PartIndex i = 0; i < parts_; ++i)
            for (DirectionIndex d = 0; d < directions_; ++d) by_part_[i * directions_ + d] = WordSet<Set>::from(f.blockers(d, i));
        for (std::size_t k = 0; k < f.attachment_parts().size(); ++k)
            if (f.attachment_stops(k, mode)) stopping_.push_back(WordSet<Set>::from(f.attachment_parts()[k]));
        for (const PartSet& u : f.model().unstable) unstable_.insert(WordSet<Set>::from(u));
        for (std::size_t k = 0; k < f.attachment_parts().size(); ++k)
            if (!f.covers(k).empty() && !f.attachment_stops(k, mode))
                covered_.push_back({WordSet<Set>::from(f.attachment_parts()[k]), WordSet<Set>::from(f.covers(k))});
        if (f.has_gravity()) {
            for (const PartSet& s : f.held_by()) held_by_.push_back(WordSet<Set>::from(s));
            for (const PartSet& s : f.holds()) holds_.push_back(WordSet<Set>::from(s));
            fixture_ = f.model().fixture;
            remembered_.resize(std::size_t{1} << kRememberedBits);
        }
    }
    [[nodiscard]] bool operator()(const Set& a, const Set& b) const {
        if (!unstable_.empty() && ((count(a) > 1 && unstable_.count(a)) || (count(b) > 1 && unstable_.count(b))))
            return false;
        if (f_.has_split_notes()) return f_.is_task(to_part_set(a), to_part_set(b), mode_);
        for (const Set& s : stopping_)
            if (!none(s & a) && !none(s & b)) return false;
        for (const auto& [parts, cover] : covered_)
            if (!none(parts & a) && !none(parts & b) && (!none(cover & a) || !none(cover & b))) return false;
        const bool a_smaller = count(a) <= count(b);
        const Set& side = a_smaller ? a : b;
        const Set& other = a_smaller ? b : a;
        const bool free = directions_ == 6 ? free_along<6>(side, other)  // the six axes: the common case
                                           : free_along(side, other);
        // Stability last: it is the dearest test, and most splits fail an earlier one.
        return free && (held_by_.empty() || (stable(a) && stable(b)));
    }

    // Whether operator() holds for every split, read off the rules it applies: no unstable
    // set, annotation, stopping or covered attachment, no gravity, and a direction along which
    // no part is blocked by any other. (Sufficient, not necessary: false says nothing.)
    [[nodiscard]] bool passes_every_split() const {
        if (!unstable_.empty() || f_.has_split_notes() || !stopping_.empty() || !covered_.empty() || !held_by_.empty())
            return false;
        for (std::size_t d = 0; d < directions_; ++d) {
            bool blocks_nothing = true;
            for (PartIndex i = 0; i < parts_ && blocks_nothing; ++i) blocks_nothing = none(by_part_[i * directions_ + d]);
            if (blocks_nothing) return true;
        }
        return false;
    }

private:
    // Stability is a property of the set, and one set is a side of many splits: the answers are
    // kept in a small direct-mapped cache (a collision only recomputes). This makes a TaskTest
    // one thread's: each counting thread has its own, and a graph is built on one thread.
    [[nodiscard]] bool stable(const Set& s) const {
        if (count(s) == 1) return true;
        const std::uint64_t h = static_cast<std::uint64_t>(typename WordSet<Set>::Hash{}(s)) * 0x9E3779B97F4A7C15ULL;
        Remembered& r = remembered_[h >> (64 - kRememberedBits)];
        if (r.filled && r.key == s) return r.stable;
        r = {s, none(falling(held_by_, holds_, fixture_, s)), true};
        return r.stable;
    }
    static constexpr unsigned kRememberedBits = 12;
    struct Remembered {
        Set key{};
        bool stable = false;
        bool filled = false;
    };

    // A direction along which `side` moves clear of `other`, D of them.
    // The first direction alone first: in a loosely blocked product most splits that are free
    // at all are free along it, and that costs one pass over the side, not one per direction.
    template <std::size_t D>
    [[nodiscard]] bool free_along(const Set& side, const Set& other) const {
        Set first{};
        each(side, [&](PartIndex i) { first |= by_part_[i * D]; });
        if (none(first & other)) return true;
        std::array<Set, D - 1> hit{};
        each(side, [&](PartIndex i) {
            const Set* row = by_part_.data() + i * D + 1;
            for (std::size_t d = 0; d + 1 < D; ++d) hit[d] |= row[d];
        });
        for (const Set& h : hit)
            if (none(h & other)) return true;
        return false;
    }
    [[nodiscard]] bool free_along(const Set& side, const Set& other) const {
        for (std::size_t d = 0; d < directions_; ++d) {
            Set hit{};
            each(side, [&](PartIndex i) { hit |= by_part_[i * directions_ + d]; });
            if (none(hit & other)) return true;
        }
        return false;
    }

    const Feasibility& f_;
    Mode mode_;
    std::size_t parts_;
    std::size_t directions_;
    std::vector<Set> by_part_;  // [part * directions + direction]: what the part hits along it
    std::vector<Set> stopping_;
    std::unordered_set<Set, typename WordSet<Set>::Hash> unstable_;
    std::vector<std::pair<Set, Set>> covered_;  // attachments with covers: (parts, cover)
    std::vector<Set> held_by_;                  // with gravity (DESIGN §11), else empty
    std::vector<Set> holds_;
    std::optional<PartIndex> fixture_;
    mutable std::vector<Remembered> remembered_;
};

// Larger products: the feasibility's own judgement.
template <>
class TaskTest<PartSet> {
public:
    TaskTest(const Feasibility& f, Mode mode) : f_(f), mode_(mode) {}
    [[nodiscard]] bool operator()(const PartSet& a, const PartSet& b) const {
        if (f_.has_unstable() && ((a.size() > 1 && f_.unstable(a)) || (b.size() > 1 && f_.unstable(b)))) return false;
        return f_.is_task(a, b, mode_);
    }

private:
    const Feasibility& f_;
    Mode mode_;
};

}  // namespace aoplan::detail
