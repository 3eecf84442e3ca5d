#include "SynthModelWriter.h"

#include <fmt/format.h>

#include <iterator>
#include <utility>

namespace tessera::synth {
namespace fs = std::filesystem;
namespace {

constexpr size_t kOutlierFlushBytes = size_t{64} << 10;

Status writeText(AtomicFile& file, std::string& text) {
    TESSERA_CHECK(file.write(std::as_bytes(std::span(text))));
    text.clear();
    return {};
}

}  // namespace

Result<SynthModelWriter> SynthModelWriter::create(colmap::Model frame, const fs::path& sparseDir,
                                                  const fs::path& outliersFile) {
    TESSERA_TRY(colmap::TextModelStream model,
                colmap::TextModelStream::create(std::move(frame), sparseDir));
    TESSERA_TRY(AtomicFile outliers, AtomicFile::create(outliersFile));
    return SynthModelWriter(std::move(model), std::move(outliers));
}

SynthModelWriter::SynthModelWriter(colmap::TextModelStream model, AtomicFile outliers)
    : m_model(std::move(model)), m_outliers(std::move(outliers)) {
    m_outlierText = "# ids of deliberate outlier points in ../sparse/points3D.txt\n";
}

Status SynthModelWriter::add(const std::vector<PointCandidate>& candidates) {
    for (const PointCandidate& c : candidates) {
        const uint64_t id = m_nextId++;
        m_track.clear();
        for (const auto& [view, xy] : c.observations) m_track.push_back({view + 1, xy});
        TESSERA_CHECK(m_model.addPoint(id, c.position, c.colour, c.error, m_track));
        ++m_stats.points;
        m_stats.observations += c.observations.size();
        if (c.outlier) {
            ++m_stats.outliers;
            fmt::format_to(std::back_inserter(m_outlierText), "{}\n", id);
        }
    }
    if (m_outlierText.size() >= kOutlierFlushBytes)
        TESSERA_CHECK(writeText(m_outliers, m_outlierText));
    return {};
}

Status SynthModelWriter::finish() {
    TESSERA_CHECK(m_model.finish());
    TESSERA_CHECK(writeText(m_outliers, m_outlierText));
    return m_outliers.commit();
}

}  // namespace tessera::synth
