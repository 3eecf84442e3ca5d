#pragma once
// A scene that grows with its capture (recipe key "repeat"): for scale tests, the views must
// not all look at the same street -- there every added view lengthens every point track and
// the observations grow quadratically. Here the walk is stretched to
// (views - 1) * viewSpacing along its own direction and the scene's geometry is copied every
// `period` along it, so each view sees as much scene as a view of the original recipe.

#include "synth/SceneRecipe.h"

namespace tessera::synth {

// The recipe laid out for `views` input views (a recipe without "repeat" comes back as it
// is). The walk starts where the recipe's does, keeps its facing, and is flanked at its far
// end by as much geometry as the original walk is.
SceneRecipe repeatedForViews(SceneRecipe recipe, int views);

// How many copies of the geometry a walk of `views` views gets (1 for a fixed scene); of
// the recipe as written, not of repeatedForViews()'s result.
int repeatCopies(const SceneRecipe& recipe, int views);

}  // namespace tessera::synth
