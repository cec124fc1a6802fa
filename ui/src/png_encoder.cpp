#include "png_encoder.hpp"

#include <isa-l/crc.h>
#include <isa-l/igzip_lib.h>
#include <libdeflate.h>

#include <array>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

namespace ascent::ui {

namespace {

void writeBigEndian(char* at, std::uint32_t value)
{
    at[0] = static_cast<char>(value >> 24);
    at[1] = static_cast<char>(value >> 16);
    at[2] = static_cast<char>(value >> 8);
    at[3] = static_cast<char>(value);
}

void appendBigEndian(QByteArray& out, std::uint32_t value)
{
    std::array<char, 4> bytes;
    writeBigEndian(bytes.data(), value);
    out.append(bytes.data(), 4);
}

/// CRC-32 of the PNG specification (section 5.5): the reflected IEEE polynomial of gzip.
std::uint32_t crc32(const char* data, std::size_t size)
{
    return crc32_gzip_refl(0, reinterpret_cast<const unsigned char*>(data), size);
}

/// One PNG chunk: length, type, data, CRC-32 of type and data (PNG specification, section 5.3).
void appendChunk(QByteArray& out, const char (&type)[5], const char* data, std::size_t size)
{
    appendBigEndian(out, static_cast<std::uint32_t>(size));
    const qsizetype typeAt = out.size();
    out.append(type, 4);
    if (size)
        out.append(data, static_cast<qsizetype>(size));
    appendBigEndian(out, crc32(out.constData() + typeAt, size + 4));
}

#if defined(__x86_64__) && defined(__GNUC__)
#define ASCENT_PNG_X86 1
/// Four pixels at a time: each minus the one to its left (bytes, wrapping), then B G R A reordered to R G B
/// [A]. Stores 16 bytes for 12 without alpha: the caller leaves room behind the row.
__attribute__((target("ssse3"))) std::size_t subRowSsse3(const QRgb* in, std::size_t width, bool alpha,
                                                         unsigned char* o)
{
    const __m128i order = alpha ? _mm_setr_epi8(2, 1, 0, 3, 6, 5, 4, 7, 10, 9, 8, 11, 14, 13, 12, 15)
                                : _mm_setr_epi8(2, 1, 0, 6, 5, 4, 10, 9, 8, 14, 13, 12, -1, -1, -1, -1);
    const std::size_t step = alpha ? 16 : 12;
    __m128i previous = _mm_setzero_si128();
    std::size_t x = 0;
    for (; x + 4 <= width; x += 4, o += step) {
        const __m128i current = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + x));
        const __m128i left = _mm_alignr_epi8(current, previous, 12);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(o), _mm_shuffle_epi8(_mm_sub_epi8(current, left), order));
        previous = current;
    }
    return x;
}

/// The same eight pixels at a time; the pixels to the left are loaded one pixel back (the first eight are
/// left to the SSSE3 loop, whose left of the first pixel is zero). Stores 32 bytes for 24 without alpha.
__attribute__((target("avx2"))) std::size_t subRowAvx2(const QRgb* in, std::size_t width, bool alpha,
                                                       unsigned char* o)
{
    std::size_t x = subRowSsse3(in, std::min<std::size_t>(width, 8), alpha, o);
    if (x < 8)
        return x;
    const std::size_t channels = alpha ? 4 : 3;
    o += x * channels;
    const __m256i order = alpha ? _mm256_setr_epi8(2, 1, 0, 3, 6, 5, 4, 7, 10, 9, 8, 11, 14, 13, 12, 15, 2, 1,
                                                   0, 3, 6, 5, 4, 7, 10, 9, 8, 11, 14, 13, 12, 15)
                                : _mm256_setr_epi8(2, 1, 0, 6, 5, 4, 10, 9, 8, 14, 13, 12, -1, -1, -1, -1, 2,
                                                   1, 0, 6, 5, 4, 10, 9, 8, 14, 13, 12, -1, -1, -1, -1);
    // Without alpha each lane holds 12 bytes: the first three and the fifth to seventh 32-bit words.
    const __m256i pack = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7);
    for (; x + 8 <= width; x += 8, o += 8 * channels) {
        const __m256i current = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in + x));
        const __m256i left = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in + x - 1));
        __m256i bytes = _mm256_shuffle_epi8(_mm256_sub_epi8(current, left), order);
        if (!alpha)
            bytes = _mm256_permutevar8x32_epi32(bytes, pack);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(o), bytes);
    }
    return x;
}
#endif

} // namespace

