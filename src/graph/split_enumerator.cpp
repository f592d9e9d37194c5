#include "aoplan/graph/split_enumerator.hpp"

#include <optional>

#include "feasibility/split_algorithms.hpp"
#include "feasibility/task_test.hpp"

namespace aoplan {

using detail::Word;

struct SplitEnumerator::Impl {
    std::optional<detail::SplitGraph<Word>> words;     // products of up to 64 parts
    std::optional<detail::SplitGraph<detail::Bits4>> bits;  // up to 256
    std::optional<detail::SplitGraph<PartSet>> sets;   // larger ones
    // The task tests on the same sets, by mode (assembly, disassembly).
    std::vector<detail::TaskTest<Word>> word_tasks;
    std::vector<detail::TaskTest<detail::Bits4>> bits_tasks;
    detail::Algorithm algorithm = detail::Algorithm::fast;
    // A piece that is not connected on its own (never for single parts or subassemblies on the
    // bench): then both halves are checked with Feasibility::admissible, as the first algorithm did.
    bool check_admissible = false;
    bool check_unstable = false;
};

SplitEnumerator::SplitEnumerator(const Feasibility& feasibility, const Pieces& pieces, SplitGenerator generator)
    : feasibility_(feasibility), generator_(generator) {
    auto impl = std::make_shared<Impl>();
    const std::size_t n = feasibility.part_count();
    for (const PartSet& p : pieces.all())
        if (p.size() > 1 && !feasibility.connected(p)) impl->check_admissible = true;
    impl->check_unstable = feasibility.has_unstable();
    impl->algorithm = detail::algorithm_of(generator);
    // With a disconnected piece the fast search's reasoning about components does not hold.
    if (impl->check_admissible && impl->algorithm == detail::Algorithm::fast) impl->algorithm = detail::Algorithm::connected;
    if (n <= 64) {
        detail::SplitGraph<Word> g;
        for (PartIndex i = 0; i < n; ++i) {
            g.neighbors.push_back(detail::to_word(feasibility.neighbors(i)));
            g.piece.push_back(detail::to_word(pieces.piece_of(i)));
        }
        impl->words = std::move(g);
        for (Mode m : {Mode::assembly, Mode::disassembly}) impl->word_tasks.emplace_back(feasibility, m);
    } else if (n <= 256) {
        detail::SplitGraph<detail::Bits4> g;
        for (PartIndex i = 0; i < n; ++i) {
            g.neighbors.push_back(detail::to_bits<4>(feasibility.neighbors(i)));
            g.piece.push_back(detail::to_bits<4>(pieces.piece_of(i)));
        }
        impl->bits = std::move(g);
        for (Mode m : {Mode::assembly, Mode::disassembly}) impl->bits_tasks.emplace_back(feasibility, m);
    } else {
        detail::SplitGraph<PartSet> g;
        for (PartIndex i = 0; i < n; ++i) {
            g.neighbors.push_back(feasibility.neighbors(i));
            g.piece.push_back(pieces.piece_of(i));
        }
        impl->sets = std::move(g);
    }
    impl_ = std::move(impl);
}

void SplitEnumerator::for_each_split(const PartSet& s, const std::function<void(const PartSet&, const PartSet&)>& f) const {
    const Impl& impl = *impl_;
    auto accept = [&](const PartSet& a, const PartSet& b) {
        if (impl.check_admissible) return feasibility_.admissible(a) && feasibility_.admissible(b);
        if (!impl.check_unstable) return true;
        return (a.size() == 1 || !feasibility_.unstable(a)) && (b.size() == 1 || !feasibility_.unstable(b));
    };
    if (impl.words) {
        auto emit = [&](Word a, Word b) {
            const PartSet pa = detail::to_part_set(a), pb = detail::to_part_set(b);
            if (accept(pa, pb)) f(pa, pb);
        };
        detail::splits(*impl.words, impl.algorithm, detail::to_word(s), emit);
    } else if (impl.bits) {
        auto emit = [&](const detail::Bits4& a, const detail::Bits4& b) {
            const PartSet pa = detail::to_part_set(a), pb = detail::to_part_set(b);
            if (accept(pa, pb)) f(pa, pb);
        };
        detail::splits(*impl.bits, impl.algorithm, detail::to_bits<4>(s), emit);
    } else {
        auto emit = [&](const PartSet& a, const PartSet& b) {
            if (accept(a, b)) f(a, b);
        };
        detail::splits(*impl.sets, impl.algorithm, s, emit);
    }
}

void SplitEnumerator::for_each_task(const PartSet& s, Mode mode,
                                    const std::function<void(const PartSet&, const PartSet&)>& f) const {
    const Impl& impl = *impl_;
    const std::size_t m = mode == Mode::assembly ? 0 : 1;
    // The task test includes rule 1's unstable sets; only a disconnected piece needs more.
    auto admissible = [&](const PartSet& a, const PartSet& b) {
        return !impl.check_admissible || (feasibility_.admissible(a) && feasibility_.admissible(b));
    };
    if (impl.words) {
        auto emit = [&](Word a, Word b) {
            if (!impl.word_tasks[m](a, b)) return;
            const PartSet pa = PartSet::from_low_word(a), pb = PartSet::from_low_word(b);
            if (admissible(pa, pb)) f(pa, pb);
        };
        detail::splits(*impl.words, impl.algorithm, detail::to_word(s), emit);
    } else if (impl.bits) {
        auto emit = [&](const detail::Bits4& a, const detail::Bits4& b) {
            if (!impl.bits_tasks[m](a, b)) return;
            const PartSet pa = detail::to_part_set(a), pb = detail::to_part_set(b);
            if (admissible(pa, pb)) f(pa, pb);
        };
        detail::splits(*impl.bits, impl.algorithm, detail::to_bits<4>(s), emit);
    } else {
        for_each_split(s, [&](const PartSet& a, const PartSet& b) {
            if (feasibility_.is_task(a, b, mode)) f(a, b);
        });
    }
}

std::vector<Split> SplitEnumerator::admissible_splits(const PartSet& s) const {
    std::vector<Split> out;
    for_each_split(s, [&](const PartSet& a, const PartSet& b) { out.push_back({a, b}); });
    return out;
}

}  // namespace aoplan
