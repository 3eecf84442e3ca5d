#pragma once
// The superpixel size of a bake left to choose it. A superpixel is drawn by one surface
// fitted to its depth samples, so its size is the finest structure the render can follow
// (branches, railings, the edge of a horn against the far wall): what matters is the part
// of the view it covers, not its pixels. So the size scales with the photos: the reference
// size at the reference resolution (about 2700 superpixels a view), smaller on smaller
// photos, down to a floor.
//
// But a superpixel needs real samples of its own, or its depth is borrowed from similar
// superpixels (synthesis): it is never smaller than holds minSamples well-seen dense-stereo
// samples on average. So densify's points on small photos give small superpixels, and
// structure-from-motion points alone keep the reference size.
//
// Pure and deterministic: the same views give the same size, whatever order they are added
// in, and every shard of a bake surveys all of them.

#include <cstdint>
#include <string>

namespace tessera::baker {

struct SuperpixelScaleOptions {
    int referenceSize = 24;                       // pixels, at the reference resolution
    double referencePixels = 1536.0 * 1024.0;     // and at smaller photos, smaller in proportion
    int minSize = 8;                              // pixels: the floor
    double minSamples = 20;                       // well-seen samples a superpixel holds on average
};

class SuperpixelScaleSurvey {
public:
    explicit SuperpixelScaleSurvey(SuperpixelScaleOptions options = {});

    // One view: its size and how many well-seen dense observations it has.
    void addView(int width, int height, uint64_t observations);

    double samplesPerPixel() const;
    double meanViewPixels() const;
    double resolutionSize() const;  // the size in proportion to the views (within the bounds)
    double sampleSize() const;      // the smallest that holds minSamples on average (within the bounds)
    // The size for the views added so far (referenceSize where none was added).
    int chosenSize() const;
    // "8 px (0.19 MP views: 8 px; 0.317 well-seen dense samples a pixel: 8 px hold 20)"
    std::string describe() const;

private:
    SuperpixelScaleOptions m_options;
    uint64_t m_views = 0, m_pixels = 0, m_observations = 0;
};

}  // namespace tessera::baker
