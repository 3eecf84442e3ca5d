#include "tessera/eval/BenchResults.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tessera/eval/Statistics.h"

namespace tessera::eval {
namespace {

nlohmann::ordered_json number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

int modeIndex(const BenchResults& r, const std::string& name) {
    const auto it = std::find(r.modes.begin(), r.modes.end(), name);
    return it == r.modes.end() ? -1 : static_cast<int>(it - r.modes.begin());
}

double layerFragments(const PassSamples& p) {
    std::vector<double> sum(std::min(p.planarFragments.size(), p.warpFragments.size()));
    for (size_t i = 0; i < sum.size(); ++i) sum[i] = p.planarFragments[i] + p.warpFragments[i];
    return median(sum);
}

nlohmann::ordered_json fragmentsJson(const PassSamples& p) {
    nlohmann::ordered_json json;
    json["planar"] = number(median(p.planarFragments));
    json["warp"] = number(median(p.warpFragments));
    json["layer"] = number(layerFragments(p));
    json["blend"] = number(median(p.blendFragments));
    return json;
}

}  // namespace

std::vector<std::pair<const char*, const std::vector<double>*>> PassSamples::named() const {
    return {{"warp_solve", &warpSolve}, {"layers", &layers},    {"blend", &blend},
            {"holes", &holes},         {"gpu_total", &gpuTotal}, {"cpu_solve", &cpuSolve},
            {"cpu_record", &cpuRecord}};
}

double BenchResults::speedupOver(const std::string& numerator) const {
    const int sel = modeIndex(*this, "selective"), other = modeIndex(*this, numerator);
    if (sel < 0 || other < 0) return NAN;
    const double s = median(frameMs[static_cast<size_t>(sel)]);
    return s > 0 ? median(frameMs[static_cast<size_t>(other)]) / s : NAN;
}

nlohmann::ordered_json benchJson(const BenchResults& r) {
    nlohmann::ordered_json json;
    nlohmann::ordered_json med = nlohmann::ordered_json::object(), p90 = med, passes = med,
                           host = med, fragments = med;
    for (size_t m = 0; m < r.modes.size(); ++m) {
        med[r.modes[m]] = number(median(r.frameMs[m]));
        host[r.modes[m]] = number(m < r.hostMs.size() ? median(r.hostMs[m]) : NAN);
        p90[r.modes[m]] = number(percentile(r.frameMs[m], 90));
        nlohmann::ordered_json pass = nlohmann::ordered_json::object();
        if (m < r.passes.size())
            for (const auto& [name, samples] : r.passes[m].named())
                pass[name] = number(median(*samples));
        passes[r.modes[m]] = pass;
        if (m < r.passes.size() && !r.passes[m].blendFragments.empty())
            fragments[r.modes[m]] = fragmentsJson(r.passes[m]);
    }
    json["median_ms"] = med;
    json["p90_ms"] = p90;
    json["speedup_vs_swarp"] = number(r.speedupOver("swarp"));
    json["speedup_vs_fplan"] = number(r.speedupOver("fplan"));
    json["host_ms"] = host;
    json["pass_ms"] = passes;
    json["device"] = r.device;
    json["size"] = {r.width, r.height};
    json["layers"] = r.layers;
    json["frames"] = r.frames;
    if (!fragments.empty()) json["fragments_per_pixel"] = fragments;
    return json;
}

std::string benchTable(const BenchResults& r) {
    std::string out =
        fmt::format("{:<10} {:>8} {:>9} {:>8} {:>8} {:>9} {:>8} {:>8} {:>8} {:>8} {:>9} {:>8}\n",
                    "mode", "FPS", "frame ms", "p90 ms", "host ms", "solve GPU", "layers", "blend",
                    "holes", "GPU all", "solve CPU", "rec CPU");
    for (size_t m = 0; m < r.modes.size(); ++m) {
        const double med = median(r.frameMs[m]);
        out += fmt::format("{:<10} {:>8.1f} {:>9.2f} {:>8.2f} {:>8.2f}", r.modes[m],
                           med > 0 ? 1000.0 / med : 0.0, med, percentile(r.frameMs[m], 90),
                           m < r.hostMs.size() ? median(r.hostMs[m]) : NAN);
        if (m < r.passes.size()) {
            const auto named = r.passes[m].named();
            for (size_t i = 0; i < named.size(); ++i)
                out += fmt::format(" {:>{}.2f}", median(*named[i].second),
                                   named[i].first == std::string("cpu_solve") ||
                                           named[i].first == std::string("warp_solve")
                                       ? 9
                                       : 8);
        }
        out += "\n";
    }
    out += fmt::format(
        "selective/swarp frame time {:.3f} (speed-up {:.2f}x), selective/fplan {:.3f} (speed-up "
        "{:.2f}x)\n",
        1.0 / r.speedupOver("swarp"), r.speedupOver("swarp"), 1.0 / r.speedupOver("fplan"),
        r.speedupOver("fplan"));
    bool counted = false;
    for (const PassSamples& p : r.passes) counted = counted || !p.blendFragments.empty();
    if (!counted) return out;
    out += "fragments shaded per output pixel and layer (overdraw; the blend shades 1 per pixel):\n";
    out += fmt::format("{:<10} {:>8} {:>8} {:>8} {:>8}\n", "mode", "planar", "warp", "layer", "blend");
    for (size_t m = 0; m < r.modes.size() && m < r.passes.size(); ++m) {
        const PassSamples& p = r.passes[m];
        if (p.blendFragments.empty()) continue;
        out += fmt::format("{:<10} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f}\n", r.modes[m],
                           median(p.planarFragments), median(p.warpFragments), layerFragments(p),
                           median(p.blendFragments));
    }
    return out;
}

}  // namespace tessera::eval
