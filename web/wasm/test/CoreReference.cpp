// The native side of the web core's smoke test (core-smoke.mjs): splits a package into the
// web export's files (format/WebChunkGroups.h) and runs the same PlayerCore natively on them,
// writing what the WebAssembly build must reproduce: the JSON the API returns, every view's
// decoded arrays and a few frames' uniforms and warp vertices.
//   web_core_reference PACKAGE OUTDIR  ->  OUTDIR/scene/{head,index,view-NNNNN}.bin,
//                                          OUTDIR/reference/{reference.json, *.bin}
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "../src/PlayerCore.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Hash.h"
#include "tessera/format/WebChunkGroups.h"
#include "tessera/frame/RenderSettings.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

template <class T>
Status writeArray(const fs::path& path, const std::vector<T>& values) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
    if (!out) return makeError("{}: cannot write", path.string());
    return {};
}

Result<std::vector<std::byte>> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError("{}: cannot read", path.string());
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::byte> out(bytes.size());
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

Status split(const fs::path& package, const fs::path& dir) {
    TESSERA_TRY(auto reader, format::PackageReader::open(package));
    const auto bytes = reader.fileBytes();
    const auto& toc = reader.entries();
    const auto places = format::webChunkGroups(toc);
    const auto sizes = format::webGroupSizes(toc, reader.viewCount());
    std::vector<std::vector<std::byte>> groups(sizes.size());
    for (size_t g = 0; g < sizes.size(); ++g) groups[g].resize(sizes[g]);
    for (size_t i = 0; i < toc.size(); ++i)
        std::memcpy(groups[places[i].group].data() + places[i].offset, bytes.data() + toc[i].offset,
                    toc[i].storedSize);
    const auto head = bytes.subspan(0, format::webHeadSize(reader.header()));
    TESSERA_CHECK(writeArray(dir / "head.bin", std::vector<std::byte>(head.begin(), head.end())));
    for (size_t g = 0; g < groups.size(); ++g)
        TESSERA_CHECK(writeArray(dir / format::webGroupFileName(uint32_t(g)), groups[g]));
    return {};
}

// Packages with one view chunk corrupted and its hash resealed, so that the decoders (zstd,
// Draco, the images, the records' checks) meet the bad bytes: each split into its own folder,
// with the error (or none) the native core gives when it loads the view.
Result<nlohmann::json> writeCorrupt(const fs::path& package, const fs::path& dir) {
    TESSERA_TRY(auto original, readBytes(package));
    const format::ChunkType types[] = {format::ChunkType::LabelMap, format::ChunkType::WarpMeshes,
                                       format::ChunkType::DepthSamples, format::ChunkType::ColourImage,
                                       format::ChunkType::DepthMeshes, format::ChunkType::Labels};
    nlohmann::json cases = nlohmann::json::array();
    uint64_t state = 1;
    auto next = [&state] { return state = state * 6364136223846793005ull + 1442695040888963407ull, state >> 33; };
    for (int trial = 0; trial < 24; ++trial) {
        TESSERA_TRY(auto reader, format::PackageReader::fromBytes(original, "corrupt.tpk"));
        const uint32_t view = uint32_t(trial) % reader.viewCount();
        const auto index = reader.find(types[size_t(trial) % std::size(types)], view);
        if (!index) continue;
        std::vector<std::byte> bytes = original;
        format::TocEntry e = reader.entries()[*index];
        if (e.storedSize == 0) continue;
        for (int k = 0; k < 1 + trial % 3; ++k)
            bytes[e.offset + next() % e.storedSize] ^= std::byte(uint8_t(1u << (next() % 8)));
        e.contentHash = hash64(std::span(bytes).subspan(e.offset, e.storedSize));
        format::FileHeader h;
        std::memcpy(&h, bytes.data(), sizeof(h));
        std::memcpy(bytes.data() + h.tocOffset + *index * sizeof(e), &e, sizeof(e));
        h.tocHash = hash64(std::span(bytes).subspan(h.tocOffset, uint64_t{h.chunkCount} * sizeof(e)));
        h.headerHash = 0;
        h.headerHash = hash64(std::as_bytes(std::span(&h, 1)));
        std::memcpy(bytes.data(), &h, sizeof(h));
        const fs::path caseDir = dir / fmt::format("{}", trial);
        fs::create_directories(caseDir);
        const fs::path corruptPackage = caseDir / "corrupt.tpk";
        TESSERA_CHECK(writeArray(corruptPackage, bytes));
        TESSERA_CHECK(split(corruptPackage, caseDir));
        fs::remove(corruptPackage);
        web::PlayerCore core("corrupt.tpk");
        TESSERA_TRY(auto head, readBytes(caseDir / "head.bin"));
        TESSERA_TRY(auto indexBytes, readBytes(caseDir / "index.bin"));
        TESSERA_CHECK(core.open(std::move(head), std::move(indexBytes)));
        TESSERA_TRY(auto viewBytes, readBytes(caseDir / format::webGroupFileName(view + 1)));
        const Status loaded = core.loadView(int(view), std::move(viewBytes));
        cases.push_back({{"dir", caseDir.string()},
                         {"view", view},
                         {"chunk", std::string(format::chunkTypeName(e.type))},
                         {"error", loaded.ok() ? std::string() : loaded.error().message}});
    }
    return cases;
}

