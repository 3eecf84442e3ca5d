#include "tessera/ui/DebugPanel.h"

#include <imgui.h>

#include <array>

#include "tessera/ui/CameraResolution.h"

namespace tessera::ui {
namespace {

// The label colours of the paper's Figure 4, as the renderer's tint uses them.
const std::array<ImVec4, 4> kLabelColours{ImVec4(0.45f, 0.0f, 0.0f, 1.0f),
                                          ImVec4(0.85f, 0.25f, 0.25f, 1.0f),
                                          ImVec4(0.2f, 0.35f, 0.95f, 1.0f),
                                          ImVec4(0.15f, 0.7f, 0.3f, 1.0f)};
const std::array<const char*, 4> kLabelNames{"FPLAN", "PLAN", "SWARP", "MESH"};

void passTimes(const PanelInput& in) {
    const renderer::FrameStats& s = in.stats;
    if (!ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingFixedFit)) return;
    ImGui::TableSetupColumn("pass");
    ImGui::TableSetupColumn("GPU ms");
    ImGui::TableSetupColumn("CPU ms");
    ImGui::TableHeadersRow();
    const auto row = [](const char* name, double gpu, double cpu) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        ImGui::TableNextColumn();
        if (gpu >= 0) ImGui::Text("%.3f", gpu); else ImGui::TextUnformatted("-");
        ImGui::TableNextColumn();
        if (cpu >= 0) ImGui::Text("%.3f", cpu); else ImGui::TextUnformatted("-");
    };
    row("view selection", -1, s.cpuSelectMs);
    row("warp solve", s.gpuWarpSolveMs, s.cpuWarpSolveMs);
    row("layers (planar + warp)", s.gpuLayersMs, -1);
    row("blend", s.gpuBlendMs, -1);
    row("hole fill", s.gpuHoleFillMs, -1);
    row("record", -1, s.cpuRecordMs);
    row("UI", -1, in.uiCpuMs);
    row("host (thread CPU)", -1, in.hostCpuMs);
    row("total", s.gpuTotalMs, -1);
    ImGui::EndTable();
}

void viewsAndStreaming(const PanelInput& in) {
    const renderer::FrameStats& s = in.stats;
    ImGui::TextUnformatted("Views in use:");
    for (int index : s.viewsUsed) {
        if (index < 0) continue;
        const bool named = in.views && static_cast<size_t>(index) < in.views->size();
        ImGui::BulletText("%d %s", index, named ? (*in.views)[static_cast<size_t>(index)].name.c_str() : "");
    }
    ImGui::Text("Resident %d / %zu views, %.1f / %.0f MiB", s.residentViews,
                in.views ? in.views->size() : size_t{0},
                static_cast<double>(s.gpuBytesResident) / (1 << 20),
                static_cast<double>(in.gpuBudgetBytes) / (1 << 20));
    ImGui::Text("Pending loads %d, failed %d", s.pendingLoads, s.failedViews);
    for (const std::string& failure : in.failedViews)
        ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "failed: %s", failure.c_str());
    ImGui::Text("Holes filled: %.2f %% of pixels", 100.0 * s.holeFraction);
}

void modeAndTint(PanelState& state) {
    int mode = static_cast<int>(state.settings.mode);
    for (renderer::RenderMode m : renderer::kAllModes) {
        ImGui::RadioButton(renderer::modeName(m), &mode, static_cast<int>(m));
        ImGui::SameLine();
    }
    ImGui::NewLine();
    state.settings.mode = static_cast<renderer::RenderMode>(mode);
    ImGui::Checkbox("Tint by label", &state.settings.labelTint);
    ImGui::SameLine();
    ImGui::Checkbox("Fill holes", &state.settings.fillHoles);
}

