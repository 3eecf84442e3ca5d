#pragma once
// For synthetic captures: how the chosen labels relate to what each superpixel really shows
// (the ground-truth class maps in gt/classes/). A confusion table class x label, so that one
// can see whether slanted planes became PLAN and foliage or glossy paint did not.

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "stages/Labels.h"
#include "stages/Selection.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

// Class ids of gt/classes (see the capture's gt/README.md).
constexpr int kGroundTruthClassCount = 7;
constexpr std::array<const char*, kGroundTruthClassCount> kGroundTruthClassNames{
    "sky", "facade", "slanted", "ground", "foliage", "glossy", "opening"};

struct LabelConfusion {
    // counts[class][label]: superpixels whose majority class is `class`.
    std::array<std::array<uint64_t, kLabelCount>, kGroundTruthClassCount> counts{};
    // Of the FPLAN superpixels per class, how many had synthetic depth only.
    std::array<uint64_t, kGroundTruthClassCount> fplanSynthetic{};

    double fraction(int cls, Label label) const;
    void add(const LabelConfusion& other);  // the tallies of more views
    std::string format() const;
};

struct ConfusionInput {
    std::string viewName;
    const SuperpixelResult* superpixels = nullptr;
    const ViewSelection* selection = nullptr;
    const std::vector<bool>* syntheticOnly = nullptr;  // per superpixel
};

// Reads gt/classes/<stem>.png for every view (resized to the baked size by nearest
// neighbour) and tallies. Errors name a missing or mismatched class map.
Result<LabelConfusion> labelConfusion(const std::filesystem::path& captureDir,
                                      std::span<const ConfusionInput> views);

}  // namespace tessera::baker
