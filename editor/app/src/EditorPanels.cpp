#include "EditorPanels.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "tessera/editor/LabelShares.h"
#include "tessera/format/LabelColours.h"
#include "tessera/ibr/BlendWeights.h"
#include "tessera/editor/Pick.h"
#include "tessera/ui/CameraResolution.h"

namespace tessera::edit {
namespace {

using format::RenderLabel;
constexpr int kLabels = int(format::kLabelCount);
const auto& kLabelNames = format::kLabelNames;

ImVec4 colourOf(editor::Rgb c) { return ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1.f); }
// A label's colour for text on the dark theme: FPLAN's dark red is unreadable as it is, so
// text gets the colour lifted halfway to white (swatches, buttons and bars keep the real one).
ImVec4 textColourOf(editor::Rgb c) {
    const ImVec4 v = colourOf(c);
    return ImVec4(0.5f + 0.5f * v.x, 0.5f + 0.5f * v.y, 0.5f + 0.5f * v.z, 1.f);
}

ScreenRect clipRect() {
    const ImVec2 lo = ImGui::GetWindowDrawList()->GetClipRectMin(), hi = ImGui::GetWindowDrawList()->GetClipRectMax();
    return {lo.x, lo.y, hi.x, hi.y};
}

// The display size of a w x h image in `avail`: an integer zoom when it fits (pixel-exact
// nearest-neighbour blits), else scaled down.
ImVec2 fitImage(int w, int h, ImVec2 avail) {
    if (w <= 0 || h <= 0) return {0, 0};
    float scale = std::min(avail.x / float(w), avail.y / float(h));
    if (scale >= 1) scale = std::floor(scale);
    scale = std::max(scale, 0.05f);
    return {float(w) * scale, float(h) * scale};
}

// Records where the last widget was drawn under `id` (the replay's widget targets).
void name(PanelOutput& out, const std::string& id) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    out.targets.widgets[id] = {lo.x, lo.y, hi.x, hi.y};
}

void place(std::vector<PictureRequest>& out, PictureRequest::Kind kind, uint32_t view, ImVec2 size) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    out.push_back({kind, view, {p.x, p.y, p.x + size.x, p.y + size.y}, clipRect()});
}

// Windows showing pictures draw no background: the pictures are blitted onto the canvas
// under the UI, and ImGui's (nearly opaque) window background would otherwise dim them. The
// canvas is cleared to a dark grey, so such a window still has a plain background.
void window(const char* name, float x, float y, float w, float h, bool showsPictures = false) {
    ImGui::SetNextWindowPos({x, y}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize({w, h}, ImGuiCond_FirstUseEver);
    ImGui::Begin(name, nullptr, showsPictures ? ImGuiWindowFlags_NoBackground : ImGuiWindowFlags_None);
}

void menuBar(EditorState& s, PanelOutput& out) {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Save", nullptr, false, s.scene != nullptr)) s.save(s.savePath, false);
        if (ImGui::MenuItem("Export glTF", nullptr, false, s.scene != nullptr)) s.exportGltf(s.exportPath, s.currentView);
        if (ImGui::MenuItem("Quit")) out.quit = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, s.doc.canUndo())) s.doc.undo();
        if (ImGui::MenuItem("Redo", "Ctrl+Y", false, s.doc.canRedo())) s.doc.redo();
        ImGui::EndMenu();
    }
    ImGui::TextDisabled("%s", s.status.c_str());
    ImGui::EndMainMenuBar();
}

void viewsPanel(EditorState& s, PanelOutput& out, float h) {
    window("Views", 0, 20, 190, h - 20, true);
    for (uint32_t v = 0; s.scene && v < s.scene->viewCount(); ++v) {
        const auto& rec = s.scene->cameraRecords()[v];
        if (ImGui::Selectable(fmt::format("{}: {}", v, rec.name).c_str(), v == s.currentView)) s.currentView = v;
        const float w = std::max(32.0f, ImGui::GetContentRegionAvail().x);
        const ImVec2 size{w, w * float(rec.height) / float(std::max(1u, rec.width))};
        // Only thumbnails on screen are requested (each is decoded and uploaded once).
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const ScreenRect clip = clipRect();
        if (p.y + size.y >= clip.y0 && p.y <= clip.y1) place(out.pictures, PictureRequest::Kind::Thumbnail, v, size);
        ImGui::PushID(int(v));
        if (ImGui::InvisibleButton("thumb", size)) s.currentView = v;
        name(out, fmt::format("views.{}", v));
        ImGui::PopID();
    }
    ImGui::End();
}

