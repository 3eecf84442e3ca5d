#include "synth/RepeatedScene.h"

#include <algorithm>
#include <cmath>

namespace tessera::synth {
namespace {

// The walk's unit direction and the stretched walk's extra length beyond the recipe's own.
struct Stretch {
    Vec3 direction;
    float extra = 0;
};

Stretch stretchOf(const SceneRecipe& recipe, int views) {
    const Vec3 along = recipe.camera.pathEnd - recipe.camera.pathStart;
    const float baseLength = length(along);
    Stretch s;
    s.direction = baseLength > 0 ? along * (1.0f / baseLength) : Vec3{1, 0, 0};
    const float wanted = static_cast<float>(std::max(1, views - 1)) * recipe.repeat->viewSpacing;
    s.extra = wanted - baseLength;
    return s;
}

}  // namespace

int repeatCopies(const SceneRecipe& recipe, int views) {
    if (!recipe.repeat) return 1;
    const Stretch s = stretchOf(recipe, views);
    return 1 + std::max(0, static_cast<int>(std::ceil(s.extra / recipe.repeat->period)));
}

SceneRecipe repeatedForViews(SceneRecipe recipe, int views) {
    if (!recipe.repeat) return recipe;
    const Stretch s = stretchOf(recipe, views);
    const int copies = repeatCopies(recipe, views);  // of the recipe's own walk
    CameraRecipe& cam = recipe.camera;
    const Vec3 end = cam.pathStart + s.direction * (length(cam.pathEnd - cam.pathStart) + s.extra);
    // The walk faces the recipe's lookAt from its middle: move that point with the middle so
    // that every view of the long walk faces the same way as the original's.
    cam.lookAt = cam.lookAt + s.direction * (0.5f * s.extra);
    cam.pathEnd = end;

    const SceneRecipe original = recipe;
    for (int k = 1; k < copies; ++k) {
        const Vec3 offset = s.direction * (static_cast<float>(k) * recipe.repeat->period);
        for (BoxRecipe b : original.boxes) {
            b.min = b.min + offset;
            b.max = b.max + offset;
            recipe.boxes.push_back(b);
        }
        for (QuadRecipe q : original.quads) {
            q.origin = q.origin + offset;
            recipe.quads.push_back(q);
        }
        for (TreeRecipe t : original.trees) {
            t.base = t.base + offset;
            t.crownCentre = t.crownCentre + offset;
            recipe.trees.push_back(t);
        }
        for (EllipsoidRecipe e : original.ellipsoids) {
            e.centre = e.centre + offset;
            recipe.ellipsoids.push_back(e);
        }
    }
    return recipe;
}

}  // namespace tessera::synth
