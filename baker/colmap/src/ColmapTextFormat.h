#pragma once
// The lines of COLMAP's text model, as the whole-model writer (writeTextModel) and the
// streaming one (TextModelStream) both write them: one formatting for both, so that a model
// streamed gives the bytes of the same model written whole. Doubles use fmt's shortest
// round-trip form; the comment headers follow COLMAP's own writer.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "colmap/ColmapModel.h"
#include "tessera/core/Result.h"

namespace tessera::colmap::text {

// Every image name must be one the text format can hold: COLMAP's reader splits lines on
// white space. The error names dir/images.txt.
Status checkNames(const Model& model, const std::filesystem::path& dir);

// The whole of cameras.txt.
std::string camerasText(const Model& model);

// images.txt: the header (with the totals), then per image its pose line and a line of its
// observations (each appended with appendObservation, `first` for the first of the line,
// then a '\n').
void appendImagesHeader(std::string& out, size_t images, size_t observations);
void appendImagePose(std::string& out, uint32_t id, const Image& image);
void appendObservation(std::string& out, bool first, const Eigen::Vector2d& xy, uint64_t point3DId);

// points3D.txt: the header (with the totals), then per point its line: appendPoint, one
// appendTrackElement per element, then a '\n'.
void appendPointsHeader(std::string& out, size_t points, size_t trackElements);
void appendPoint(std::string& out, uint64_t id, const Eigen::Vector3d& position,
                 const std::array<uint8_t, 3>& colour, double error);
void appendTrackElement(std::string& out, uint32_t imageId, uint32_t observationIndex);

}  // namespace tessera::colmap::text
