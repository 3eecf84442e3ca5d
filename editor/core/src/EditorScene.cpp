#include "tessera/editor/EditorScene.h"

#include <stb_image.h>

#include <algorithm>

#include "tessera/ibr/PackageCamera.h"

namespace tessera::editor {

Result<std::unique_ptr<EditorScene>> EditorScene::open(const std::filesystem::path& path) {
    TESSERA_TRY(auto reader, format::PackageReader::open(path));
    std::unique_ptr<EditorScene> scene(new EditorScene(std::move(reader)));
    scene->m_path = path;
    for (uint32_t v = 0; v < scene->m_reader.viewCount(); ++v) {
        TESSERA_TRY(auto record, scene->m_reader.camera(v));
        TESSERA_TRY(auto labels, scene->m_reader.labels(v));
        scene->m_cameras.push_back(ibr::cameraFromRecord(record));
        scene->m_records.push_back(std::move(record));
        scene->m_labels.push_back(std::move(labels));
    }
    scene->m_views.resize(scene->m_reader.viewCount());
    scene->m_viewErrors.resize(scene->m_reader.viewCount());
    return scene;
}

namespace {

Status decodeView(const format::PackageReader& reader, uint32_t v, ViewData* data) {
    TESSERA_TRY(const auto image, reader.colourImage(v));
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(image.bytes.data()),
                                            static_cast<int>(image.bytes.size()), &w, &h, &channels, 4);
    if (!pixels) return makeError("{}: view {}: the colour image does not decode ({})", reader.name(), v, stbi_failure_reason());
    data->rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    data->width = w;
    data->height = h;
    TESSERA_TRY(data->labelMap, reader.labelMap(v));
    if (int(data->labelMap.width) != w || int(data->labelMap.height) != h)
        return makeError("{}: view {}: the label map is {}x{}, the image {}x{}", reader.name(), v,
                         data->labelMap.width, data->labelMap.height, w, h);
    TESSERA_TRY(data->superpixels, reader.superpixels(v));
    if (reader.has(format::ChunkType::LikelihoodTerms, v)) {
        TESSERA_TRY(data->terms, reader.likelihoodTerms(v));
        std::stable_sort(data->terms.begin(), data->terms.end(), [](const auto& a, const auto& b) {
            return a.superpixel != b.superpixel ? a.superpixel < b.superpixel : a.targetView < b.targetView;
        });
    }
    return {};
}

}  // namespace

Result<const ViewData*> EditorScene::view(uint32_t index) const {
    if (index >= m_views.size()) return makeError("{}: no view {}", m_path.string(), index);
    if (m_viewErrors[index]) return *m_viewErrors[index];
    if (!m_views[index]) {
        auto data = std::make_unique<ViewData>();
        if (const Status s = decodeView(m_reader, index, data.get()); !s) {
            m_viewErrors[index] = s.error();
            return s.error();
        }
        m_views[index] = std::move(data);
    }
    return static_cast<const ViewData*>(m_views[index].get());
}

std::span<const format::LikelihoodTerm> EditorScene::termsOf(const ViewData& view, uint32_t superpixel) {
    const auto lo = std::lower_bound(view.terms.begin(), view.terms.end(), superpixel,
                                     [](const auto& t, uint32_t s) { return t.superpixel < s; });
    auto hi = lo;
    while (hi != view.terms.end() && hi->superpixel == superpixel) ++hi;
    return {lo, hi};
}

}  // namespace tessera::editor
