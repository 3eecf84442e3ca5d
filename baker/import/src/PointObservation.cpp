#include "import/PointObservation.h"

#include <algorithm>

namespace tessera::baker {

std::vector<uint64_t> sortedPointIds(std::span<const PointObservation> observations) {
    std::vector<uint64_t> ids;
    ids.reserve(observations.size());
    for (const PointObservation& o : observations) ids.push_back(o.pointId);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

}  // namespace tessera::baker
