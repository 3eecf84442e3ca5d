// `tessera-bake info PKG [--json] [--verify]`: the header, each view (name, size, superpixels,
// label shares) and the stored/raw bytes per chunk type. It validates what it reads (header,
// TOC, cameras, labels); --verify checks every byte (each chunk's hash and decode, and the
// padding), so it is the full checker: a corrupt package gives one line per corrupt chunk
// and exit status 1.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bake/LabelTable.h"
#include "commands/CommandRegistry.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/format/LabelColours.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageVerify.h"
#include "tessera/format/ViewExposure.h"

namespace tessera::baker {
namespace {

using format::ChunkType;

using format::kLabelNames;

Result<nlohmann::json> describePackage(const format::PackageReader& reader) {
    nlohmann::json out;
    out["file"] = reader.name();
    out["version"] = fmt::format("{}.{}", reader.header().major, reader.header().minor);
    out["file_size"] = reader.fileSize();
    out["view_count"] = reader.viewCount();
    out["chunk_count"] = reader.entries().size();

    std::vector<uint64_t> viewBytes(reader.viewCount(), 0);
    std::map<std::string, nlohmann::json> types;
    uint64_t totalStored = 0, totalRaw = 0;
    for (const format::TocEntry& e : reader.entries()) {
        const std::string name = format::isKnownChunkType(e.type)
                                     ? std::string(format::chunkTypeName(e.type))
                                     : fmt::format("UNKNOWN_{}", e.type);
        nlohmann::json& type = types[name];
        if (type.is_null()) type = {{"count", 0}, {"stored", 0}, {"raw", 0}};
        type["count"] = type["count"].get<uint64_t>() + 1;
        type["stored"] = type["stored"].get<uint64_t>() + e.storedSize;
        type["raw"] = type["raw"].get<uint64_t>() + e.rawSize;
        totalStored += e.storedSize;
        totalRaw += e.rawSize;
        if (e.view != format::kSceneLevel) viewBytes[e.view] += e.storedSize;
    }
    out["chunk_types"] = types;
    out["total"] = {{"stored", totalStored}, {"raw", totalRaw}};

    out["views"] = nlohmann::json::array();
    std::vector<std::array<uint64_t, format::kLabelCount>> labelCounts;
    // The views' exposures, where the bake estimated them, checked as the renderer checks
    // them (format::viewExposures). A metadata chunk it cannot read, or exposures it refuses,
    // are the full check's and the renderer's to report: info shows none.
    std::optional<std::vector<format::ViewExposure>> exposure;
    if (const auto meta = reader.metadata(); meta.ok() && meta->contains("exposure"))
        if (auto parsed = format::viewExposures(*meta, reader.viewCount(), reader.name()); parsed.ok())
            exposure = std::move(parsed).value();
    for (uint32_t v = 0; v < reader.viewCount(); ++v) {
        TESSERA_TRY(const auto camera, reader.camera(v));
        nlohmann::json view = {{"index", v},
                               {"name", camera.name},
                               {"width", camera.width},
                               {"height", camera.height},
                               {"bytes", viewBytes[v]}};
        if (const auto index = reader.find(ChunkType::Superpixels, v))
            view["superpixels"] = reader.entries()[*index].elementCount;
        if (reader.has(ChunkType::Labels, v)) {
            TESSERA_TRY(const auto labels, reader.labels(v));
            std::array<uint64_t, format::kLabelCount> counts{};
            for (uint8_t label : labels) ++counts[label];
            nlohmann::json shares;
            for (uint32_t l = 0; l < format::kLabelCount; ++l)
                shares[kLabelNames[l]] =
                    labels.empty() ? 0.0 : 100.0 * double(counts[l]) / double(labels.size());
            view["label_percent"] = shares;
            labelCounts.push_back(counts);
        }
        if (exposure) view["exposure"] = (*exposure)[v];
        out["views"].push_back(view);
    }
    if (!labelCounts.empty()) {
        const LabelTable table = computeLabelTable(labelCounts);
        nlohmann::json labels;
        for (uint32_t l = 0; l < format::kLabelCount; ++l)
            labels[kLabelNames[l]] = {{"mean_percent", table.meanPercent[l]}, {"sd_percent", table.sdPercent[l]}};
        out["label_table"] = labels;
    }
    return out;
}

void printText(const nlohmann::json& info) {
    fmt::print("{}: Tessera scene package version {}, {} bytes, {} views, {} chunks\n",
               info["file"].get<std::string>(), info["version"].get<std::string>(),
               info["file_size"].get<uint64_t>(), info["view_count"].get<uint32_t>(),
               info["chunk_count"].get<uint64_t>());
    fmt::print("views:\n");
    for (const auto& view : info["views"]) {
        std::string line =
            fmt::format("  {:>4}  {:<24} {}x{}  {:>10} bytes", view["index"].get<uint32_t>(),
                        view["name"].get<std::string>(), view["width"].get<uint32_t>(),
                        view["height"].get<uint32_t>(), view["bytes"].get<uint64_t>());
        if (view.contains("superpixels"))
            line += fmt::format("  {:>6} superpixels", view["superpixels"].get<uint64_t>());
        if (view.contains("label_percent"))
            for (const char* label : kLabelNames)
                line +=
                    fmt::format("  {} {:.1f}%", label, view["label_percent"][label].get<double>());
        if (view.contains("exposure"))
            line += fmt::format("  exposure {:.3f} {:.3f} {:.3f}", view["exposure"][0].get<double>(),
                                view["exposure"][1].get<double>(), view["exposure"][2].get<double>());
        fmt::print("{}\n", line);
    }
    if (info.contains("label_table")) {
        LabelTable table;
        for (uint32_t l = 0; l < format::kLabelCount; ++l) {
            table.meanPercent[l] = info["label_table"][kLabelNames[l]]["mean_percent"].get<double>();
            table.sdPercent[l] = info["label_table"][kLabelNames[l]]["sd_percent"].get<double>();
        }
        fmt::print("labels over views (as the paper's Table 1):\n{}", formatLabelTable(table));
    }
    fmt::print("chunk types:\n  {:<18} {:>6} {:>14} {:>14}\n", "type", "count", "stored", "raw");
    for (const auto& [name, type] : info["chunk_types"].items())
        fmt::print("  {:<18} {:>6} {:>14} {:>14}\n", name, type["count"].get<uint64_t>(),
                   type["stored"].get<uint64_t>(), type["raw"].get<uint64_t>());
    fmt::print("  {:<18} {:>6} {:>14} {:>14}\n", "total", "",
               info["total"]["stored"].get<uint64_t>(), info["total"]["raw"].get<uint64_t>());
}

// The full check, with a progress bar; every problem on its own line, then one error.
Status verifyAll(const format::PackageReader& reader, bool quietOk) {
    format::VerifyReport report;
    {
        Progress progress("verify", reader.entries().size(), "chunks");
        report = format::verifyPackage(reader, [&] { progress.advance(); });
    }
    for (const std::string& problem : report.problems) logError("{}", problem);
    if (!report.ok())
        return makeError("{}: corrupt: {} problem(s) in {} chunks, {} bytes checked",
                         reader.name(), report.problems.size(), report.chunksChecked,
                         report.bytesChecked);
    if (!quietOk)
        logInfo("{}: verified: {} chunks, all {} bytes", reader.name(), report.chunksChecked,
                report.bytesChecked);
    return {};
}

}  // namespace

Command registerInfoCommand(CLI::App& root) {
    struct Options {
        std::string package;
        bool json = false;
        bool verify = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand("info",
                                        "Print a scene package's header, views and "
                                        "the size of each chunk type");
    app->add_option("package", options->package, "Scene package (.tpk)")->required();
    app->add_flag("--json", options->json, "Machine-readable output");
    app->add_flag("--verify", options->verify,
                  "Check every byte: each chunk's hash and decode, and the padding between "
                  "chunks (without it, only the header, TOC, cameras and labels are read)");
    return Command{app, [options]() -> Status {
                       TESSERA_TRY(const auto reader,
                                   format::PackageReader::open(options->package));
                       if (options->verify) TESSERA_CHECK(verifyAll(reader, options->json));
                       TESSERA_TRY(auto info, describePackage(reader));
                       if (options->verify) info["verified"] = true;
                       if (options->json)
                           fmt::print("{}\n", info.dump(2));
                       else
                           printText(info);
                       return {};
                   }};
}

}  // namespace tessera::baker
