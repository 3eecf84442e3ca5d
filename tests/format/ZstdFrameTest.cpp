// parseZstdFrame (the web build's zstd frame checks) against libzstd's own answers: the
// declared content size and the frame's length, for the frames the writer makes and for
// truncated and corrupted ones.
#include <gtest/gtest.h>
#include <zstd.h>

#include <fmt/format.h>

#include <random>
#include <vector>

#include "tessera/format/ZstdFrame.h"

using namespace tessera::format;

namespace {

std::vector<std::byte> compress(const std::vector<std::byte>& raw, int level, bool checksum, bool contentSize) {
    ZSTD_CCtx* cctx = ZSTD_createCCtx();
    ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, level);
    ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, checksum ? 1 : 0);
    ZSTD_CCtx_setParameter(cctx, ZSTD_c_contentSizeFlag, contentSize ? 1 : 0);
    std::vector<std::byte> out(ZSTD_compressBound(raw.size()));
    const size_t n = ZSTD_compress2(cctx, out.data(), out.size(), raw.data(), raw.size());
    ZSTD_freeCCtx(cctx);
    EXPECT_FALSE(ZSTD_isError(n));
    out.resize(n);
    return out;
}

// What libzstd says of `bytes`, where it can say it, for a standard frame (the readers refuse
// any other before asking libzstd, which also reads its legacy formats).
void expectAgreesWithLibzstd(const std::vector<std::byte>& bytes, const std::string& what) {
    const ZstdFrame frame = parseZstdFrame(bytes);
    if (!isStandardZstdFrame(bytes)) {
        EXPECT_FALSE(frame.valid) << what;
        return;
    }
    const unsigned long long declared = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
    if (declared == ZSTD_CONTENTSIZE_UNKNOWN) {
        EXPECT_TRUE(frame.valid) << what;
        EXPECT_FALSE(frame.sizeDeclared) << what;
    } else if (declared != ZSTD_CONTENTSIZE_ERROR) {
        ASSERT_TRUE(frame.valid) << what;
        EXPECT_TRUE(frame.sizeDeclared) << what;
        EXPECT_EQ(frame.contentSize, declared) << what;
    }
    const size_t length = ZSTD_findFrameCompressedSize(bytes.data(), bytes.size());
    if (!ZSTD_isError(length)) {
        EXPECT_TRUE(frame.valid) << what;
        EXPECT_EQ(frame.frameSize, length) << what;
    }
}

std::vector<std::byte> sample(size_t size, bool compressible, uint32_t seed) {
    std::mt19937 random(seed);
    std::vector<std::byte> raw(size);
    for (size_t i = 0; i < size; ++i)
        raw[i] = std::byte(compressible ? uint8_t((i / 97) % 5) : uint8_t(random()));
    return raw;
}

}  // namespace

TEST(ZstdFrame, ReadsWhatLibzstdReadsOfWholeFrames) {
    for (size_t size : {size_t{0}, size_t{1}, size_t{255}, size_t{256}, size_t{300}, size_t{65791},
                        size_t{70000}, size_t{1} << 20})
        for (bool compressible : {true, false})
            for (int level : {1, 19})
                for (bool checksum : {false, true})
                    for (bool contentSize : {true, false}) {
                        const auto frame = compress(sample(size, compressible, uint32_t(size)), level,
                                                    checksum, contentSize);
                        const std::string what = fmt::format("{} bytes, level {}, checksum {}, size {}",
                                                             size, level, checksum, contentSize);
                        expectAgreesWithLibzstd(frame, what);
                        const ZstdFrame parsed = parseZstdFrame(frame);
                        EXPECT_EQ(parsed.frameSize, frame.size()) << what;
                        EXPECT_EQ(parsed.sizeDeclared, contentSize) << what;
                        if (contentSize) {
                            EXPECT_EQ(parsed.contentSize, size) << what;
                        }
                    }
}

TEST(ZstdFrame, TruncatedAndAppendedFramesDoNotFillTheBytes) {
    const auto frame = compress(sample(5000, false, 3), 3, true, true);
    for (size_t n = 1; n < frame.size(); ++n) {
        const std::vector<std::byte> cut(frame.begin(), frame.begin() + std::ptrdiff_t(n));
        expectAgreesWithLibzstd(cut, fmt::format("the first {} bytes", n));
        EXPECT_NE(parseZstdFrame(cut).frameSize, n) << n;
    }
    auto longer = frame;
    longer.push_back(std::byte{0});
    EXPECT_EQ(parseZstdFrame(longer).frameSize, frame.size());
}

TEST(ZstdFrame, CorruptFramesAgreeWithLibzstdOrAreRefused) {
    const auto frame = compress(sample(20000, true, 5), 5, false, true);
    std::mt19937 random(11);
    for (int trial = 0; trial < 2000; ++trial) {
        auto bytes = frame;
        for (int k = 0; k < 1 + trial % 3; ++k)
            bytes[random() % bytes.size()] ^= std::byte(uint8_t(1u << (random() % 8)));
        expectAgreesWithLibzstd(bytes, fmt::format("trial {}", trial));
    }
    const std::vector<std::byte> skippable = {std::byte{0x50}, std::byte{0x2A}, std::byte{0x4D},
                                              std::byte{0x18}, std::byte{0},    std::byte{0},
                                              std::byte{0},    std::byte{0}};
    EXPECT_FALSE(parseZstdFrame(skippable).valid) << "a chunk holds a standard frame";
}

TEST(ZstdFrame, LegacyFramesAreNotStandardOnes) {
    // A standard frame with the magic number of zstd 0.7's format: libzstd still reads its
    // header, both readers refuse it.
    std::vector<std::byte> legacy = compress(sample(3088, true, 1), 3, true, true);
    ASSERT_TRUE(isStandardZstdFrame(legacy));
    legacy[0] = std::byte{0x27};
    EXPECT_FALSE(isStandardZstdFrame(legacy));
    EXPECT_FALSE(parseZstdFrame(legacy).valid);
    EXPECT_FALSE(isStandardZstdFrame(std::vector<std::byte>(3)));
}
