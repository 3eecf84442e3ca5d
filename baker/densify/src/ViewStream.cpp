#include "ViewStream.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <tuple>

#include "densify/Densify.h"
#include "densify/DepthMapFile.h"
#include "tessera/core/Hash.h"
#include "tessera/core/Progress.h"

namespace tessera::densify {

namespace {

uint64_t bytesOf(const cv::Mat& m) { return m.empty() ? 0 : m.total() * m.elemSize(); }
uint64_t bytesOf(const DepthMap& m) { return bytesOf(m.depth) + bytesOf(m.score); }

uint64_t planeHash(const cv::Mat& plane, uint64_t seed) {
    cv::Mat continuous = plane.isContinuous() ? plane : plane.clone();
    return hash64(std::span(continuous.ptr<const std::byte>(0), continuous.total() * continuous.elemSize()), seed);
}

// What a view's raw depth map is computed from: the options of the sweep, then (ownKey) the
// view's grey image, camera and depth range, then (depthMapKey) its neighbours' own keys. A
// depth map file with another key was made from another capture or with other options.
uint64_t optionsSeed(const DensifyOptions& o) {
    return hash64(
        fmt::format("tessera densify depth v1 max-size {} holdout {} neighbours {} {} {} {} sweep {} {} {} {} {} {} {}",
                    o.maxSize, o.holdout, o.neighbours.count, o.neighbours.minAngleDegrees,
                    o.neighbours.bestAngleDegrees, o.neighbours.maxAngleDegrees, o.sweep.windowRadius,
                    o.sweep.disparityStep, o.sweep.minDepths, o.sweep.maxDepths, o.sweep.bestNeighbours,
                    o.sweep.minScore, o.sweep.minTextureStd));
}

uint64_t ownKey(const StereoView& v, uint64_t seed) {
    const ibr::Intrinsics& k = v.camera.intrinsics();
    const auto q = v.camera.quaternion();
    const auto t = v.camera.translation();
    const std::string text =
        fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}", v.name, v.visIndex, k.width, k.height,
                    k.fx, k.fy, k.cx, k.cy, q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z(), v.minDepth, v.maxDepth,
                    v.scaleToOriginal);
    return planeHash(v.grey, hash64(text, seed));
}

// The first error of a parallel loop, in view order.
Status firstError(std::vector<std::optional<Error>>& errors) {
    for (auto& e : errors)
        if (e) return *e;
    return {};
}

}  // namespace

ViewStream::ViewStream(const baker::Capture& capture, std::vector<StereoView>& views, const DensifyOptions& options,
                       uint64_t budget, size_t blockViews, bool fromFiles)
    : m_capture(capture),
      m_views(views),
      m_options(options),
      m_schedule([&] {
          std::vector<std::vector<size_t>> neighbours;
          for (const StereoView& v : views) neighbours.push_back(v.neighbours);
          return neighbours;
      }()),
      m_budget(budget),
      m_blockViews(std::max<size_t>(1, blockViews)),
      m_fromFiles(fromFiles),
      m_optionsSeed(optionsSeed(options)),
      m_ownKey(views.size()),
      m_raw(views.size()),
      m_filtered(views.size()),
      m_used(views.size()),
      m_rawDone(views.size(), 0),
      m_filteredDone(views.size(), 0) {
    const std::filesystem::path gt = options.capture / "gt" / "depth";
    if (std::filesystem::is_directory(gt)) {
        m_rawTally.emplace(gt);
        m_filteredTally.emplace(gt);
    }
    for (size_t v = 0; v < views.size(); ++v)
        m_report.largestViewBytes = std::max(m_report.largestViewBytes, pixels(v) * (4 + 3 + 8 + 8 + 1));
}

uint64_t ViewStream::pixels(size_t v) const {
    return uint64_t(m_views[v].camera.width()) * uint64_t(m_views[v].camera.height());
}

uint64_t ViewStream::residentBytes(uint64_t* depthMaps) const {
    uint64_t total = 0, maps = 0;
    for (size_t v = 0; v < m_views.size(); ++v) {
        maps += bytesOf(m_raw[v]) + bytesOf(m_filtered[v]);
        total += bytesOf(m_views[v].grey) + bytesOf(m_views[v].colour) + bytesOf(m_used[v]);
    }
    if (depthMaps) *depthMaps = maps;
    return total + maps;
}

