#pragma once
// What `tessera-view --bench` measures, and its JSON. Per mode, the wall time of every
// timed frame (fence to fence) and the renderer's per-pass times of the frames whose
// timestamps came back. JSON keys: "median_ms" {mode: ms}, "p90_ms" {mode: ms},
// "speedup_vs_swarp" (swarp median / selective median), "speedup_vs_fplan" (fplan median /
// selective median), "host_ms" {mode: median ms of the render thread's CPU time per frame:
// view selection, solve, recording, submission}, "pass_ms" {mode: {pass: median ms}} (passes
// warp_solve, layers, blend, holes, gpu_total, cpu_solve, cpu_record),
// "device", "size" [w, h], "frames" (timed frames per mode), and where the device counts
// fragments "fragments_per_pixel" {mode: {"planar", "warp", "layer" (the two together):
// median fragments shaded per output pixel in one layer; "blend": the same for the blend,
// one per pixel, the yardstick}}.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace tessera::eval {

struct PassSamples {
    // layers: per layer one render pass with its planar and warp batches.
    std::vector<double> layers, warpSolve, blend, holes, gpuTotal, cpuSolve, cpuRecord;
    // (name, samples) in table order.
    std::vector<std::pair<const char*, const std::vector<double>*>> named() const;
    // Fragments shaded per output pixel and layer (planar and warp batches) and in the blend,
    // one sample per frame whose counts came back (none where the device has no counters).
    std::vector<double> planarFragments, warpFragments, blendFragments;
};

struct BenchResults {
    std::vector<std::string> modes;
    std::vector<std::vector<double>> frameMs;  // per mode: one wall time per timed frame
    std::vector<std::vector<double>> hostMs;   // per mode: the render thread's CPU time per frame
    std::vector<PassSamples> passes;           // per mode
    std::string device;
    int width = 0, height = 0;
    int frames = 0;
    int layers = 0;  // input views each frame drew (tessera-view --layers, or auto's choice)

    // `numerator` median / selective median; NaN when either mode is missing.
    double speedupOver(const std::string& numerator) const;
};

nlohmann::ordered_json benchJson(const BenchResults& results);

// The text table: per mode FPS, median and p90 frame ms, and the median time per pass;
// then the ratios.
std::string benchTable(const BenchResults& results);

}  // namespace tessera::eval
