// tessera-edit's window: GLFW + Vulkan + ImGui (as tessera-view), the renderer on the open
// package, the pictures the panels asked for, --screenshot, --replay and --dump-state.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fmt/format.h>
#include <cstdlib>
#include <map>

#include "EditorOptions.h"
#include "EditorPanels.h"
#include "EditorState.h"
#include "GpuImages.h"
#include "Replay.h"
#include "StateDump.h"
#include "tessera/core/Log.h"
#include "tessera/editor/Pick.h"
#include "tessera/shell/ImageOutput.h"
#include "tessera/shell/SizeOption.h"
#include "tessera/shell/WindowFrames.h"
#include "tessera/shell/WindowedGpu.h"
#include "tessera/ui/CameraResolution.h"
#include "tessera/ui/ImGuiLayer.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/VulkanCheck.h"
#include "tessera/vulkan/window/Window.h"

namespace tessera::edit {
namespace {

using Clock = std::chrono::steady_clock;

// Where the layout is remembered between runs (ImGui's ini; Debian's 1.86 has no docking).
std::string layoutFile() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    std::filesystem::path dir = xdg && *xdg ? std::filesystem::path(xdg) : home ? std::filesystem::path(home) / ".config" : "";
    if (dir.empty()) return {};
    dir /= "tessera";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return ec ? std::string() : (dir / "tessera-edit.ini").string();
}

std::vector<uint8_t> downscale(const editor::ViewData& d, int width, int& height) {
    height = std::max(1, int(std::lround(double(width) * d.height / std::max(1, d.width))));
    std::vector<uint8_t> out(size_t(width) * size_t(height) * 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int sx = std::min(d.width - 1, x * d.width / width), sy = std::min(d.height - 1, y * d.height / height);
            std::memcpy(&out[(size_t(y) * size_t(width) + size_t(x)) * 4], &d.rgba[(size_t(sy) * size_t(d.width) + size_t(sx)) * 4], 4);
        }
    return out;
}

using Gpu = shell::WindowedGpu;

struct DeviceObjects {
    std::unique_ptr<renderer::Renderer> renderer;
    std::unique_ptr<shell::WindowFrames> window;
    Canvas canvas;
    GpuPicture overlay;
    std::map<uint32_t, GpuPicture> thumbnails;
    std::filesystem::path rendererPackage;  // the open package
};

// Screenshots, replays and state dumps are of the full-size novel view, whatever the frame
// times: dynamic resolution is off for them (as for tessera-view's screenshots).
bool deterministicRun(const EditorOptions& o) {
    return !o.screenshot.empty() || !o.replay.empty() || !o.dumpState.empty();
}

class Editor {
public:
    Editor(const EditorOptions& o, Gpu& gpu, DeviceObjects& d)
        : m_o(o), m_gpu(gpu), m_d(d),
          m_resolution(o.shared.targetFps, o.shared.dynamicResolution && !deterministicRun(o)) {}
    Status run();

private:
    // What the frames of one run share.
    struct RunState {
        std::optional<ReplayPlayer> player;
        bool screenshot = false;
        bool scripted = false;  // a fixed layout (no ini) and every frame with its views resident
        int framesDone = 0;
        int novelW = 640, novelH = 360;  // the novel view's size in the last frame's layout
        ScreenRect lastNovel{};
    };
    // The window's layout of the last interactive run (not for scripted runs: theirs is fixed).
    void loadLayout();
    // The package on the command line, with its renderer; true when it could not be opened.
    bool openStartPackage();
    // A scene opened from the GUI: its renderer, the camera at its first view.
    void adoptOpenedScene();
    void homeCamera();  // the fly camera at the first view's pose
    PanelInput panelInput(VkExtent2D extent, const renderer::FrameStats& stats) const;
    Status renderNovel(VkCommandBuffer cmd, const RunState& r);
    // One frame with a swapchain image; true when the run ends with it.
    Result<bool> drawFrame(shell::WindowFrame& frame, RunState& r, double seconds);
    // Where the overlay and the novel view were drawn (the screenshot tests read it).
    void logLayout(const ScreenRect& novel) const;
    Status openRenderer(const std::filesystem::path& package);
    Status refreshRendererLabels();
    Status updateOverlay();
    void updateCamera(double seconds, const PanelOutput& out);
    void pickNovel(const Eigen::Vector2d& pixel);
    std::vector<Blit> blits(const PanelOutput& out);
    // Whether the novel view must be rendered again: the camera (or the size it is rendered
    // at), the settings or the labels changed, or views the frame wants were still streaming
    // in. An idle editor renders nothing.
    bool novelNeedsFrame(const ibr::Camera& camera, const renderer::RenderSettings& settings) const {
        const NovelKey& k = m_novelKey;
        if (k.renderer != m_d.renderer.get() || k.revision != m_rendererRevision) return true;
        if (k.settings.mode != settings.mode || k.settings.labelTint != settings.labelTint ||
            k.settings.fillHoles != settings.fillHoles)
            return true;
        const ibr::Camera& a = k.camera;
        const ibr::Camera& b = camera;
        if (a.width() != b.width() || a.height() != b.height() || a.rotation() != b.rotation() ||
            a.translation() != b.translation() || a.intrinsics().fx != b.intrinsics().fx ||
            a.intrinsics().fy != b.intrinsics().fy)
            return true;
        const renderer::FrameStats stats = m_d.renderer->lastStats();
        const int wanted = std::min<int>(4, int(m_d.renderer->views().size()) - stats.failedViews);
        const int used = int(std::count_if(stats.viewsUsed.begin(), stats.viewsUsed.end(), [](int v) { return v >= 0; }));
        return stats.pendingLoads > 0 || used < wanted;
    }
    DumpContext dumpContext(int frame) const {
        DumpContext c;
        c.frame = frame;
        c.novelCamera = m_d.renderer ? &m_novelCamera : nullptr;
        if (m_d.renderer) c.viewsUsed = m_d.renderer->lastStats().viewsUsed;
        c.renderWidth = m_renderW;
        c.renderHeight = m_renderH;
        c.resolutionScale = m_resolution.scale();
        c.dynamicResolution = m_resolution.enabled();
        return c;
    }

