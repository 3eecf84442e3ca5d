// Masked texturing of a layer fragment: the input view's colour at source pixel `src`,
// discarded where the label map says another superpixel owns that pixel, unless the seam
// fill gives it to this one. `word` is the superpixel's id and confidence (SharedTypes.h
// kSuperpixelIdBits).
layout(location = 0) out vec4 outColour;  // rgb; a: (confidence * 4 + label code - 1) / 255
layout(location = 1) out float outDepth;  // novel camera depth

void shadeLayer(vec2 src, uint word, float depth) {
    uint id = word & ((1u << kSuperpixelIdBits) - 1u);
    uint confidence = word >> kSuperpixelIdBits;
    LayerCamera cam = frame.layers[push.params.x];
    ivec2 texel = ivec2(floor(src));
    ivec2 size = ivec2(cam.size.xy);
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) discard;
    // Its own pixels, and with the seam fill (RenderSettings::seamFill) its fringe: the
    // neighbours' pixels next to its outline that SeamFill.h gives it.
    uvec2 owners = imageLoad(viewLabels, texel).rg;
    if (owners.x != id && (owners.y != id || frame.visibility.z < 0.5)) discard;
    // A fringe fragment stands in for a pixel its view does not draw there: in the blend it
    // weighs less than the fragments of the superpixels that own their pixels.
    if (owners.x != id) confidence = max(1u, uint(float(confidence) * frame.visibility.w));
    outColour = vec4(texture(viewImage, src * cam.size.zw).rgb,
                     float(confidence * 4u + push.params.z - 1u) / 255.0);
    outDepth = depth;
}
