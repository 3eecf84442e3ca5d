#include "import/DenseVisibility.h"

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "import/CaptureImport.h"
#include "import/DensePoints.h"
#include "import/ObservationStore.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::baker {

namespace {

// Points are read a chunk at a time and each chunk is projected into every view of the
// batch in parallel (one task per view: a view's grid has one writer).
constexpr size_t kChunkPoints = size_t{1} << 16;
constexpr size_t kBytesPerCell = 4 + 4 + 2 + 3;  // ViewGrid's four grids

struct Chunk {
    uint64_t first = 0;  // index of its first point in the cloud
    std::vector<Eigen::Vector3d> positions;
    std::vector<std::array<uint8_t, 3>> rgb;
    std::vector<uint32_t> listOffsets{0};  // point k lists lists[listOffsets[k], listOffsets[k+1])
    std::vector<uint32_t> lists;

    size_t size() const { return positions.size(); }
    bool listsView(size_t k, uint32_t modelIndex) const {
        return std::find(lists.begin() + listOffsets[k], lists.begin() + listOffsets[k + 1], modelIndex) !=
               lists.begin() + listOffsets[k + 1];
    }
    uint32_t listed(size_t k) const { return listOffsets[k + 1] - listOffsets[k]; }
};

// One view's cells: the nearest point's depth and the nearest listed point's (then those
// over the 3x3 cells around), the front points (then their sum over the 3x3 cells), and the
// photo's mean colour.
struct ViewGrid {
    cv::Mat nearest;        // CV_32F
    cv::Mat nearestListed;  // CV_32F, of the points the view lists
    cv::Mat front;          // CV_16U
    cv::Mat colour;         // CV_8UC3 BGR

