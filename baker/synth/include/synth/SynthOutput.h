#pragma once
// Writers for the synthetic capture's files: PNG colour and class images, 32-bit float TIFF
// depth maps (through OpenCV's codecs into memory, then an atomic write), the gt README and
// capture.json.

#include <filesystem>
#include <string>

#include "synth/SynthRender.h"
#include "tessera/core/Result.h"

namespace tessera::synth {

Status writeColourPng(const std::filesystem::path& path, const ViewRender& render);
Status writeClassPng(const std::filesystem::path& path, const ViewRender& render);
Status writeDepthTiff(const std::filesystem::path& path, const ViewRender& render);

// The text of DIR/gt/README.md.
std::string groundTruthReadme();

}  // namespace tessera::synth
