#include "EvalReport.h"

#include <fmt/format.h>

#include "tessera/core/FileIO.h"
#include "tessera/eval/Canvas.h"
#include "tessera/eval/HtmlReport.h"
#include "tessera/eval/ImageMetrics.h"
#include "tessera/eval/ImageSheet.h"
#include "tessera/eval/Plot.h"
#include "tessera/shell/ImageOutput.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxTileWidth = 480;  // sheets of large photos stay a few MB

Status writeImage(const fs::path& path, const eval::Image& image) {
    return shell::writePng(path, image.width, image.height, image.pixels);
}

std::string stem(const std::string& name) {
    return fs::path(name).stem().string();
}

// The view name's stem with anything but [A-Za-z0-9_-] replaced by '_'.
std::string safeStem(const std::string& name) {
    std::string safe;
    for (char c : stem(name)) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_';
        safe += ok ? c : '_';
    }
    return safe;
}

}  // namespace

std::string sheetFileName(size_t index, const std::string& viewName) {
    return fmt::format("sheet_{:02d}_{}.png", index, safeStem(viewName));
}

fs::path fullRenderPath(const std::string& mode, const std::string& viewName, bool unfilled) {
    return fs::path("full") / mode / (safeStem(viewName) + (unfilled ? "_nofill.png" : ".png"));
}

Result<EvalReport> EvalReport::create(const fs::path& dir, std::string package) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot create the report folder: {}", dir.string(), ec.message());
    EvalReport report;
    report.m_dir = dir;
    report.m_package = std::move(package);
    return report;
}

Status EvalReport::addView(const eval::EvalResults& results, size_t index,
                           const ViewImages& images) {
    const eval::EvalResults::View& view = results.views.at(index);
    for (size_t m = 0; m < results.modes.size(); ++m)
        for (bool unfilled : {false, true}) {
            const auto& renders = unfilled ? images.unfilled : images.renders;
            if (m >= renders.size()) continue;
            const fs::path path = m_dir / fullRenderPath(results.modes[m], view.name, unfilled);
            std::error_code ec;
            fs::create_directories(path.parent_path(), ec);
            if (ec)
                return makeError("{}: cannot create the folder: {}", path.parent_path().string(),
                                 ec.message());
            TESSERA_CHECK(writeImage(path, renders[m]));
        }
    std::vector<eval::Tile> tiles;
    tiles.push_back({"ground truth\n(held-out photo)", images.photo});
    size_t selective = 0;
    for (size_t m = 0; m < results.modes.size() && m < images.renders.size(); ++m) {
        tiles.push_back(
            {fmt::format("{}\n{:.2f} dB SSIM {:.3f}", results.modes[m], view.psnr[m], view.ssim[m]),
             images.renders[m]});
        if (results.modes[m] == "selective") selective = m;
    }
    if (!images.tinted.empty()) tiles.push_back({"selective\nlabel tint", images.tinted});
    if (selective < images.renders.size()) {
        TESSERA_TRY(eval::Image heat, eval::errorHeatMap(images.renders[selective], images.photo));
        tiles.push_back({"selective\nerror", std::move(heat)});
        // The legend as large as the other tiles will be once the sheet shrinks them.
        const eval::Image shrunk = eval::shrinkToWidth(tiles.back().image, kMaxTileWidth);
        tiles.push_back(
            {"error\nscale", eval::heatLegend(shrunk.width, std::min(shrunk.height, 200))});
    }
    const std::string name = sheetFileName(index, view.name);
    const eval::Image sheet = eval::composeSheet(
        fmt::format("{} ({}x{})", view.name, images.photo.width, images.photo.height), tiles, 4,
        kMaxTileWidth);
    TESSERA_CHECK(writeImage(m_dir / name, sheet));
    if (m_sheets.size() <= index) m_sheets.resize(index + 1);
    m_sheets[index] = name;
    return {};
}

Status EvalReport::finish(const eval::EvalResults& results) {
    eval::LinePlot plot;
    plot.title = fmt::format("PSNR per held-out view ({} views)", results.views.size());
    plot.yLabel = "PSNR (dB)";
    for (const auto& v : results.views) plot.categories.push_back(stem(v.name));
    for (size_t m = 0; m < results.modes.size(); ++m) {
        eval::Series s{results.modes[m], eval::paletteColour(m), {}};
        for (const auto& v : results.views) s.values.push_back(v.psnr[m]);
        plot.series.push_back(std::move(s));
    }
    TESSERA_CHECK(writeImage(m_dir / "psnr.png", eval::renderLinePlot(plot)));
    TESSERA_CHECK(writeTextFileAtomic(m_dir / "eval.json", eval::evalJson(results).dump(2) + "\n"));
    eval::ReportFiles files{"psnr.png", m_sheets, "eval.json"};
    return writeTextFileAtomic(m_dir / "index.html", eval::evalHtml(results, m_package, files));
}

}  // namespace tessera::app
