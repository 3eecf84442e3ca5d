#pragma once
// A full check of a scene package: what opening it checks (header, TOC, chunk layout), plus
// every chunk's content hash, every known chunk decoded, and every byte between chunks
// zero. Opening a package checks only its header and TOC (a small part of the file), and
// chunks are verified lazily when first read; this reads everything, so that any flipped
// byte anywhere in the file is found. `tessera-bake info --verify` runs it.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tessera/format/PackageReader.h"

namespace tessera::format {

struct VerifyReport {
    uint64_t chunksChecked = 0;
    uint64_t bytesChecked = 0;        // the whole file when the check completes
    std::vector<std::string> problems;  // one line per corrupt chunk or region, in file order
    bool ok() const { return problems.empty(); }
};

// Checks every chunk of an opened package. `onChunk` (optional) is called once per chunk,
// for a progress bar; it may be called from worker threads.
VerifyReport verifyPackage(const PackageReader& reader,
                           const std::function<void()>& onChunk = {});

}  // namespace tessera::format