void ViewStream::notePeak() {
    uint64_t maps = 0;
    const uint64_t total = residentBytes(&maps);
    m_report.peakBytes = std::max(m_report.peakBytes, total);
    m_report.peakDepthMapBytes = std::max(m_report.peakDepthMapBytes, maps);
}

bool ViewStream::filteredNeeded(size_t u) const { return m_schedule.readersOf(u).back() >= m_next; }

bool ViewStream::rawNeeded(size_t w) const {
    for (size_t u : m_schedule.readersOf(w))
        if (m_filtered[u].depth.empty() && filteredNeeded(u)) return true;
    return false;
}

bool ViewStream::greyNeeded(size_t w) const {
    if (m_fromFiles) return false;  // the maps are read back: a view's image gives its key only
    for (size_t x : m_schedule.readersOf(w))
        if (m_raw[x].depth.empty() && rawNeeded(x)) return true;
    return false;
}

void ViewStream::dropUnneeded() {
    for (size_t v = 0; v < m_views.size(); ++v)
        if (!m_filtered[v].depth.empty() && !filteredNeeded(v)) m_filtered[v] = {};
    for (size_t v = 0; v < m_views.size(); ++v)
        if (!m_raw[v].depth.empty() && !rawNeeded(v)) m_raw[v] = {};
    for (size_t v = 0; v < m_views.size(); ++v) {
        if (!m_views[v].grey.empty() && !greyNeeded(v)) m_views[v].grey = cv::Mat();
        if (!m_views[v].colour.empty() && v < m_next) m_views[v].colour = cv::Mat();
    }
}

void ViewStream::makeRoom(const std::vector<char>& keep, uint64_t incoming) {
    uint64_t resident = residentBytes();
    if (resident + incoming <= m_budget) return;
    // (next use, kind, view): the latest use first; at one use, the cheapest to compute again.
    std::vector<std::tuple<size_t, int, size_t>> candidates;
    for (size_t v = 0; v < m_views.size(); ++v) {
        if (keep[v]) continue;
        const size_t next = m_schedule.nextReader(v, m_next);
        if (!m_views[v].colour.empty()) candidates.emplace_back(v, 3, v);
        if (!m_views[v].grey.empty()) candidates.emplace_back(next, 2, v);
        if (!m_filtered[v].depth.empty()) candidates.emplace_back(next, 1, v);
        if (!m_raw[v].depth.empty()) candidates.emplace_back(next, 0, v);
    }
    std::sort(candidates.begin(), candidates.end(), std::greater<>());
    for (const auto& [next, kind, v] : candidates) {
        if (resident + incoming <= m_budget) break;
        cv::Mat* planes[2] = {nullptr, nullptr};
        switch (kind) {
            case 3: planes[0] = &m_views[v].colour; break;
            case 2: planes[0] = &m_views[v].grey; break;
            case 1: planes[0] = &m_filtered[v].depth, planes[1] = &m_filtered[v].score; break;
            default: planes[0] = &m_raw[v].depth, planes[1] = &m_raw[v].score; break;
        }
        for (cv::Mat* p : planes)
            if (p) {
                resident -= bytesOf(*p);
                *p = cv::Mat();
            }
    }
}

Status ViewStream::loadImages(const std::vector<size_t>& views, bool keepColour) {
    if (views.empty()) return {};
    std::vector<std::optional<Error>> errors(views.size());
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t i) {
        const size_t v = views[i];
        auto image = baker::loadImage(m_capture.views[v]);
        if (!image) {
            errors[i] = image.error();
            return;
        }
        StereoView& sv = m_views[v];
        cv::Mat grey;
        cv::cvtColor(*image, grey, cv::COLOR_BGR2GRAY);
        grey.convertTo(sv.grey, CV_32F, 1.0 / 255);
        if (m_fromFiles || m_options.shard) m_ownKey[v] = ownKey(sv, m_optionsSeed);
        if (keepColour && v >= m_next) sv.colour = std::move(*image);
        if (m_fromFiles) sv.grey = cv::Mat();
    });
    m_report.imageLoads += views.size();
    return firstError(errors);
}

