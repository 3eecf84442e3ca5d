// libFuzzer target for the COLMAP binary reader: cameras.bin, images.bin and points3D.bin
// in one input, led by the sizes of the first two (FuzzInput.h). A model that parses is
// also summarised as capture-info does.
#include "FuzzInput.h"
#include "colmap/ColmapModel.h"
#include "colmap/ModelStats.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace tessera;
    const auto parts = fuzz::splitSized(data, size, 3);
    auto model = colmap::parseBinaryModel(parts[0], parts[1], parts[2], "fuzz");
    if (model) (void)colmap::computeModelStats(*model);
    return 0;
}
