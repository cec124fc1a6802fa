#pragma once
// PNG encoding tuned for charts.
//
// Qt's PNG writer (libpng on zlib) tries all five row filters on every row and keeps the alpha channel; for
// a 1200×800 chart that was 30–50 ms, most of an export. Charts are opaque and mostly flat colour: 8-bit
// RGB with the Sub filter (Up for a row like the one above), compressed by ISA-L's igzip at level 1 (Debian's
// libisal, Intel's well-kept deflate library, vectorised), encodes the same picture in about a millisecond.
// igzip has no PNG layer, so the PNG framing (signature, IHDR, one IDAT, IEND, each with its CRC-32) is
// written here: a dozen lines of the PNG specification. Any PNG reader reads the result.
#include <QByteArray>
#include <QImage>

#include <cstddef>

namespace ascent::ui {

/// The image as PNG bytes, or an empty array when memory runs out. A format with an alpha channel is
/// written as RGBA, an opaque one as RGB. Safe to call from any thread.
QByteArray encodeChartPng(const QImage& image);

namespace detail {
/// How the Sub filter is computed: byte by byte, or with the processor's vector instructions (the same
/// bytes).
enum class FilterCode { Scalar, Ssse3, Avx2 };
/// The fastest this processor has.
FilterCode bestFilterCode();
/// Rows [first, last) of an RGB32 or ARGB32 image as PNG scanlines into `out`, which has room for them and
/// 16 bytes more: a row the same as the one above with the Up filter (filter byte 2, then zeros), any other
/// with the Sub filter (filter byte 1, then each byte minus the one a pixel to its left, R G B [A]). `code`
/// must be one the processor has (bestFilterCode() or below).
void filterRows(const QImage& image, bool alpha, int first, int last, unsigned char* out, FilterCode code);
/// The size of the compressor's state (ISA-L's isal_zstream).
std::size_t compressorStateSize();
/// encodeChartPng() with the compressor's state in `compressorState` (compressorStateSize() bytes, aligned
/// as new aligns) instead of the thread's own: the same bytes wherever it lies.
QByteArray encodeChartPng(const QImage& image, void* compressorState);
} // namespace detail

} // namespace ascent::ui
