#include "png_encoder.hpp"

#include "large_buffer.hpp"

#include <libdeflate.h>

#include <array>
#include <cstdint>
#include <memory>

namespace ascent::ui {

namespace {

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

void appendBigEndian(QByteArray& out, std::uint32_t value)
{
    const std::array<char, 4> bytes{static_cast<char>(value >> 24), static_cast<char>(value >> 16),
                                    static_cast<char>(value >> 8), static_cast<char>(value)};
    out.append(bytes.data(), 4);
}

/// One PNG chunk: length, type, data, CRC-32 of type and data (PNG specification, section 5.3).
void appendChunk(QByteArray& out, const char (&type)[5], const unsigned char* data, std::size_t size)
{
    appendBigEndian(out, static_cast<std::uint32_t>(size));
    const qsizetype typeAt = out.size();
    out.append(type, 4);
    if (size)
        out.append(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const auto* crcFrom = reinterpret_cast<const unsigned char*>(out.constData() + typeAt);
    appendBigEndian(out, libdeflate_crc32(0, crcFrom, size + 4));
}

/// The image's rows as PNG scanlines: a filter byte (1, Sub: each byte minus the one a pixel to its left)
/// and then R G B [A] per pixel. Sub turns the flat runs of a chart into zeros, which compress best.
bool scanlines(const QImage& image, bool alpha, LargeBuffer& out)
{
    const std::size_t width = static_cast<std::size_t>(image.width());
    const std::size_t channels = alpha ? 4 : 3;
    const std::size_t rowBytes = 1 + width * channels;
    if (!out.resize(rowBytes * static_cast<std::size_t>(image.height())))
        return false;
    for (int y = 0; y < image.height(); ++y) {
        const auto* in = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        unsigned char* o = out.data() + rowBytes * static_cast<std::size_t>(y);
        *o++ = 1;
        QRgb left = 0; // the pixel left of the first is zero in every channel
        for (std::size_t x = 0; x < width; ++x) {
            const QRgb p = in[x];
            *o++ = static_cast<unsigned char>(qRed(p) - qRed(left));
            *o++ = static_cast<unsigned char>(qGreen(p) - qGreen(left));
            *o++ = static_cast<unsigned char>(qBlue(p) - qBlue(left));
            if (alpha)
                *o++ = static_cast<unsigned char>(qAlpha(p) - qAlpha(left));
            left = p;
        }
    }
    return true;
}

/// The buffers of one thread, kept between images: an export encodes dozens of the same size, and fresh
/// megabytes each time cost more in page faults than the compression itself.
struct Buffers {
    LargeBuffer raw;
    LargeBuffer compressed;
    std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor;
};

} // namespace

QByteArray encodeChartPng(const QImage& image)
{
    if (image.isNull())
        return {};
    const bool alpha = image.hasAlphaChannel();
    const QImage::Format format = alpha ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    const QImage source = image.format() == format ? image : image.convertToFormat(format);
    thread_local Buffers buffers;
    LargeBuffer& raw = buffers.raw;
    if (!scanlines(source, alpha, raw))
        return {};

    // Level 3: measured on 1200×800 charts, levels 2–4 are the fastest of libdeflate 1.14 (level 1 takes
    // twice as long) and level 3 gives the smallest files of them, about a tenth smaller than zlib's level 1.
    if (!buffers.compressor)
        buffers.compressor.reset(libdeflate_alloc_compressor(3));
    if (!buffers.compressor)
        return {};
    LargeBuffer& compressed = buffers.compressed;
    if (!compressed.resize(libdeflate_zlib_compress_bound(buffers.compressor.get(), raw.size())))
        return {};
    const std::size_t compressedSize = libdeflate_zlib_compress(
        buffers.compressor.get(), raw.data(), raw.size(), compressed.data(), compressed.size());
    if (compressedSize == 0)
        return {};

    QByteArray out;
    out.reserve(static_cast<qsizetype>(compressedSize) + 64);
    out.append("\x89PNG\r\n\x1a\n", 8);
    QByteArray
        header; // IHDR: width, height, bit depth 8, RGB or RGBA, deflate, per-row filters, no interlace
    appendBigEndian(header, static_cast<std::uint32_t>(source.width()));
    appendBigEndian(header, static_cast<std::uint32_t>(source.height()));
    const char rest[] = {8, char(alpha ? 6 : 2), 0, 0, 0};
    header.append(rest, sizeof rest);
    appendChunk(out, "IHDR", reinterpret_cast<const unsigned char*>(header.constData()),
                std::size_t(header.size()));
    appendChunk(out, "IDAT", compressed.data(), compressedSize);
    appendChunk(out, "IEND", nullptr, 0);
    return out;
}

} // namespace ascent::ui