// A package whose metadata names a held-out camera's rotation wrongly (its hash resealed): the
// metadata's readers throw inside nlohmann::json, and the error must come back as a message,
// also from WebAssembly.
Result<nlohmann::json> writeBadMetadata(const fs::path& package, const fs::path& dir) {
    TESSERA_TRY(auto bytes, readBytes(package));
    TESSERA_TRY(auto reader, format::PackageReader::fromBytes(bytes, "bad-metadata.tpk"));
    const auto index = reader.find(format::ChunkType::Metadata, format::kSceneLevel);
    if (!index) return makeError("{}: no metadata", package.string());
    format::TocEntry e = reader.entries()[*index];
    std::string text(reinterpret_cast<const char*>(bytes.data() + e.offset), e.storedSize);
    const size_t at = text.find("\"rotation\"");
    if (at == std::string::npos) return makeError("{}: no held-out camera rotation", package.string());
    bytes[e.offset + at + 8] = std::byte{'m'};  // "rotatiom": the same length
    e.contentHash = hash64(std::span(bytes).subspan(e.offset, e.storedSize));
    format::FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof(h));
    std::memcpy(bytes.data() + h.tocOffset + *index * sizeof(e), &e, sizeof(e));
    h.tocHash = hash64(std::span(bytes).subspan(h.tocOffset, uint64_t{h.chunkCount} * sizeof(e)));
    h.headerHash = 0;
    h.headerHash = hash64(std::as_bytes(std::span(&h, 1)));
    std::memcpy(bytes.data(), &h, sizeof(h));
    fs::create_directories(dir);
    TESSERA_CHECK(writeArray(dir / "bad-metadata.tpk", bytes));
    TESSERA_CHECK(split(dir / "bad-metadata.tpk", dir));
    fs::remove(dir / "bad-metadata.tpk");
    web::PlayerCore core("bad-metadata.tpk");
    TESSERA_TRY(auto head, readBytes(dir / "head.bin"));
    TESSERA_TRY(auto indexBytes, readBytes(dir / "index.bin"));
    const Status opened = core.open(std::move(head), std::move(indexBytes));
    if (opened.ok()) return makeError("{}: a rotation misnamed opens", package.string());
    return nlohmann::json{{"dir", dir.string()}, {"error", opened.error().message}};
}

