#include "tessera/ibr/LayerCount.h"

#include <numbers>

namespace tessera::ibr {

double neighbourTurnDegrees(const ViewIndex& views) {
    return views.medianNeighbourTurn(4) * 180.0 / std::numbers::pi;
}

int defaultLayerCount(const ViewIndex& views) {
    return neighbourTurnDegrees(views) > kTurningCaptureDegrees ? kLayersWhereCamerasTurn
                                                                 : kLayersWhereAxesAreParallel;
}

}  // namespace tessera::ibr
