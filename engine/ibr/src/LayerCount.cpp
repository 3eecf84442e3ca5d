#include "tessera/ibr/LayerCount.h"

#include <numbers>

namespace tessera::ibr {

int defaultLayerCount(const ViewIndex& views) {
    const double turnDegrees = views.medianNeighbourTurn(4) * 180.0 / std::numbers::pi;
    return turnDegrees > kTurningCaptureDegrees ? kLayersWhereCamerasTurn : kLayersWhereAxesAreParallel;
}

}  // namespace tessera::ibr