namespace detail {

FilterCode bestFilterCode()
{
#ifdef ASCENT_PNG_X86
    if (__builtin_cpu_supports("avx2"))
        return FilterCode::Avx2;
    if (__builtin_cpu_supports("ssse3"))
        return FilterCode::Ssse3;
#endif
    return FilterCode::Scalar;
}

void filterRows(const QImage& image, bool alpha, int first, int last, unsigned char* out, FilterCode code)
{
    const std::size_t width = static_cast<std::size_t>(image.width());
    const std::size_t channels = alpha ? 4 : 3;
    const std::size_t rowBytes = 1 + width * channels;
    for (int y = first; y < last; ++y) {
        const auto* in = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        unsigned char* o = out + rowBytes * static_cast<std::size_t>(y - first);
        // A row the same as the one above (two fifths of a chart's rows: margins, bands, the plot between
        // its lines): the Up filter makes it all zeros, found by a memory compare at a tenth of the Sub
        // filter's cost.
        if (y > 0 && std::memcmp(in, image.constScanLine(y - 1), width * sizeof(QRgb)) == 0) {
            *o = 2;
            std::memset(o + 1, 0, rowBytes - 1);
            continue;
        }
        *o++ = 1;
        std::size_t x = 0;
#ifdef ASCENT_PNG_X86
        if (code == FilterCode::Avx2)
            x = subRowAvx2(in, width, alpha, o);
        else if (code == FilterCode::Ssse3)
            x = subRowSsse3(in, width, alpha, o);
        o += x * channels;
#endif
        QRgb left = x ? in[x - 1] : 0; // the pixel left of the first is zero in every channel
        for (; x < width; ++x) {
            const QRgb p = in[x];
            *o++ = static_cast<unsigned char>(qRed(p) - qRed(left));
            *o++ = static_cast<unsigned char>(qGreen(p) - qGreen(left));
            *o++ = static_cast<unsigned char>(qBlue(p) - qBlue(left));
            if (alpha)
                *o++ = static_cast<unsigned char>(qAlpha(p) - qAlpha(left));
            left = p;
        }
    }
}

} // namespace detail

namespace {

/// Rows [first, last) of the image as PNG scanlines into `out`; returns their size (`out` holds 16 bytes
/// more, for the vector code's last store).
std::size_t scanlines(const QImage& image, bool alpha, int first, int last, std::vector<unsigned char>& out)
{
    const std::size_t rowBytes = 1 + std::size_t(image.width()) * (alpha ? 4 : 3);
    const std::size_t size = rowBytes * static_cast<std::size_t>(last - first);
    out.resize(size + 16);
    static const detail::FilterCode code = detail::bestFilterCode();
    detail::filterRows(image, alpha, first, last, out.data(), code);
    return size;
}

/// What one thread keeps between images: the compressor's state (82 KB) and level-1 tables, and a slice
/// of scanlines (a few dozen rows, so that it stays in the cache between filtering and compressing).
struct Buffers {
    std::unique_ptr<isal_zstream> stream = std::make_unique<isal_zstream>();
    std::vector<unsigned char> level = std::vector<unsigned char>(ISAL_DEF_LVL1_DEFAULT);
    std::vector<unsigned char> slice;
};

Buffers& threadBuffers()
{
    thread_local Buffers buffers;
    return buffers;
}

constexpr std::size_t sliceBytes = 256 * 1024;
constexpr qsizetype outputStep = 256 * 1024;

} // namespace