uint64_t ViewStream::depthMapKey(size_t v) const {
    uint64_t key = *m_ownKey[v];
    for (size_t n : m_views[v].neighbours) key = hash64(fmt::format("{:016x} {:016x}", key, *m_ownKey[n]));
    return key;
}

Status ViewStream::computeRaw(const std::vector<size_t>& views) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::optional<Error>> errors(views.size());
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t i) {
        const size_t v = views[i];
        if (m_fromFiles) {
            auto map = readDepthMapFile(depthMapPath(m_options.capture, m_views[v].visIndex), depthMapKey(v),
                                        m_views[v].camera.width(), m_views[v].camera.height());
            if (map) m_raw[v] = std::move(*map);
            else errors[i] = map.error();
        } else {
            m_raw[v] = sweepDepth(m_views, v, m_options.sweep);
        }
    });
    m_report.sweepSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    TESSERA_CHECK(firstError(errors));
    m_report.sweeps += views.size();
    return noteComputed(views, m_raw, m_rawDone, m_rawTally);
}

Status ViewStream::computeFiltered(const std::vector<size_t>& views) {
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t i) {
        m_filtered[views[i]] = filterView(m_views, m_raw, views[i], m_options.consistency);
    });
    return noteComputed(views, m_filtered, m_filteredDone, m_filteredTally);
}

Status ViewStream::noteComputed(const std::vector<size_t>& views, const std::vector<DepthMap>& maps,
                                std::vector<char>& done, std::optional<AccuracyTally>& tally) {
    for (size_t v : views) {
        if (done[v]) {
            ++m_report.recomputed;
            continue;
        }
        done[v] = 1;
        if (tally) TESSERA_CHECK(tally->add(m_views[v], maps[v].depth));
    }
    return {};
}

Status ViewStream::fuseAll(FusionSink& sink) {
    const size_t n = m_views.size();
    Progress progress(m_fromFiles ? "densify: read and fuse depth maps" : "densify: sweep and fuse", n, "views");
    // What fusing views [from, to) needs, and the bytes of it all and of what is missing.
    struct Needs {
        std::vector<size_t> filtered, raw, images;              // all needed
        std::vector<size_t> missingFiltered, missingRaw, load;  // of those, what to compute
        std::vector<char> keep;
        uint64_t total = 0, incoming = 0;
    };
    auto needsOf = [&](size_t from, size_t to) {
        Needs d;
        std::vector<size_t> block;
        for (size_t v = from; v < to; ++v) block.push_back(v);
        d.filtered = m_schedule.readsOfAll(block);
        for (size_t u : d.filtered)
            if (m_filtered[u].depth.empty()) d.missingFiltered.push_back(u);
        d.raw = m_schedule.readsOfAll(d.missingFiltered);
        for (size_t w : d.raw)
            if (m_raw[w].depth.empty()) d.missingRaw.push_back(w);
        d.images = m_schedule.readsOfAll(d.missingRaw);
        d.keep.assign(n, 0);
        for (size_t u : d.filtered) {
            d.keep[u] = 1;
            d.total += 8 * pixels(u) + (u >= from ? pixels(u) : 0);  // map; mask
            if (m_filtered[u].depth.empty()) d.incoming += 8 * pixels(u);
            if (u >= from && m_used[u].empty()) d.incoming += pixels(u);
        }
        for (size_t w : d.raw) {
            d.keep[w] = 1;
            d.total += 8 * pixels(w);
            if (m_raw[w].depth.empty()) d.incoming += 8 * pixels(w);
        }
        for (size_t w : d.images) {
            d.keep[w] = 1;
            d.total += 4 * pixels(w);
            if (m_fromFiles ? !m_ownKey[w] : m_views[w].grey.empty()) d.load.push_back(w);
        }
        for (size_t v = from; v < to; ++v) {
            d.total += 3 * pixels(v);
            if (m_views[v].colour.empty()) d.load.push_back(v);
        }
        std::sort(d.load.begin(), d.load.end());
        d.load.erase(std::unique(d.load.begin(), d.load.end()), d.load.end());
        for (size_t w : d.load) d.incoming += 7 * pixels(w);
        return d;
    };
    while (m_next < n) {
        size_t to = m_next + 1;
        Needs needs = needsOf(m_next, to);
        while (to < n && to - m_next < m_blockViews) {
            Needs more = needsOf(m_next, to + 1);
            if (more.total > m_budget) break;
            needs = std::move(more);
            ++to;
        }
        makeRoom(needs.keep, needs.incoming);
        TESSERA_CHECK(loadImages(needs.load, true));
        TESSERA_CHECK(computeRaw(needs.missingRaw));
        TESSERA_CHECK(computeFiltered(needs.missingFiltered));
        for (size_t u : needs.filtered)
            if (u >= m_next && m_used[u].empty()) m_used[u] = cv::Mat::zeros(m_filtered[u].depth.size(), CV_8UC1);
        notePeak();
        for (size_t v = m_next; v < to; ++v) {
            fuseView(m_views, m_filtered, m_used, v, m_options.consistency, m_options.fusion, sink);
            m_used[v] = cv::Mat();
        }
        progress.advance(to - m_next);
        m_next = to;
        dropUnneeded();
    }
    return {};
}

