#include "tessera/eval/EvalResults.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tessera/eval/Statistics.h"

namespace tessera::eval {
namespace {

using Member = std::vector<double> EvalResults::View::*;

std::vector<double> column(const EvalResults& r, Member member, size_t mode) {
    std::vector<double> values;
    for (const auto& v : r.views)
        if (mode < (v.*member).size()) values.push_back((v.*member)[mode]);
    return values;
}

std::vector<double> perMode(const EvalResults& r, Member member,
                            double (*reduce)(std::span<const double>)) {
    std::vector<double> out;
    for (size_t m = 0; m < r.modes.size(); ++m) out.push_back(reduce(column(r, member, m)));
    return out;
}

double medianOf(std::span<const double> s) {
    return median(s);
}

nlohmann::ordered_json number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

nlohmann::ordered_json byMode(const std::vector<std::string>& modes,
                              const std::vector<double>& values) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (size_t m = 0; m < modes.size(); ++m)
        out[modes[m]] = number(m < values.size() ? values[m] : NAN);
    return out;
}

// The covered fraction of each mode's pixels from its hole fraction.
std::vector<double> covered(const std::vector<double>& holes) {
    std::vector<double> out;
    for (double h : holes) out.push_back(1.0 - h);
    return out;
}

}  // namespace

std::vector<double> EvalResults::meanPsnr() const {
    return perMode(*this, &View::psnr, &mean);
}
std::vector<double> EvalResults::meanSsim() const {
    return perMode(*this, &View::ssim, &mean);
}
std::vector<double> EvalResults::medianFrameMs() const {
    return perMode(*this, &View::frameMs, &medianOf);
}

int EvalResults::bestMode(const std::string& exclude) const {
    const std::vector<double> means = meanPsnr();
    int best = -1;
    for (size_t m = 0; m < modes.size(); ++m)
        if (modes[m] != exclude && (best < 0 || means[m] > means[static_cast<size_t>(best)]))
            best = static_cast<int>(m);
    return best;
}

nlohmann::ordered_json evalJson(const EvalResults& r) {
    nlohmann::ordered_json json;
    json["views"] = nlohmann::ordered_json::array();
    for (const auto& v : r.views)
        json["views"].push_back({{"name", v.name},
                                 {"psnr", byMode(r.modes, v.psnr)},
                                 {"ssim", byMode(r.modes, v.ssim)},
                                 {"coverage", byMode(r.modes, covered(v.holes))},
                                 {"holes", byMode(r.modes, v.holes)}});
    json["mean"] = {{"psnr", byMode(r.modes, r.meanPsnr())},
                    {"ssim", byMode(r.modes, r.meanSsim())}};
    json["frame_ms"] = byMode(r.modes, r.medianFrameMs());
    json["device"] = r.device;
    json["size"] = {r.width, r.height};
    if (r.renderScale != 1.0) json["render_scale"] = r.renderScale;
    return json;
}

std::string evalTable(const EvalResults& r) {
    std::string out = fmt::format("{:<16}", "PSNR dB / SSIM");
    for (const auto& m : r.modes) out += fmt::format(" {:>15}", m);
    out += "\n";
    auto row = [&](const std::string& name, const std::vector<double>& psnr,
                   const std::vector<double>& ssim) {
        std::string line =
            fmt::format("{:<16}", name.size() > 16 ? name.substr(0, 15) + "~" : name);
        for (size_t m = 0; m < r.modes.size(); ++m)
            line += fmt::format(" {:>8.2f} {:>6.3f}", m < psnr.size() ? psnr[m] : NAN,
                                m < ssim.size() ? ssim[m] : NAN);
        return line + "\n";
    };
    for (const auto& v : r.views) out += row(v.name, v.psnr, v.ssim);
    out += row("mean", r.meanPsnr(), r.meanSsim());
    std::string holes = fmt::format("{:<16}", "holes % (mean)");
    std::string ms = fmt::format("{:<16}", "frame ms (med)");
    const std::vector<double> frame = r.medianFrameMs();
    for (size_t m = 0; m < r.modes.size(); ++m) {
        holes +=
            fmt::format(" {:>15.2f}", 100.0 * mean(column(r, &EvalResults::View::holes, m)));
        ms += fmt::format(" {:>15.2f}", frame[m]);
    }
    out += holes + "\n" + ms + "\n";
    const auto selective = std::find(r.modes.begin(), r.modes.end(), "selective");
    const int best = r.bestMode("selective");
    if (selective != r.modes.end() && best >= 0) {
        const std::vector<double> means = r.meanPsnr();
        const double sel = means[static_cast<size_t>(selective - r.modes.begin())];
        out += fmt::format("selective {:.2f} dB, best other mode {} {:.2f} dB: {:+.2f} dB\n", sel,
                           r.modes[static_cast<size_t>(best)], means[static_cast<size_t>(best)],
                           sel - means[static_cast<size_t>(best)]);
    }
    return out;
}

}  // namespace tessera::eval
