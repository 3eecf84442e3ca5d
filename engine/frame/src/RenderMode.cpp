#include "tessera/frame/RenderSettings.h"

namespace tessera::frame {

const char* modeName(RenderMode mode) {
    switch (mode) {
        case RenderMode::Selective: return "selective";
        case RenderMode::FPlan: return "fplan";
        case RenderMode::Plan: return "plan";
        case RenderMode::SWarp: return "swarp";
        case RenderMode::Mesh: return "mesh";
    }
    return "selective";
}

Result<RenderMode> modeFromName(const std::string& name) {
    for (RenderMode m : kAllModes)
        if (name == modeName(m)) return m;
    return makeError("unknown render mode '{}' (selective, fplan, plan, swarp, mesh)", name);
}

}  // namespace tessera::frame
