#include "tessera/format/ChunkLayouts.h"

namespace tessera::format {

std::string_view chunkTypeName(uint32_t type) {
    switch (static_cast<ChunkType>(type)) {
        case ChunkType::Metadata:
            return "METADATA";
        case ChunkType::Camera:
            return "CAMERA";
        case ChunkType::ColourImage:
            return "COLOUR_IMAGE";
        case ChunkType::LabelMap:
            return "LABEL_MAP";
        case ChunkType::Superpixels:
            return "SUPERPIXELS";
        case ChunkType::Labels:
            return "LABELS";
        case ChunkType::DepthSamples:
            return "DEPTH_SAMPLES";
        case ChunkType::WarpMeshes:
            return "WARP_MESHES";
        case ChunkType::LikelihoodTerms:
            return "LIKELIHOOD_TERMS";
        case ChunkType::LabelStatistics:
            return "LABEL_STATISTICS";
        case ChunkType::DepthMeshes:
            return "DEPTH_MESHES";
    }
    return "UNKNOWN";
}

std::string_view codecName(uint32_t codec) {
    switch (static_cast<Codec>(codec)) {
        case Codec::None:
            return "none";
        case Codec::Zstd:
            return "zstd";
        case Codec::Draco:
            return "draco";
        case Codec::Jpeg:
            return "jpeg";
        case Codec::Png:
            return "png";
        case Codec::Json:
            return "json";
    }
    return "unknown";
}

bool isKnownChunkType(uint32_t type) {
    return type >= 1 && type <= kLastKnownChunkType;
}

bool isSceneLevelType(ChunkType type) {
    return type == ChunkType::Metadata || type == ChunkType::LabelStatistics;
}

}  // namespace tessera::format
