#include <string>
#include <vector>

#include "commands/CommandRegistry.h"
#include "shard/Merge.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"

namespace tessera::baker {

Command registerMergeCommand(CLI::App& root) {
    struct Options {
        std::vector<std::filesystem::path> parts;
        std::string out;
    };
    auto o = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand(
        "merge", "Join the shard packages of `bake --shard I/N` (all N of them) into the scene package: "
                 "byte-identical to the single-process bake of the same capture and options");
    app->add_option("parts", o->parts, "The N shard packages, in any order")->required();
    app->add_option("-o,--out", o->out, "Output scene package (.tpk)")->required();
    return Command{app, [o]() -> Status {
        TESSERA_CHECK(checkOutputFile(o->out, "--out"));
        TESSERA_TRY(MergeReport report, mergeShards(o->parts, o->out));
        logInfo("merged {} shards ({} views) into {} ({:.1f} MB) in {:.2f} s", report.shards, report.views, o->out,
                report.packageBytes / 1e6, report.seconds);
        return {};
    }};
}

}  // namespace tessera::baker
