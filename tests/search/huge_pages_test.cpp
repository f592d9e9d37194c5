// The large arrays of the counting passes (src/search/huge_pages.hpp): from half a huge page up
// they start on a huge page, which is what lets the system back them with huge pages, and a
// vector growing across that size keeps its values.

#include <cstdint>
#include <new>

#include <gtest/gtest.h>

#include "search/huge_pages.hpp"

namespace aoplan::detail {
namespace {

TEST(HugePages, LargeArraysStartOnAHugePage) {
    for (std::size_t bytes : {huge_page / 2, huge_page, huge_page + 1, 3 * huge_page}) {
        SCOPED_TRACE(bytes);
        const LargeArray<std::uint8_t> a = large_array<std::uint8_t>(bytes);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.get()) % huge_page, 0u);
        a[0] = 1;
        a[bytes - 1] = 2;  // the whole size is there (ASan would say otherwise)
        EXPECT_EQ(a[0] + a[bytes - 1], 3);
    }
    const LargeArray<std::uint64_t> none = large_array<std::uint64_t>(0);
    EXPECT_NE(none.get(), nullptr);
    EXPECT_THROW((void)large_array<std::uint64_t>(static_cast<std::size_t>(-1) / 4), std::bad_array_new_length);
}

TEST(HugePages, WholeHugePagesRoundUp) {
    EXPECT_EQ(whole_huge_pages(0), 0u);
    EXPECT_EQ(whole_huge_pages(1), std::size_t{2} << 20);
    EXPECT_EQ(whole_huge_pages(std::size_t{2} << 20), std::size_t{2} << 20);
    EXPECT_EQ(whole_huge_pages((std::size_t{2} << 20) + 1), std::size_t{4} << 20);
}

TEST(HugePages, AVectorGrowingIntoHugePagesKeepsItsValues) {
    LargeVector<std::uint64_t> v;
    const std::size_t n = 3 * huge_page / sizeof(std::uint64_t);
    for (std::uint64_t i = 0; i < n; ++i) v.push_back(i * i);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % huge_page, 0u);
    std::uint64_t wrong = 0;
    for (std::uint64_t i = 0; i < n; ++i) wrong += v[i] != i * i;
    EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace aoplan::detail