    cv::Point cellOf(const Eigen::Vector2d& pixel, int cellSize) const {
        return {std::min(static_cast<int>(pixel.x()) / cellSize, nearest.cols - 1),
                std::min(static_cast<int>(pixel.y()) / cellSize, nearest.rows - 1)};
    }
};

// Each cell takes the smallest value of itself and its 8 neighbours (the image border adds
// nothing).
void nearestAround(cv::Mat& depth) {
    cv::erode(depth, depth, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
              cv::Scalar::all(std::numeric_limits<float>::infinity()));
}

cv::Size cellsOf(const InputView& view, int cellSize) {
    return {(view.camera.width() + cellSize - 1) / cellSize, (view.camera.height() + cellSize - 1) / cellSize};
}

Status readChunk(DensePointReader& reader, Chunk& chunk, uint64_t& next, bool withLists) {
    chunk.first = next;
    chunk.positions.clear();
    chunk.rgb.clear();
    chunk.listOffsets.assign(1, 0);
    chunk.lists.clear();
    DensePoint point;
    while (chunk.size() < kChunkPoints) {
        TESSERA_TRY(const bool more, reader.next(point));
        if (!more) break;
        chunk.positions.push_back(point.position);
        chunk.rgb.push_back(point.rgb);
        if (withLists) chunk.lists.insert(chunk.lists.end(), point.visibleIn.begin(), point.visibleIn.end());
        chunk.listOffsets.push_back(static_cast<uint32_t>(chunk.lists.size()));
        ++next;
    }
    reader.dropPages();
    return {};
}

// Calls visit(chunk) for every chunk of the cloud, in order.
template <class Visit>
Status forEachChunk(const std::filesystem::path& ply, bool withLists, Visit visit) {
    TESSERA_TRY(DensePointReader reader, DensePointReader::open(ply));
    Chunk chunk;
    uint64_t next = 0;
    while (true) {
        TESSERA_CHECK(readChunk(reader, chunk, next, withLists));
        if (chunk.size() == 0) return {};
        TESSERA_CHECK(visit(chunk));
    }
}

// The dense cloud's colours, and one observed flag per point: false (and logged) when the
// cloud has no colours, so that no view gains points.
Result<bool> hasDenseColours(const std::filesystem::path& ply, const std::vector<bool>& observed) {
    TESSERA_TRY(const DensePointReader probe, DensePointReader::open(ply));
    if (!probe.hasColour()) {
        logInfo("import: {} has no uchar red, green and blue: dense points stay in the views their .vis lists",
                ply.string());
        return false;
    }
    if (observed.size() != probe.size())
        return makeError("dense visibility: {} flags for the {} points of {}", observed.size(), probe.size(),
                         ply.string());
    return true;
}

// Batches [begin, end) of views whose grids fit the budget, in view order.
std::vector<std::pair<size_t, size_t>> gridBatches(const Capture& capture, int cellSize, uint64_t memoryBudget) {
    std::vector<std::pair<size_t, size_t>> batches;
    for (size_t begin = 0; begin < capture.views.size();) {
        size_t end = begin, bytes = 0;
        while (end < capture.views.size() &&
               (end == begin || bytes + kBytesPerCell * cellsOf(capture.views[end], cellSize).area() <= memoryBudget))
            bytes += kBytesPerCell * cellsOf(capture.views[end++], cellSize).area();
        batches.push_back({begin, end});
        begin = end;
    }
    return batches;
}

// The empty grids of views [begin, begin + count), with each view's image at cell size.
Status makeGrids(const Capture& capture, size_t begin, int cellSize, std::vector<ViewGrid>& grids) {
    const size_t count = grids.size();
    std::vector<Status> failures(count);
    tbb::parallel_for(size_t{0}, count, [&](size_t b) {
        const InputView& view = capture.views[begin + b];
        ViewGrid& g = grids[b];
        const cv::Size size = cellsOf(view, cellSize);
        g.nearest.create(size, CV_32F);
        g.nearest.setTo(std::numeric_limits<float>::infinity());
        g.nearestListed = g.nearest.clone();
        g.front = cv::Mat::zeros(size, CV_16U);
        cv::Mat image = view.image;
        if (image.empty()) {
            auto loaded = loadImage(view);
            if (!loaded) {
                failures[b] = loaded.error();
                return;
            }
            image = std::move(*loaded);
        }
        cv::resize(image, g.colour, size, 0, 0, cv::INTER_AREA);
    });
    for (const Status& s : failures) TESSERA_CHECK(s);
    return {};
}

// The three passes over the cloud for one batch of views: the points each of them gains,
// appended to the observation file.
Status extendBatch(const std::filesystem::path& ply, const Capture& capture, ObservationStore& store,
                   uint64_t firstId, std::vector<bool>& observed, const DenseVisibilityOptions& options,
                   size_t begin, std::vector<ViewGrid>& grids, DenseVisibilityReport& report, Progress& progress) {
    const size_t count = grids.size();
    const int cellSize = options.cellSize;
    const auto tolerance = static_cast<float>(1 + options.depthTolerance);
    const double colourTolerance = options.colourTolerance * 255.0 * 3.0;  // sum over B, G, R

    // visit(b, k, depth, pixel, cell) for every point k of the chunk that lands in view
    // begin + b of the batch; one task per view.
    auto project = [&](const Chunk& chunk, auto visit) {
        tbb::parallel_for(size_t{0}, count, [&](size_t b) {
            const ibr::Camera& camera = capture.views[begin + b].camera;
            for (size_t k = 0; k < chunk.size(); ++k) {
                auto q = camera.project(chunk.positions[k]);
                if (!q || !camera.inImage(*q)) continue;
                visit(b, k, static_cast<float>(camera.depthOf(chunk.positions[k])), *q,
                      grids[b].cellOf(*q, cellSize));
            }
        });
    };
    auto isFront = [&](size_t b, float depth, cv::Point cell) {
        return depth <= tolerance * grids[b].nearest.at<float>(cell);
    };

    // Pass 1: the nearest point of every cell, and the nearest the view lists.
    TESSERA_CHECK(forEachChunk(ply, true, [&](const Chunk& chunk) -> Status {
        project(chunk, [&](size_t b, size_t k, float depth, const Eigen::Vector2d&, cv::Point cell) {
            float& n = grids[b].nearest.at<float>(cell);
            n = std::min(n, depth);
            if (chunk.listsView(k, capture.views[begin + b].modelIndex)) {
                float& l = grids[b].nearestListed.at<float>(cell);
                l = std::min(l, depth);
            }
        });
        return {};
    }));
    for (ViewGrid& g : grids) {
        nearestAround(g.nearest);
        nearestAround(g.nearestListed);
    }
    progress.advance();

    // Pass 2: the front points of every cell.
    TESSERA_CHECK(forEachChunk(ply, false, [&](const Chunk& chunk) -> Status {
        project(chunk, [&](size_t b, size_t, float depth, const Eigen::Vector2d&, cv::Point cell) {
            uint16_t& f = grids[b].front.at<uint16_t>(cell);
            if (isFront(b, depth, cell) && f < std::numeric_limits<uint16_t>::max()) ++f;
        });
        return {};
    }));
    // The sum over the 3x3 cells around, saturated at the type's maximum.
    for (ViewGrid& g : grids)
        cv::boxFilter(g.front, g.front, -1, cv::Size(3, 3), cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    progress.advance();

    // Pass 3: the points each view adds, appended chunk by chunk in view order.
    std::vector<std::vector<PointObservation>> added(count);
    const Status appended = forEachChunk(ply, true, [&](const Chunk& chunk) -> Status {
        for (auto& a : added) a.clear();
        project(chunk, [&](size_t b, size_t k, float depth, const Eigen::Vector2d& q, cv::Point cell) {
            const ViewGrid& g = grids[b];
            if (!isFront(b, depth, cell) || g.front.at<uint16_t>(cell) < options.minSupport ||
                chunk.listsView(k, capture.views[begin + b].modelIndex))
                return;
            // What the view's stereo saw there already, the point only repeats.
            if (depth * tolerance >= g.nearestListed.at<float>(cell)) return;
            const cv::Vec3b& c = g.colour.at<cv::Vec3b>(cell);
            const auto& rgb = chunk.rgb[k];
            const int difference = std::abs(c[0] - rgb[2]) + std::abs(c[1] - rgb[1]) + std::abs(c[2] - rgb[0]);
            if (difference > colourTolerance) return;
            added[b].push_back(PointObservation{firstId + chunk.first + k, chunk.positions[k], q, chunk.listed(k)});
        });
        for (size_t b = 0; b < count; ++b) {
            if (added[b].empty()) continue;
            TESSERA_CHECK(store.append(capture.views[begin + b].observationRecord, added[b]));
            report.added += added[b].size();
            for (const PointObservation& o : added[b]) {
                const uint64_t index = o.pointId - firstId;
                if (!observed[index]) observed[index] = true, ++report.newPoints;
            }
        }
        return {};
    });
    TESSERA_CHECK(appended);
    progress.advance();
    return {};
}

}  // namespace

Result<DenseVisibilityReport> extendDenseVisibility(const std::filesystem::path& ply, const Capture& capture,
                                                    ObservationStore& store, uint64_t firstId,
                                                    std::vector<bool>& observed,
                                                    const DenseVisibilityOptions& options) {
    DenseVisibilityReport report;
    if (!options.enabled || capture.views.empty()) return report;
    if (options.cellSize < 1 || options.minSupport < 1 || !(options.depthTolerance >= 0) ||
        !(options.colourTolerance >= 0))
        return makeError("dense visibility: cell size and support must be positive, tolerances not negative");
    TESSERA_TRY(const bool coloured, hasDenseColours(ply, observed));
    if (!coloured) return report;

    const auto batches = gridBatches(capture, options.cellSize, options.memoryBudget);
    Progress progress("dense visibility", 3 * batches.size(), "passes");
    for (const auto& batch : batches) {
        std::vector<ViewGrid> grids(batch.second - batch.first);
        TESSERA_CHECK(makeGrids(capture, batch.first, options.cellSize, grids));
        TESSERA_CHECK(extendBatch(ply, capture, store, firstId, observed, options, batch.first, grids, report,
                                  progress));
    }
    return report;
}

}  // namespace tessera::baker
