#include "ascent/ui/process_memory.hpp"

#include <cstdint>
#include <cstdlib>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ASCENT_SANITIZED 1
#endif
#endif
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(ASCENT_SANITIZED)
#define ASCENT_HUGE_HEAP 1
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace ascent::ui {

bool reserveHugePageHeap()
{
#ifdef ASCENT_HUGE_HEAP
    constexpr std::size_t reserve = std::size_t(24) << 20;
    constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
    // Blocks up to 32 MiB (glibc's largest threshold) come from the heap rather than a fresh mapping each,
    // and a free heap top is kept rather than given back, so the advised memory is what gets reused.
    if (!mallopt(M_MMAP_THRESHOLD, 32 << 20) || !mallopt(M_TRIM_THRESHOLD, 128 << 20))
        return false;
    void* block = std::malloc(reserve);
    if (!block)
        return false;
    const auto at = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t from = (at + hugePage - 1) & ~(hugePage - 1);
    const std::uintptr_t to = (at + reserve) & ~(hugePage - 1);
    const bool advised = to > from && madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE) == 0;
    std::free(block);
    return advised;
#else
    return false;
#endif
}

} // namespace ascent::ui
