#pragma once
// The open package as the editor sees it: the reader, each view's camera, and (decoded on
// first use, then kept) its RGBA image, label map, superpixel records and likelihood terms.
// No Vulkan: the GUI and the tests share it.

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/format/PackageReader.h"
#include "tessera/ibr/Camera.h"

namespace tessera::editor {

struct ViewData {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // the decoded input image
    format::LabelMap labelMap;
    std::vector<format::SuperpixelRecord> superpixels;
    std::vector<format::LikelihoodTerm> terms;  // sorted by superpixel, then target view
};

class EditorScene {
public:
    // Opens and validates the package (header, TOC) and decodes every view's camera and
    // labels. Errors name the file.
    static Result<std::unique_ptr<EditorScene>> open(const std::filesystem::path& path);

    const std::filesystem::path& path() const { return m_path; }
    const format::PackageReader& reader() const { return m_reader; }
    uint32_t viewCount() const { return m_reader.viewCount(); }
    const std::vector<format::CameraRecord>& cameraRecords() const { return m_records; }
    const std::vector<ibr::Camera>& cameras() const { return m_cameras; }
    // The labels as stored in the package.
    const std::vector<std::vector<uint8_t>>& storedLabels() const { return m_labels; }

    // The view's decoded data (decoded once; errors are remembered and returned again).
    Result<const ViewData*> view(uint32_t index) const;

    // The terms of one superpixel (a sub-span of ViewData::terms).
    static std::span<const format::LikelihoodTerm> termsOf(const ViewData& view, uint32_t superpixel);

private:
    explicit EditorScene(format::PackageReader reader) : m_reader(std::move(reader)) {}
    std::filesystem::path m_path;
    format::PackageReader m_reader;
    std::vector<format::CameraRecord> m_records;
    std::vector<ibr::Camera> m_cameras;
    std::vector<std::vector<uint8_t>> m_labels;
    // Per view: decoded data, or the decode error (both empty until first use).
    mutable std::vector<std::unique_ptr<ViewData>> m_views;
    mutable std::vector<std::optional<Error>> m_viewErrors;
};

}  // namespace tessera::editor
