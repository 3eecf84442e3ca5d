// The WebGL2 renderer: draws what engine/renderer/src/FrameRecorder.cpp records, with the
// same shaders (shaders.js: the renderer's GLSL cross-compiled, web/shaders/CMakeLists.txt).
// Per layer (a layer of an RGBA8 and of an R32F texture array, and a depth buffer; reversed
// depth: cleared to 0, GREATER passes, as RendererPipelines.cpp; Vulkan's clip depth range
// [0, w] through EXT_clip_control where the browser has it) its view's planar batches
// (FPLAN, PLAN, MESH: label codes 1, 2, 4), then its warp batch (code 3); the blend (the
// 4-layer variant for frames of up to 4 layers); the pull-push fill as fragment passes.
// Rows: rendering with Vulkan's coordinates unchanged puts Vulkan's row 0 in the
// framebuffer's first row in memory, so readPixels returns the rows top-down as the Vulkan
// renderer's output; the on-screen blit flips them.
import { shaders } from './shaders.js';
import { createProgram, setSampler, createTexture, createTarget, createFramebuffer } from './gl.js';

const kMaxLayers = 8;  // SharedTypes.h
const kQuadTexels = 5;  // texels (uvec4) per QuadRecord
const kQuadTextureWidth = 2040;  // texels per row of a view's quad texture (a multiple of 5)
const kWarpStride = 24;  // bytes per WarpVertex: novel vec2, source vec2, depth, id
// Texture units: the layer passes' view textures, the blend's layers and view depths, the
// fill's inputs. Distinct, so that no bound program samples a texture being drawn into.
const kUnitImage = 0, kUnitLabels = 1, kUnitQuads = 2;
const kUnitLayerColour = 3, kUnitLayerDepth = 4, kUnitViewDepth = 5;  // 5 .. 12
const kUnitFine = 13, kUnitCoarse = 14, kUnitOutput = 15;

