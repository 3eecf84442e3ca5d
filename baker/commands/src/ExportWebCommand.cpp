// `tessera-bake export-web PKG --out DIR [--force] [--player DIR]`: a static folder that any
// HTTP server serves as a page showing the scene:
//
//   DIR/index.html, DIR/player/...   the web player (share/tessera/web/player beside the
//                                    program, its page in that folder or beside it)
//   DIR/scene/head.bin               the package's header and table of contents
//   DIR/scene/index.bin              what the first frame needs: scene-level chunks, every
//                                    view's camera and superpixels
//   DIR/scene/view-NNNNN.bin         each view's other chunks
//   DIR/scene/scene.json             {"format": "tessera-web 1", "package", "views",
//                                     "fileSize", "viewsPerFrame"}
//
// Which chunk goes in which file is format::webChunkGroups, the function the player reads
// them by; every chunk keeps its stored bytes, so the page verifies each chunk's hash as
// tessera-view does. The package is checked in full first (every hash, every decode): a
// corrupt package is refused here rather than shown as an error to whoever opens the page.
// The folder is written beside DIR and renamed into place, so that DIR is either the
// previous export or the new one, never a mixture.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "commands/CommandRegistry.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/InstallPaths.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageVerify.h"
#include "tessera/format/WebChunkGroups.h"
#include "tessera/ibr/LayerCount.h"
#include "tessera/ibr/PackageCamera.h"
#include "tessera/ibr/ViewIndex.h"

