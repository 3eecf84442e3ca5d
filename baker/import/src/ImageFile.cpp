#include "import/ImageFile.h"

#include <opencv2/imgcodecs.hpp>

// libjpeg's headers need FILE and size_t declared first.
#include <cstddef>
#include <cstdio>
#include <csetjmp>
#include <jerror.h>
#include <jpeglib.h>

#include <limits>
#include <string_view>
#include <vector>

#include "tessera/core/FileIO.h"

namespace tessera::baker {
namespace {

// The photo formats a capture may hold (those `tessera-bake capture` lists), by their full
// signatures -- exactly the ones OpenCV's decoders check, so that imdecode() always picks
// the decoder this file checked for. Anything else is refused: OpenCV sniffs many more
// formats (DICOM, JPEG 2000, OpenEXR, ...), and a photo that is none of ours must not reach
// their decoders (fuzzing found a PNG with a broken signature decoded by GDCM, which
// asserted).
const char* formatOf(std::span<const std::byte> bytes) {
    auto starts = [&](std::initializer_list<int> magic) {
        if (bytes.size() < magic.size()) return false;
        size_t i = 0;
        for (int b : magic)
            if (bytes[i++] != std::byte(b)) return false;
        return true;
    };
    if (starts({0xFF, 0xD8, 0xFF})) return "JPEG";
    if (starts({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) return "PNG";
    if (starts({'I', 'I', 0x2A, 0x00}) || starts({'M', 'M', 0x00, 0x2A})) return "TIFF";
    return "";
}

// libjpeg reports errors through a callback that must not return: longjmp back to the
// decode, with the message kept. Warnings (level -1) are data corruption -- a truncated
// file is "Premature end of JPEG file" -- and are errors here too, except for extraneous
// bytes before a marker, which some cameras write and which lose no pixels.
struct JpegErrors {
    jpeg_error_mgr manager;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpegFail(j_common_ptr cinfo) {
    auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

void jpegMessage(j_common_ptr cinfo, int level) {
    if (level < 0 && cinfo->err->msg_code != JWRN_EXTRANEOUS_DATA) jpegFail(cinfo);
}

// Sets up a decompressor on `bytes` with the errors above, reads the JPEG's header and hands
// the decompressor to `read`. Returns libjpeg's message if it failed anywhere (in the header
// or in `read`), else an empty string. A failure longjmps back here out of `read`, so `read`
// must own no object with a destructor (keep buffers in the caller).
template <class Read>
std::string withJpegHeader(std::span<const std::byte> bytes, Read&& read) {
    jpeg_decompress_struct cinfo{};
    JpegErrors errors{};
    cinfo.err = jpeg_std_error(&errors.manager);
    errors.manager.error_exit = jpegFail;
    errors.manager.emit_message = jpegMessage;
    if (setjmp(errors.jump) != 0) {
        jpeg_destroy_decompress(&cinfo);
        return errors.message;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
                 static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&cinfo, TRUE);
    read(cinfo);
    jpeg_destroy_decompress(&cinfo);
    return {};
}

// Decodes every scan line (the cheapest way: luminance only, fast IDCT, no upsampling) to
// find out whether libjpeg reads the whole image without complaint. Returns an empty string
// when it does, else libjpeg's message.
std::string checkJpegDecodes(std::span<const std::byte> bytes) {
    std::vector<JSAMPLE> row;  // here, not in the lambda: an error longjmps out of it
    return withJpegHeader(bytes, [&row](jpeg_decompress_struct& cinfo) {
        if (cinfo.jpeg_color_space == JCS_YCbCr || cinfo.jpeg_color_space == JCS_GRAYSCALE)
            cinfo.out_color_space = JCS_GRAYSCALE;
        cinfo.dct_method = JDCT_IFAST;
        cinfo.do_fancy_upsampling = FALSE;
        jpeg_start_decompress(&cinfo);
        row.resize(size_t{cinfo.output_width} * size_t(cinfo.output_components));
        JSAMPROW rows[1] = {row.data()};
        while (cinfo.output_scanline < cinfo.output_height) jpeg_read_scanlines(&cinfo, rows, 1);
        jpeg_finish_decompress(&cinfo);
    });
}

// A JPEG's size and components from its frame header, read by libjpeg without decoding
// (stb_image refuses to report sizes over 2^30 bytes of pixels, which is exactly what a bomb
// claims). Empty message on success.
std::string readJpegHeader(std::span<const std::byte> bytes, ImageHeader& header) {
    return withJpegHeader(bytes, [&header](const jpeg_decompress_struct& cinfo) {
        header.width = cinfo.image_width;
        header.height = cinfo.image_height;
        header.channels = cinfo.num_components;
        header.sixteenBit = cinfo.data_precision > 8;
    });
}

// A PNG's size from its IHDR chunk, which the format requires to come first: 8 bytes of
// signature, then length 13, "IHDR", width and height (big-endian), bit depth, colour type.
std::string readPngHeader(std::span<const std::byte> bytes, ImageHeader& header) {
    if (bytes.size() < 8 + 8 + 13) return "truncated before the end of its IHDR chunk";
    auto be32 = [&](size_t at) {
        uint32_t v = 0;
        for (size_t i = 0; i < 4; ++i) v = (v << 8) | std::to_integer<uint32_t>(bytes[at + i]);
        return v;
    };
    const char* type = reinterpret_cast<const char*>(bytes.data() + 12);
    if (be32(8) != 13 || std::string_view(type, 4) != "IHDR") return "its first chunk is not IHDR";
    header.width = be32(16);
    header.height = be32(20);
    const int depth = std::to_integer<int>(bytes[24]);
    const int colour = std::to_integer<int>(bytes[25]);
    constexpr int kChannels[7] = {1, 0, 3, 1, 2, 0, 4};  // by PNG colour type
    if (colour > 6 || kChannels[colour] == 0) return fmt::format("colour type {} is invalid", colour);
    header.channels = kChannels[colour];
    header.sixteenBit = depth == 16;
    return {};
}

}  // namespace

Result<ImageHeader> readImageHeader(std::span<const std::byte> bytes, const std::string& where) {
    if (bytes.empty()) return makeError("{}: empty file, not an image", where);
    ImageHeader header;
    header.format = formatOf(bytes);
    if (header.format.empty())
        return makeError("{}: not a JPEG, PNG or TIFF image (unknown file signature)", where);
    if (bytes.size() > size_t(std::numeric_limits<long>::max()))
        return makeError("{}: file of {} bytes is too large for an image", where, bytes.size());
    if (header.format == "TIFF") {
        // No header reader here: checked after decoding, within OpenCV's own 2^30-pixel limit.
        header.format.clear();
        return header;
    }
    const std::string problem = header.format == "JPEG" ? readJpegHeader(bytes, header)
                                                        : readPngHeader(bytes, header);
    if (!problem.empty()) return makeError("{}: corrupt {} header ({})", where, header.format, problem);
    if (header.width == 0 || header.height == 0)
        return makeError("{}: {} header says {}x{} pixels", where, header.format, header.width,
                         header.height);
    return header;
}

Result<cv::Mat> decodeColourImage(std::span<const std::byte> bytes, const std::string& where,
                                  const ImageExpectations& expect) {
    TESSERA_TRY(const ImageHeader header, readImageHeader(bytes, where));
    if (!header.format.empty()) {
        if (header.pixels() > expect.maxPixels)
            return makeError("{}: image is {}x{} ({:.3g} megapixels), above the limit of {:.3g} "
                             "megapixels per image (--max-image-pixels raises it)",
                             where, header.width, header.height, double(header.pixels()) / 1e6,
                             double(expect.maxPixels) / 1e6);
        if ((expect.width && header.width != *expect.width) ||
            (expect.height && header.height != *expect.height))
            return makeError("{}: image is {}x{} but its camera says {}x{}", where, header.width,
                             header.height, expect.width.value_or(header.width),
                             expect.height.value_or(header.height));
        if (header.format == "JPEG")
            if (std::string problem = checkJpegDecodes(bytes); !problem.empty())
                return makeError("{}: corrupt or truncated JPEG: {}", where, problem);
    }
    cv::Mat image;
    try {
        const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U,
                             const_cast<std::byte*>(bytes.data()));
        image = cv::imdecode(buffer, cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
        return makeError("{}: cannot decode the image: {}", where, e.what());
    } catch (const std::bad_alloc&) {
        return makeError("{}: out of memory decoding the image", where);
    }
    if (image.empty())
        return makeError("{}: cannot decode the image (corrupt, truncated or unsupported)", where);
    // Checked again on what was decoded: for formats without a header check, and in case a
    // decoder reads a header differently from the checks above.
    {
        const uint64_t pixels = uint64_t(image.cols) * uint64_t(image.rows);
        if (pixels > expect.maxPixels)
            return makeError("{}: image is {}x{}, above the limit of {:.3g} megapixels per image "
                             "(--max-image-pixels raises it)",
                             where, image.cols, image.rows, double(expect.maxPixels) / 1e6);
        if ((expect.width && uint32_t(image.cols) != *expect.width) ||
            (expect.height && uint32_t(image.rows) != *expect.height))
            return makeError("{}: image is {}x{} but its camera says {}x{}", where, image.cols,
                             image.rows, expect.width.value_or(uint32_t(image.cols)),
                             expect.height.value_or(uint32_t(image.rows)));
    }
    return image;
}

Result<cv::Mat> readColourImage(const std::filesystem::path& path, const ImageExpectations& expect) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return makeError("{}: missing image (no such file)", path.string());
    // Mapped, not read: a huge file costs address space, not memory, until it is decoded.
    TESSERA_TRY(const MappedFile file, MappedFile::open(path));
    return decodeColourImage(file.bytes(), path.string(), expect);
}

}  // namespace tessera::baker
