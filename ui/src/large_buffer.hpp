#pragma once
// Memory for the images and buffers of the chart export, in transparent huge pages where the system offers
// them (Linux with transparent_hugepage set to "madvise" or "always").
//
// Why: the export draws into and encodes 4 MB images; the first touch of fresh memory costs a page
// fault per 4 KiB page, and on the virtual machines this was measured on, that was 10 ms per image (about
// 10 µs a fault), more than drawing the chart. With 2 MiB pages the same image takes two faults.
#include <QImage>

#include <cstddef>

namespace ascent::ui {

/// At least `size` bytes aligned to 2 MiB and advised as huge pages (plain aligned memory elsewhere);
/// release with freeLarge(). Null when memory runs out.
void* allocateLarge(std::size_t size);
void freeLarge(void* memory);

/// An image of the given size and format whose pixels live in allocateLarge() memory; null image when memory
/// runs out. The pixels are not initialised.
QImage largeImage(QSize size, QImage::Format format);

} // namespace ascent::ui
