#include "png_encoder.hpp"

#include <libdeflate.h>

#include <array>
#include <cstdint>
#include <memory>

namespace ascent::ui {

namespace {

/// libdeflate's level 2: on charts (mostly flat colour, no row filter) the fastest of its levels (1 searches
/// longer on such pictures) for files within a few per cent of its best.
constexpr int compressionLevel = 2;

void appendBigEndian(QByteArray& out, std::uint32_t value)
{
    const std::array<char, 4> bytes{char(value >> 24), char(value >> 16), char(value >> 8), char(value)};
    out.append(bytes.data(), 4);
}

/// One chunk: length, type, data, and the CRC-32 of type and data (PNG specification, 5.3 and 5.5).
void appendChunk(QByteArray& out, const char (&type)[5], const char* data, qsizetype size)
{
    appendBigEndian(out, static_cast<std::uint32_t>(size));
    const qsizetype typeAt = out.size();
    out.append(type, 4);
    out.append(data, size);
    appendBigEndian(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.constData() + typeAt,
                                                                     static_cast<std::size_t>(size + 4))));
}

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

/// What a thread keeps from one image to the next: the compressor and the two buffers. Fresh memory of a
/// chart's size (some megabytes) costs a page fault every 4 KiB on first touch, more than filtering it.
struct Encoder {
    std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor{
        libdeflate_alloc_compressor(compressionLevel)};
    QByteArray scanlines;
    QByteArray compressed;
};

Encoder& threadEncoder()
{
    thread_local Encoder encoder;
    return encoder;
}

} // namespace

namespace detail {

void filterScanlines(const QImage& image, bool alpha, QByteArray& out)
{
    const int width = image.width(), height = image.height();
    const int channels = alpha ? 4 : 3;
    const qsizetype rowBytes = 1 + qsizetype(width) * channels;
    out.resize(rowBytes * height);
    auto* o = reinterpret_cast<unsigned char*>(out.data());
    for (int y = 0; y < height; ++y) {
        const auto* in = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        *o++ = 0; // filter type None: flat colour compresses as runs already
        for (int x = 0; x < width; ++x) {
            const QRgb p = in[x];
            *o++ = static_cast<unsigned char>(qRed(p));
            *o++ = static_cast<unsigned char>(qGreen(p));
            *o++ = static_cast<unsigned char>(qBlue(p));
            if (alpha)
                *o++ = static_cast<unsigned char>(qAlpha(p));
        }
    }
}

} // namespace detail

QByteArray encodeChartPng(const QImage& image)
{
    if (image.isNull())
        return {};
    const bool alpha = image.hasAlphaChannel();
    // Straight (not premultiplied) colours, as PNG stores them.
    const QImage::Format format = alpha ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    const QImage source = image.format() == format ? image : image.convertToFormat(format);
    Encoder& encoder = threadEncoder();
    if (source.isNull() || !encoder.compressor)
        return {};
    detail::filterScanlines(source, alpha, encoder.scanlines);
    const QByteArray& raw = encoder.scanlines;
    QByteArray& zlib = encoder.compressed;
    zlib.resize(qsizetype(libdeflate_zlib_compress_bound(encoder.compressor.get(), std::size_t(raw.size()))));
    const std::size_t compressed =
        libdeflate_zlib_compress(encoder.compressor.get(), raw.constData(), std::size_t(raw.size()),
                                 zlib.data(), std::size_t(zlib.size()));
    if (compressed == 0)
        return {};

    QByteArray out;
    out.reserve(qsizetype(compressed) + 128);
    out.append("\x89PNG\r\n\x1a\n", 8);
    // IHDR: width, height, bit depth 8, colour type RGB (2) or RGBA (6), deflate, adaptive filters, no
    // interlace.
    QByteArray header;
    appendBigEndian(header, static_cast<std::uint32_t>(source.width()));
    appendBigEndian(header, static_cast<std::uint32_t>(source.height()));
    const char rest[] = {8, char(alpha ? 6 : 2), 0, 0, 0};
    header.append(rest, sizeof rest);
    appendChunk(out, "IHDR", header.constData(), header.size());
    // pHYs: pixels per metre in x and y, unit metre (1).
    if (image.dotsPerMeterX() > 0 && image.dotsPerMeterY() > 0) {
        QByteArray physical;
        appendBigEndian(physical, static_cast<std::uint32_t>(image.dotsPerMeterX()));
        appendBigEndian(physical, static_cast<std::uint32_t>(image.dotsPerMeterY()));
        physical.append(char(1));
        appendChunk(out, "pHYs", physical.constData(), physical.size());
    }
    appendChunk(out, "IDAT", zlib.constData(), qsizetype(compressed));
    appendChunk(out, "IEND", nullptr, 0);
    return out;
}

} // namespace ascent::ui