export class Renderer {
    constructor(gl) {
        this.gl = gl;
        if (!gl.getExtension('EXT_color_buffer_float'))
            throw new Error('WebGL2: this browser cannot render to float textures ' +
                            '(EXT_color_buffer_float), which the renderer needs');
        // Vulkan's depth range: window depth = clip z / w = near / z, every bit of the float
        // depth buffer used. Without the extension the _fixup shaders map it to GL's range.
        const clip = gl.getExtension('EXT_clip_control');
        if (clip) clip.clipControlEXT(clip.LOWER_LEFT_EXT, clip.ZERO_TO_ONE_EXT);
        this.clipControl = !!clip;
        const fixup = clip ? '' : '_fixup';
        this.planar = createProgram(gl, shaders, `planar${fixup}.vert`, 'planar.frag');
        this.warp = createProgram(gl, shaders, `warp${fixup}.vert`, 'warp.frag');
        this.blend4 = createProgram(gl, shaders, 'fullscreen_position.vert', 'blend4.frag');
        this.blend8 = createProgram(gl, shaders, 'fullscreen_position.vert', 'blend.frag');
        this.pullOutput = createProgram(gl, shaders, 'fullscreen_position.vert', 'fill_pull_output.frag');
        this.pull = createProgram(gl, shaders, 'fullscreen_position.vert', 'fill_pull.frag');
        this.push = createProgram(gl, shaders, 'fullscreen_position.vert', 'fill_push.frag');
        this.fillOutput = createProgram(gl, shaders, 'fullscreen_position.vert', 'fill_output.frag');
        this.blit = createProgram(gl, shaders, 'fullscreen.vert', 'blit.frag');
        for (const p of [this.planar, this.warp]) {
            gl.useProgram(p.program);
            setSampler(gl, p, 'viewImage', kUnitImage);
            setSampler(gl, p, 'viewLabels', kUnitLabels);
            setSampler(gl, p, 'quadTexels', kUnitQuads);
        }
        for (const p of [this.blend4, this.blend8]) {
            gl.useProgram(p.program);
            setSampler(gl, p, 'layerColour', kUnitLayerColour);
            setSampler(gl, p, 'layerDepth', kUnitLayerDepth);
            for (let i = 0; i < kMaxLayers; ++i) setSampler(gl, p, `viewDepth[${i}]`, kUnitViewDepth + i);
        }
        for (const p of [this.pullOutput, this.pull, this.push, this.fillOutput]) {
            gl.useProgram(p.program);
            setSampler(gl, p, 'fine', kUnitFine);
            setSampler(gl, p, 'coarse', kUnitCoarse);
            setSampler(gl, p, 'outputImage', kUnitOutput);
        }
        gl.useProgram(this.blit.program);
        setSampler(gl, this.blit, 'frameImage', kUnitFine);
        this.frameUbo = gl.createBuffer();
        this.warpBuffer = gl.createBuffer();
        this.warpBytes = 0;
        this.emptyVao = gl.createVertexArray();
        this.warpVao = gl.createVertexArray();
        gl.bindVertexArray(this.warpVao);
        gl.bindBuffer(gl.ARRAY_BUFFER, this.warpBuffer);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 2, gl.FLOAT, false, kWarpStride, 0);
        gl.enableVertexAttribArray(1);
        gl.vertexAttribPointer(1, 2, gl.FLOAT, false, kWarpStride, 8);
        gl.enableVertexAttribArray(2);
        gl.vertexAttribPointer(2, 1, gl.FLOAT, false, kWarpStride, 16);
        gl.enableVertexAttribArray(3);
        gl.vertexAttribIPointer(3, 1, gl.UNSIGNED_INT, kWarpStride, 20);
        gl.bindVertexArray(null);
        // The view depth of the blend's unused slots (never read: the blend reads the
        // frame's layer count).
        this.noViewDepth = createTexture(gl);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32F, 1, 1, 0, gl.RED, gl.FLOAT, new Float32Array([-1]));
        this.targets = null;
        this.targetsBySize = new Map();
    }

    // A view's textures: its photo (linear filtering, clamped, as the Vulkan renderer's
    // sampler), its label map (RG32UI: superpixel, seam fringe owner), its quad records
    // (RGBA32UI, kQuadTexels per record) and its coarse depth image (R32F).
    uploadView(image, labels, quads, depth) {
        const gl = this.gl;
        gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
        const view = {bytes: 0};
        view.image = createTexture(gl, gl.TEXTURE_2D, gl.LINEAR);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, image.width, image.height, 0, gl.RGBA,
                      gl.UNSIGNED_BYTE, image.rgba);
        view.labels = createTexture(gl);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RG32UI, image.width, image.height, 0, gl.RG_INTEGER,
                      gl.UNSIGNED_INT, labels);
        const words = new Uint32Array(quads.buffer, quads.byteOffset, quads.length);
        const texels = Math.max(1, words.length / 4);
        const width = Math.min(kQuadTextureWidth, texels);
        const height = Math.ceil(texels / width);
        const padded = new Uint32Array(width * height * 4);
        padded.set(words);
        view.quads = createTexture(gl);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32UI, width, height, 0, gl.RGBA_INTEGER,
                      gl.UNSIGNED_INT, padded);
        view.depth = createTexture(gl);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32F, depth.width, depth.height, 0, gl.RED, gl.FLOAT,
                      depth.depth);
        view.bytes = image.width * image.height * 12 + padded.byteLength + depth.depth.byteLength;
        return view;
    }

    dropView(view) {
        const gl = this.gl;
        for (const t of [view.image, view.labels, view.quads, view.depth]) gl.deleteTexture(t);
    }

    // The frame's render targets for `layers` layers at width x height (FrameTargets.cpp):
    // the layers, the output, the pull-push levels (half size down to 1x1) with a pushed
    // copy of each but the last (a pass cannot write what it reads), and the filled output.
    // The targets of the last two sizes are kept (the page's and the test driver's).
    ensureTargets(width, height, layers) {
        const key = `${width}x${height}`;
        const t = this.targetsBySize.get(key);
        if (t && t.layers >= layers) {
            this.targets = t;
            return t;
        }
        if (t) this.releaseTargets(t);
        else if (this.targetsBySize.size >= 2)
            this.releaseTargets(this.targetsBySize.values().next().value);
        const gl = this.gl;
        const n = Math.max(layers, t ? t.layers : 1);
        const targets = {width, height, layers: n, layerFbs: [], levels: [], pushed: []};
        targets.colour = createTexture(gl, gl.TEXTURE_2D_ARRAY);
        gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA8, width, height, n);
        targets.depthOut = createTexture(gl, gl.TEXTURE_2D_ARRAY);
        gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.R32F, width, height, n);
        targets.depth = gl.createRenderbuffer();
        gl.bindRenderbuffer(gl.RENDERBUFFER, targets.depth);
        gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT32F, width, height);
        for (let i = 0; i < n; ++i)
            targets.layerFbs.push(createFramebuffer(
                gl, [[targets.colour, i], [targets.depthOut, i]], targets.depth, `layer ${i} framebuffer`));
        targets.output = createTarget(gl, gl.RGBA8, width, height);
        targets.outputFb = createFramebuffer(gl, [targets.output], null, 'output framebuffer');
        let w = Math.max(1, (width + 1) >> 1), h = Math.max(1, (height + 1) >> 1);
        for (;;) {
            const texture = createTarget(gl, gl.RGBA16F, w, h);
            targets.levels.push({texture, fb: createFramebuffer(gl, [texture], null, 'fill level'),
                                 width: w, height: h});
            if (w === 1 && h === 1) break;
            w = Math.max(1, (w + 1) >> 1);
            h = Math.max(1, (h + 1) >> 1);
        }
        for (let i = 0; i + 1 < targets.levels.length; ++i) {
            const l = targets.levels[i];
            const texture = createTarget(gl, gl.RGBA16F, l.width, l.height);
            targets.pushed.push({texture, fb: createFramebuffer(gl, [texture], null, 'pushed level')});
        }
        targets.filled = createTarget(gl, gl.RGBA8, width, height);
        targets.filledFb = createFramebuffer(gl, [targets.filled], null, 'filled output framebuffer');
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        this.targetsBySize.set(key, targets);
        this.targets = targets;
        return targets;
    }

    releaseTargets(t) {
        const gl = this.gl;
        for (const fb of [...t.layerFbs, t.outputFb, t.filledFb, ...t.levels.map((l) => l.fb),
                          ...t.pushed.map((l) => l.fb)])
            gl.deleteFramebuffer(fb);
        for (const tex of [t.colour, t.depthOut, t.output, t.filled, ...t.levels.map((l) => l.texture),
                           ...t.pushed.map((l) => l.texture)])
            gl.deleteTexture(tex);
        gl.deleteRenderbuffer(t.depth);
        this.targetsBySize.delete(`${t.width}x${t.height}`);
        if (this.targets === t) this.targets = null;
    }

    bindTexture(unit, texture, target = this.gl.TEXTURE_2D) {
        const gl = this.gl;
        gl.activeTexture(gl.TEXTURE0 + unit);
        gl.bindTexture(target, texture);
    }

    setPush(prog, suffix, values) {
        for (const location of prog.locations(suffix)) this.gl.uniform4uiv(location, values);
    }

    fullscreen(prog, fb, width, height) {
        const gl = this.gl;
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        gl.viewport(0, 0, width, height);
        gl.useProgram(prog.program);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    // One frame. `frame`: the core's frame() result (chosen views, the FrameUniforms bytes,
    // the CPU-solved warp vertices and each layer's range of them); `gpuViews`: view -> the view
    // textures; `batches[i]`: layer i's ModeBatches (viewBatches); `fill`: whether the fill
    // runs (RenderSettings::fillHoles or translucent pixels) and fillHoles. Returns the
    // texture holding the frame (RGBA8).
    render(frame, width, height, gpuViews, batches, fill) {
        const gl = this.gl;
        const count = frame.views.length;
        const t = this.ensureTargets(width, height, Math.max(1, count));
        gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, this.frameUbo);
        gl.bufferData(gl.UNIFORM_BUFFER, frame.uniforms, gl.DYNAMIC_DRAW);
        const warp = frame.warp;
        if (warp && warp.byteLength > 0) {
            gl.bindBuffer(gl.ARRAY_BUFFER, this.warpBuffer);
            gl.bufferData(gl.ARRAY_BUFFER, warp, gl.DYNAMIC_DRAW);
        }
        gl.disable(gl.BLEND);
        gl.disable(gl.CULL_FACE);
        gl.disable(gl.SCISSOR_TEST);
        gl.disable(gl.DITHER);
        gl.colorMask(true, true, true, true);
        // Layers: each cleared (colour, novel depth and depth 0), its planar batches, then its
        // warp batch over them.
        gl.viewport(0, 0, width, height);
        gl.enable(gl.DEPTH_TEST);
        gl.depthFunc(gl.GREATER);  // reversed depth: near / z
        gl.depthMask(true);
        gl.depthRange(0, 1);
        const zero = new Float32Array(4);
        const mark = this.profiler(t);
        for (let i = 0; i < count; ++i) {
            gl.bindFramebuffer(gl.FRAMEBUFFER, t.layerFbs[i]);
            gl.clearBufferfv(gl.COLOR, 0, zero);
            gl.clearBufferfv(gl.COLOR, 1, zero);
            gl.clearBufferfv(gl.DEPTH, 0, [0]);
            const view = gpuViews.get(frame.views[i]);
            this.bindTexture(kUnitImage, view.image);
            this.bindTexture(kUnitLabels, view.labels);
            this.bindTexture(kUnitQuads, view.quads);
            const b = batches[i];
            gl.useProgram(this.planar.program);
            gl.bindVertexArray(this.emptyVao);
            for (const [first, quads, code] of [[b.fplanFirst, b.fplanCount, 1],
                                                [b.planFirst, b.planCount, 2],
                                                [b.meshFirst, b.meshCount, 4]]) {
                if (!quads) continue;
                this.setPush(this.planar, 'push.params', [i, first, code, 0]);
                gl.drawArrays(gl.TRIANGLES, 0, quads * 6);
            }
            const warpCount = frame.warpCount ? frame.warpCount[i] : 0;
            if (warpCount > 0) {
                gl.useProgram(this.warp.program);
                gl.bindVertexArray(this.warpVao);
                this.setPush(this.warp, 'push.params', [i, 0, 3, 0]);
                gl.drawArrays(gl.TRIANGLES, frame.warpFirst[i], warpCount);
            }
        }
        gl.bindVertexArray(this.emptyVao);
        gl.disable(gl.DEPTH_TEST);
        gl.depthMask(false);
        // Blend: a full-screen triangle into the output.
        this.bindTexture(kUnitLayerColour, t.colour, gl.TEXTURE_2D_ARRAY);
        this.bindTexture(kUnitLayerDepth, t.depthOut, gl.TEXTURE_2D_ARRAY);
        for (let i = 0; i < kMaxLayers; ++i)
            this.bindTexture(kUnitViewDepth + i, i < count ? gpuViews.get(frame.views[i]).depth : this.noViewDepth);
        mark('layers');
        this.fullscreen(count <= 4 ? this.blend4 : this.blend8, t.outputFb, width, height);
        mark('blend');
        let result = t.output;
        if (fill.run) {
            // Pull level 0 from the output and up the levels, push down to level 0 (into
            // the pushed copies), then the output's holes and translucent pixels.
            const levels = t.levels;
            this.bindTexture(kUnitOutput, t.output);
            this.fullscreen(this.pullOutput, levels[0].fb, levels[0].width, levels[0].height);
            for (let i = 0; i + 1 < levels.length; ++i) {
                this.bindTexture(kUnitFine, levels[i].texture);
                this.fullscreen(this.pull, levels[i + 1].fb, levels[i + 1].width, levels[i + 1].height);
            }
            let coarse = levels[levels.length - 1].texture;
            for (let i = levels.length - 1; i-- > 0;) {
                this.bindTexture(kUnitFine, levels[i].texture);
                this.bindTexture(kUnitCoarse, coarse);
                this.fullscreen(this.push, t.pushed[i].fb, levels[i].width, levels[i].height);
                coarse = t.pushed[i].texture;
            }
            this.bindTexture(kUnitCoarse, coarse);
            this.bindTexture(kUnitOutput, t.output);
            gl.useProgram(this.fillOutput.program);
            this.setPush(this.fillOutput, 'push.mode', [fill.fillHoles ? 1 : 0, 0, 0, 0]);
            this.fullscreen(this.fillOutput, t.filledFb, width, height);
            result = t.filled;
            // Unbind the fill's inputs: the next frame draws into them.
            for (const unit of [kUnitFine, kUnitCoarse, kUnitOutput]) this.bindTexture(unit, null);
        }
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        mark('fill');
        this.result = result;
        return result;
    }

    // With `profile` set, each pass's milliseconds in `passMs` (each waited for by a one-pixel
    // read back, which costs time of its own: for finding where the time goes only).
    profiler(t) {
        if (!this.profile) return () => {};
        const gl = this.gl, pixel = new Uint8Array(4);
        let last = performance.now();
        this.passMs = {};
        return (name) => {
            gl.bindFramebuffer(gl.FRAMEBUFFER, t.outputFb);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            const now = performance.now();
            this.passMs[name] = now - last;
            last = now;
        };
    }

    // The last frame's pixels, RGBA8, rows top-down (as the Vulkan renderer's output).
    readPixels() {
        const gl = this.gl, t = this.targets;
        const fb = this.result === t.filled ? t.filledFb : t.outputFb;
        const pixels = new Uint8Array(t.width * t.height * 4);
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        gl.pixelStorei(gl.PACK_ALIGNMENT, 1);
        gl.readPixels(0, 0, t.width, t.height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        return pixels;
    }

    // The last frame onto the canvas (its drawing buffer), rows flipped, linear scaling.
    display(canvasWidth, canvasHeight) {
        const gl = this.gl;
        if (!this.result) return;
        this.bindTexture(kUnitFine, this.result);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
        gl.bindVertexArray(this.emptyVao);
        this.fullscreen(this.blit, null, canvasWidth, canvasHeight);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        this.bindTexture(kUnitFine, null);
    }
}