namespace tessera::baker {
namespace {

namespace fs = std::filesystem;

constexpr const char* kWebFormat = "tessera-web 1";

// A folder being written: removed with everything in it unless released.
class TempFolder {
public:
    explicit TempFolder(fs::path path) : m_path(std::move(path)) {}
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    ~TempFolder() {
        if (m_path.empty()) return;
        std::error_code ignored;
        fs::remove_all(m_path, ignored);
    }
    const fs::path& path() const { return m_path; }
    void release() { m_path.clear(); }

private:
    fs::path m_path;
};

// A fresh folder `<out>.tmp-XXXXXX` beside the output (same file system: the rename is atomic).
Result<fs::path> makeTempFolderBeside(const fs::path& out) {
    std::string pattern = (out.parent_path() / (out.filename().string() + ".tmp-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
        return makeError("{}: cannot create a temporary folder beside it: {}", out.string(), std::strerror(errno));
    return fs::path(pattern);
}

// A folder this command wrote: scene/scene.json says so.
bool isPreviousExport(const fs::path& dir) {
    const auto text = readTextFile(dir / "scene" / "scene.json");
    if (!text) return false;
    const auto json = nlohmann::json::parse(*text, nullptr, false);
    return json.is_object() && json.contains("format") && json["format"].is_string() &&
           json["format"].get<std::string>().starts_with("tessera-web");
}

// What may be replaced: nothing, an empty folder, a previous export, or anything with --force.
Status checkReplaceable(const fs::path& out, bool force) {
    std::error_code ec;
    if (!fs::exists(out, ec)) return {};
    if (!fs::is_directory(out, ec)) return makeError("--out {}: exists and is not a folder", out.string());
    if (fs::is_empty(out, ec) || force || isPreviousExport(out)) return {};
    return makeError("--out {}: a folder that is not empty and not a previous export-web output "
                     "(no scene/scene.json); --force replaces it",
                     out.string());
}

// The player's page (index.html) and its folder (the page's modules, WebAssembly, shaders).
struct PlayerFiles {
    fs::path dir;
    fs::path page;
};

Result<PlayerFiles> findPlayer(const fs::path& chosen) {
    const fs::path dir = chosen.empty() ? installedWebPlayerDir() : chosen;
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        return makeError("web player not found: {} is not a folder ({}); the build writes it where emscripten "
                         "is installed (scripts/setup) and TESSERA_BUILD_WEB is ON",
                         dir.string(), chosen.empty() ? "share/tessera/web/player beside the program" : "--player");
    // The page sits in the player folder or beside it (share/tessera/web/index.html).
    for (const fs::path& page : {dir / "index.html", dir.parent_path() / "index.html"})
        if (fs::is_regular_file(page, ec)) return PlayerFiles{dir, page};
    return makeError("web player {}: no index.html in it or beside it", dir.string());
}

// Copies the player: the page to <root>/index.html, every other file of the folder under
// <root>/player.
Result<uint64_t> copyPlayer(const PlayerFiles& player, const fs::path& root) {
    uint64_t bytes = 0;
    std::error_code ec;
    fs::copy_file(player.page, root / "index.html", ec);
    if (ec) return makeError("{}: cannot copy into {}: {}", player.page.string(), root.string(), ec.message());
    bytes += fs::file_size(player.page, ec);
    for (auto it = fs::recursive_directory_iterator(player.dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        const fs::path relative = it->path().lexically_relative(player.dir);
        if (relative == "index.html") continue;
        const fs::path target = root / "player" / relative;
        if (it->is_directory(ec)) {
            fs::create_directories(target, ec);
        } else {
            fs::create_directories(target.parent_path(), ec);
            if (!ec) fs::copy_file(it->path(), target, ec);
            if (!ec) bytes += it->file_size(ec);
        }
        if (ec) return makeError("{}: cannot copy into {}: {}", it->path().string(), target.string(), ec.message());
    }
    if (ec) return makeError("web player {}: {}", player.dir.string(), ec.message());
    return bytes;
}

// The views a frame draws by default (tessera-view --layers auto), for the page's first fetches.
Result<int> defaultViewsPerFrame(const format::PackageReader& reader) {
    std::vector<ibr::ViewPose> poses;
    for (uint32_t v = 0; v < reader.viewCount(); ++v) {
        TESSERA_TRY(const auto record, reader.camera(v));
        if (Status usable = ibr::checkCameraRecord(record); !usable)
            return usable.error().withContext(fmt::format("{}: view {} ({})", reader.name(), v, record.name));
        poses.push_back(ibr::ViewPose::of(ibr::cameraFromRecord(record)));
    }
    return ibr::defaultLayerCount(ibr::ViewIndex(poses));
}

struct SceneBytes {
    uint64_t head = 0, index = 0, views = 0;
};

// scene/: head.bin, the group files and scene.json.
Result<SceneBytes> writeScene(const format::PackageReader& reader, const fs::path& package, const fs::path& scene) {
    std::error_code ec;
    fs::create_directories(scene, ec);
    if (ec) return makeError("{}: cannot create: {}", scene.string(), ec.message());
    SceneBytes sizes;
    const auto file = reader.fileBytes();
    sizes.head = format::webHeadSize(reader.header());
    TESSERA_CHECK(writeFileAtomic(scene / "head.bin", file.subspan(0, sizes.head)));

    const auto& toc = reader.entries();
    const auto places = format::webChunkGroups(toc);
    const auto groupSizes = format::webGroupSizes(toc, reader.viewCount());
    std::vector<AtomicFile> groups;
    std::vector<uint64_t> written(groupSizes.size(), 0);
    groups.reserve(groupSizes.size());
    for (uint32_t g = 0; g < groupSizes.size(); ++g) {
        TESSERA_TRY(auto out, AtomicFile::create(scene / format::webGroupFileName(g)));
        groups.push_back(std::move(out));
    }
    {
        Progress progress("export", toc.size(), "chunks");
        for (size_t i = 0; i < toc.size(); ++i) {
            const format::WebChunkPlace place = places[i];
            // The group files are written front to back: each chunk lands where the player
            // will look for it, or the export stops.
            if (place.group >= groups.size() || place.offset != written[place.group])
                return makeError("{}: web layout of {} is inconsistent (group {}, offset {})", reader.name(),
                                 reader.describe(i), place.group, place.offset);
            TESSERA_TRY(const auto bytes, reader.storedBytes(i));
            TESSERA_CHECK(groups[place.group].write(bytes));
            written[place.group] += bytes.size();
            progress.advance();
        }
    }
    for (uint32_t g = 0; g < groups.size(); ++g) {
        if (written[g] != groupSizes[g])
            return makeError("{}: {} holds {} bytes, expected {}", reader.name(), format::webGroupFileName(g),
                             written[g], groupSizes[g]);
        TESSERA_CHECK(groups[g].commit());
        (g == format::kWebIndexGroup ? sizes.index : sizes.views) += written[g];
    }

    TESSERA_TRY(const int viewsPerFrame, defaultViewsPerFrame(reader));
    const nlohmann::json manifest = {{"format", kWebFormat},
                                     {"package", package.filename().string()},
                                     {"views", reader.viewCount()},
                                     {"fileSize", reader.fileSize()},
                                     {"viewsPerFrame", viewsPerFrame}};
    TESSERA_CHECK(writeTextFileAtomic(scene / "scene.json", manifest.dump(2) + "\n"));
    return sizes;
}

// Puts `temp` at `out`: a rename where nothing (or an empty folder) is there, else an atomic
// exchange with the old folder, which is then removed.
Status moveIntoPlace(const fs::path& temp, const fs::path& out) {
    std::error_code ec;
    if (!fs::exists(out, ec) || fs::is_empty(out, ec)) {
        if (::rename(temp.c_str(), out.c_str()) != 0)
            return makeError("--out {}: cannot rename {} to it: {}", out.string(), temp.string(), std::strerror(errno));
        return {};
    }
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, out.c_str(), RENAME_EXCHANGE) != 0)
        return makeError("--out {}: cannot replace it with {}: {}", out.string(), temp.string(), std::strerror(errno));
    // `temp` now holds the old folder; the caller's guard removes it.
    return {};
}

}  // namespace

Command registerExportWebCommand(CLI::App& root) {
    struct Options {
        std::string package, out, player;
        bool force = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand(
        "export-web", "Write a static web folder (the player page and the package split into one file per view) "
                      "that any HTTP server serves: opening it shows the scene and plays its walkthrough");
    app->add_option("package", o->package, "Scene package (.tpk)")->required();
    app->add_option("-o,--out", o->out, "Output folder (replaced atomically when it is a previous export)")
        ->required();
    app->add_flag("--force", o->force, "Replace --out even when it is a folder of something else");
    app->add_option("--player", o->player,
                    "The web player folder to copy (default: share/tessera/web/player beside the program)");
    return Command{app, [o]() -> Status {
        // "site/" is the folder "site": the temporary goes beside it, not into it.
        fs::path out = fs::path(o->out).lexically_normal();
        if (out.filename().empty() && out.has_parent_path()) out = out.parent_path();
        TESSERA_CHECK(checkOutputDirectory(out, "--out"));
        TESSERA_CHECK(checkReplaceable(out, o->force));
        TESSERA_TRY(const PlayerFiles player, findPlayer(o->player));
        TESSERA_TRY(const auto reader, format::PackageReader::open(o->package));
        {
            format::VerifyReport report;
            {
                Progress progress("verify", reader.entries().size(), "chunks");
                report = format::verifyPackage(reader, [&] { progress.advance(); });
            }
            for (const std::string& problem : report.problems) logError("{}", problem);
            if (!report.ok())
                return makeError("{}: corrupt: {} problem(s); not exported (tessera-bake info --verify lists them)",
                                 reader.name(), report.problems.size());
        }

        std::error_code ec;
        const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
        fs::create_directories(parent, ec);
        if (ec) return makeError("--out {}: cannot create {}: {}", out.string(), parent.string(), ec.message());
        TESSERA_TRY(const fs::path tempPath, makeTempFolderBeside(out));
        TempFolder temp(tempPath);
        // mkdtemp makes the folder 0700; the export is for serving.
        fs::permissions(temp.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                         fs::perms::others_read | fs::perms::others_exec, ec);
        TESSERA_TRY(const uint64_t playerBytes, copyPlayer(player, temp.path()));
        TESSERA_TRY(const SceneBytes scene, writeScene(reader, o->package, temp.path() / "scene"));
        TESSERA_CHECK(moveIntoPlace(temp.path(), out));
        logInfo("{}: {} views from {}: head {} bytes, index {} bytes (before the first frame), views {} bytes, "
                "player {} bytes",
                out.string(), reader.viewCount(), o->package, scene.head, scene.index, scene.views, playerBytes);
        return {};
    }};
}

}  // namespace tessera::baker
