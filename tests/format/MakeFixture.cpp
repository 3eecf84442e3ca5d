// Writes the fixture of the current format version from SamplePackage.h. Run once per
// format version (1.0, 1.1 and 1.2 are committed):
//   build/bin/tessera_make_format_fixture tests/format/fixtures/v1_2.tpk
#include <cstdio>

#include "SamplePackage.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.tpk\n", argv[0]);
        return 2;
    }
    const tessera::Status status = tessera::format::testing::sampleWriter().write(argv[1]);
    if (!status) {
        std::fprintf(stderr, "error: %s\n", status.error().message.c_str());
        return 1;
    }
    return 0;
}
