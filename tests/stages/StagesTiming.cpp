// Times stages 2-4 on one real image (herzjesu25/images/0000.jpg, 1536x1024) with synthetic
// sparse points (one per 600 px at random pixels, none in the top-right quarter, so that
// depth synthesis has work both near and far from samples). Usage: stages_timing [image] [threads]
#include "stages/DepthSynthesis.h"

#include <tbb/global_control.h>
#include <opencv2/imgcodecs.hpp>

#include <cinttypes>
#include <cstdio>
#include <ctime>
#include <random>

using namespace tessera;
using namespace tessera::baker;

int main(int argc, char** argv) {
    const std::string path =
        argc > 1 ? argv[1]
                 : std::string(TESSERA_SHARED_DIR) + "/datasets/herzjesu25/images/0000.jpg";
    const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty()) {
        std::printf("skip: cannot read %s\n", path.c_str());
        return 0;
    }
    ibr::Intrinsics k{1.2 * img.cols, 1.2 * img.cols, img.cols / 2.0,
                      img.rows / 2.0, img.cols,       img.rows};
    const ibr::Camera cam(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<PointObservation> obs;
    for (int i = 0; i < img.cols * img.rows / 600; ++i) {
        const Eigen::Vector2d p(u(rng) * img.cols, u(rng) * img.rows);
        if (p.x() > img.cols / 2 && p.y() < img.rows / 2) continue;
        obs.push_back({std::uint64_t(i), cam.unproject(p, 2 + 6 * p.y() / img.rows), p});
    }
    // Process CPU time beside the stages' wall-clock times: on a shared, loaded machine
    // the wall clock also counts the time other processes held the cores.
    const std::clock_t c0 = std::clock();
    auto sp = computeSuperpixels(img, {});
    const std::clock_t c1 = std::clock();
    if (!sp) return std::printf("error: %s\n", sp.error().message.c_str()), 1;
    auto samples = computeDepthSamples(*sp, cam, obs);
    if (!samples) return std::printf("error: %s\n", samples.error().message.c_str()), 1;
    const std::clock_t c2 = std::clock();
    auto syn = synthesiseDepth(*sp, *samples);
    const std::clock_t c3 = std::clock();
    if (!syn) return std::printf("error: %s\n", syn.error().message.c_str()), 1;
    const double mp = img.cols * img.rows / 1e6;
    std::printf("%dx%d, %d threads: %d superpixels, %d samples kept\n", img.cols, img.rows, threads,
                sp->count(), samples->kept);
    std::printf(
        "superpixels %.3f s, depth samples %.4f s, depth synthesis %.3f s "
        "(%" PRIu64 " targets: %" PRIu64 " synthesised, %" PRIu64 " no sources, %" PRIu64
        " inconsistent, %" PRIu64 " sky)\n",
        sp->seconds, samples->seconds, syn->seconds, syn->counts.targets, syn->counts.synthesised,
        syn->counts.noSources, syn->counts.inconsistent, syn->counts.sky);
    auto cpu = [](std::clock_t a, std::clock_t b) { return double(b - a) / CLOCKS_PER_SEC; };
    std::printf(
        "CPU time: superpixels %.3f s, depth samples %.4f s, depth synthesis %.3f s, "
        "total %.3f s per megapixel\n",
        cpu(c0, c1), cpu(c1, c2), cpu(c2, c3), cpu(c0, c3) / mp);
    // Determinism on a full-size image: again with all cores, same labels and depths?
    {
        tbb::global_control all(tbb::global_control::max_allowed_parallelism, 64);
        auto sp2 = computeSuperpixels(img, {});
        auto samples2 = computeDepthSamples(*sp2, cam, obs);
        auto syn2 = synthesiseDepth(*sp2, *samples2);
        bool same = cv::countNonZero(sp->labels != sp2->labels) == 0 && syn->status == syn2->status;
        for (int id = 0; same && id < sp->count(); ++id) {
            same = syn->synthetic[id].size() == syn2->synthetic[id].size();
            for (size_t j = 0; same && j < syn->synthetic[id].size(); ++j)
                same = syn->synthetic[id][j].depth == syn2->synthetic[id][j].depth;
        }
        std::printf("same result with all cores: %s (superpixels %.3f s, synthesis %.3f s)\n",
                    same ? "yes" : "NO", sp2->seconds, syn2->seconds);
    }
    std::printf("total %.3f s = %.3f s per megapixel\n",
                sp->seconds + samples->seconds + syn->seconds,
                (sp->seconds + samples->seconds + syn->seconds) / mp);
    return 0;
}
