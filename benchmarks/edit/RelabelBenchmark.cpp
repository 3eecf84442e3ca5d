// How long an edit takes to reach the novel view: from new labels to the first frame drawn
// with them, headless, at the first held-out camera (or the first view's).
//   preview package: write the labels to a preview package (LabelSave) and open a renderer
//                    on it (its views decoded and uploaded again);
//   setViewLabels:   Renderer::setViewLabels on the views that changed, then the frame.
// Each edit moves the labels of the views the frame uses on by one. Prints milliseconds
// (median of --repeats).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

#include "tessera/core/Log.h"
#include "tessera/editor/LabelSave.h"
#include "tessera/format/PackageReader.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/shell/GpuContext.h"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

Status run(const std::string& packagePath, int repeats, const std::string& size) {
    TESSERA_TRY(auto reader, format::PackageReader::open(packagePath));
    std::vector<std::vector<uint8_t>> labels;
    for (uint32_t v = 0; v < reader.viewCount(); ++v) {
        TESSERA_TRY(auto l, reader.labels(v));
        labels.push_back(std::move(l));
    }
    shell::GpuContextOptions options;
    TESSERA_TRY(auto instance, shell::createInstance(options));
    TESSERA_TRY(auto device, shell::createDevice(instance, options, VK_NULL_HANDLE));
    TESSERA_TRY(auto r, renderer::Renderer::open(*device, packagePath));
    ibr::Camera camera = r->testCameras().empty() ? r->views()[0].camera : r->testCameras()[0].camera;
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0)
        camera = ibr::Camera(camera.intrinsics().scaled(w, h), camera.rotation(), camera.translation());
    const renderer::RenderSettings tinted{renderer::RenderMode::Selective, true, true};
    TESSERA_CHECK(r->renderToPixels(camera, tinted));
    std::vector<uint32_t> used;
    for (int v : r->lastStats().viewsUsed)
        if (v >= 0) used.push_back(uint32_t(v));
    const auto edit = [&] {
        for (uint32_t v : used)
            for (uint8_t& l : labels[v]) l = uint8_t((l + 1) % 3);
    };

    // Each edit is handed over both ways, so that both frames draw the same labels.
    std::vector<double> save, reopen, before, handOver, after;
    const fs::path preview = fs::temp_directory_path() / "bench-relabel-preview.tpk";
    for (int i = 0; i < repeats; ++i) {
        edit();
        auto t = Clock::now();
        TESSERA_CHECK(editor::saveWithLabels(reader, packagePath, labels, preview));
        save.push_back(msSince(t));
        const auto opened = Clock::now();
        TESSERA_TRY(auto reopened, renderer::Renderer::open(*device, preview));
        TESSERA_CHECK(reopened->renderToPixels(camera, tinted));
        reopen.push_back(msSince(opened));
        before.push_back(msSince(t));
        reopened.reset();

        t = Clock::now();
        for (uint32_t v : used) TESSERA_CHECK(r->setViewLabels(v, labels[v]));
        handOver.push_back(msSince(t));
        TESSERA_CHECK(r->renderToPixels(camera, tinted));
        after.push_back(msSince(t));
    }
    fs::remove(preview);
    fmt::print("{}: {} views, frame {}x{} using views", packagePath, reader.viewCount(), camera.width(), camera.height());
    for (uint32_t v : used) fmt::print(" {}", v);
    fmt::print("\n  edit -> frame, preview package:  {:8.1f} ms  (save {:.1f}, open + frame {:.1f})\n", median(before),
               median(save), median(reopen));
    fmt::print("  edit -> frame, setViewLabels:    {:8.1f} ms  (setViewLabels on {} views {:.2f})\n", median(after),
               used.size(), median(handOver));
    fmt::print("  (medians of {} edits)\n", repeats);
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"bench_relabel — ms from an edit of the labels to the novel frame drawn with them"};
    std::string package, size = "1280x720";
    int repeats = 5;
    app.add_option("package", package, "Scene package (.tpk)")->required();
    app.add_option("--repeats", repeats, "Edits per method")->capture_default_str();
    app.add_option("--size", size, "Frame size WxH")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    if (const Status s = run(package, std::max(1, repeats), size); !s) {
        logError("{}", s.error().message);
        return 1;
    }
    return 0;
}
