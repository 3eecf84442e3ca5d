// libFuzzer target for the capture import's photo check (baker/pipeline/ImageFile.h): the
// header read (stb_image), then -- when the header says a small image -- the full check the
// import makes (libjpeg's integrity pass, OpenCV's decode) against a camera of that size,
// and against a camera of another size, which must be refused from the header alone.
#include <cstdio>
#include <cstdlib>

#include "import/ImageFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace tessera::baker;
    const auto bytes = std::span(reinterpret_cast<const std::byte*>(data), size);
    auto header = readImageHeader(bytes, "fuzz.img");
    if (!header || header->format.empty()) return 0;
    // Decoding is bounded by the pixel limit: a fuzzer's "30000x30000" must not allocate.
    ImageExpectations expect;
    expect.maxPixels = 1 << 20;
    expect.width = header->width;
    expect.height = header->height;
    auto image = decodeColourImage(bytes, "fuzz.img", expect);
    if (image && (uint32_t(image->cols) != header->width || uint32_t(image->rows) != header->height)) {
        std::fprintf(stderr, "header says %ux%u, decoded %dx%d\n", header->width, header->height,
                     image->cols, image->rows);
        std::abort();
    }
    expect.width = header->width + 1;
    if (decodeColourImage(bytes, "fuzz.img", expect)) {
        std::fprintf(stderr, "an image of the wrong size was accepted\n");
        std::abort();
    }
    return 0;
}
