#include "densify/PlaneSweep.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>

namespace tessera::densify {

namespace {

// OpenCV warps index pixels by their integer position; Tessera's cameras put the pixel
// centre at +0.5. The homography maps reference pixel indices to neighbour pixel indices.
cv::Matx33d planeHomography(const ibr::Camera& ref, const ibr::Camera& nb, double depth) {
    const Eigen::Matrix3d rRel = nb.rotation() * ref.rotation().transpose();
    const Eigen::Vector3d tRel = nb.translation() - rRel * ref.translation();
    const Eigen::Vector3d normal(0, 0, 1);
    Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
    shift(0, 2) = shift(1, 2) = 0.5;
    Eigen::Matrix3d unshift = Eigen::Matrix3d::Identity();
    unshift(0, 2) = unshift(1, 2) = -0.5;
    const Eigen::Matrix3d h =
        unshift * nb.K() * (rRel + tRel * normal.transpose() / depth) * ref.Kinv() * shift;
    cv::Matx33d out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(r, c) = h(r, c);
    return out;
}

cv::Mat boxMean(const cv::Mat& m, int radius) {
    cv::Mat out;
    cv::boxFilter(m, out, CV_32F, cv::Size(2 * radius + 1, 2 * radius + 1), cv::Point(-1, -1),
                  true, cv::BORDER_REFLECT);
    return out;
}

}  // namespace

int depthCount(const StereoView& ref, const std::vector<StereoView>& views,
               const SweepOptions& options) {
    const Eigen::Vector2d centre(ref.camera.width() / 2.0, ref.camera.height() / 2.0);
    double widest = 0;
    for (size_t n : ref.neighbours) {
        auto nearPx = views[n].camera.project(ref.camera.unproject(centre, ref.minDepth));
        auto farPx = views[n].camera.project(ref.camera.unproject(centre, ref.maxDepth));
        if (nearPx && farPx) widest = std::max(widest, (*nearPx - *farPx).norm());
    }
    return std::clamp(static_cast<int>(std::ceil(widest / options.disparityStep)), options.minDepths, options.maxDepths);
}

DepthMap sweepDepth(const std::vector<StereoView>& views, size_t refIndex,
                    const SweepOptions& options) {
    const StereoView& ref = views[refIndex];
    const cv::Size size = ref.grey.size();
    DepthMap out;
    out.depth = cv::Mat::zeros(size, CV_32FC1);
    out.score = cv::Mat::zeros(size, CV_32FC1);
    if (ref.neighbours.empty() || ref.minDepth <= 0 || ref.maxDepth <= ref.minDepth) return out;

    const int r = options.windowRadius;
    const cv::Mat meanI = boxMean(ref.grey, r);
    cv::Mat varI = boxMean(ref.grey.mul(ref.grey), r) - meanI.mul(meanI);
    cv::Mat textured = varI > options.minTextureStd * options.minTextureStd;

    const int depths = depthCount(ref, views, options);
    const double invNear = 1 / ref.minDepth, invFar = 1 / ref.maxDepth;
    const size_t k = std::min<size_t>(ref.neighbours.size(), 8);
    const int best = std::min<int>(options.bestNeighbours, static_cast<int>(k));
    const float minusInf = -std::numeric_limits<float>::infinity();

    cv::Mat bestScore(size, CV_32FC1, cv::Scalar(minusInf));
    cv::Mat bestIndex(size, CV_32SC1, cv::Scalar(-1));
    cv::Mat scoreBefore(size, CV_32FC1, cv::Scalar(minusInf));  // at bestIndex - 1
    cv::Mat scoreAfter(size, CV_32FC1, cv::Scalar(minusInf));   // at bestIndex + 1
    cv::Mat previous(size, CV_32FC1, cv::Scalar(minusInf));
    cv::Mat combined(size, CV_32FC1);
    // Per neighbour, reused across depths: window means of J, J^2 and I*J.
    std::vector<cv::Mat> meanJ(k), meanJJ(k), meanIJ(k);
    cv::Mat warped, product;
    const cv::Size window(2 * r + 1, 2 * r + 1);
    const float minVarJ = options.minTextureStd * options.minTextureStd * 0.25f;
    for (int d = 0; d < depths; ++d) {
        const double inv = invFar + (invNear - invFar) * (d + 0.5) / depths;
        for (size_t j = 0; j < k; ++j) {
            const StereoView& nb = views[ref.neighbours[j]];
            cv::warpPerspective(nb.grey, warped, planeHomography(ref.camera, nb.camera, 1 / inv),
                                size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                                cv::BORDER_CONSTANT, cv::Scalar(0));
            cv::boxFilter(warped, meanJ[j], CV_32F, window, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
            cv::multiply(warped, warped, product);
            cv::boxFilter(product, meanJJ[j], CV_32F, window, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
            cv::multiply(warped, ref.grey, product);
            cv::boxFilter(product, meanIJ[j], CV_32F, window, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
        }
        // ZNCC per neighbour, the mean of the best ones, and the running best depth, in one
        // pass over the pixels.
        for (int y = 0; y < size.height; ++y) {
            const float* mi = meanI.ptr<float>(y);
            const float* vi = varI.ptr<float>(y);
            const float* p = previous.ptr<float>(y);
            float* c = combined.ptr<float>(y);
            float* bs = bestScore.ptr<float>(y);
            int* bi = bestIndex.ptr<int>(y);
            float* before = scoreBefore.ptr<float>(y);
            float* after = scoreAfter.ptr<float>(y);
            const float* mj[8];
            const float* mjj[8];
            const float* mij[8];
            for (size_t j = 0; j < k; ++j) {
                mj[j] = meanJ[j].ptr<float>(y);
                mjj[j] = meanJJ[j].ptr<float>(y);
                mij[j] = meanIJ[j].ptr<float>(y);
            }
            for (int x = 0; x < size.width; ++x) {
                float top[8];
                for (size_t j = 0; j < k; ++j) {
                    const float varJ = mjj[j][x] - mj[j][x] * mj[j][x];
                    // A flat (or out-of-image, zero-filled) window in the neighbour cannot match.
                    top[j] = varJ < minVarJ ? -1.f
                                            : (mij[j][x] - mi[x] * mj[j][x]) /
                                                  std::sqrt(std::max(vi[x] * varJ, 1e-10f));
                }
                std::partial_sort(top, top + best, top + k, std::greater<float>());
                float sum = 0;
                for (int j = 0; j < best; ++j) sum += top[j];
                c[x] = sum / static_cast<float>(best);
                if (c[x] > bs[x]) {
                    bs[x] = c[x];
                    bi[x] = d;
                    before[x] = p[x];
                    after[x] = minusInf;
                } else if (bi[x] == d - 1) {
                    after[x] = c[x];
                }
            }
        }
        std::swap(previous, combined);
    }

    for (int y = 0; y < size.height; ++y) {
        const uchar* tex = textured.ptr<uchar>(y);
        float* depth = out.depth.ptr<float>(y);
        float* score = out.score.ptr<float>(y);
        for (int x = 0; x < size.width; ++x) {
            const int d = bestIndex.at<int>(y, x);
            const float s = bestScore.at<float>(y, x);
            // Depths at the ends of the range are likely outside it: no estimate.
            if (!tex[x] || d <= 0 || d >= depths - 1 || s < options.minScore) continue;
            const float a = scoreBefore.at<float>(y, x), b = scoreAfter.at<float>(y, x);
            const float curvature = a - 2 * s + b;
            double offset = 0;
            if (curvature < 0) offset = std::clamp(0.5 * (a - b) / curvature, -0.5, 0.5);
            const double inv = invFar + (invNear - invFar) * (d + 0.5 + offset) / depths;
            depth[x] = static_cast<float>(1 / inv);
            score[x] = s;
        }
    }
    return out;
}

}  // namespace tessera::densify