std::vector<uint32_t> brushIds(const editor::ViewData& d, int cx, int cy, float radius) {
    std::vector<uint32_t> ids;
    const int r = int(std::ceil(radius));
    for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x)
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius)
                if (auto id = editor::superpixelAt(d.labelMap, x, y)) ids.push_back(*id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

void inputViewPanel(EditorState& s, PanelOutput& out) {
    window("Input view", 190, 20, 420, 390, true);
    if (!s.scene) {
        ImGui::TextUnformatted("No package open (Package panel).");
        ImGui::End();
        return;
    }
    auto& o = s.overlay;
    const char* kinds[] = {"labels", "real samples", "synthetic depth", "PLAN-able", "posterior margin"};
    int kind = int(o.kind);
    ImGui::SetNextItemWidth(140);
    if (ImGui::Combo("overlay", &kind, kinds, editor::kOverlayKindCount)) o.kind = editor::OverlayKind(kind);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("opacity", &o.opacity, 0, 1);
    for (int l = 0; l < kLabels; ++l) {
        ImGui::PushStyleColor(ImGuiCol_Text, textColourOf(editor::kLabelColours[size_t(l)]));
        ImGui::Checkbox(kLabelNames[l], &o.showLabel[size_t(l)]);
        ImGui::PopStyleColor();
        ImGui::SameLine();
    }
    ImGui::Checkbox("boundaries", &o.boundaries);
    ImGui::Checkbox("brush (B)", &s.brush);
    name(out, "input.brush");
    if (s.brush) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(90);
        ImGui::Combo("label (1-4)", &s.brushLabel, kLabelNames.data(), kLabels);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(90);
        ImGui::SliderFloat("##radius", &s.brushRadius, 1, 40, "radius %.0f px");
    }
    auto data = s.scene->view(s.currentView);
    if (!data) {
        ImGui::TextWrapped("%s", data.error().message.c_str());
        ImGui::End();
        return;
    }
    const editor::ViewData& d = **data;
    const ImVec2 size = fitImage(d.width, d.height, ImGui::GetContentRegionAvail());
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    place(out.pictures, PictureRequest::Kind::Overlay, s.currentView, size);
    out.targets.images["overlay"] = {{origin.x, origin.y, origin.x + size.x, origin.y + size.y}, d.width, d.height};
    ImGui::InvisibleButton("overlay", size);
    s.hovered.reset();
    if (ImGui::IsItemHovered()) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        if (auto px = editor::imagePixelFromDisplay({origin.x, origin.y}, {size.x, size.y}, d.width, d.height, {m.x, m.y})) {
            if (auto id = editor::superpixelAt(d.labelMap, px->x, px->y)) s.hovered = SuperpixelRef{s.currentView, *id};
            if (s.brush && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
                if (!s.doc.inStroke()) s.doc.beginStroke();
                for (uint32_t id : brushIds(d, px->x, px->y, s.brushRadius))
                    (void)s.doc.paint(s.currentView, id, RenderLabel(s.brushLabel));
            } else if (!s.brush && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && s.hovered) {
                s.pinned = s.hovered;
            }
        }
    }
    if (s.doc.inStroke() && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) s.doc.endStroke();
    ImGui::End();
}

