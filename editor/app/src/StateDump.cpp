#include "StateDump.h"

#include "tessera/core/FileIO.h"
#include "tessera/format/LabelColours.h"

namespace tessera::edit {
namespace {

using Json = nlohmann::json;
const auto& kLabelNames = format::kLabelNames;

Json refJson(const std::optional<SuperpixelRef>& r) {
    if (!r) return nullptr;
    return {{"view", r->view}, {"superpixel", r->superpixel}};
}

}  // namespace

Json cameraJson(const ibr::Camera& c) {
    const auto& k = c.intrinsics();
    Json rotation = Json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({c.rotation()(r, 0), c.rotation()(r, 1), c.rotation()(r, 2)});
    return {{"fx", k.fx},
            {"fy", k.fy},
            {"cx", k.cx},
            {"cy", k.cy},
            {"width", k.width},
            {"height", k.height},
            {"rotation", rotation},
            {"translation", {c.translation().x(), c.translation().y(), c.translation().z()}}};
}

Json stateJson(const EditorState& s, const DumpContext& c) {
    Json j;
    j["frame"] = c.frame;
    j["package"] = s.scene ? s.scene->path().string() : std::string();
    j["current_view"] = s.currentView;
    j["hovered"] = refJson(s.hovered);
    j["pinned"] = refJson(s.pinned);
    // What the inspector shows: the pinned superpixel, else the hovered one.
    const auto shown = s.pinned ? s.pinned : s.hovered;
    if (s.scene && shown && shown->view < s.doc.viewCount() && shown->superpixel < s.doc.labels(shown->view).size()) {
        const uint8_t label = s.doc.labels(shown->view)[shown->superpixel];
        j["inspector"] = {{"view", shown->view},
                          {"superpixel", shown->superpixel},
                          {"label", kLabelNames[label]},
                          {"pinned", s.pinned.has_value()}};
    } else {
        j["inspector"] = nullptr;
    }
    j["brush"] = {{"on", s.brush}, {"label", kLabelNames[size_t(std::clamp(s.brushLabel, 0, int(format::kLabelCount) - 1))]}, {"radius", s.brushRadius}};
    Json changed = Json::array();
    if (s.scene) {
        const auto& stored = s.scene->storedLabels();
        for (uint32_t v = 0; v < s.doc.viewCount() && v < stored.size(); ++v) {
            const auto labels = s.doc.labels(v);
            for (uint32_t i = 0; i < labels.size() && i < stored[v].size(); ++i)
                if (labels[i] != stored[v][i])
                    changed.push_back({{"view", v}, {"superpixel", i}, {"from", kLabelNames[stored[v][i]]},
                                       {"to", kLabelNames[labels[i]]}});
        }
    }
    j["labels_changed"] = changed;
    j["unsaved_changes"] = s.doc.changedCount();
    j["undo_depth"] = s.doc.undoDepth();
    j["redo_depth"] = s.doc.redoDepth();
    Json keys = Json::array();
    for (const auto& k : s.keyframes)
        keys.push_back({{"time", k.time},
                        {"position", {k.position.x(), k.position.y(), k.position.z()}},
                        {"fov_y_degrees", k.fovYDegrees}});
    j["keyframes"] = keys;
    j["selected_keyframe"] = s.selectedKeyframe;
    j["path_file"] = s.pathFile;
    j["save_path"] = s.savePath;
    j["status"] = s.status;
    j["error"] = s.error;
    j["confirm_overwrite"] = s.confirmOverwrite;
    if (s.lastPick) {
        Json views = Json::array();
        for (uint32_t v : s.lastPick->views) views.push_back(v);
        j["last_pick"] = {{"pixel", {s.lastPick->pixel.x(), s.lastPick->pixel.y()}},
                          {"camera", cameraJson(s.lastPick->camera)},
                          {"views", views},
                          {"hit", refJson(s.lastPick->hit)}};
    } else {
        j["last_pick"] = nullptr;
    }
    j["novel_camera"] = c.novelCamera ? cameraJson(*c.novelCamera) : Json(nullptr);
    j["views_used"] = c.viewsUsed;
    j["novel_render"] = {{"width", c.renderWidth},
                         {"height", c.renderHeight},
                         {"scale", c.resolutionScale},
                         {"dynamic_resolution", c.dynamicResolution}};
    j["renderer_refresh"] = {{"ms", s.rendererRefreshMs}, {"views", s.rendererRefreshViews}};
    return j;
}

Status writeStateJson(const std::filesystem::path& file, const EditorState& s, const DumpContext& c) {
    const std::string text = stateJson(s, c).dump(2) + "\n";
    return writeFileAtomic(file, std::as_bytes(std::span(text.data(), text.size())));
}

}  // namespace tessera::edit
