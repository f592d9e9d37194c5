// PartSet against std::set<size_t> on random operations, across the 64-part word boundary.

#include <algorithm>
#include <iterator>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "aoplan/model/part_set.hpp"

namespace aoplan {
namespace {

PartSet from(const std::set<std::size_t>& s) {
    PartSet p;
    for (auto i : s) p.insert(i);
    return p;
}

std::set<std::size_t> random_set(std::mt19937_64& rng, std::size_t universe) {
    std::set<std::size_t> s;
    for (std::size_t i = 0; i < universe; ++i)
        if (rng() % 3 == 0) s.insert(i);
    return s;
}

TEST(PartSet, MatchesStdSetAcrossWords) {
    std::mt19937_64 rng(7);
    for (int round = 0; round < 500; ++round) {
        const std::size_t universe = 1 + rng() % 200;
        const auto x = random_set(rng, universe), y = random_set(rng, universe);
        const PartSet a = from(x), b = from(y);
        std::set<std::size_t> u, i, d;
        std::set_union(x.begin(), x.end(), y.begin(), y.end(), std::inserter(u, u.end()));
        std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::inserter(i, i.end()));
        std::set_difference(x.begin(), x.end(), y.begin(), y.end(), std::inserter(d, d.end()));
        ASSERT_EQ((a | b), from(u));
        ASSERT_EQ((a & b), from(i));
        ASSERT_EQ((a - b), from(d));
        ASSERT_EQ((a & b).hash(), from(i).hash());  // canonical: equal sets hash equal
        ASSERT_EQ(a.size(), x.size());
        ASSERT_EQ(a.intersects(b), !i.empty());
        ASSERT_EQ(a.common(b), i.size());
        ASSERT_EQ(a.is_subset_of(b), d.empty());
        ASSERT_EQ(a.lowest(), x.empty() ? PartSet::npos : *x.begin());
        ASSERT_EQ(a.indices(), std::vector<std::size_t>(x.begin(), x.end()));
    }
}

TEST(PartSet, FirstN) {
    for (std::size_t n : {0u, 1u, 63u, 64u, 65u, 128u, 130u}) {
        const PartSet s = PartSet::first(n);
        EXPECT_EQ(s.size(), n);
        if (n > 0) {
            EXPECT_TRUE(s.contains(n - 1));
        }
        EXPECT_FALSE(s.contains(n));
    }
    PartSet s = PartSet::single(100);
    s.erase(100);
    EXPECT_TRUE(s.empty());
    EXPECT_EQ(s, PartSet{});
}

}  // namespace
}  // namespace aoplan
