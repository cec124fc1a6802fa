#pragma once
// PNG encoding for exported charts: 8-bit RGB (RGBA where the image has alpha), rows unfiltered, the whole
// picture compressed by one libdeflate call, and the resolution in a pHYs chunk.
//
// Why not QImageWriter: Qt's PNG writer (libpng on zlib) tries every filter on every row and keeps alpha,
// several times slower on a chart than this. libdeflate (Debian's libdeflate-dev) compresses a buffer in one
// call whose output depends only on its input and level, so the same chart is always the same file. The
// framing (signature, IHDR, pHYs, IDAT, IEND, each with its CRC-32) is the PNG specification's, section 5.
#include <QByteArray>
#include <QImage>

namespace ascent::ui {

/// The image as PNG bytes, or an empty array for a null image or when memory runs out. A format with an
/// alpha channel is written as RGBA, an opaque one as RGB; the image's dots per metre go into pHYs.
/// Safe to call from any thread.
QByteArray encodeChartPng(const QImage& image);

namespace detail {
/// The rows of an RGB32 or ARGB32 image as PNG scanlines into `out`: each the filter byte 0 (None), then
/// its pixels' bytes, R G B [A].
void filterScanlines(const QImage& image, bool alpha, QByteArray& out);
} // namespace detail

} // namespace ascent::ui