namespace detail {

std::size_t compressorStateSize()
{
    return sizeof(isal_zstream);
}

QByteArray encodeChartPng(const QImage& image, void* compressorState)
{
    if (image.isNull())
        return {};
    const bool alpha = image.hasAlphaChannel();
    const QImage::Format format = alpha ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    const QImage source = image.format() == format ? image : image.convertToFormat(format);
    if (source.isNull())
        return {};
    Buffers& buffers = threadBuffers();

    QByteArray out;
    out.append("\x89PNG\r\n\x1a\n", 8);
    // IHDR: width, height, bit depth 8, RGB or RGBA, deflate, per-row filters, no interlace.
    QByteArray header;
    appendBigEndian(header, static_cast<std::uint32_t>(source.width()));
    appendBigEndian(header, static_cast<std::uint32_t>(source.height()));
    const char rest[] = {8, char(alpha ? 6 : 2), 0, 0, 0};
    header.append(rest, sizeof rest);
    appendChunk(out, "IHDR", header.constData(), std::size_t(header.size()));

    // One IDAT chunk: its length is written once the zlib stream is complete.
    const qsizetype lengthAt = out.size();
    out.append("\0\0\0\0IDAT", 8);
    const qsizetype dataAt = out.size();

    // The zlib stream (RFC 1950) is framed here: its header (deflate, 32 KB window, fastest), the first
    // scanline byte in a stored block of its own (RFC 1951, 3.2.4), the rest compressed by igzip as raw
    // deflate with that byte as its history, and the Adler-32 of all.
    //
    // Why not igzip's own zlib stream: when it starts without history, igzip 2.30's level-1 body (x86,
    // isal_deflate_icf_body_hash_hist_04) files its third byte under a hash computed from the address of
    // the compressor's state instead of from the data (its `.write_first_byte` path hashes rcx, which
    // still holds that address). The stream stays valid, but now and then a match was chosen differently
    // from one process to the next (one export of all examples in 40, here): the same chart was not the
    // same file. With history set, that path is never taken (tests/ui/tst_chart_export.cpp,
    // pngSameWhereverTheStateLies).
    out.append("\x78\x01", 2);
    std::uint32_t adler = 1;

    // Level 1 of ISA-L's igzip: on 1200×800 charts it compressed in 0.6 ms what took libdeflate (level 2–4,
    // its fastest on such pictures) 4 ms and zlib 5 ms, for files a tenth larger than libdeflate's.
    isal_zstream& stream = *::new (compressorState) isal_zstream; // begins its lifetime there; set by init
    isal_deflate_init(&stream);
    stream.level = 1;
    stream.level_buf = buffers.level.data();
    stream.level_buf_size = static_cast<std::uint32_t>(buffers.level.size());
    stream.gzip_flag = IGZIP_DEFLATE;
    stream.flush = NO_FLUSH;
    const std::size_t rowBytes = 1 + std::size_t(source.width()) * (alpha ? 4 : 3);
    const int rowsPerSlice = std::max(1, int(sliceBytes / rowBytes));
    qsizetype deflateAt = out.size();
    for (int first = 0; first < source.height(); first += rowsPerSlice) {
        const int last = std::min(source.height(), first + rowsPerSlice);
        const std::size_t size = scanlines(source, alpha, first, last, buffers.slice);
        // libdeflate's Adler-32 (AVX-512 or AVX2, by the CPU): 58-68 GB/s here against ISA-L's 12 GB/s,
        // which had taken 0.24 ms of a 1200 × 800 chart's 0.6 ms.
        adler = libdeflate_adler32(adler, buffers.slice.data(), size);
        stream.next_in = buffers.slice.data();
        stream.avail_in = static_cast<std::uint32_t>(size);
        if (first == 0) {
            // Not final, stored, padded to the byte; LEN 1 and NLEN, both little-endian; the byte.
            const char stored[] = {0, 1, 0, char(0xfe), char(0xff), char(buffers.slice[0])};
            out.append(stored, sizeof stored);
            deflateAt = out.size();
            if (isal_deflate_set_dict(&stream, buffers.slice.data(), 1) != COMP_OK)
                return {};
            ++stream.next_in;
            --stream.avail_in;
        }
        stream.end_of_stream = last == source.height() ? 1 : 0;
        do {
            const qsizetype written = deflateAt + qsizetype(stream.total_out);
            if (out.size() - written < outputStep / 4)
                out.resize(written + outputStep); // the new bytes are left uninitialised
            stream.next_out = reinterpret_cast<std::uint8_t*>(out.data() + written);
            stream.avail_out = static_cast<std::uint32_t>(out.size() - written);
            if (isal_deflate(&stream) != COMP_OK)
                return {};
        } while (stream.avail_in > 0 || (stream.end_of_stream && stream.internal_state.state != ZSTATE_END));
    }
    out.resize(deflateAt + qsizetype(stream.total_out));
    appendBigEndian(out, adler);
    const qsizetype dataSize = out.size() - dataAt;
    writeBigEndian(out.data() + lengthAt, static_cast<std::uint32_t>(dataSize));
    appendBigEndian(out, crc32(out.constData() + lengthAt + 4, std::size_t(dataSize) + 4));
    appendChunk(out, "IEND", nullptr, 0);
    return out;
}

} // namespace detail

QByteArray encodeChartPng(const QImage& image)
{
    return detail::encodeChartPng(image, threadBuffers().stream.get());
}

} // namespace ascent::ui
