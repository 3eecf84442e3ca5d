#pragma once
// The input views' sparse model (sparse/) and the ids of its outlier points
// (gt/outliers.txt), written as the views' point candidates come instead of held: a view's
// candidates are merged when they are sampled, in view order, so that the ids (in view
// order, then candidate order) and each observation's index in its image (the image's
// observations merged before it) do not depend on how the views were batched or threaded.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "SynthPoints.h"
#include "colmap/ColmapModel.h"
#include "colmap/ColmapTextStream.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Result.h"

namespace tessera::synth {

struct PointCloudStats {
    size_t points = 0;
    size_t observations = 0;
    size_t outliers = 0;
};

class SynthModelWriter {
public:
    // `frame`: the input cameras and images (ids 1..views, in view order), no points.
    static Result<SynthModelWriter> create(colmap::Model frame,
                                           const std::filesystem::path& sparseDir,
                                           const std::filesystem::path& outliersFile);

    // The candidates of the next view (views in index order).
    Status add(const std::vector<PointCandidate>& candidates);
    // Writes the model's files and commits gt/outliers.txt.
    Status finish();
    const PointCloudStats& stats() const { return m_stats; }

private:
    SynthModelWriter(colmap::TextModelStream model, AtomicFile outliers);

    colmap::TextModelStream m_model;
    AtomicFile m_outliers;
    std::string m_outlierText;  // not yet written to m_outliers
    std::vector<colmap::TextModelStream::TrackPixel> m_track;
    PointCloudStats m_stats;
    uint64_t m_nextId = 1;
};

}  // namespace tessera::synth