Result<size_t> ViewStream::sweepShard(const std::vector<size_t>& todo) {
    const size_t n = m_views.size();
    const size_t blocks = (todo.size() + m_blockViews - 1) / m_blockViews;
    // The last block whose sweeps read each view's image.
    std::vector<size_t> lastBlock(n, 0);
    std::vector<char> read(n, 0);
    for (size_t i = 0; i < todo.size(); ++i)
        for (size_t w : m_schedule.readsOf(todo[i])) {
            lastBlock[w] = i / m_blockViews;
            read[w] = 1;
        }
    Progress progress("densify: plane sweep", todo.size(), "views");
    std::vector<char> kept(n, 0);
    for (size_t b = 0; b < blocks; ++b) {
        const std::vector<size_t> block(todo.begin() + long(b * m_blockViews),
                                        todo.begin() + long(std::min(todo.size(), (b + 1) * m_blockViews)));
        const std::vector<size_t> images = m_schedule.readsOfAll(block);
        std::vector<char> keep(n, 0);
        std::vector<size_t> load;
        uint64_t incoming = 0;
        for (size_t w : images) {
            keep[w] = 1;
            if (m_views[w].grey.empty()) {
                load.push_back(w);
                incoming += 4 * pixels(w);
            }
        }
        for (size_t v : block) incoming += 16 * pixels(v);
        makeRoom(keep, incoming);
        TESSERA_CHECK(loadImages(load, false));
        std::vector<std::optional<Error>> errors(block.size());
        tbb::parallel_for(size_t{0}, block.size(), [&](size_t i) {
            const size_t v = block[i];
            const auto path = depthMapPath(m_options.capture, m_views[v].visIndex);
            const uint64_t key = depthMapKey(v);
            // A rerun of a shard keeps the depth maps already written with the same key.
            if (readDepthMapFile(path, key, m_views[v].camera.width(), m_views[v].camera.height()).ok()) {
                kept[v] = 1;
            } else {
                m_raw[v] = sweepDepth(m_views, v, m_options.sweep);
                Status s = writeDepthMapFile(path, key, m_raw[v]);
                if (!s) errors[i] = s.error();
            }
            progress.advance();
        });
        notePeak();
        for (size_t v : block) m_raw[v] = {};  // on disk now
        m_report.sweeps += block.size() - size_t(std::count_if(block.begin(), block.end(), [&](size_t v) { return kept[v]; }));
        TESSERA_CHECK(firstError(errors));
        for (size_t w = 0; w < n; ++w)
            if (!m_views[w].grey.empty() && (!read[w] || lastBlock[w] <= b)) m_views[w].grey = cv::Mat();
    }
    return size_t(std::count(kept.begin(), kept.end(), 1));
}

}  // namespace tessera::densify
