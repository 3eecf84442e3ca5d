#pragma once
// How many input views a frame draws when the user does not say (tessera-view --layers
// auto): chosen from how the capture's cameras turn between neighbours.
//
// Where the cameras' axes are near parallel (a walk along a street, a drive), the 4 views
// nearest a novel camera see what it sees, and farther views add only worse-placed
// fragments of the same surfaces: more layers lose there. Where the cameras turn around an
// object or inside a courtyard, each view sees a different part of the novel view's field,
// and 8 layers cover and blend what 4 leave to the hole fill. The threshold sits between the
// turns of the two kinds of capture (docs/quality-decomposition.md lists them): a few
// degrees along streets, several times that around buildings.

#include "tessera/ibr/ViewIndex.h"

namespace tessera::ibr {

inline constexpr int kLayersWhereAxesAreParallel = 4;
inline constexpr int kLayersWhereCamerasTurn = 8;
// ViewIndex::medianNeighbourTurn over the 4 nearest views, in degrees, above which a capture
// counts as turning.
inline constexpr double kTurningCaptureDegrees = 6.0;

// ViewIndex::medianNeighbourTurn over the 4 nearest views, in degrees.
double neighbourTurnDegrees(const ViewIndex& views);

// kLayersWhereCamerasTurn when neighbourTurnDegrees exceeds kTurningCaptureDegrees, else
// kLayersWhereAxesAreParallel.
int defaultLayerCount(const ViewIndex& views);

}  // namespace tessera::ibr
