#pragma once
// The large arrays of the counting passes, in transparent huge pages where the system gives
// them (madvise). A pass writes every page of its node arrays and tables, and in 4 KiB pages
// the page faults cost a third of the dense pass's time (docs/PERFORMANCE.md, "Counting near
// the bound"). In the one-thread depth-first pass they cost random40 40 % more in some
// processes and not in others: whether glibc gave the freed arrays back to the system, to be
// faulted in again by the next pass, depended on what else the process had allocated. The
// parallel depth-first pass takes its blocks of records from allocate_large too.
// Internal to the library.

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include <sys/mman.h>

namespace aoplan::detail {

inline constexpr std::size_t huge_page = std::size_t{2} << 20;

// What an allocation of whole huge pages takes for `bytes`.
[[nodiscard]] constexpr std::size_t whole_huge_pages(std::size_t bytes) {
    return (bytes + huge_page - 1) / huge_page * huge_page;
}

// From half a huge page up, whole huge pages: complete16's nodes and counts, 2 MB each and just
// short of a huge page, took 1,024 page faults a pass in small pages. Below, malloc.
[[nodiscard]] inline void* allocate_large(std::size_t bytes) {
    void* p = nullptr;
    if (bytes < huge_page / 2) {
        p = std::malloc(bytes == 0 ? 1 : bytes);
    } else {
        const std::size_t rounded = whole_huge_pages(bytes);
        p = std::aligned_alloc(huge_page, rounded);
#ifdef MADV_HUGEPAGE
        if (p) (void)madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without it, small pages
#endif
    }
    if (!p) throw std::bad_alloc();
    return p;
}

struct FreeArray {
    void operator()(void* p) const { std::free(p); }
};
template <class T>
using LargeArray = std::unique_ptr<T[], FreeArray>;

// An array of trivial values, not initialised.
template <class T>
LargeArray<T> large_array(std::size_t count) {
    static_assert(std::is_trivial_v<T>);
    if (count > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return LargeArray<T>(static_cast<T*>(allocate_large(count * sizeof(T))));
}

// For vectors that grow with the nodes of a pass.
template <class T>
struct LargeAllocator {
    using value_type = T;
    static_assert(alignof(T) <= alignof(std::max_align_t));
    LargeAllocator() = default;
    template <class U>
    explicit LargeAllocator(const LargeAllocator<U>&) {}
    [[nodiscard]] T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(allocate_large(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) { std::free(p); }
    friend bool operator==(const LargeAllocator&, const LargeAllocator&) { return true; }
};
template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace aoplan::detail
