#pragma once
// The three rendering methods a superpixel can be given (paper section 4), in the order the
// package stores them.

#include <array>
#include <cstdint>
#include <string_view>

namespace tessera::baker {

enum class Label : uint8_t { FPlan = 0, Plan = 1, SWarp = 2 };
constexpr int kLabelCount = 3;
constexpr std::array<Label, kLabelCount> kAllLabels{Label::FPlan, Label::Plan, Label::SWarp};

constexpr std::string_view labelName(Label label) {
    switch (label) {
        case Label::FPlan: return "FPLAN";
        case Label::Plan: return "PLAN";
        case Label::SWarp: return "SWARP";
    }
    return "?";
}
constexpr int labelIndex(Label label) { return static_cast<int>(label); }

}  // namespace tessera::baker
