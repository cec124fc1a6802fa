#include "ascent/ui/process_memory.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ASCENT_SANITIZED 1
#endif
#endif
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(ASCENT_SANITIZED)
#define ASCENT_HUGE_HEAP 1
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23 // Linux 5.14
#endif
#endif

namespace ascent::ui {

#ifdef ASCENT_HUGE_HEAP
namespace {
std::uintptr_t hugeHeapFrom = 0; ///< the first huge page of the heap, once advised
void* volatile below = nullptr;  ///< the heap's top below it, kept to the end on purpose (volatile: an
                                 ///< allocation never read is otherwise left out by the compiler)
/// Gives [from, from + length) (from on a huge page) pages of this process's own with the same bytes: a
/// fresh mapping in huge pages, the bytes copied into it, moved over the range. The shared huge pages would
/// otherwise be split on the first write and copied 4 KiB at a time: a copy-on-write fault each, or 512 in
/// one MADV_POPULATE_WRITE call (2.3-2.4 ms a 2 MiB page here, against 0.5-0.8 ms this way where the fresh
/// page's memory is warm, and about the same as before where the host must back it first). No other thread
/// may touch the range meanwhile. False where any step failed (the range then holds its bytes as before).
bool copyIntoFreshHugePages(std::uintptr_t from, std::size_t length)
{
    constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
    void* mapped = mmap(nullptr, length + hugePage, PROT_READ | PROT_WRITE,
                        MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (mapped == MAP_FAILED)
        return false;
    // Aligned as the range is, so that the huge pages move whole; the ends beside it are given back.
    const auto base = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t aligned = (base + hugePage - 1) & ~(hugePage - 1);
    if (aligned > base)
        munmap(mapped, aligned - base);
    if (base + hugePage > aligned)
        munmap(reinterpret_cast<void*>(aligned + length), base + hugePage - aligned);
    auto* to = reinterpret_cast<void*>(aligned);
    // Its pages made at once, in the kernel: huge ones where it gives them, else 512 a 2 MiB, still
    // without a fault each.
    if (madvise(to, length, MADV_HUGEPAGE) == 0 && madvise(to, length, MADV_POPULATE_WRITE) == 0) {
        std::memcpy(to, reinterpret_cast<const void*>(from), length);
        auto* range = reinterpret_cast<void*>(from);
        if (mremap(to, length, length, MREMAP_MAYMOVE | MREMAP_FIXED, range) != MAP_FAILED)
            return true;
        // The kernel unmaps the range before it moves the pages there: where the move then failed (out
        // of memory), the heap has a hole, which gets its bytes back in pages of its own.
        if (madvise(range, length, MADV_NORMAL) != 0) {
            if (mmap(range, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) !=
                range)
                std::abort(); // no heap to go on with
            madvise(range, length, MADV_HUGEPAGE);
            std::memcpy(range, to, length);
        }
    }
    munmap(to, length);
    return false;
}
} // namespace
#endif

bool reserveHugePageHeap()
{
#ifdef ASCENT_HUGE_HEAP
    static const bool advised = [] {
        constexpr std::size_t reserve = std::size_t(24) << 20;
        constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
        // Blocks up to 32 MiB (glibc's largest threshold) come from the heap rather than a fresh mapping
        // each, and a free heap top is kept rather than given back, so the advised memory is what gets
        // reused.
        if (!mallopt(M_MMAP_THRESHOLD, 32 << 20) || !mallopt(M_TRIM_THRESHOLD, 128 << 20))
            return false;
        const auto breakBefore = reinterpret_cast<std::uintptr_t>(sbrk(0));
        void* block = std::malloc(reserve);
        if (!block)
            return false;
        const auto at = reinterpret_cast<std::uintptr_t>(block);
        // From the program break's heap, whose top it ends: glibc maps the block elsewhere where the break
        // cannot grow.
        const bool inHeap =
            at + reserve > breakBefore && at + reserve <= reinterpret_cast<std::uintptr_t>(sbrk(0));
        const std::uintptr_t from = (at + hugePage - 1) & ~(hugePage - 1);
        const std::uintptr_t to = (at + reserve) & ~(hugePage - 1);
        const bool inHugePages =
            inHeap && to > from && madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE) == 0;
        std::free(block);
        if (!inHugePages)
            return false;
        // The heap's top up to the first huge page is taken for good, so that what is allocated from now
        // on lies in huge pages: the part below (up to 2 MiB, by where the heap begins) was the first to
        // be handed out again, in 4 KiB pages, and an export's solving and first chart took up to 250 page
        // faults there (8-10 µs each here). Never touched beyond its header, it costs no memory. (Where
        // malloc finds room for it elsewhere, it is of no use and given back.)
        if (from > at) {
            below = std::malloc(from - at);
            if (reinterpret_cast<std::uintptr_t>(below) != at) {
                std::free(below);
                below = nullptr;
            }
        }
        // Every thread allocates from that heap too, not from an arena of its own in fresh 4 KiB pages
        // (the PNG encoders' buffers and the font thread's configuration took 400-500 faults there).
        mallopt(M_ARENA_MAX, 1);
        hugeHeapFrom = from;
        return true;
    }();
    return advised;
#else
    return false;
#endif
}

bool unshareHeap()
{
#ifdef ASCENT_HUGE_HEAP
#if __GLIBC_PREREQ(2, 33) // mallinfo2
    if (!hugeHeapFrom)
        return false;
    // The free top of the heap (keepcost) is untouched or given back: only what lies below it was shared.
    // Up to the end of the huge page the top begins in: the rest of a huge page split by the copy would
    // take a fault a page.
    constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
    const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t used =
        std::min(end & ~std::uintptr_t(4095), (end - mallinfo2().keepcost + hugePage - 1) & ~(hugePage - 1));
    if (used <= hugeHeapFrom)
        return true; // nothing shared
    if (copyIntoFreshHugePages(hugeHeapFrom, used - hugeHeapFrom))
        return true;
    // An older kernel (or a sandbox) refuses the advice: the faults come as before.
    return madvise(reinterpret_cast<void*>(hugeHeapFrom), used - hugeHeapFrom, MADV_POPULATE_WRITE) == 0;
#else
    return false;
#endif
#else
    return false;
#endif
}

} // namespace ascent::ui
