#include "tessera/frame/SeamFill.h"

#include "Parallel.h"

namespace tessera::frame {

std::vector<uint32_t> seamFillOwners(std::span<const uint32_t> labelIds, uint32_t width,
                                     uint32_t height, std::span<const float> depth, int radius,
                                     double tolerance) {
    std::vector<uint32_t> owners(size_t(width) * height, kNoSeamOwner);
    if (labelIds.size() != owners.size() || radius <= 0) return owners;
    auto depthOf = [&](uint32_t id) { return id < depth.size() ? depth[id] : 0.0f; };
    const int w = int(width), h = int(height);
    parallelFor(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const uint32_t own = labelIds[size_t(y) * width + x];
            const float ownDepth = depthOf(own);
            uint32_t best = kNoSeamOwner;
            int bestDistance = 1 << 30;
            // Nearest first by squared distance; ties to the first in scan order, so the
            // result does not depend on threads.
            for (int dy = -radius; dy <= radius; ++dy) {
                const int yy = y + dy;
                if (yy < 0 || yy >= h) continue;
                for (int dx = -radius; dx <= radius; ++dx) {
                    const int xx = x + dx;
                    if (xx < 0 || xx >= w) continue;
                    const uint32_t id = labelIds[size_t(yy) * width + xx];
                    if (id == own) continue;
                    const int distance = dx * dx + dy * dy;
                    if (distance >= bestDistance) continue;
                    const float d = depthOf(id);
                    if (!(d > 0)) continue;  // never drawn: draws no fringe
                    // A neighbour nearer than the owner (beyond the tolerance): its fringe
                    // would fatten it over what lies behind it.
                    if (ownDepth > 0 && double(ownDepth) > double(d) * (1.0 + tolerance)) continue;
                    best = id;
                    bestDistance = distance;
                }
            }
            owners[size_t(y) * width + x] = best;
        }
    });
    return owners;
}

}  // namespace tessera::frame
