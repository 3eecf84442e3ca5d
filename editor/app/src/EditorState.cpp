#include "EditorState.h"

#include <fmt/format.h>

#include "tessera/core/Log.h"
#include "tessera/export/GltfExport.h"
#include "tessera/editor/LabelSave.h"

namespace tessera::edit {

void EditorState::fail(const std::string& message) {
    logError("{}", message);  // the stderr line; the dialog shows the same text
    error = message;
    status = "error: " + message;
}

bool EditorState::open(const std::string& path) {
    auto opened = editor::EditorScene::open(path);
    if (!opened) {
        fail(opened.error().message);
        return false;
    }
    auto loaded = editor::LabelDocument::fromLabels((*opened)->storedLabels());
    if (!loaded) {
        fail(fmt::format("{}: {}", path, loaded.error().message));
        return false;
    }
    scene = std::move(opened).value();
    doc = std::move(loaded).value();
    currentView = 0;
    hovered.reset();
    pinned.reset();
    openPath = path;
    savePath = path.size() > 4 && path.ends_with(".tpk") ? path.substr(0, path.size() - 4) + "-edited.tpk" : path + ".edited.tpk";
    exportPath = "view.glb";
    lastPick.reset();
    status = fmt::format("opened {} ({} views)", path, scene->viewCount());
    return true;
}

bool EditorState::save(const std::string& path, bool confirmed) {
    if (!scene) return false;
    editor::SaveOptions options;
    options.overwriteOpenFile = confirmed;
    const Status saved = editor::saveWithLabels(scene->reader(), scene->path(), doc.allLabels(), path, options);
    if (!saved) {
        fail(saved.error().message);  // nothing lost: the edits stay in the document
        return false;
    }
    const size_t changed = doc.changedCount();
    doc.markSaved();
    status = fmt::format("saved {} ({} superpixels changed)", path, changed);
    logInfo("{}", status);
    return true;
}

bool EditorState::exportGltf(const std::string& path, uint32_t view) {
    if (!scene || view >= scene->viewCount()) return false;
    auto stats = exporter::exportPackageViewGltf(scene->reader(), view, doc.labels(view), path);
    if (!stats) {
        fail(stats.error().message);
        return false;
    }
    status = fmt::format("exported view {} to {}: {} triangles, {} bytes", view, path, stats->triangles, stats->bytes);
    logInfo("{}", status);
    return true;
}

void EditorState::addKeyframe(const ibr::CameraKeyframe& pose) {
    ibr::CameraKeyframe k = pose;
    k.time = keyframes.empty() ? 0.0 : keyframes.back().time + 2.0;
    keyframes.push_back(k);
    selectedKeyframe = int(keyframes.size()) - 1;
}

void EditorState::moveKeyframe(const ibr::CameraKeyframe& pose) {
    if (selectedKeyframe < 0 || selectedKeyframe >= int(keyframes.size())) return;
    const double time = keyframes[size_t(selectedKeyframe)].time;
    keyframes[size_t(selectedKeyframe)] = pose;
    keyframes[size_t(selectedKeyframe)].time = time;
}

void EditorState::deleteKeyframe() {
    if (selectedKeyframe < 0 || selectedKeyframe >= int(keyframes.size())) return;
    keyframes.erase(keyframes.begin() + selectedKeyframe);
    selectedKeyframe = std::min(selectedKeyframe, int(keyframes.size()) - 1);
}

std::optional<ibr::CameraPath> EditorState::path() const {
    auto p = ibr::CameraPath::fromKeyframes(keyframes);
    if (!p) return std::nullopt;
    return std::move(p).value();
}

bool EditorState::savePathFile() {
    auto p = ibr::CameraPath::fromKeyframes(keyframes);
    if (!p) {
        fail(fmt::format("{}: {}", pathFile, p.error().message));
        return false;
    }
    if (const Status s = p->save(pathFile); !s) {
        fail(s.error().message);
        return false;
    }
    status = fmt::format("saved {} keyframes to {}", keyframes.size(), pathFile);
    return true;
}

bool EditorState::loadPathFile() {
    auto p = ibr::CameraPath::load(pathFile);
    if (!p) {
        fail(p.error().message);
        return false;
    }
    keyframes = p->keyframes();
    selectedKeyframe = keyframes.empty() ? -1 : 0;
    status = fmt::format("loaded {} keyframes from {}", keyframes.size(), pathFile);
    return true;
}

}  // namespace tessera::edit