    const EditorOptions& m_o;
    Gpu& m_gpu;
    DeviceObjects& m_d;
    EditorState m_s;
    const editor::EditorScene* m_rendererScene = nullptr;
    uint64_t m_rendererRevision = 0;
    struct OverlayKey {
        const void* scene = nullptr;
        uint32_t view = 0;
        uint64_t revision = 0;
        editor::OverlaySettings settings;
        std::optional<SuperpixelRef> hovered, pinned;
    } m_overlayKey;
    bool m_overlayBuilt = false;
    ibr::Camera m_novelCamera;      // the novel view's camera at the view's size (picks, dumps)
    int m_novelW = 0, m_novelH = 0;  // that size
    // Dynamic resolution: the novel view is rendered at a scale of its size while the camera
    // moves (the blit onto the canvas upscales it), at full size once it stops.
    ui::CameraResolution m_resolution;
    int m_renderW = 0, m_renderH = 0;  // the size its last frame was rendered at
    ScreenRect m_overlayRect;
    double m_lookX = 0, m_lookY = 0;
    bool m_looking = false;
    std::vector<std::vector<uint8_t>> m_rendererLabels;  // what the renderer draws with
    ScreenTargets m_targets;  // the last frame's widgets and images (for the replay)
    struct NovelKey {
        const renderer::Renderer* renderer = nullptr;
        ibr::Camera camera;
        renderer::RenderSettings settings;
        uint64_t revision = 0;
    } m_novelKey;  // what the novel view's last frame showed
    bool m_novelSkipped = false;
};

bool sameKey(const auto& a, const auto& b) {
    return a.scene == b.scene && a.view == b.view && a.revision == b.revision && a.settings.kind == b.settings.kind &&
           a.settings.opacity == b.settings.opacity && a.settings.showLabel == b.settings.showLabel &&
           a.settings.boundaries == b.settings.boundaries && a.hovered == b.hovered && a.pinned == b.pinned;
}

Status Editor::openRenderer(const std::filesystem::path& package) {
    TESSERA_CHECK(m_gpu.device->waitIdle());
    m_d.renderer.reset();
    TESSERA_TRY(m_d.renderer, renderer::Renderer::open(*m_gpu.device, package));
    m_d.rendererPackage = package;
    m_rendererLabels = m_s.scene ? m_s.scene->storedLabels() : std::vector<std::vector<uint8_t>>{};
    return {};
}

// After an edit: the views whose labels differ from the renderer's get theirs in place
// (Renderer::setViewLabels rebuilds only those views' batches), so the next frame shows it.
Status Editor::refreshRendererLabels() {
    if (!m_d.renderer) return {};
    const auto start = Clock::now();
    const auto& labels = m_s.doc.allLabels();
    m_rendererLabels.resize(labels.size());
    int views = 0;
    for (size_t v = 0; v < labels.size(); ++v) {
        if (m_rendererLabels[v] == labels[v]) continue;
        TESSERA_CHECK(m_d.renderer->setViewLabels(uint32_t(v), labels[v]));
        m_rendererLabels[v] = labels[v];
        ++views;
    }
    m_s.rendererRefreshMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    m_s.rendererRefreshViews = views;
    return {};
}

Status Editor::updateOverlay() {
    if (!m_s.scene) return {};
    OverlayKey key{m_s.scene.get(), m_s.currentView, m_s.doc.revision(), m_s.overlay, m_s.hovered, m_s.pinned};
    if (m_overlayBuilt && sameKey(key, m_overlayKey)) return {};
    auto data = m_s.scene->view(m_s.currentView);
    if (!data) return {};  // the panel shows the error
    const editor::ViewData& d = **data;
    std::vector<uint32_t> highlight;
    if (m_s.hovered && m_s.hovered->view == m_s.currentView) highlight.push_back(m_s.hovered->superpixel);
    if (m_s.pinned && m_s.pinned->view == m_s.currentView) highlight.push_back(m_s.pinned->superpixel);
    const auto rgba = editor::composeOverlay(d.rgba, d.labelMap, overlayColours(m_s, d, m_s.currentView),
                                             m_s.overlay.opacity, m_s.overlay.boundaries, highlight);
    TESSERA_CHECK(uploadPicture(*m_gpu.device, rgba, d.width, d.height, m_d.overlay));
    m_overlayKey = key;
    m_overlayBuilt = true;
    return {};
}

std::vector<Blit> Editor::blits(const PanelOutput& out) {
    std::vector<Blit> list;
    for (const PictureRequest& r : out.pictures) {
        Blit b;
        b.target = r.rect;
        b.clip = r.clip;
        if (r.kind == PictureRequest::Kind::Novel) {
            if (!m_d.renderer) continue;
            b.source = m_d.renderer->outputImage();
            b.width = m_renderW;  // upscaled to the view's area
            b.height = m_renderH;
            b.sourceIsShaderRead = true;
            b.filter = VK_FILTER_LINEAR;
        } else if (r.kind == PictureRequest::Kind::Overlay) {
            if (!m_d.overlay.valid()) continue;
            b.source = m_d.overlay.image.get();
            b.width = m_d.overlay.width;
            b.height = m_d.overlay.height;
            m_overlayRect = r.rect;
        } else {
            GpuPicture& thumb = m_d.thumbnails[r.view];
            if (!thumb.valid()) {
                auto data = m_s.scene->view(r.view);
                if (!data) continue;
                int h = 0;
                const auto small = downscale(**data, 160, h);
                if (!uploadPicture(*m_gpu.device, small, 160, h, thumb)) continue;
            }
            b.source = thumb.image.get();
            b.width = thumb.width;
            b.height = thumb.height;
            b.filter = VK_FILTER_LINEAR;
        }
        list.push_back(b);
    }
    return list;
}

void Editor::updateCamera(double seconds, const PanelOutput& out) {
    const ImGuiIO& io = ImGui::GetIO();
    shell::FlyInput in;
    if (!io.WantTextInput && out.novelHovered) {
        // Through ImGui's input state (the GLFW backend fills it; a replay writes it).
        const auto held = [](int key) { return ImGui::IsKeyDown(key) ? 1.0 : 0.0; };
        in.forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
        in.right = held(GLFW_KEY_D) - held(GLFW_KEY_A);
        in.up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
        in.fast = held(GLFW_KEY_LEFT_SHIFT) > 0;
        in.wheel = io.MouseWheel;
    }
    const double x = io.MousePos.x, y = io.MousePos.y;
    const bool right = io.MouseDown[ImGuiMouseButton_Right];
    if (right && m_looking) {
        in.yawPixels = x - m_lookX;
        in.pitchPixels = y - m_lookY;
    }
    m_looking = right && (m_looking || out.novelHovered);
    m_lookX = x;
    m_lookY = y;
    if (out.pathPreviewStarted) m_s.previewTime = m_s.keyframes.front().time;
    if (m_s.previewing) {
        auto path = m_s.path();
        if (!path) {
            m_s.previewing = false;
        } else {
            m_s.previewTime += seconds;
            m_s.fly.jumpTo(path->sample(m_s.previewTime));
            if (m_s.previewTime >= path->endTime()) m_s.previewing = false;
        }
    }
    m_s.fly.update(in, seconds);
}

void Editor::pickNovel(const Eigen::Vector2d& pixel) {
    if (!m_s.scene || !m_d.renderer) return;
    std::vector<editor::PickView> views;
    for (int v : m_d.renderer->lastStats().viewsUsed) {
        if (v < 0 || uint32_t(v) >= m_s.scene->viewCount()) continue;
        auto data = m_s.scene->view(uint32_t(v));
        if (!data) continue;
        views.push_back({uint32_t(v), &m_s.scene->cameras()[size_t(v)], &(*data)->labelMap, (*data)->superpixels,
                         m_s.doc.labels(uint32_t(v))});
    }
    NovelPick pick{pixel, m_novelCamera, {}, std::nullopt};
    for (const auto& v : views) pick.views.push_back(v.index);
    const auto hit = editor::pickNovelPixel(m_novelCamera, pixel, views);
    if (hit) pick.hit = SuperpixelRef{hit->view, hit->superpixel};
    m_s.lastPick = pick;
    if (hit) {
        m_s.pinned = SuperpixelRef{hit->view, hit->superpixel};
        m_s.currentView = hit->view;
        m_s.status = fmt::format("picked view {} superpixel {}", hit->view, hit->superpixel);
    } else {
        m_s.status = "nothing under that pixel";
    }
}

void Editor::loadLayout() {
    static std::string ini;  // ImGui keeps the pointer
    ini = layoutFile();
    ImGui::GetIO().IniFilename = ini.empty() ? nullptr : ini.c_str();
    if (!ini.empty()) ImGui::LoadIniSettingsFromDisk(ini.c_str());
}

void Editor::homeCamera() {
    if (m_d.renderer && !m_d.renderer->views().empty())
        m_s.fly = shell::FlyCamera(ibr::keyframeFromCamera(m_d.renderer->views()[0].camera, 0), 1.0);
}

bool Editor::openStartPackage() {
    bool openFailed = false;
    if (!m_o.package.empty()) {
        openFailed = !m_s.open(m_o.package);
        if (!openFailed) {
            const Status r = openRenderer(m_s.scene->path());
            if (!r) {
                m_s.fail(r.error().message);
                openFailed = true;
            }
        }
    }
    if (m_s.scene && m_d.renderer && !m_d.renderer->views().empty()) {
        homeCamera();
        m_rendererScene = m_s.scene.get();
        m_rendererRevision = m_s.doc.revision();
    }
    return openFailed;
}

void Editor::adoptOpenedScene() {
    if (const Status r = openRenderer(m_s.scene->path()); !r) m_s.fail(r.error().message);
    m_rendererScene = m_s.scene.get();
    m_rendererRevision = m_s.doc.revision();
    homeCamera();
    m_d.thumbnails.clear();
    m_overlayBuilt = false;
}

PanelInput Editor::panelInput(VkExtent2D extent, const renderer::FrameStats& stats) const {
    PanelInput in;
    in.windowWidth = float(extent.width);
    in.windowHeight = float(extent.height);
    in.novelWidth = m_novelW;
    in.novelHeight = m_novelH;
    if (m_d.renderer && m_novelW > 0) {
        const ui::RenderSize size = m_resolution.renderSize(m_novelW, m_novelH);  // as this frame's
        in.renderWidth = size.width;
        in.renderHeight = size.height;
    }
    in.dynamicResolution = m_resolution.enabled();
    in.resolutionScale = m_resolution.scale();
    in.refining = m_resolution.refining();
    in.targetFps = m_resolution.targetFps();
    in.stats = &stats;
    return in;
}

Status Editor::renderNovel(VkCommandBuffer cmd, const RunState& r) {
    m_novelCamera = m_s.fly.camera(r.novelW, r.novelH);
    // The frame at the scale of the view's size (upscaled onto it by the blit).
    const ui::RenderSize size = m_resolution.renderSize(r.novelW, r.novelH);
    const bool resized = size.width != m_renderW || size.height != m_renderH;
    const ibr::Camera renderCamera = m_s.fly.camera(size.width, size.height);
    if (r.scripted) TESSERA_CHECK(m_d.renderer->waitForViews(renderCamera));
    m_d.renderer->prefetch(renderCamera);
    const renderer::RenderSettings settings = m_s.render;
    if (novelNeedsFrame(renderCamera, settings)) {
        // The renderer cycles its per-frame buffers with the frame ring's slots: after frames
        // without it, nothing of it may still be in flight; nor may anything use its render
        // targets when a new size re-creates them.
        if (m_novelSkipped || resized) TESSERA_VK_CHECK(vkQueueWaitIdle, m_gpu.device->queue());
        m_novelSkipped = false;
        TESSERA_CHECK(m_d.renderer->recordFrame(cmd, renderCamera, settings));
        m_novelKey = {m_d.renderer.get(), renderCamera, settings, m_rendererRevision};
        m_renderW = size.width;
        m_renderH = size.height;
    } else {
        m_novelSkipped = true;  // the last frame is still in the output image
    }
    m_novelW = r.novelW;
    m_novelH = r.novelH;
    return {};
}

void Editor::logLayout(const ScreenRect& novel) const {
    logInfo("overlay: view {} at {} {} size {} {} image {} {}", m_s.currentView, m_overlayRect.x0, m_overlayRect.y0,
            m_overlayRect.x1 - m_overlayRect.x0, m_overlayRect.y1 - m_overlayRect.y0, m_d.overlay.width,
            m_d.overlay.height);
    logInfo("novel: at {} {} size {} {} rendered {}x{}", novel.x0, novel.y0, novel.x1 - novel.x0, novel.y1 - novel.y0,
            m_renderW, m_renderH);
}

Result<bool> Editor::drawFrame(shell::WindowFrame& frame, RunState& r, double seconds) {
    shell::WindowFrames& wf = *m_d.window;
    const VkExtent2D extent = frame.extent;
    ReplayRequests requests;
    Status replayed;
    wf.ui().beginFrame([&] {
        if (!r.player) return;
        auto step = r.player->step(r.framesDone, m_targets);
        if (step) requests = std::move(step).value();
        else replayed = step.error();
    });
    const renderer::FrameStats stats = m_d.renderer ? m_d.renderer->lastStats() : renderer::FrameStats{};
    const PanelOutput out = drawPanels(m_s, panelInput(extent, stats));
    m_targets = out.targets;
    if (out.novelClick) pickNovel(*out.novelClick);
    // An edit reaches the renderer as soon as it is complete (a stroke when it ends), in time
    // for this frame.
    if (m_s.scene && m_s.doc.revision() != m_rendererRevision && !m_s.doc.inStroke()) {
        if (const Status refreshed = refreshRendererLabels(); !refreshed) m_s.fail(refreshed.error().message);
        m_rendererRevision = m_s.doc.revision();
    }
    updateCamera(seconds, out);
    TESSERA_CHECK(updateOverlay());
    r.lastNovel = out.novelRect;
    r.novelW = std::max(64, int(out.novelRect.x1 - out.novelRect.x0));
    r.novelH = std::max(64, int(out.novelRect.y1 - out.novelRect.y0));
    if (m_d.renderer) TESSERA_CHECK(renderNovel(frame.cmd, r));
    const std::vector<Blit> list = blits(out);
    TESSERA_CHECK(m_d.canvas.record(*m_gpu.device, frame.cmd, extent, list));
    wf.recordPresent(frame, m_d.canvas.image(), extent);
    const bool lastFrame = r.player ? (r.player->finished() || !replayed.ok())
                                    : r.screenshot && r.framesDone + 1 >= m_o.screenshotFrames;
    std::string shot = requests.screenshot;
    if (lastFrame && r.screenshot) shot = m_o.screenshot;
    if (!shot.empty()) TESSERA_CHECK(wf.recordScreenshot(frame));
    TESSERA_CHECK(wf.submit(frame));
    ++r.framesDone;
    if (!requests.dump.empty()) TESSERA_CHECK(writeStateJson(requests.dump, m_s, dumpContext(r.framesDone)));
    if (!shot.empty()) {
        TESSERA_CHECK(wf.waitAll());
        TESSERA_TRY(auto pixels, wf.screenshotPixels());
        TESSERA_CHECK(shell::writePng(shot, int(extent.width), int(extent.height), pixels));
        logInfo("screenshot: {} ({}x{}, {} frames)", shot, extent.width, extent.height, r.framesDone);
    }
    if (!replayed) {
        TESSERA_CHECK(wf.waitAll());
        return replayed.error();
    }
    if (lastFrame || out.quit) {
        TESSERA_CHECK(wf.waitAll());
        if (lastFrame && r.screenshot) logLayout(r.lastNovel);
        return true;
    }
    return false;
}

Status Editor::run() {
    RunState r;
    r.screenshot = !m_o.screenshot.empty();
    if (!m_o.replay.empty()) {
        TESSERA_TRY(auto events, loadReplay(m_o.replay));
        r.player.emplace(std::move(events));
    }
    r.scripted = r.screenshot || r.player.has_value();
    if (!r.scripted) loadLayout();
    m_s.overlay.opacity = m_o.overlayOpacity;
    const bool openFailed = openStartPackage();
    double lastFrameMs = -1;  // the previous frame's time, for dynamic resolution
    auto last = Clock::now();
    while (!m_gpu.window->shouldClose()) {
        m_gpu.window->pollEvents();
        if (m_gpu.window->minimised()) {
            m_gpu.window->waitEvents();
            continue;
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - last).count();
        last = Clock::now();
        if (r.framesDone > 0) lastFrameMs = seconds * 1000.0;

        // A newly opened scene gets its renderer; edits reach the renderer once a stroke ends.
        if (m_s.scene && m_s.scene.get() != m_rendererScene) adoptOpenedScene();

        shell::WindowFrames& wf = *m_d.window;
        // Dynamic resolution, decided before the frame begins (as in tessera-view's window):
        // from the frame before's time and whether its camera moved. A new scale re-creates
        // the renderer's targets, which frames in flight may still use: they finish first.
        if (m_d.renderer && m_resolution.beginFrame(m_s.fly.camera(r.novelW, r.novelH), lastFrameMs)) {
            TESSERA_CHECK(wf.waitAll());
            logInfo("dynamic resolution: novel view at {}", m_resolution.describe(r.novelW, r.novelH));
        }
        TESSERA_TRY(shell::WindowFrame frame, wf.begin());
        if (frame.image) {
            TESSERA_TRY(const bool done, drawFrame(frame, r, seconds));
            if (done) break;
        } else {
            TESSERA_CHECK(wf.submit(frame));
        }
        TESSERA_CHECK(wf.recreateIfNeeded(frame));
    }
    TESSERA_CHECK(m_d.window->waitAll());
    if (!m_o.dumpState.empty()) TESSERA_CHECK(writeStateJson(m_o.dumpState, m_s, dumpContext(r.framesDone)));
    if (openFailed && r.screenshot) return makeError("{}: could not be opened (the error dialog is in the screenshot)", m_o.package);
    return {};
}

}  // namespace

Status runEditorWindow(const EditorOptions& o) {
    TESSERA_TRY(const auto size, shell::parseSize(o.size));
    TESSERA_TRY(Gpu gpu, Gpu::open("tessera-edit " + o.package, size, o.shared.gpuContextOptions()));
    vk::Device& device = *gpu.device;
    Status status;
    {
        DeviceObjects d;
        TESSERA_TRY(d.window, shell::WindowFrames::create(gpu));
        Editor editor(o, gpu, d);
        status = editor.run();
        (void)device.waitIdle();
        if (ImGui::GetIO().IniFilename) ImGui::SaveIniSettingsToDisk(ImGui::GetIO().IniFilename);
        d.window.reset();
    }
    TESSERA_CHECK(device.waitIdle());
    gpu.device.reset();
    shell::reportValidation(gpu.instance);
    return status;
}

}  // namespace tessera::edit
