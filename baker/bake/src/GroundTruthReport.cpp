#include "bake/GroundTruthReport.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tessera::baker {
namespace fs = std::filesystem;

double LabelConfusion::fraction(int cls, Label label) const {
    uint64_t total = 0;
    for (uint64_t c : counts[static_cast<size_t>(cls)]) total += c;
    return total ? static_cast<double>(counts[static_cast<size_t>(cls)][static_cast<size_t>(label)]) / total : 0.0;
}

std::string LabelConfusion::format() const {
    std::string out = fmt::format("{:<10}{:>8}{:>10}{:>10}{:>10}{:>10}{:>16}\n", "class", "count", "FPLAN",
                                  "PLAN", "SWARP", "MESH", "FPLAN synth.");
    for (int c = 0; c < kGroundTruthClassCount; ++c) {
        uint64_t total = 0;
        for (uint64_t n : counts[static_cast<size_t>(c)]) total += n;
        if (total == 0) continue;
        out += fmt::format("{:<10}{:>8}", kGroundTruthClassNames[static_cast<size_t>(c)], total);
        for (Label l : kAllLabels) out += fmt::format("{:>9.1f}%", 100 * fraction(c, l));
        out += fmt::format("{:>15.1f}%\n", 100.0 * fplanSynthetic[static_cast<size_t>(c)] / total);
    }
    return out;
}

void LabelConfusion::add(const LabelConfusion& other) {
    for (size_t c = 0; c < counts.size(); ++c) {
        for (size_t l = 0; l < counts[c].size(); ++l) counts[c][l] += other.counts[c][l];
        fplanSynthetic[c] += other.fplanSynthetic[c];
    }
}

Result<LabelConfusion> labelConfusion(const fs::path& captureDir, std::span<const ConfusionInput> views) {
    LabelConfusion confusion;
    for (const auto& v : views) {
        const fs::path path = captureDir / "gt" / "classes" / (fs::path(v.viewName).stem().string() + ".png");
        cv::Mat classes = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
        if (classes.empty()) return makeError("{}: missing or unreadable class map", path.string());
        const cv::Mat& labels = v.superpixels->labels;
        if (classes.size() != labels.size())
            cv::resize(classes, classes, labels.size(), 0, 0, cv::INTER_NEAREST);
        const size_t n = v.superpixels->superpixels.size();
        std::vector<std::array<uint32_t, kGroundTruthClassCount>> votes(n);
        for (int y = 0; y < labels.rows; ++y)
            for (int x = 0; x < labels.cols; ++x) {
                const int c = classes.at<uint8_t>(y, x);
                if (c < kGroundTruthClassCount) ++votes[static_cast<size_t>(labels.at<int32_t>(y, x))][static_cast<size_t>(c)];
            }
        for (size_t s = 0; s < n; ++s) {
            const auto& vote = votes[s];
            const int cls = static_cast<int>(std::max_element(vote.begin(), vote.end()) - vote.begin());
            const Label label = v.selection->decisions[s].label;
            ++confusion.counts[static_cast<size_t>(cls)][static_cast<size_t>(label)];
            if (label == Label::FPlan && (*v.syntheticOnly)[s]) ++confusion.fplanSynthetic[static_cast<size_t>(cls)];
        }
    }
    return confusion;
}

}  // namespace tessera::baker