void inspectorPanel(EditorState& s, PanelOutput& out) {
    window("Superpixel inspector", 190, 410, 420, 390);
    const std::optional<SuperpixelRef> ref = s.pinned ? s.pinned : s.hovered;
    if (!s.scene || !ref) {
        ImGui::TextUnformatted("Hover a superpixel in the input view; click to pin it.");
        ImGui::End();
        return;
    }
    auto data = s.scene->view(ref->view);
    if (!data || ref->superpixel >= (*data)->superpixels.size()) {
        ImGui::End();
        return;
    }
    const auto& r = (*data)->superpixels[ref->superpixel];
    const auto label = s.doc.label(ref->view, ref->superpixel);
    ImGui::Text("view %u  superpixel %u  %s", ref->view, ref->superpixel, s.pinned ? "(pinned)" : "(hover)");
    ImGui::SameLine();
    ImGui::TextColored(textColourOf(editor::labelColour(label)), "%s", kLabelNames[int(label)]);
    if (s.pinned) {
        if (ImGui::SmallButton("unpin")) s.pinned.reset();
        name(out, "inspector.unpin");
    }
    ImGui::Text("pixels %u  box [%d,%d)-[%d,%d)", r.pixelCount, r.x0, r.y0, r.x1, r.y1);
    ImGui::Text("samples: %u real, %u synthetic%s%s", r.realSamples, r.syntheticSamples,
                (r.flags & format::kSuperpixelSyntheticDepth) ? "  (depth synthesised)" : "",
                (r.flags & format::kSuperpixelSky) ? "  (sky/far)" : "");
    ImGui::Text("FPLAN depth %.4f", r.fplanDepth);
    if (r.flags & format::kSuperpixelHasPlane)
        ImGui::Text("PLAN plane n=(%.3f, %.3f, %.3f) d=%.3f  inliers %.0f%%", r.planPlane[0], r.planPlane[1],
                    r.planPlane[2], r.planPlane[3], 100.0 * r.planInlierRatio);
    else
        ImGui::TextUnformatted("PLAN: no plane fitted");
    ImGui::Text("set label:");
    for (int l = 0; l < kLabels; ++l) {
        ImGui::SameLine();
        ImGui::PushStyleColor(ImGuiCol_Button, colourOf(editor::kLabelColours[size_t(l)]));
        const std::string button = fmt::format("{} ({})##set{}", kLabelNames[l], l + 1, l);
        if (ImGui::Button(button.c_str())) (void)s.doc.setLabel(ref->view, ref->superpixel, RenderLabel(l));
        name(out, std::string("inspector.") + kLabelNames[l]);
        ImGui::PopStyleColor();
    }
    // The MAP decision: summed terms and the posterior per label, with a bar chart of the
    // posteriors relative to the worst; and per label the photo-consistency the blend weighs
    // the superpixel's fragments by (format 1.2; "-" where it was not evaluated).
    if (ImGui::BeginTable("sums", 5, ImGuiTableFlags_Borders)) {
        for (const char* h : {"label", "sum log p_geom", "sum log p_photo", "log posterior", "RMS error (blend weight)"})
            ImGui::TableSetupColumn(h);
        ImGui::TableHeadersRow();
        for (int l = 0; l < kLabels; ++l) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(textColourOf(editor::kLabelColours[size_t(l)]), "%s", kLabelNames[l]);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", r.likelihood[size_t(l)].logGeom);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", r.likelihood[size_t(l)].logPhoto);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", r.likelihood[size_t(l)].logPosterior);
            ImGui::TableNextColumn();
            const double rms = format::decodePhotoError(r.photoError[size_t(l)]);
            if (rms < 0)
                ImGui::TextUnformatted("-");
            else
                ImGui::Text("%.3f (%.2f)", rms, ibr::blendConfidence(float(rms)));
        }
        ImGui::EndTable();
    }
    float lo = 1e30f, hi = -1e30f;
    for (const auto& l : r.likelihood) lo = std::min(lo, l.logPosterior), hi = std::max(hi, l.logPosterior);
    const float span = std::max(1e-6f, hi - lo);
    for (int l = 0; l < kLabels; ++l) {
        ImGui::PushStyleColor(ImGuiCol_PlotHistogram, colourOf(editor::kLabelColours[size_t(l)]));
        ImGui::ProgressBar(0.05f + 0.95f * (r.likelihood[size_t(l)].logPosterior - lo) / span, {-1, 12}, kLabelNames[l]);
        ImGui::PopStyleColor();
    }
    const auto terms = editor::EditorScene::termsOf(**data, ref->superpixel);
    ImGui::Text("per target view (%zu):", terms.size());
    if (ImGui::BeginTable("terms", 7, ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY, {0, 140})) {
        for (const char* h : {"view", "geom F", "geom P", "geom S", "photo F", "photo P", "photo S"})
            ImGui::TableSetupColumn(h);
        ImGui::TableHeadersRow();
        for (const auto& t : terms) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::Text("%u", t.targetView);
            for (float v : t.logGeom) ImGui::TableNextColumn(), ImGui::Text("%.2f", v);
            for (float v : t.logPhoto) ImGui::TableNextColumn(), ImGui::Text("%.2f", v);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

void novelPanel(EditorState& s, const PanelInput& in, PanelOutput& out) {
    window("Novel view", 610, 20, 670, 390, true);
    const char* modes[] = {"selective", "fplan", "plan", "swarp", "mesh"};  // by RenderMode
    int mode = int(s.render.mode);
    ImGui::SetNextItemWidth(110);
    if (ImGui::Combo("mode", &mode, modes, int(renderer::kAllModes.size()))) s.render.mode = renderer::RenderMode(mode);
    ImGui::SameLine();
    ImGui::Checkbox("label tint", &s.render.labelTint);
    ImGui::SameLine();
    ImGui::TextDisabled("left click: pick  right drag: look  WASD");
    if (in.renderWidth > 0) {
        // The scale on the same line (the picture keeps its area), the viewer's panel line
        // in its tooltip.
        ImGui::SameLine();
        ImGui::Text("%.0f%% %dx%d", 100 * in.resolutionScale, in.renderWidth, in.renderHeight);
        if (ImGui::IsItemHovered()) {
            const std::string line = ui::resolutionText(in.dynamicResolution, in.resolutionScale, in.refining,
                                                        in.targetFps, in.renderWidth, in.renderHeight);
            ImGui::SetTooltip("%s%s", line.c_str(),
                              in.dynamicResolution ? "" : "\ndynamic resolution off (--no-dynamic-resolution, "
                                                          "or a screenshot, replay or state dump)");
        }
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 size{std::max(64.0f, std::floor(avail.x)), std::max(64.0f, std::floor(avail.y))};
    const ImVec2 p = ImGui::GetCursorScreenPos();
    out.novelRect = {p.x, p.y, p.x + size.x, p.y + size.y};
    if (s.scene) place(out.pictures, PictureRequest::Kind::Novel, 0, size);
    out.targets.images["novel"] = {out.novelRect, in.novelWidth, in.novelHeight};
    ImGui::InvisibleButton("novel", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    out.novelHovered = ImGui::IsItemHovered();
    if (out.novelHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && in.novelWidth > 0) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        // The centre of the frame pixel under the mouse (ImGui's mouse positions are whole
        // screen pixels, the corners of the frame's pixels when it is shown 1:1).
        const double x = std::floor((m.x - p.x) / size.x * float(in.novelWidth));
        const double y = std::floor((m.y - p.y) / size.y * float(in.novelHeight));
        out.novelClick = Eigen::Vector2d(std::clamp(x, 0.0, in.novelWidth - 1.0) + 0.5,
                                         std::clamp(y, 0.0, in.novelHeight - 1.0) + 0.5);
    }
    ImGui::End();
}

void statisticsPanel(EditorState& s) {
    window("Statistics", 610, 410, 330, 390);
    if (!s.scene) {
        ImGui::End();
        return;
    }
    const editor::LabelShares shares = editor::computeLabelShares(s.doc.allLabels());
    ImGui::Text("%% superpixels per label (Table 1), %zu edited", s.doc.changedCount());
    if (ImGui::BeginTable("stats", 1 + kLabels, ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY)) {
        ImGui::TableSetupScrollFreeze(0, 2);
        ImGui::TableSetupColumn("view");
        for (const char* h : kLabelNames) ImGui::TableSetupColumn(h);
        ImGui::TableHeadersRow();
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted("mean ± sd");
        for (size_t l = 0; l < format::kLabelCount; ++l)
            ImGui::TableNextColumn(), ImGui::Text("%.1f ± %.1f", shares.meanPercent[l], shares.sdPercent[l]);
        for (size_t v = 0; v < shares.viewPercent.size(); ++v) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::Text("%zu", v);
            for (size_t l = 0; l < format::kLabelCount; ++l) ImGui::TableNextColumn(), ImGui::Text("%.1f", shares.viewPercent[v][l]);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

void packagePanel(EditorState& s, PanelOutput& out) {
    window("Package", 940, 410, 340, 170);
    ImGui::SetNextItemWidth(230);
    ImGui::InputText("##open", &s.openPath);
    name(out, "package.open-path");
    ImGui::SameLine();
    if (ImGui::Button("Open")) s.open(s.openPath);
    name(out, "package.open");
    if (s.scene) {
        ImGui::SetNextItemWidth(230);
        ImGui::InputText("##save", &s.savePath);
        name(out, "package.save-path");
        ImGui::SameLine();
        if (ImGui::Button("Save as")) {
            std::error_code ec;
            if (std::filesystem::equivalent(s.savePath, s.scene->path(), ec)) s.confirmOverwrite = true;
            else s.save(s.savePath, false);
        }
        name(out, "package.save-as");
        ImGui::SetNextItemWidth(170);
        ImGui::InputText("##export", &s.exportPath);
        name(out, "package.export-path");
        ImGui::SameLine();
        if (ImGui::Button("Export glTF")) s.exportGltf(s.exportPath, s.currentView);
        name(out, "package.export");
        ImGui::Text("%zu superpixels edited%s", s.doc.changedCount(), s.doc.dirty() ? " (unsaved)" : "");
    }
    ImGui::End();
    if (s.confirmOverwrite) ImGui::OpenPopup("Overwrite?");
    if (ImGui::BeginPopupModal("Overwrite?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s is the open package. Overwrite it?", s.savePath.c_str());
        if (ImGui::Button("Overwrite")) {
            s.save(s.savePath, true);
            s.confirmOverwrite = false;
            ImGui::CloseCurrentPopup();
        }
        name(out, "package.overwrite");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            s.confirmOverwrite = false;
            s.status = "not saved: " + s.savePath + " is the open package";
            ImGui::CloseCurrentPopup();
        }
        name(out, "package.cancel");
        ImGui::EndPopup();
    }
}

void pathPanel(EditorState& s, PanelOutput& out) {
    window("Camera path", 940, 580, 340, 220);
    if (ImGui::Button("Add")) s.addKeyframe(s.fly.pose());
    name(out, "path.add");
    ImGui::SameLine();
    if (ImGui::Button("Move here")) s.moveKeyframe(s.fly.pose());
    name(out, "path.move");
    ImGui::SameLine();
    if (ImGui::Button("Delete")) s.deleteKeyframe();
    name(out, "path.delete");
    ImGui::SameLine();
    if (!s.previewing) {
        if (ImGui::Button("Preview") && s.keyframes.size() >= 2) {
            s.previewing = true;
            s.previewTime = s.keyframes.front().time;
            out.pathPreviewStarted = true;
        }
    } else if (ImGui::Button("Stop")) {
        s.previewing = false;
    }
    ImGui::SetNextItemWidth(180);
    ImGui::InputText("##path", &s.pathFile);
    name(out, "path.file");
    ImGui::SameLine();
    if (ImGui::Button("Save")) s.savePathFile();
    name(out, "path.save");
    ImGui::SameLine();
    if (ImGui::Button("Load")) s.loadPathFile();
    name(out, "path.load");
    if (ImGui::BeginListBox("##keys", {-1, -1})) {
        for (int i = 0; i < int(s.keyframes.size()); ++i) {
            const auto& k = s.keyframes[size_t(i)];
            const std::string line = fmt::format("{:5.1f} s  ({:.2f}, {:.2f}, {:.2f})  fov {:.0f}", k.time,
                                                 k.position.x(), k.position.y(), k.position.z(), k.fovYDegrees);
            ImGui::PushID(i);
            if (ImGui::Selectable(line.c_str(), i == s.selectedKeyframe)) {
                s.selectedKeyframe = i;
                s.fly.jumpTo(k);
            }
            ImGui::PopID();
            name(out, fmt::format("path.key.{}", i));
        }
        ImGui::EndListBox();
    }
    ImGui::End();
}

void errorDialog(EditorState& s, PanelOutput& out) {
    if (!s.error.empty() && !ImGui::IsPopupOpen("Error")) ImGui::OpenPopup("Error");
    if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(600);
        ImGui::TextUnformatted(s.error.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::Button("OK")) {
            s.error.clear();
            ImGui::CloseCurrentPopup();
        }
        name(out, "error.ok");
        ImGui::EndPopup();
    }
}

}  // namespace

std::vector<std::optional<editor::Rgb>> overlayColours(const EditorState& s, const editor::ViewData& d, uint32_t v) {
    std::vector<std::optional<editor::Rgb>> colours(d.superpixels.size());
    const auto labels = s.doc.labels(v);
    for (size_t i = 0; i < colours.size() && i < labels.size(); ++i)
        colours[i] = editor::superpixelColour(s.overlay, RenderLabel(labels[i]), d.superpixels[i]);
    return colours;
}

PanelOutput drawPanels(EditorState& s, const PanelInput& in) {
    PanelOutput out;
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantTextInput) {
        if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) s.doc.undo();
        if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) s.doc.redo();
        if (!io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_B)) s.brush = !s.brush;
        for (int l = 0; l < kLabels && s.scene; ++l) {
            if (io.KeyCtrl || !ImGui::IsKeyPressed(GLFW_KEY_1 + l)) continue;
            if (s.brush) s.brushLabel = l;
            else if (s.pinned) (void)s.doc.setLabel(s.pinned->view, s.pinned->superpixel, RenderLabel(l));
        }
    }
    menuBar(s, out);
    viewsPanel(s, out, in.windowHeight);
    inputViewPanel(s, out);
    inspectorPanel(s, out);
    novelPanel(s, in, out);
    statisticsPanel(s);
    packagePanel(s, out);
    pathPanel(s, out);
    errorDialog(s, out);
    return out;
}

}  // namespace tessera::edit
