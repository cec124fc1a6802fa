#pragma once
// The process's heap in transparent huge pages.
//
// Why: on the virtual machines this was measured on, the first touch of a fresh 4 KiB page costs about
// 10 µs, and Qt's start, the window and the charts touch thousands: the window's start to its first
// picture took 6700 page faults and 211 ms, with the heap in 2 MiB pages 1400 and 145 ms. The same as
// glibc's own tunable glibc.malloc.hugetlb=1, which must be set before the process starts.
namespace ascent::ui {

/// Grows the heap once by a block advised as huge pages and keeps it for later allocations (large blocks
/// too). Call first thing in main(). Does nothing off Linux and glibc, under the address sanitizer (it has
/// its own allocator), or where the kernel gives no huge pages (the advice is then ignored). True where the
/// heap was advised.
bool reserveHugePageHeap();

/// Right after fork(), in each of the two processes, before it starts a thread: the part of the heap in use
/// (from the first huge page to the heap's free top) is copied for this process at once, into fresh huge
/// pages moved over it (else with one MADV_POPULATE_WRITE call), rather than a page at a time at its next
/// write (a copy-on-write fault each, 11 µs here; an export's two processes took 450 of them). Whether it
/// was copied: false where reserveHugePageHeap() did nothing, or the kernel can do neither (MADV_POPULATE_
/// WRITE came with Linux 5.14), which changes nothing but the faults.
bool unshareHeap();

} // namespace ascent::ui
