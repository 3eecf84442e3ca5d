// libFuzzer target for tessera-edit's replay scripts (editor/app/src/ReplayScript.h).
#include <string_view>

#include "ReplayScript.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    (void)tessera::edit::parseReplay(text, "fuzz.json");
    return 0;
}
