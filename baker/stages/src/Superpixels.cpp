#include "stages/Superpixels.h"

#include "StageTimer.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/slic.hpp>

#include <algorithm>

namespace tessera::baker {

float chi2(const LabHistogram& a, const LabHistogram& b) {
    float sum = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        const float s = a[k] + b[k];
        if (s > 0) {
            const float d = a[k] - b[k];
            sum += d * d / s;
        }
    }
    return sum;
}

namespace {

int slicType(SlicAlgorithm algorithm) {
    switch (algorithm) {
        case SlicAlgorithm::Slic:
            return cv::ximgproc::SLIC;
        case SlicAlgorithm::Slico:
            return cv::ximgproc::SLICO;
        case SlicAlgorithm::Mslic:
            return cv::ximgproc::MSLIC;
    }
    return cv::ximgproc::SLIC;
}

Status checkInputs(const cv::Mat& bgr, const SuperpixelOptions& options) {
    if (bgr.empty()) return makeError("superpixels: empty image");
    if (bgr.type() != CV_8UC3)
        return makeError("superpixels: image type {} is not 8-bit BGR (CV_8UC3)", bgr.type());
    if (options.regionSize < 2)
        return makeError("superpixels: region size {} < 2", options.regionSize);
    if (options.iterations < 1)
        return makeError("superpixels: iterations {} < 1", options.iterations);
    if (!(options.ruler > 0))
        return makeError("superpixels: ruler {} is not positive", options.ruler);
    if (options.minElementSizePercent < 0 || options.minElementSizePercent > 100)
        return makeError("superpixels: min element size {} % not in [0, 100]",
                         options.minElementSizePercent);
    return {};
}

// Renumbers labels 0..n-1 by first appearance in raster order, so ids do not depend on
// OpenCV's internal numbering or on gaps left by the connectivity merge.
int relabelCompact(cv::Mat& labels) {
    double maxLabel = 0;
    cv::minMaxLoc(labels, nullptr, &maxLabel);
    std::vector<int> remap(static_cast<size_t>(maxLabel) + 1, -1);
    int next = 0;
    for (int y = 0; y < labels.rows; ++y) {
        int* row = labels.ptr<int>(y);
        for (int x = 0; x < labels.cols; ++x) {
            int& id = remap[static_cast<size_t>(row[x])];
            if (id < 0) id = next++;
            row[x] = id;
        }
    }
    return next;
}

void accumulateStatistics(const cv::Mat& labels, const cv::Mat& lab, SuperpixelResult& out) {
    const int n = out.count();
    std::vector<Eigen::Vector3d> labSum(n, Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector2d> posSum(n, Eigen::Vector2d::Zero());
    std::vector<std::array<int, 3 * kLabHistogramBins>> counts(n);
    for (auto& c : counts) c.fill(0);
    for (auto& s : out.superpixels) {
        s.x0 = labels.cols;
        s.y0 = labels.rows;
        s.x1 = 0;
        s.y1 = 0;
    }
    for (int y = 0; y < labels.rows; ++y) {
        const int* row = labels.ptr<int>(y);
        const cv::Vec3b* labRow = lab.ptr<cv::Vec3b>(y);
        for (int x = 0; x < labels.cols; ++x) {
            const int id = row[x];
            Superpixel& s = out.superpixels[id];
            s.x0 = std::min(s.x0, x);
            s.y0 = std::min(s.y0, y);
            s.x1 = std::max(s.x1, x + 1);
            s.y1 = std::max(s.y1, y + 1);
            ++s.pixelCount;
            posSum[id] += Eigen::Vector2d(x + 0.5, y + 0.5);
            const cv::Vec3b& c = labRow[x];
            labSum[id] += Eigen::Vector3d(c[0], c[1], c[2]);
            // 8-bit Lab: every channel spans 0..255, so bin = v * 20 / 256.
            for (int ch = 0; ch < 3; ++ch)
                ++counts[id][ch * kLabHistogramBins + (c[ch] * kLabHistogramBins >> 8)];
        }
    }
    for (int id = 0; id < n; ++id) {
        Superpixel& s = out.superpixels[id];
        const double inv = 1.0 / s.pixelCount;
        s.centroid = posSum[id] * inv;
        const Eigen::Vector3d m = labSum[id] * inv;
        // OpenCV's 8-bit Lab stores L * 255 / 100, a + 128 and b + 128.
        s.meanLab = Eigen::Vector3f(float(m.x() * 100.0 / 255.0), float(m.y() - 128.0),
                                    float(m.z() - 128.0));
        const float norm = 1.0f / (3.0f * static_cast<float>(s.pixelCount));
        for (size_t k = 0; k < s.histogram.size(); ++k)
            s.histogram[k] = static_cast<float>(counts[id][k]) * norm;
    }
}

std::vector<std::vector<int>> adjacency(const cv::Mat& labels, int n) {
    std::vector<std::vector<int>> neighbours(n);
    auto link = [&](int a, int b) {
        if (a == b) return;
        // Consecutive boundary pixels usually repeat the last pair: skip those cheaply.
        if (neighbours[a].empty() || neighbours[a].back() != b) neighbours[a].push_back(b);
        if (neighbours[b].empty() || neighbours[b].back() != a) neighbours[b].push_back(a);
    };
    for (int y = 0; y < labels.rows; ++y) {
        const int* row = labels.ptr<int>(y);
        const int* below = y + 1 < labels.rows ? labels.ptr<int>(y + 1) : nullptr;
        for (int x = 0; x < labels.cols; ++x) {
            if (x + 1 < labels.cols) link(row[x], row[x + 1]);
            if (below) link(row[x], below[x]);
        }
    }
    for (auto& list : neighbours) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    return neighbours;
}

}  // namespace

Result<SuperpixelResult> computeSuperpixels(const cv::Mat& bgr, const SuperpixelOptions& options) {
    StageTimer timer;
    if (Status s = checkInputs(bgr, options); !s) return s.error();

    // SLIC clusters in CIELab, as in Achanta et al.
    cv::Mat lab;
    cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
    cv::Ptr<cv::ximgproc::SuperpixelSLIC> slic = cv::ximgproc::createSuperpixelSLIC(
        lab, slicType(options.algorithm), options.regionSize, options.ruler);
    slic->iterate(options.iterations);
    if (options.minElementSizePercent > 0)
        slic->enforceLabelConnectivity(options.minElementSizePercent);

    SuperpixelResult out;
    slic->getLabels(out.labels);
    if (out.labels.type() != CV_32S || out.labels.size() != bgr.size())
        return makeError("superpixels: SLIC returned an unexpected label map");
    double minLabel = 0;
    cv::minMaxLoc(out.labels, &minLabel, nullptr);
    if (minLabel < 0) return makeError("superpixels: SLIC returned a negative label");
    if (!out.labels.isContinuous()) out.labels = out.labels.clone();
    const int n = relabelCompact(out.labels);
    out.superpixels.resize(n);
    accumulateStatistics(out.labels, lab, out);
    out.neighbours = adjacency(out.labels, n);
    out.seconds = timer.seconds();
    return out;
}

}  // namespace tessera::baker
