#include "tessera/frame/ViewChooser.h"

#include <algorithm>
#include <span>

#include "tessera/ibr/LayerCount.h"

namespace tessera::frame {
namespace {

// How many of the nearest views the coverage choice picks from, per view drawn.
constexpr int kCoverageCandidatesPerView = 3;

bool sameCamera(const ibr::Camera& a, const ibr::Camera& b) {
    const auto &ka = a.intrinsics(), &kb = b.intrinsics();
    return ka.fx == kb.fx && ka.fy == kb.fy && ka.cx == kb.cx && ka.cy == kb.cy &&
           ka.width == kb.width && ka.height == kb.height && a.rotation() == b.rotation() &&
           a.translation() == b.translation();
}

}  // namespace

ViewChooser::ViewChooser(const format::PackageReader& reader, std::vector<ibr::Camera> cameras,
                         double coverageWeight)
    : m_reader(&reader), m_cameras(std::move(cameras)), m_coverageWeight(coverageWeight) {
    std::vector<ibr::ViewPose> poses;
    for (const ibr::Camera& c : m_cameras) poses.push_back(ibr::ViewPose::of(c));
    m_index = ibr::ViewIndex(poses);
    m_spacing = m_index.medianSpacing();
    m_footprints.resize(m_cameras.size());
    m_cellsStamp.resize(m_cameras.size(), 0);
    m_coverageCells.resize(m_cameras.size());
}

int ViewChooser::defaultLayerCount() const { return ibr::defaultLayerCount(m_index); }

ibr::ViewSelectionOptions ViewChooser::selectionOptions(int count) const {
    ibr::ViewSelectionOptions options;
    options.count = count;
    options.distanceScale = m_spacing;
    return options;
}

const ibr::ViewFootprint& ViewChooser::footprint(int view) const {
    auto& cached = m_footprints[size_t(view)];
    if (cached) return *cached;
    cached = ibr::viewFootprint(m_cameras[size_t(view)], {}, {});  // covers nothing
    // A view whose records do not decode is reported by the loader; here it covers nothing.
    auto records = m_reader->superpixels(uint32_t(view));
    if (!records) return *cached;
    std::vector<Eigen::Vector2f> centres;
    std::vector<float> depths;
    for (const auto& sp : *records) {
        if (sp.flags & format::kSuperpixelNoDepth) continue;
        centres.emplace_back(0.5f * float(sp.x0 + sp.x1), 0.5f * float(sp.y0 + sp.y1));
        depths.push_back(sp.fplanDepth);
    }
    *cached = ibr::viewFootprint(m_cameras[size_t(view)], centres, depths);
    return *cached;
}

const std::vector<char>& ViewChooser::coverageCells(const ibr::Camera& camera, int view) const {
    if (m_coverageStamp == 0 || !sameCamera(camera, m_coverageCamera)) {
        m_coverageCamera = camera;
        ++m_coverageStamp;
    }
    auto& cells = m_coverageCells[size_t(view)];
    if (m_cellsStamp[size_t(view)] != m_coverageStamp) {
        ibr::coveredCells(camera, m_cameras[size_t(view)], footprint(view), ibr::CoverageOptions{},
                          cells);
        m_cellsStamp[size_t(view)] = m_coverageStamp;
    }
    return cells;
}

std::vector<int> ViewChooser::pickCovering(const ibr::Camera& camera,
                                           const std::vector<int>& candidates, int count) const {
    if (!(m_coverageWeight > 0) || int(candidates.size()) <= count) {
        std::vector<int> out(candidates.begin(),
                             candidates.begin() + std::min<ptrdiff_t>(ptrdiff_t(candidates.size()), count));
        return out;
    }
    ibr::CoverageOptions coverage;
    coverage.weight = m_coverageWeight;
    const ibr::ViewPose novel = ibr::ViewPose::of(camera);
    const ibr::ViewSelectionOptions options = selectionOptions(count);
    std::vector<double> scores;
    std::vector<std::span<const char>> cells;
    for (int v : candidates) {
        scores.push_back(ibr::viewScore(novel, m_index.pose(v), options));
        cells.push_back(coverageCells(camera, v));
    }
    std::vector<int> out;
    for (int i : ibr::selectCovering(scores, cells, count, coverage))
        out.push_back(candidates[size_t(i)]);
    return out;
}

std::vector<int> ViewChooser::rank(const ibr::Camera& camera, const std::vector<int>& candidates,
                                   int count) const {
    std::vector<ibr::ViewPose> poses;
    for (int v : candidates) poses.push_back(m_index.pose(v));
    std::vector<int> nearest;
    for (int i : ibr::selectViews(ibr::ViewPose::of(camera), poses,
                                  selectionOptions(count * kCoverageCandidatesPerView)))
        nearest.push_back(candidates[size_t(i)]);
    return pickCovering(camera, nearest, count);
}

std::vector<int> ViewChooser::rankAll(const ibr::Camera& camera, int count,
                                      const std::function<bool(int)>& usable) const {
    return pickCovering(camera,
                        m_index.select(ibr::ViewPose::of(camera),
                                       selectionOptions(count * kCoverageCandidatesPerView), usable),
                        count);
}

}  // namespace tessera::frame
