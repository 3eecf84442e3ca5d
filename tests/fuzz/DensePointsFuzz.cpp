// libFuzzer target for the dense point reader: a PLY (ascii or binary) and its .vis in one
// input, led by the PLY's size (FuzzInput.h).
#include "FuzzInput.h"
#include "import/DensePoints.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto parts = tessera::fuzz::splitSized(data, size, 2);
    (void)tessera::baker::parseDensePoints(parts[0], parts[1], "fuzz.ply");
    return 0;
}