// The blend's rules, live: each is what a tessera-view flag turns off for a whole run
// (--blend-views, --no-confidence, --no-confidence-fill, --no-agreement-fill, --no-exposure,
// --no-lone-view-fill, --no-visibility-test, --no-seam-fill, --bilinear), here to see what
// each does to the picture. All are frame uniforms: a toggle costs no upload.
void blendRules(PanelState& state) {
    renderer::RenderSettings& s = state.settings;
    ImGui::SliderInt("views blended", &s.blendViews, 1, renderer::kMaxViewsPerFrame);
    ImGui::Checkbox("consistency weights", &s.confidenceWeights);
    ImGui::SameLine();
    ImGui::Checkbox("confidence fill", &s.confidenceFill);
    ImGui::Checkbox("agreement fill", &s.agreementFill);
    ImGui::SameLine();
    ImGui::Checkbox("exposure divided out", &s.exposureAgreement);
    ImGui::Checkbox("lone view fill", &s.loneViewFill);
    ImGui::SameLine();
    ImGui::Checkbox("visibility test", &s.visibilityTest);
    ImGui::Checkbox("seam fill", &s.seamFill);
    ImGui::SameLine();
    ImGui::Checkbox("bicubic", &s.bicubic);
}

void pathControls(const PanelInput& in, PanelState& state, PanelActions& actions) {
    std::array<char, 512> buffer{};
    state.pathFile.copy(buffer.data(), buffer.size() - 1);
    if (ImGui::InputText("file", buffer.data(), buffer.size())) state.pathFile = buffer.data();
    actions.toggleRecording = ImGui::Button(in.recording ? "Stop recording" : "Record");
    ImGui::SameLine();
    if (in.recording) {
        actions.addKeyframe = ImGui::Button("Add keyframe");
        ImGui::SameLine();
    }
    actions.savePath = ImGui::Button("Save");
    ImGui::SameLine();
    actions.loadPath = ImGui::Button("Load");
    ImGui::SameLine();
    if (in.playing) actions.stopPath = ImGui::Button("Stop");
    else actions.playPath = ImGui::Button("Play");
    ImGui::Text("%zu keyframes recorded%s", in.recordedKeyframes, in.recording ? " (recording)" : "");
    if (in.playing) ImGui::Text("playing %.1f / %.1f s", in.playTime, in.playDuration);
    if (!in.pathMessage.empty()) ImGui::TextWrapped("%s", in.pathMessage.c_str());
}

}  // namespace

PanelActions drawDebugPanel(const PanelInput& input, PanelState& state) {
    PanelActions actions;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (!ImGui::Begin("Tessera (F1 hides)")) {
        ImGui::End();
        return actions;
    }
    if (input.frameTimes) {
        ImGui::Text("%.1f FPS  (%.2f ms)", input.frameTimes->fps(), input.frameTimes->meanMs());
        input.frameTimes->draw("##frametimes");
    }
    if (input.dynamicResolution || input.renderWidth > 0)
        ImGui::TextUnformatted(resolutionText(input.dynamicResolution, input.resolutionScale, input.refining,
                                              input.targetFps, input.renderWidth, input.renderHeight)
                                   .c_str());
    if (ImGui::CollapsingHeader("Time per pass", ImGuiTreeNodeFlags_DefaultOpen)) passTimes(input);
    if (ImGui::CollapsingHeader("Superpixels drawn", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (size_t l = 0; l < kLabelNames.size(); ++l) {
            ImGui::ColorButton(kLabelNames[l], kLabelColours[l], ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
            ImGui::SameLine();
            ImGui::Text("%-6s %u", kLabelNames[l], input.stats.superpixelsDrawn[l]);
        }
    }
    if (ImGui::CollapsingHeader("Views and streaming", ImGuiTreeNodeFlags_DefaultOpen))
        viewsAndStreaming(input);
    if (ImGui::CollapsingHeader("Mode", ImGuiTreeNodeFlags_DefaultOpen)) modeAndTint(state);
    if (ImGui::CollapsingHeader("Blend")) blendRules(state);  // closed: most sessions never open it
    if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        const Eigen::Vector3d& p = input.cameraPosition;
        ImGui::Text("position %.3f %.3f %.3f", p.x(), p.y(), p.z());
        ImGui::Text("speed %.2f /s (wheel)", input.moveSpeed);
        actions.jumpToNearestView = ImGui::Button("Nearest view (N)");
        ImGui::SameLine();
        actions.resetCamera = ImGui::Button("Reset (R)");
    }
    if (ImGui::CollapsingHeader("Path", ImGuiTreeNodeFlags_DefaultOpen))
        pathControls(input, state, actions);
    ImGui::End();
    return actions;
}

}  // namespace tessera::ui
