#pragma once
// The display colour of each render label, in 8 bits: FPLAN dark red, PLAN medium red, SWARP
// blue — the renderer's label tint (kTint in shaders/blend.frag), as in the paper's Figure 4
// — and MESH green.
// One definition for everything that shows labels without the GPU: the editor's overlay and
// the glTF export's materials.

#include <array>
#include <cstdint>

#include "tessera/format/ChunkLayouts.h"

namespace tessera::format {

inline constexpr std::array<std::array<uint8_t, 3>, kLabelCount> kLabelColoursRgb8{
    std::array<uint8_t, 3>{115, 0, 0}, std::array<uint8_t, 3>{217, 64, 64},
    std::array<uint8_t, 3>{26, 77, 242}, std::array<uint8_t, 3>{38, 179, 77}};

// The display name of each render label (null-terminated, for printf and ImGui too).
inline constexpr std::array<const char*, kLabelCount> kLabelNames{"FPLAN", "PLAN", "SWARP", "MESH"};

}  // namespace tessera::format
