#pragma once
// The files of `--eval --report DIR`: per held-out view an image sheet and every mode's
// render at full size, filled and not (written as the views are rendered, so that only one
// view's images are in memory), then the PSNR plot, eval.json and index.html. Every file is
// written atomically. The full-size renders are for outside scoring tools (a script's
// --tessera-dir, say, takes DIR/full/selective):
//   DIR/full/<mode>/<view stem>.png         the render as scored (holes filled, alpha 255)
//   DIR/full/<mode>/<view stem>_nofill.png  the same render unfilled: alpha 0 at the holes

#include <filesystem>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/eval/EvalResults.h"
#include "tessera/eval/Image.h"

namespace tessera::app {

// What one held-out view's sheet shows, besides its scores (taken from the results).
struct ViewImages {
    eval::Image photo;
    std::vector<eval::Image> renders;  // per mode, in results.modes order
    std::vector<eval::Image> unfilled; // per mode, the same renders without the hole fill
    eval::Image tinted;                // selective with the label tint
};

class EvalReport {
public:
    // Creates DIR (and its parents).
    static Result<EvalReport> create(const std::filesystem::path& dir, std::string package);

    // The sheet of results.views[index] (already scored).
    Status addView(const eval::EvalResults& results, size_t index, const ViewImages& images);
    // psnr.png, eval.json, index.html.
    Status finish(const eval::EvalResults& results);

    const std::filesystem::path& dir() const { return m_dir; }

private:
    std::filesystem::path m_dir;
    std::string m_package;
    std::vector<std::string> m_sheets;
};

// "test_000.png" -> "sheet_00_test_000.png": a safe file name for view `index`.
std::string sheetFileName(size_t index, const std::string& viewName);
// ("selective", "0008.png", false) -> "full/selective/0008.png"; unfilled: "..._nofill.png".
std::filesystem::path fullRenderPath(const std::string& mode, const std::string& viewName,
                                     bool unfilled);

}  // namespace tessera::app
