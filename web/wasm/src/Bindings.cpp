// The JavaScript API of tessera-core.js (embind): class PlayerCore, as docs/web.md and
// web/player use it. Methods that can fail return an error string ('' for none) or, for
// the view accessors, null when the view is not loaded; typed arrays are copies the caller
// owns (the module's memory may move when it grows). JSON crosses as strings.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <optional>

#include "PlayerCore.h"
#include "WebJson.h"
#include "tessera/frame/FrameUniforms.h"

namespace tessera::web {
namespace {

using emscripten::val;

std::vector<std::byte> bytesOf(const val& array) {
    std::vector<std::byte> out(array["length"].as<size_t>());
    if (!out.empty())
        val(emscripten::typed_memory_view(out.size(), reinterpret_cast<uint8_t*>(out.data())))
            .call<void>("set", array);
    return out;
}

template <class T>
val copyOf(const T* data, size_t count) {
    return val(emscripten::typed_memory_view(count, data)).call<val>("slice");
}

std::string errorOf(const Status& status) { return status.ok() ? std::string() : status.error().message; }

// What the engine throws on untrusted input is caught where it reads it; what is left is the
// allocator's (a package whose sizes do not fit the page's memory): an error, not an abort.
template <class F>
std::string guarded(const std::string& name, F&& run) {
    try {
        return run();
    } catch (const std::exception& e) {
        return fmt::format("{}: {}", name, e.what());
    }
}

class PlayerCoreJs {
public:
    explicit PlayerCoreJs(std::string name) : m_core(std::move(name)) {}

    std::string open(const val& head, const val& index) {
        return guarded(m_core.name(), [&] { return errorOf(m_core.open(bytesOf(head), bytesOf(index))); });
    }
    int viewCount() const { return m_core.viewCount(); }
    int viewsPerFrame() const { return m_core.viewsPerFrame(); }
    double viewGroupBytes(int v) const {
        auto bytes = m_core.viewGroupBytes(v);
        return bytes.ok() ? double(*bytes) : -1.0;
    }
    std::string cameraOf(int v) const { return m_core.cameraJson(v); }
    std::string testCameras() const { return m_core.testCamerasJson(); }
    std::string walkthrough(int frames, int width, int height) const {
        return m_core.walkthroughJson(frames, width, height);
    }
    std::string wantedViews(const std::string& camera, int count) const {
        return m_core.wantedViewsJson(camera, count);
    }
    std::string loadView(int v, const val& bytes) {
        return guarded(m_core.name(), [&] { return errorOf(m_core.loadView(v, bytesOf(bytes))); });
    }
    void dropView(int v) { m_core.dropView(v); }
    double viewHostBytes(int v) const {
        auto data = m_core.view(v);
        return data.ok() ? double(frame::hostBytesOf(**data)) : 0.0;
    }
    val viewImage(int v) const {
        auto data = m_core.view(v);
        if (!data.ok()) return val::null();
        val out = val::object();
        out.set("width", (*data)->width);
        out.set("height", (*data)->height);
        out.set("rgba", copyOf((*data)->rgba.data(), (*data)->rgba.size()));
        return out;
    }
    val viewLabels(int v) const {
        auto data = m_core.view(v);
        if (!data.ok()) return val::null();
        const std::vector<uint32_t> texels = frame::labelTexels(**data);
        return copyOf(texels.data(), texels.size());
    }
    val viewQuads(int v) const {
        auto data = m_core.view(v);
        if (!data.ok()) return val::null();
        const auto& quads = (*data)->quads;
        return copyOf(reinterpret_cast<const float*>(quads.data()),
                      quads.size() * sizeof(quads[0]) / sizeof(float));
    }
    val viewDepthImage(int v) const {
        auto data = m_core.view(v);
        if (!data.ok()) return val::null();
        const frame::ViewDepthImage& depth = (*data)->depthImage;
        val out = val::object();
        out.set("width", depth.width);
        out.set("height", depth.height);
        out.set("depth", copyOf(depth.nearest.data(), depth.nearest.size()));
        return out;
    }
    val viewBatches(int v, const std::string& modeText) const {
        auto data = m_core.view(v);
        auto mode = frame::modeFromName(modeText);
        if (!data.ok() || !mode.ok()) return val::null();
        const frame::ModeBatches& b = (*data)->modes[size_t(*mode)];
        val out = val::object();
        out.set("fplanFirst", b.fplanFirst);
        out.set("fplanCount", b.fplanCount);
        out.set("planFirst", b.planFirst);
        out.set("planCount", b.planCount);
        out.set("meshFirst", b.meshFirst);
        out.set("meshCount", b.meshCount);
        return out;
    }
    val frame(const std::string& cameraJson, int width, int height, const std::string& settingsJson,
              const std::string& residentJson) const {
        val out = val::object();
        std::optional<Result<PlannedFrame>> result;
        const std::string thrown = guarded(m_core.name(), [&] {
            result = m_core.planFrameJson(cameraJson, width, height, settingsJson, residentJson);
            return std::string();
        });
        if (!result || !result->ok()) {
            out.set("error", result ? result->error().message : thrown);
            return out;
        }
        const Result<PlannedFrame>& planned = *result;
        const PlannedFrame& f = *planned;
        out.set("error", std::string());
        out.set("views", val::array(f.views.begin(), f.views.end()));
        out.set("uniforms", copyOf(reinterpret_cast<const uint8_t*>(f.uniforms.data()), f.uniforms.size()));
        out.set("warp", copyOf(reinterpret_cast<const float*>(f.warp.data()),
                               f.warp.size() * sizeof(frame::WarpVertex) / sizeof(float)));
        out.set("warpFirst", val::array(f.warpFirst.begin(), f.warpFirst.end()));
        out.set("warpCount", val::array(f.warpCount.begin(), f.warpCount.end()));
        out.set("superpixelsDrawn", val::array(f.superpixelsDrawn.begin(), f.superpixelsDrawn.end()));
        return out;
    }
    std::string defaultSettings() const { return settingsToJson(frame::RenderSettings{}).dump(); }

private:
    PlayerCore m_core;
};

}  // namespace
}  // namespace tessera::web

EMSCRIPTEN_BINDINGS(tessera_core) {
    using tessera::web::PlayerCoreJs;
    emscripten::class_<PlayerCoreJs>("PlayerCore")
        .constructor<std::string>()
        .function("open", &PlayerCoreJs::open)
        .function("viewCount", &PlayerCoreJs::viewCount)
        .function("viewsPerFrame", &PlayerCoreJs::viewsPerFrame)
        .function("viewGroupBytes", &PlayerCoreJs::viewGroupBytes)
        .function("cameraOf", &PlayerCoreJs::cameraOf)
        .function("testCameras", &PlayerCoreJs::testCameras)
        .function("walkthrough", &PlayerCoreJs::walkthrough)
        .function("wantedViews", &PlayerCoreJs::wantedViews)
        .function("loadView", &PlayerCoreJs::loadView)
        .function("dropView", &PlayerCoreJs::dropView)
        .function("viewHostBytes", &PlayerCoreJs::viewHostBytes)
        .function("viewImage", &PlayerCoreJs::viewImage)
        .function("viewLabels", &PlayerCoreJs::viewLabels)
        .function("viewQuads", &PlayerCoreJs::viewQuads)
        .function("viewDepthImage", &PlayerCoreJs::viewDepthImage)
        .function("viewBatches", &PlayerCoreJs::viewBatches)
        .function("frame", &PlayerCoreJs::frame)
        .function("defaultSettings", &PlayerCoreJs::defaultSettings);
}
