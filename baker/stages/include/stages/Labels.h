#pragma once
// The rendering methods a superpixel can be given, in the order the package stores them:
// the paper's three (section 4) and MESH, per-pixel depth on a fixed grid (ibr/DepthMesh.h).

#include <array>
#include <cstdint>
#include <string_view>

namespace tessera::baker {

enum class Label : uint8_t { FPlan = 0, Plan = 1, SWarp = 2, Mesh = 3 };
constexpr int kLabelCount = 4;
constexpr std::array<Label, kLabelCount> kAllLabels{Label::FPlan, Label::Plan, Label::SWarp, Label::Mesh};
// Cheapest to draw first: a tie goes to the earlier (MESH has more triangles than a quad but
// no per-frame solve, so it sits between PLAN and SWARP).
constexpr std::array<Label, kLabelCount> kLabelsByCost{Label::FPlan, Label::Plan, Label::Mesh, Label::SWarp};

constexpr std::string_view labelName(Label label) {
    switch (label) {
        case Label::FPlan: return "FPLAN";
        case Label::Plan: return "PLAN";
        case Label::SWarp: return "SWARP";
        case Label::Mesh: return "MESH";
    }
    return "?";
}
constexpr int labelIndex(Label label) { return static_cast<int>(label); }

}  // namespace tessera::baker
