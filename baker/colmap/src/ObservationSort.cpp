#include "colmap/ObservationSort.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

// A record on disk: image index (uint32), x, y (double), point id (uint64), packed.
constexpr size_t kRecordBytes = 4 + 8 + 8 + 8;
// The scatter's buffers, all buckets together, and the bounds of one bucket's.
constexpr size_t kScatterBytes = size_t{8} << 20;
constexpr size_t kMinBufferRecords = 512, kMaxBufferRecords = (size_t{1} << 20) / kRecordBytes;
// Records read back per block.
constexpr size_t kBlockRecords = (size_t{4} << 20) / kRecordBytes;

void encode(const ObservationRecord& r, std::byte* out) {
    std::memcpy(out, &r.image, 4);
    std::memcpy(out + 4, r.xy.data(), 8);
    std::memcpy(out + 12, r.xy.data() + 1, 8);
    std::memcpy(out + 20, &r.point3DId, 8);
}

ObservationRecord decode(const std::byte* in) {
    ObservationRecord r;
    std::memcpy(&r.image, in, 4);
    std::memcpy(r.xy.data(), in + 4, 8);
    std::memcpy(r.xy.data() + 1, in + 12, 8);
    std::memcpy(&r.point3DId, in + 20, 8);
    return r;
}

uint32_t imageOf(const std::byte* in) {
    uint32_t image;
    std::memcpy(&image, in, 4);
    return image;
}

}  // namespace

Result<ObservationSort> ObservationSort::create(size_t images, const fs::path& folder,
                                                std::string what, uint64_t bucketBytes) {
    TESSERA_TRY(SpillFile records, SpillFile::create(folder, what));
    return ObservationSort(std::move(records), images, folder, std::move(what),
                           std::max<uint64_t>(1, bucketBytes / kRecordBytes));
}

ObservationSort::ObservationSort(SpillFile records, size_t images, fs::path folder,
                                 std::string what, uint64_t bucketRecords)
    : m_records(std::move(records)),
      m_folder(std::move(folder)),
      m_what(std::move(what)),
      m_counts(images, 0),
      m_bucketRecords(bucketRecords) {}

Status ObservationSort::add(const ObservationRecord& record) {
    std::byte bytes[kRecordBytes];
    encode(record, bytes);
    TESSERA_CHECK(m_records.append(std::span<const std::byte>(bytes, kRecordBytes)));
    ++m_counts[record.image];
    ++m_total;
    return {};
}

// Consecutive images up to m_bucketRecords records a bucket; an image with more is one alone.
std::vector<ObservationSort::Bucket> ObservationSort::makeBuckets() const {
    std::vector<Bucket> buckets;
    Bucket bucket;
    for (size_t i = 0; i < m_counts.size(); ++i) {
        if (bucket.endImage > bucket.firstImage && bucket.records + m_counts[i] > m_bucketRecords) {
            buckets.push_back(bucket);
            bucket = Bucket{i, i, bucket.firstRecord + bucket.records, 0};
        }
        bucket.endImage = i + 1;
        bucket.records += m_counts[i];
    }
    if (bucket.endImage > bucket.firstImage) buckets.push_back(bucket);
    return buckets;
}

