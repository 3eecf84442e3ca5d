// libFuzzer target for the COLMAP text reader: cameras.txt, images.txt and points3D.txt,
// joined by NUL bytes in one input. A model that parses is also summarised as capture-info
// does (computeModelStats projects every observation through its camera model).
#include "FuzzInput.h"
#include "colmap/ColmapModel.h"
#include "colmap/ModelStats.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace tessera;
    const auto parts = fuzz::splitAtNul(data, size, 3);
    auto model = colmap::parseTextModel(parts[0], parts[1], parts[2], "fuzz");
    if (model) (void)colmap::computeModelStats(*model);
    return 0;
}
