#include "import/ObservationStore.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

namespace tessera::baker {
namespace fs = std::filesystem;
namespace {

constexpr size_t kObservationBytes = 8 + 5 * 8 + 4;  // id, world xyz, pixel xy, views
constexpr size_t kPointBytes = 8 + 3 * 8;        // id, position xyz

std::string tempFolder() {
    std::error_code ec;
    const fs::path dir = fs::temp_directory_path(ec);
    return ec ? std::string("/tmp") : dir.string();
}

// An unnamed file in the temporary folder: nothing is left behind, however the process ends.
Result<int> createTempFile(const char* what) {
    const std::string dir = tempFolder();
    int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd < 0) {
        std::string name = dir + "/tessera-XXXXXX";
        fd = ::mkstemp(name.data());
        if (fd >= 0) ::unlink(name.c_str());
    }
    if (fd < 0)
        return makeError("{}: cannot create a temporary file for {}: {} (set TMPDIR to a writable folder)", dir,
                         what, std::strerror(errno));
    return fd;
}

Status writeAll(int fd, const std::byte* data, size_t size, uint64_t offset, const char* what) {
    while (size > 0) {
        const ssize_t n = ::pwrite(fd, data, size, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            return makeError("{}: cannot write the temporary file of {}: {}", tempFolder(), what,
                             std::strerror(errno));
        data += n, size -= static_cast<size_t>(n), offset += static_cast<uint64_t>(n);
    }
    return {};
}

Status readAll(int fd, std::byte* data, size_t size, uint64_t offset, const char* what) {
    while (size > 0) {
        const ssize_t n = ::pread(fd, data, size, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            return makeError("{}: cannot read the temporary file of {} back: {}", tempFolder(), what,
                             n < 0 ? std::strerror(errno) : "truncated");
        data += n, size -= static_cast<size_t>(n), offset += static_cast<uint64_t>(n);
    }
    return {};
}

template <class T>
void put(std::byte*& out, T value) {
    std::memcpy(out, &value, sizeof(T));
    out += sizeof(T);
}

template <class T>
T get(const std::byte*& in) {
    T value;
    std::memcpy(&value, in, sizeof(T));
    in += sizeof(T);
    return value;
}

}  // namespace

// ---- ObservationStore ----

Result<std::shared_ptr<ObservationStore>> ObservationStore::create() {
    TESSERA_TRY(int fd, createTempFile("the point observations"));
    return std::shared_ptr<ObservationStore>(new ObservationStore(fd));
}

ObservationStore::~ObservationStore() {
    if (m_fd >= 0) ::close(m_fd);
}

size_t ObservationStore::addRecord() {
    m_records.emplace_back();
    return m_records.size() - 1;
}

Status ObservationStore::append(size_t record, std::span<const PointObservation> observations) {
    if (observations.empty()) return {};
    std::vector<std::byte> bytes(observations.size() * kObservationBytes);
    std::byte* out = bytes.data();
    for (const PointObservation& o : observations) {
        put(out, o.pointId);
        for (int i = 0; i < 3; ++i) put(out, o.world[i]);
        for (int i = 0; i < 2; ++i) put(out, o.pixel[i]);
        put(out, o.views);
    }
    TESSERA_CHECK(writeAll(m_fd, bytes.data(), bytes.size(), m_end, "the point observations"));
    m_records[record].push_back({m_end, observations.size()});
    m_end += bytes.size();
    return {};
}

uint64_t ObservationStore::count(size_t record) const {
    uint64_t n = 0;
    for (const Run& r : m_records[record]) n += r.count;
    return n;
}

Result<std::vector<PointObservation>> ObservationStore::read(size_t record) const {
    std::vector<PointObservation> out;
    out.reserve(count(record));
    std::vector<std::byte> bytes;
    for (const Run& run : m_records[record]) {
        bytes.resize(run.count * kObservationBytes);
        TESSERA_CHECK(readAll(m_fd, bytes.data(), bytes.size(), run.offset, "the point observations"));
        const std::byte* in = bytes.data();
        for (uint64_t k = 0; k < run.count; ++k) {
            PointObservation& o = out.emplace_back();
            o.pointId = get<uint64_t>(in);
            for (int i = 0; i < 3; ++i) o.world[i] = get<double>(in);
            for (int i = 0; i < 2; ++i) o.pixel[i] = get<double>(in);
            o.views = get<uint32_t>(in);
        }
    }
    return out;
}

// ---- PointTable ----

Result<PointTable> PointTable::create() {
    TESSERA_TRY(int fd, createTempFile("the point positions"));
    PointTable table;
    table.m_fd = fd;
    return table;
}

PointTable::PointTable(PointTable&& other) noexcept { *this = std::move(other); }

PointTable& PointTable::operator=(PointTable&& other) noexcept {
    if (this != &other) {
        std::swap(m_fd, other.m_fd);
        std::swap(m_buffer, other.m_buffer);
        std::swap(m_count, other.m_count);
        std::swap(m_last, other.m_last);
        std::swap(m_sorted, other.m_sorted);
        std::swap(m_map, other.m_map);
        std::swap(m_mapBytes, other.m_mapBytes);
    }
    return *this;
}

PointTable::~PointTable() {
    if (m_map != nullptr) ::munmap(const_cast<std::byte*>(m_map), m_mapBytes);
    if (m_fd >= 0) ::close(m_fd);
}

Status PointTable::flush() {
    const uint64_t written = m_count * kPointBytes - m_buffer.size();
    TESSERA_CHECK(writeAll(m_fd, m_buffer.data(), m_buffer.size(), written, "the point positions"));
    m_buffer.clear();
    return {};
}

Status PointTable::add(uint64_t id, const Eigen::Vector3d& position) {
    if (m_count > 0 && id <= m_last) {
        if (id == m_last) return makeError("duplicate POINT3D_ID {}", id);
        m_sorted = false;  // sorted (and checked for repeats) in finish()
    }
    m_last = m_count > 0 ? std::max(m_last, id) : id;
    const size_t at = m_buffer.size();
    m_buffer.resize(at + kPointBytes);
    std::byte* out = m_buffer.data() + at;
    put(out, id);
    for (int i = 0; i < 3; ++i) put(out, position[i]);
    ++m_count;
    if (m_buffer.size() >= (size_t{1} << 20)) return flush();
    return {};
}

Status PointTable::finish(const fs::path& file) {
    TESSERA_CHECK(flush());
    m_mapBytes = m_count * kPointBytes;
    if (!m_sorted) {
        // Ids out of order: sorted once in memory (a model written by another tool).
        std::vector<std::byte> bytes(m_mapBytes);
        TESSERA_CHECK(readAll(m_fd, bytes.data(), bytes.size(), 0, "the point positions"));
        std::vector<std::pair<uint64_t, size_t>> order(m_count);
        for (size_t k = 0; k < m_count; ++k) {
            const std::byte* in = bytes.data() + k * kPointBytes;
            order[k] = {get<uint64_t>(in), k};
        }
        std::sort(order.begin(), order.end());
        for (size_t k = 1; k < order.size(); ++k)
            if (order[k].first == order[k - 1].first)
                return makeError("{}: duplicate POINT3D_ID {}", file.string(), order[k].first);
        std::vector<std::byte> sorted(m_mapBytes);
        for (size_t k = 0; k < m_count; ++k)
            std::memcpy(sorted.data() + k * kPointBytes, bytes.data() + order[k].second * kPointBytes, kPointBytes);
        TESSERA_CHECK(writeAll(m_fd, sorted.data(), sorted.size(), 0, "the point positions"));
        m_sorted = true;
    }
    if (m_mapBytes == 0) return {};
    void* map = ::mmap(nullptr, m_mapBytes, PROT_READ, MAP_SHARED, m_fd, 0);
    if (map == MAP_FAILED)
        return makeError("{}: cannot map the temporary file of the point positions: {}", tempFolder(),
                         std::strerror(errno));
    m_map = static_cast<const std::byte*>(map);
    return {};
}

uint64_t PointTable::idAt(size_t index) const {
    uint64_t id;
    std::memcpy(&id, m_map + index * kPointBytes, sizeof(id));
    return id;
}

Eigen::Vector3d PointTable::positionAt(size_t index) const {
    const std::byte* in = m_map + index * kPointBytes + 8;
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) p[i] = get<double>(in);
    return p;
}

std::optional<size_t> PointTable::find(uint64_t id) const {
    size_t lo = 0, hi = m_count;
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (idAt(mid) < id) lo = mid + 1;
        else hi = mid;
    }
    if (lo < m_count && idAt(lo) == id) return lo;
    return std::nullopt;
}

void PointTable::dropPages() const {
    if (m_map != nullptr) ::madvise(const_cast<std::byte*>(m_map), m_mapBytes, MADV_DONTNEED);
}

}  // namespace tessera::baker
