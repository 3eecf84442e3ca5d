#pragma once
// The --eval report's index.html: plain static HTML (no scripts, no outside files) with the
// table of numbers, the PSNR plot and every view's sheet, all by relative file name.

#include <string>
#include <vector>

#include "tessera/eval/EvalResults.h"

namespace tessera::eval {

struct ReportFiles {
    std::string plot;                 // "psnr.png"
    std::vector<std::string> sheets;  // one per view, in results.views order
    std::string json;                 // the JSON beside the report, if any
};

std::string evalHtml(const EvalResults& results, const std::string& package,
                     const ReportFiles& files);

// &, <, >, " and ' escaped for HTML text and attribute values.
std::string htmlEscape(const std::string& text);

}  // namespace tessera::eval
