#pragma once
// Whether this is the run under ASan + UBSan: ctest sets TESSERA_SANITIZER_RUN=1 for the
// suites labelled "sanitize" in a TESSERA_SANITIZE build (tests/CMakeLists.txt), and
// nowhere else. That run is there for memory errors, leaks and undefined behaviour, at
// 5-20x the Release run's time. A test that repeats one computation over a matrix of
// settings only to compare the results (thread counts, memory budgets: the bytes must not
// depend on them) runs there the settings that take distinct code paths, once each, and
// leaves the comparison over the whole matrix to the Release suite, which runs it in full.

#include <cstdlib>
#include <string_view>

namespace tessera::test {

inline bool sanitizerRun() {
    const char* value = std::getenv("TESSERA_SANITIZER_RUN");
    return value != nullptr && std::string_view(value) == "1";
}

}  // namespace tessera::test
