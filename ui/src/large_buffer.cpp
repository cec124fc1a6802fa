#include "large_buffer.hpp"

#include <algorithm>
#include <cstdlib>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace ascent::ui {

namespace {
constexpr std::size_t hugePage = std::size_t(2) << 20;
}

void* allocateLarge(std::size_t size)
{
    const std::size_t rounded = (std::max<std::size_t>(size, 1) + hugePage - 1) / hugePage * hugePage;
    void* memory = std::aligned_alloc(hugePage, rounded);
#ifdef __linux__
    if (memory)
        madvise(memory, rounded, MADV_HUGEPAGE); // advice only: without huge pages it is ordinary memory
#endif
    return memory;
}

void freeLarge(void* memory)
{
    std::free(memory);
}

QImage largeImage(QSize size, QImage::Format format)
{
    const int depth = QImage::toPixelFormat(format).bitsPerPixel();
    if (size.isEmpty() || depth <= 0)
        return {};
    const qsizetype bytesPerLine = (qsizetype(size.width()) * depth + 31) / 32 * 4;
    void* memory = allocateLarge(std::size_t(bytesPerLine) * std::size_t(size.height()));
    if (!memory)
        return {};
    return QImage(static_cast<uchar*>(memory), size.width(), size.height(), bytesPerLine, format, freeLarge,
                  memory);
}

} // namespace ascent::ui
