// Masked texturing of a layer fragment: the input view's colour at source pixel `src`,
// discarded where the label map says another superpixel owns that pixel.
layout(location = 0) out vec4 outColour;  // rgb, a = label code / 4
layout(location = 1) out float outDepth;  // novel camera depth

void shadeLayer(vec2 src, uint id, float depth) {
    LayerCamera cam = frame.layers[push.params.x];
    ivec2 texel = ivec2(floor(src));
    ivec2 size = ivec2(cam.size.xy);
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) discard;
    if (imageLoad(viewLabels, texel).r != id) discard;
    outColour = vec4(texture(viewImage, src * cam.size.zw).rgb, float(push.params.z) * 0.25);
    outDepth = depth;
}