Status run(const fs::path& package, const fs::path& out) {
    const fs::path sceneDir = out / "scene", refDir = out / "reference";
    fs::create_directories(sceneDir);
    fs::create_directories(refDir);
    TESSERA_CHECK(split(package, sceneDir));

    web::PlayerCore core(package.filename().string());
    TESSERA_TRY(auto head, readBytes(sceneDir / "head.bin"));
    TESSERA_TRY(auto index, readBytes(sceneDir / "index.bin"));
    TESSERA_CHECK(core.open(std::move(head), std::move(index)));
    nlohmann::json ref;
    ref["viewCount"] = core.viewCount();
    ref["viewsPerFrame"] = core.viewsPerFrame();
    ref["cameras"] = nlohmann::json::array();
    ref["views"] = nlohmann::json::array();
    nlohmann::json resident = nlohmann::json::array();
    for (int v = 0; v < core.viewCount(); ++v) {
        ref["cameras"].push_back(core.cameraJson(v));
        TESSERA_TRY(auto bytes, readBytes(sceneDir / format::webGroupFileName(uint32_t(v) + 1)));
        TESSERA_TRY(const uint64_t groupBytes, core.viewGroupBytes(v));
        if (groupBytes != bytes.size()) return makeError("view {}: group of {} bytes", v, bytes.size());
        TESSERA_CHECK(core.loadView(v, std::move(bytes)));
        TESSERA_TRY(const frame::ViewData* data, core.view(v));
        nlohmann::json view = {{"width", data->width}, {"height", data->height}, {"groupBytes", groupBytes}};
        for (frame::RenderMode mode : frame::kAllModes) {
            const frame::ModeBatches& b = data->modes[size_t(mode)];
            view["batches"][frame::modeName(mode)] = {
                {"fplanFirst", b.fplanFirst}, {"fplanCount", b.fplanCount}, {"planFirst", b.planFirst},
                {"planCount", b.planCount},   {"meshFirst", b.meshFirst},   {"meshCount", b.meshCount}};
        }
        ref["views"].push_back(view);
        const std::string stem = fmt::format("view-{}", v);
        TESSERA_CHECK(writeArray(refDir / (stem + ".rgba"), data->rgba));
        TESSERA_CHECK(writeArray(refDir / (stem + ".labels"), frame::labelTexels(*data)));
        TESSERA_CHECK(writeArray(refDir / (stem + ".quads"), data->quads));
        TESSERA_CHECK(writeArray(refDir / (stem + ".depth"), data->depthImage.nearest));
        resident.push_back(v);
    }
    ref["testCameras"] = core.testCamerasJson();
    ref["walkthrough"] = core.walkthroughJson(5, 0, 0);

    // Frames: along the walkthrough in the default settings, and a held-out camera at a
    // size of its own in every mode.
    struct FrameCase {
        std::string camera;
        int width, height;
        std::string settings;
    };
    std::vector<FrameCase> cases;
    for (const auto& camera : nlohmann::json::parse(core.walkthroughJson(5, 0, 0)))
        cases.push_back({camera.dump(), camera["width"].get<int>(), camera["height"].get<int>(), ""});
    const auto tests = nlohmann::json::parse(core.testCamerasJson());
    if (!tests.empty())
        for (frame::RenderMode mode : frame::kAllModes)
            cases.push_back({tests[0]["camera"].dump(), 200, 150,
                             nlohmann::json{{"mode", frame::modeName(mode)}}.dump()});
    ref["frames"] = nlohmann::json::array();
    for (size_t i = 0; i < cases.size(); ++i) {
        const FrameCase& c = cases[i];
        TESSERA_TRY(auto f, core.planFrameJson(c.camera, c.width, c.height, c.settings, resident.dump()));
        ref["frames"].push_back({{"camera", c.camera},
                                 {"width", c.width},
                                 {"height", c.height},
                                 {"settings", c.settings},
                                 {"resident", resident.dump()},
                                 {"views", f.views},
                                 {"warpFirst", f.warpFirst},
                                 {"warpCount", f.warpCount},
                                 {"superpixelsDrawn", f.superpixelsDrawn},
                                 {"wanted", core.wantedViewsJson(c.camera, core.viewsPerFrame() + 2)}});
        TESSERA_CHECK(writeArray(refDir / fmt::format("frame-{}.uniforms", i), f.uniforms));
        TESSERA_CHECK(writeArray(refDir / fmt::format("frame-{}.warp", i), f.warp));
    }
    TESSERA_TRY(ref["corrupt"], writeCorrupt(package, out / "corrupt"));
    TESSERA_TRY(ref["badMetadata"], writeBadMetadata(package, out / "bad-metadata"));
    std::ofstream(refDir / "reference.json") << ref.dump(1) << "\n";
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: web_core_reference PACKAGE OUTDIR\n");
        return 2;
    }
    if (Status s = run(argv[1], argv[2]); !s) {
        std::fprintf(stderr, "web_core_reference: %s\n", s.error().message.c_str());
        return 1;
    }
    return 0;
}
