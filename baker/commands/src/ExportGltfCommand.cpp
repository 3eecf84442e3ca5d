// `tessera-bake export-gltf PKG OUT.glb [--view N]`: one view's planar quads and SWARP
// meshes at its input camera as a glTF 2.0 binary, textured with the input image and the
// superpixel masks, one material per label (engine/export, shared with tessera-edit's
// File > Export glTF).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "commands/CommandRegistry.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/export/GltfExport.h"
#include "tessera/format/PackageReader.h"

namespace tessera::baker {

Command registerExportGltfCommand(CLI::App& root) {
    struct Options {
        std::string package, out;
        uint32_t view = 0;
    };
    auto options = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand("export-gltf",
                                        "Write one view's quads and SWARP meshes (at the input camera) "
                                        "as a textured glTF 2.0 binary, one material per label");
    app->add_option("package", options->package, "Scene package (.tpk)")->required();
    app->add_option("out", options->out, "Output file (.glb)")->required();
    app->add_option("--view", options->view, "Input view index (default 0)");
    return Command{app, [options]() -> Status {
                       TESSERA_CHECK(checkOutputFile(options->out, "out"));
                       TESSERA_TRY(const auto reader, format::PackageReader::open(options->package));
                       if (options->view >= reader.viewCount())
                           return makeError("{}: no view {} (the package has {})", options->package,
                                            options->view, reader.viewCount());
                       TESSERA_TRY(const auto camera, reader.camera(options->view));
                       TESSERA_TRY(const auto stats,
                                   exporter::exportPackageViewGltf(reader, options->view, {}, options->out));
                       logInfo("{}: view {} ({}): {} FPLAN, {} PLAN, {} SWARP superpixels, {} triangles, "
                               "atlas {}x{}, {} bytes",
                               options->out, options->view, camera.name,
                               stats.superpixels[0], stats.superpixels[1], stats.superpixels[2], stats.triangles,
                               stats.atlasWidth, stats.atlasHeight, stats.bytes);
                       return {};
                   }};
}

}  // namespace tessera::baker
