#pragma once
// A COLMAP model one record at a time, for models too large to hold (a capture of thousands
// of photos has tens of millions of observations): each file is mapped and walked once, the
// pages it has read dropped from memory as it goes, and every record handed to a callback
// instead of a Model. Records are checked as readModel's readers check them; the
// cross-references between files (validateModel) are the caller's. An error a callback
// returns is given the record's file and line (text) or byte offset (binary). Safe for
// untrusted input.

#include <cstddef>
#include <filesystem>
#include <functional>

#include "colmap/ColmapModel.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {

enum class ModelFile { Cameras, Images, Points };

template <class T>
using RecordSink = std::function<Status(T&&)>;

struct ModelSinks {
    RecordSink<Camera> camera;
    RecordSink<Image> image;  // with its observations
    RecordSink<Point3D> point;  // with its track
};

// Reads one file of the model in `dir` (resolved as readModel does: dir or dir/0, text
// first), handing each record of it, in file order, to the sink for its kind.
Status scanModelFile(const std::filesystem::path& dir, ModelFile file, const ModelSinks& sinks);

// ---- for the readers ----

// The sinks readModel uses: records added to `model`, a repeated id refused.
ModelSinks modelSinks(Model& model);

// Drops the pages of a mapped file a parser has read, every 16 MB of progress.
struct PageDropper {
    const MappedFile* file = nullptr;
    size_t last = 0;
    void at(size_t position) {
        if (file != nullptr && position - last > (size_t{16} << 20)) {
            file->dropPages();
            last = position;
        }
    }
};

// scanModelFile on a resolved folder of the given form.
Status scanTextModelFile(const std::filesystem::path& dir, ModelFile file, const ModelSinks& sinks);
Status scanBinaryModelFile(const std::filesystem::path& dir, ModelFile file, const ModelSinks& sinks);

}  // namespace tessera::colmap
