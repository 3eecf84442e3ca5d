#pragma once
// The capture's point observations out of memory: the import writes each view's
// observations to an unnamed temporary file, and a view's are read back when the view is
// computed, so that a bake or densify of any number of views holds only the observations of
// the views in its working set. Also the model's point positions, sorted by id in a mapped
// temporary file, for the import's one pass over the images.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "import/PointObservation.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

// Records of observations, each a sequence of appended runs, in one temporary file.
// Reads are safe from several threads at once; appends are not.
class ObservationStore {
public:
    static Result<std::shared_ptr<ObservationStore>> create();
    ~ObservationStore();
    ObservationStore(const ObservationStore&) = delete;
    ObservationStore& operator=(const ObservationStore&) = delete;

    size_t addRecord();
    Status append(size_t record, std::span<const PointObservation> observations);
    // A record's observations, in the order they were appended.
    Result<std::vector<PointObservation>> read(size_t record) const;
    uint64_t count(size_t record) const;
    uint64_t bytes() const { return m_end; }

private:
    explicit ObservationStore(int fd) : m_fd(fd) {}
    struct Run {
        uint64_t offset = 0, count = 0;
    };
    int m_fd = -1;
    uint64_t m_end = 0;
    std::vector<std::vector<Run>> m_records;
};

// Point id -> position, for ids added in any order (ascending, as COLMAP and our writers
// write them, streams to the file; any other order is sorted in memory once).
class PointTable {
public:
    static Result<PointTable> create();
    PointTable(PointTable&& other) noexcept;
    PointTable& operator=(PointTable&& other) noexcept;
    PointTable(const PointTable&) = delete;
    ~PointTable();

    // A repeated id is refused ("duplicate POINT3D_ID").
    Status add(uint64_t id, const Eigen::Vector3d& position);
    // After the last add: sorts if needed and maps the table. `file` names the points file
    // in errors.
    Status finish(const std::filesystem::path& file);

    size_t size() const { return m_count; }
    std::optional<size_t> find(uint64_t id) const;  // index in id order
    uint64_t idAt(size_t index) const;
    Eigen::Vector3d positionAt(size_t index) const;
    uint64_t maxId() const { return m_count ? idAt(m_count - 1) : 0; }
    // Takes the table's pages read so far out of the resident set (see MappedFile::dropPages).
    void dropPages() const;

private:
    PointTable() = default;
    Status flush();

    int m_fd = -1;
    std::vector<std::byte> m_buffer;
    uint64_t m_count = 0, m_last = 0;
    bool m_sorted = true;
    const std::byte* m_map = nullptr;
    size_t m_mapBytes = 0;
};

}  // namespace tessera::baker
