#include "tessera/eval/HtmlReport.h"

#include <cmath>

#include <fmt/format.h>

namespace tessera::eval {
namespace {

std::string cell(double v, const char* format) {
    return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("&ndash;");
}

}  // namespace

std::string htmlEscape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string evalHtml(const EvalResults& r, const std::string& package, const ReportFiles& files) {
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += fmt::format("<title>Tessera evaluation: {}</title>\n", htmlEscape(package));
    h += "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}"
         "td:first-child{text-align:left}img{max-width:100%}</style>\n</head>\n<body>\n";
    h += fmt::format("<h1>Evaluation of {}</h1>\n", htmlEscape(package));
    h += fmt::format(
        "<p>{} held-out view(s), rendered at {}x{} on {}. PSNR in dB and SSIM (11x11 Gaussian, "
        "per RGB channel, averaged) against the held-out photo; holes: the percentage of pixels "
        "that needed hole filling (the JSON's <code>holes</code>; its <code>coverage</code> is "
        "the rest, the covered fraction).{}</p>\n",
        r.views.size(), r.width, r.height, htmlEscape(r.device),
        files.json.empty() ? std::string()
                           : fmt::format(" Numbers for scripts: <a href=\"{0}\">{0}</a>.",
                                         htmlEscape(files.json)));
    h += "<table>\n<tr><th rowspan=\"2\">view</th>";
    for (const auto& m : r.modes) h += fmt::format("<th colspan=\"3\">{}</th>", htmlEscape(m));
    h += "</tr>\n<tr>";
    for (size_t m = 0; m < r.modes.size(); ++m) h += "<th>PSNR</th><th>SSIM</th><th>holes %</th>";
    h += "</tr>\n";
    for (const auto& v : r.views) {
        h += fmt::format("<tr><td>{}</td>", htmlEscape(v.name));
        for (size_t m = 0; m < r.modes.size(); ++m)
            h += fmt::format("<td>{}</td><td>{}</td><td>{}</td>", cell(v.psnr[m], "{:.2f}"),
                             cell(v.ssim[m], "{:.4f}"), cell(100.0 * v.holes[m], "{:.2f}"));
        h += "</tr>\n";
    }
    const std::vector<double> mp = r.meanPsnr(), ms = r.meanSsim(), ft = r.medianFrameMs();
    h += "<tr><th>mean</th>";
    for (size_t m = 0; m < r.modes.size(); ++m)
        h += fmt::format("<th>{}</th><th>{}</th><th></th>", cell(mp[m], "{:.2f}"),
                         cell(ms[m], "{:.4f}"));
    h += "</tr>\n<tr><th>frame ms (median)</th>";
    for (size_t m = 0; m < r.modes.size(); ++m)
        h += fmt::format("<th colspan=\"3\">{}</th>", cell(ft[m], "{:.2f}"));
    h += "</tr>\n</table>\n";
    if (!files.plot.empty())
        h += fmt::format(
            "<h2>PSNR per view and mode</h2>\n<p><img src=\"{0}\" alt=\"PSNR per view and "
            "mode\"></p>\n",
            htmlEscape(files.plot));
    h += "<h2>Views</h2>\n<p>Each sheet: the held-out photo, every mode, the selective render "
         "tinted by label "
         "(FPLAN dark red, PLAN red, SWARP blue) and the selective render's error.</p>\n";
    for (size_t i = 0; i < files.sheets.size() && i < r.views.size(); ++i)
        h += fmt::format("<h3>{}</h3>\n<p><img src=\"{}\" alt=\"{}\"></p>\n",
                         htmlEscape(r.views[i].name), htmlEscape(files.sheets[i]),
                         htmlEscape(r.views[i].name));
    h += "</body>\n</html>\n";
    return h;
}

}  // namespace tessera::eval