// Writes each record into its bucket's range of a new file, keeping their order within
// each bucket. With one bucket the records file is already that file.
Result<SpillFile> ObservationSort::scatter(const std::vector<Bucket>& buckets) {
    if (buckets.size() <= 1) return std::move(m_records);
    TESSERA_TRY(SpillFile sorted, SpillFile::create(m_folder, m_what));
    std::vector<uint32_t> bucketOf(m_counts.size());
    for (size_t b = 0; b < buckets.size(); ++b)
        std::fill(bucketOf.begin() + static_cast<std::ptrdiff_t>(buckets[b].firstImage),
                  bucketOf.begin() + static_cast<std::ptrdiff_t>(buckets[b].endImage),
                  static_cast<uint32_t>(b));
    const size_t capacity = std::clamp(kScatterBytes / kRecordBytes / buckets.size(),
                                       kMinBufferRecords, kMaxBufferRecords) *
                            kRecordBytes;
    std::vector<std::vector<std::byte>> buffers(buckets.size());
    std::vector<uint64_t> filled(buckets.size(), 0);  // records written, per bucket
    auto flush = [&](size_t b) -> Status {
        const uint64_t offset = (buckets[b].firstRecord + filled[b]) * kRecordBytes;
        TESSERA_CHECK(sorted.writeAt(offset, buffers[b]));
        filled[b] += buffers[b].size() / kRecordBytes;
        buffers[b].clear();
        return {};
    };
    std::vector<std::byte> block;
    for (uint64_t done = 0; done < m_total;) {
        const size_t n = static_cast<size_t>(std::min<uint64_t>(kBlockRecords, m_total - done));
        block.resize(n * kRecordBytes);
        TESSERA_CHECK(m_records.readAt(done * kRecordBytes, block));
        for (size_t k = 0; k < n; ++k) {
            const std::byte* record = block.data() + k * kRecordBytes;
            const uint32_t b = bucketOf[imageOf(record)];
            if (buffers[b].empty()) buffers[b].reserve(capacity);
            buffers[b].insert(buffers[b].end(), record, record + kRecordBytes);
            if (buffers[b].size() >= capacity) TESSERA_CHECK(flush(b));
        }
        done += n;
    }
    for (size_t b = 0; b < buckets.size(); ++b)
        if (!buffers[b].empty()) TESSERA_CHECK(flush(b));
    SpillFile consumed = std::move(m_records);  // its space is freed here
    return sorted;
}

// One bucket back in image order: a lone image's records stream through in blocks (they are
// in order already); several images' are counting-sorted in memory.
Status ObservationSort::readBucket(SpillFile& sorted, const Bucket& bucket, const Sink& sink) {
    const bool alone = bucket.endImage - bucket.firstImage == 1;
    std::vector<ObservationRecord> records;
    std::vector<uint64_t> cursor;  // next place of each image's records in `records`
    if (!alone) {
        records.resize(static_cast<size_t>(bucket.records));
        uint64_t start = 0;
        for (size_t i = bucket.firstImage; i < bucket.endImage; ++i) {
            cursor.push_back(start);
            start += m_counts[i];
        }
    }
    std::vector<std::byte> block;
    std::vector<ObservationRecord> chunk;
    for (uint64_t done = 0; done < bucket.records;) {
        const size_t n =
            static_cast<size_t>(std::min<uint64_t>(kBlockRecords, bucket.records - done));
        block.resize(n * kRecordBytes);
        TESSERA_CHECK(sorted.readAt((bucket.firstRecord + done) * kRecordBytes, block));
        chunk.resize(alone ? n : 0);
        for (size_t k = 0; k < n; ++k) {
            const ObservationRecord r = decode(block.data() + k * kRecordBytes);
            if (alone)
                chunk[k] = r;
            else
                records[static_cast<size_t>(cursor[r.image - bucket.firstImage]++)] = r;
        }
        if (alone) TESSERA_CHECK(sink(bucket.firstImage, chunk));
        done += n;
    }
    if (alone) return {};
    const ObservationRecord* next = records.data();
    for (size_t i = bucket.firstImage; i < bucket.endImage; ++i) {
        const size_t n = static_cast<size_t>(m_counts[i]);
        if (n > 0) TESSERA_CHECK(sink(i, std::span(next, n)));
        next += n;
    }
    return {};
}

Status ObservationSort::finish(const Sink& sink) {
    const std::vector<Bucket> buckets = makeBuckets();
    TESSERA_TRY(SpillFile sorted, scatter(buckets));
    for (const Bucket& bucket : buckets) TESSERA_CHECK(readBucket(sorted, bucket, sink));
    return {};
}

}  // namespace tessera::colmap
