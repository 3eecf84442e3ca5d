// Masked texturing of a layer fragment: the input view's colour at source pixel `src`,
// discarded where the label map says another superpixel owns that pixel, unless the seam
// fill gives it to this one. `word` is the superpixel's id and confidence (SharedTypes.h
// kSuperpixelIdBits).
layout(location = 0) out vec4 outColour;  // rgb; a: (confidence * 4 + label code - 1) / 255
layout(location = 1) out float outDepth;  // novel camera depth

// The photo at source pixel `src` (pixel units, texel centres at + 0.5) through Keys' cubic
// convolution with a = -0.5, Catmull-Rom (RenderSettings::bicubic says why): 4x4
// texels in 9 bilinear taps. Per axis the outer two taps sit on texel centres and the inner
// one between the middle pair, where the bilinear weighs them as the kernel does (both
// weights are positive). The negative lobes can overshoot at an edge: clamped.
vec3 sampleBicubic(vec2 src, vec4 size) {
    vec2 base = floor(src - 0.5) + 0.5;
    vec2 f = src - base;
    const float a = -0.5;
    vec2 g = 1.0 - f;
    vec2 w0 = a * f * g * g;
    vec2 w1 = ((a + 2.0) * f - (a + 3.0)) * f * f + 1.0;
    vec2 w2 = ((a + 2.0) * g - (a + 3.0)) * g * g + 1.0;
    vec2 w3 = a * g * f * f;
    vec2 w12 = w1 + w2;
    vec2 t0 = (base - 1.0) * size.zw;
    vec2 t12 = (base + w2 / w12) * size.zw;
    vec2 t3 = (base + 2.0) * size.zw;
    vec3 c = (texture(viewImage, vec2(t0.x, t0.y)).rgb * w0.x +
              texture(viewImage, vec2(t12.x, t0.y)).rgb * w12.x +
              texture(viewImage, vec2(t3.x, t0.y)).rgb * w3.x) * w0.y;
    c += (texture(viewImage, vec2(t0.x, t12.y)).rgb * w0.x +
          texture(viewImage, vec2(t12.x, t12.y)).rgb * w12.x +
          texture(viewImage, vec2(t3.x, t12.y)).rgb * w3.x) * w12.y;
    c += (texture(viewImage, vec2(t0.x, t3.y)).rgb * w0.x +
          texture(viewImage, vec2(t12.x, t3.y)).rgb * w12.x +
          texture(viewImage, vec2(t3.x, t3.y)).rgb * w3.x) * w3.y;
    return clamp(c, 0.0, 1.0);
}

void shadeLayer(vec2 src, uint word, float depth) {
    uint id = word & ((1u << kSuperpixelIdBits) - 1u);
    uint confidence = word >> kSuperpixelIdBits;
    LayerCamera cam = frame.layers[push.params.x];
    ivec2 texel = ivec2(floor(src));
    ivec2 size = ivec2(cam.size.xy);
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) discard;
    // Its own pixels, and with the seam fill (RenderSettings::seamFill) its fringe: the
    // neighbours' pixels next to its outline that SeamFill.h gives it.
    uvec2 owners = TESSERA_LOAD_LABELS(texel).rg;
    if (owners.x != id && (owners.y != id || frame.visibility.z < 0.5)) discard;
    // A fringe fragment stands in for a pixel its view does not draw there: in the blend it
    // weighs less than the fragments of the superpixels that own their pixels.
    if (owners.x != id) confidence = max(1u, uint(float(confidence) * frame.visibility.w));
    vec3 colour = frame.sampling.x > 0.5 ? sampleBicubic(src, cam.size)
                                          : texture(viewImage, src * cam.size.zw).rgb;
    outColour = vec4(colour,
                     float(confidence * 4u + push.params.z - 1u) / 255.0);
    outDepth = depth;
}
