#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "tessera/core/ByteReader.h"
#include "tessera/core/ByteWriter.h"

using namespace tessera;

TEST(ByteReader, ReadsWhatTheWriterWrote) {
    ByteWriter w;
    w.write<uint32_t>(0xDEADBEEF);
    w.write<double>(1.5);
    w.write<uint8_t>(7);
    auto bytes = w.take();
    ByteReader r(bytes, "buffer");
    EXPECT_EQ(*r.read<uint32_t>(), 0xDEADBEEFu);
    EXPECT_EQ(*r.read<double>(), 1.5);
    EXPECT_EQ(*r.read<uint8_t>(), 7);
    EXPECT_TRUE(r.atEnd());
}

TEST(ByteReader, TruncationIsAnErrorNotARead) {
    std::array<std::byte, 3> bytes{};
    ByteReader r(bytes, "tiny");
    auto value = r.read<uint32_t>();
    ASSERT_FALSE(value.ok());
    EXPECT_NE(value.error().message.find("tiny"), std::string::npos);
    EXPECT_NE(value.error().message.find("truncated"), std::string::npos);
    EXPECT_FALSE(r.take(4).ok());
    EXPECT_TRUE(r.take(3).ok());
    EXPECT_FALSE(r.skip(1).ok());
}

TEST(ByteReader, HugeTakeDoesNotWrap) {
    std::array<std::byte, 16> bytes{};
    ByteReader r(bytes, "buf");
    ASSERT_TRUE(r.skip(8).ok());
    EXPECT_FALSE(r.take(std::numeric_limits<size_t>::max()).ok());
    EXPECT_FALSE(r.take(std::numeric_limits<size_t>::max() - 4).ok());
}

TEST(OverflowSafe, RangeInside) {
    constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
    EXPECT_TRUE(rangeInside(0, 10, 10));
    EXPECT_FALSE(rangeInside(1, 10, 10));
    EXPECT_FALSE(rangeInside(kMax, 2, 10));
    EXPECT_FALSE(rangeInside(5, kMax, 10));
    uint64_t out = 0;
    EXPECT_TRUE(mulOverflows(kMax / 2, 3, out));
    EXPECT_FALSE(mulOverflows(1000, 1000, out));
    EXPECT_EQ(out, 1000000u);
    EXPECT_TRUE(addOverflows(kMax, 1, out));
}

// The name may be a temporary (a path's string()): the reader keeps its own copy, so the
// truncation error after the temporary is gone still names the input.
TEST(ByteReader, NameOutlivesATemporaryArgument) {
    std::array<std::byte, 2> bytes{};
    ByteReader r(bytes, std::string("/a/long/path/that/does/not/fit/small/strings/points.ply.vis"));
    const std::string filler(200, 'x');  // reuses the heap if the name were a dangling view
    EXPECT_EQ(filler.size(), 200u);
    auto value = r.read<uint64_t>();
    ASSERT_FALSE(value.ok());
    EXPECT_NE(value.error().message.find("points.ply.vis"), std::string::npos)
        << value.error().message;
}
