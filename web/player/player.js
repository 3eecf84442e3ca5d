// The page: opens the exported scene (scene/scene.json, head.bin, index.bin) with the core
// (tessera-core.js: the engine's package decoder and frame planning in WebAssembly),
// streams the views a camera needs (view-N.bin, nearest first, within a memory budget),
// renders with the WebGL2 renderer and plays the default walkthrough. window.tessera is the
// test driver's handle (scripts/web-render, tests/web). Every failure shows one line in
// #error and stops the page.
import { Renderer } from './renderer.js';
import { turned, moved, resized, centreOf } from './camera.js';

const params = new URLSearchParams(location.search);
// A positive whole number from the URL, else the default.
const param = (name, fallback) => {
    const value = Number(params.get(name));
    return Number.isInteger(value) && value > 0 ? value : fallback;
};
// Host and GPU bytes the resident views may take, ?budget=MB (the views one frame draws stay).
const kBudgetBytes = param('budget', 512) * 1024 * 1024;
const kRenderWidth = param('width', 640);  // the walkthrough's render width, ?width=
const kWalkthroughFrames = param('frames', 240);  // cameras along the walkthrough, ?frames=
const kFetchTimeoutMs = 60000;
const kParallelFetches = 2;
const kWebFormat = 'tessera-web 1';
// ?test=1: the test driver's page, which draws and fetches only what the driver asks for.
const kTestMode = params.get('test') === '1';

const $ = (id) => document.getElementById(id);
let resolveReady, rejectReady;
const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
ready.catch(() => {});  // the page shows the error; the driver reads it from tessera.error

const state = {
    failed: false, p: null, renderer: null, scene: null, settings: null,
    gpuViews: new Map(),   // view -> its textures (renderer.uploadView)
    lastUsed: new Map(),   // view -> tick it was last wanted
    pending: new Map(),    // view -> Promise of its load
    queue: [], active: 0, tick: 0,
    bytesFetched: 0, bytesBeforeFirstFrame: null, frameMs: 0, fps: 0,
    // ?play=0 or ?test=1 (the test driver) start paused.
    walkthrough: [], frameIndex: 0, playing: params.get('play') !== '0' && !kTestMode,
    camera: null, busy: false,
    dirty: !kTestMode,  // a paused camera draws again only after a change
    batches: new Map(),
    frameWanted: [],  // the views the current camera's frame draws (wantedViews' first)
};

function fail(message) {
    const line = String(message).split('\n')[0];
    if (state.failed) return;
    state.failed = true;
    $('error').textContent = line;
    window.tessera.error = line;
    $('status').textContent = 'stopped';
    rejectReady(new Error(line));
}

window.tessera = {
    ready,
    error: null,
    renderCamera: (camera, width, height, settings) => guarded(() => renderCamera(camera, width, height, settings)),
    testCameras: () => (state.p ? JSON.parse(state.p.testCameras()) : []),
    cameraOf: (name) => cameraOf(name),
    // frameMs: the last frame's planning and GL submission on the CPU (benchmark() times
    // whole frames); fps: frames shown per second by the interactive loop.
    stats: () => ({
        frameMs: state.frameMs, fps: state.fps, bytesFetched: state.bytesFetched,
        bytesBeforeFirstFrame: state.bytesBeforeFirstFrame, viewsResident: state.gpuViews.size,
        viewsPending: state.pending.size, passMs: state.renderer && state.renderer.passMs,
    }),
    benchmark: (camera, width, height, frames, settings) =>
        guarded(() => benchmark(camera, width, height, frames, settings)),
};
window.addEventListener('error', (e) => fail(`page error: ${e.message}`));
window.addEventListener('unhandledrejection', (e) => fail(`page error: ${e.reason && e.reason.message || e.reason}`));

async function guarded(fn) {
    if (state.failed) throw new Error(window.tessera.error);
    try {
        return await fn();
    } catch (e) {
        fail(e.message || e);
        throw e;
    }
}

async function fetchBytes(path) {
    const controller = new AbortController();
    const timer = setTimeout(() => controller.abort(), kFetchTimeoutMs);
    try {
        const response = await fetch(path, {signal: controller.signal});
        if (!response.ok) throw new Error(`${path}: HTTP ${response.status} ${response.statusText}`);
        const bytes = new Uint8Array(await response.arrayBuffer());
        state.bytesFetched += bytes.length;
        return bytes;
    } catch (e) {
        if (e.name === 'AbortError') throw new Error(`${path}: no answer in ${kFetchTimeoutMs / 1000} s`);
        if (e instanceof TypeError) throw new Error(`${path}: fetch failed (${e.message})`);
        throw e;
    } finally {
        clearTimeout(timer);
    }
}

// The camera of a held-out test camera by name, or of an input view by name or index; null
// when there is none.
function cameraOf(name) {
    if (!state.p) return null;
    const test = JSON.parse(state.p.testCameras()).find((t) => t.name === String(name));
    if (test) return test.camera;
    for (let v = 0; v < state.p.viewCount(); ++v) {
        const camera = JSON.parse(state.p.cameraOf(v));
        if (camera && (camera.name === String(name) || String(v) === String(name))) return camera;
    }
    return null;
}

const viewPath = (v) => `scene/view-${String(v).padStart(5, '0')}.bin`;
const cameraJson = (c) => (typeof c === 'string' ? c : JSON.stringify(c));

// View v resident: fetched, decoded by the core, its textures uploaded. Loads run
// kParallelFetches at a time, in the order they were asked for (nearest first).
function requestView(v) {
    if (state.gpuViews.has(v)) return Promise.resolve();
    if (state.pending.has(v)) return state.pending.get(v);
    const promise = new Promise((resolve, reject) => state.queue.push({v, resolve, reject}));
    state.pending.set(v, promise);
    pump();
    return promise;
}

function pump() {
    while (state.active < kParallelFetches && state.queue.length > 0) {
        const job = state.queue.shift();
        ++state.active;
        loadView(job.v).then(job.resolve, job.reject).finally(() => {
            --state.active;
            state.pending.delete(job.v);
            pump();
        });
    }
}

async function loadView(v) {
    const p = state.p;
    const expected = p.viewGroupBytes(v);
    if (expected < 0) throw new Error(`${state.scene.package}: view ${v} is not in the package`);
    // A view with no chunks of its own beyond the index has an empty file: not fetched.
    const bytes = expected > 0 ? await fetchBytes(viewPath(v)) : new Uint8Array(0);
    if (state.failed) return;
    if (bytes.length !== expected)
        throw new Error(`${viewPath(v)}: ${bytes.length} bytes, the package's table of contents says ${expected}`);
    const error = p.loadView(v, bytes);
    if (error) throw new Error(error);
    const gpu = state.renderer.uploadView(p.viewImage(v), p.viewLabels(v), p.viewQuads(v), p.viewDepthImage(v));
    gpu.hostBytes = p.viewHostBytes(v);
    state.gpuViews.set(v, gpu);
    state.lastUsed.set(v, state.tick);
    state.dirty = true;
}

function residentBytes() {
    let total = 0;
    for (const g of state.gpuViews.values()) total += g.bytes + g.hostBytes;
    return total;
}

// Least recently wanted views dropped while the resident ones exceed the budget; never one
// in `keep` (the views of the frame being drawn) or one the current camera draws.
function evict(keep) {
    let total = residentBytes();
    if (total <= kBudgetBytes) return;
    for (const v of state.frameWanted) keep.add(v);
    const order = [...state.gpuViews.keys()].filter((v) => !keep.has(v))
        .sort((a, b) => state.lastUsed.get(a) - state.lastUsed.get(b));
    for (const v of order) {
        if (total <= kBudgetBytes) break;
        const g = state.gpuViews.get(v);
        total -= g.bytes + g.hostBytes;
        state.renderer.dropView(g);
        state.p.dropView(v);
        state.gpuViews.delete(v);
        for (const key of state.batches.keys()) if (key.startsWith(`${v}:`)) state.batches.delete(key);
    }
}

// The views camera wants (nearest first: by default the frame's and the next frames'),
// asked for; returns them. The ones past the frame's (prefetch) only while the budget has
// room for them, so that a tight budget does not drop and fetch the same views every frame.
function want(camera, count = state.p.viewsPerFrame() + 2) {
    const vpf = state.p.viewsPerFrame();
    const wanted = JSON.parse(state.p.wantedViews(cameraJson(camera), count));
    state.frameWanted = wanted.slice(0, vpf);
    ++state.tick;
    const perView = state.gpuViews.size ? residentBytes() / state.gpuViews.size : 0;
    let planned = residentBytes() + state.pending.size * perView;
    wanted.forEach((v, i) => {
        state.lastUsed.set(v, state.tick);
        if (state.gpuViews.has(v) || state.pending.has(v)) return;
        if (i >= vpf && planned + perView > kBudgetBytes) return;
        planned += perView;
        requestView(v).catch((e) => fail(e.message || e));
    });
    // The queue in the current camera's order: its views first, nearest first, so that a
    // moving camera does not wait behind the views an earlier one asked for.
    const rank = new Map(wanted.map((v, i) => [v, i]));
    const order = (job) => (rank.has(job.v) ? rank.get(job.v) : wanted.length);
    state.queue.sort((a, b) => order(a) - order(b));
    return wanted;
}

function batchesOf(v, mode) {
    const key = `${v}:${mode}`;
    if (!state.batches.has(key)) state.batches.set(key, state.p.viewBatches(v, mode));
    return state.batches.get(key);
}

// One frame of `camera` at its own size into the renderer's targets; false when no view is
// resident yet.
function drawFrame(camera, settings) {
    const p = state.p;
    const resident = [...state.gpuViews.keys()];
    if (resident.length === 0) return false;
    const start = performance.now();
    const frame = p.frame(cameraJson(camera), camera.width, camera.height, JSON.stringify(settings),
                          JSON.stringify(resident));
    if (frame.error) throw new Error(frame.error);
    if (frame.views.length === 0) return false;
    const views = Array.from(frame.views);
    const batches = views.map((v) => batchesOf(v, settings.mode));
    // The fill runs where it fills holes or where pixels can be translucent over it
    // (FrameRecorder.cpp recordFill): FrameUniforms::confidence y (confidence fill) and w
    // (agreement fill).
    const u = new Float32Array(frame.uniforms.buffer, frame.uniforms.byteOffset, frame.uniforms.byteLength / 4);
    const fillHoles = settings.fillHoles !== false;
    const run = fillHoles || u[37] > 0.5 || u[39] > 0;
    state.renderer.render({...frame, views}, camera.width, camera.height, state.gpuViews, batches,
                          {run, fillHoles});
    evict(new Set(views));
    state.frameMs = performance.now() - start;
    if (state.bytesBeforeFirstFrame === null) state.bytesBeforeFirstFrame = state.bytesFetched;
    return true;
}

function toBase64(bytes) {
    let s = '';
    const chunk = 0x8000;
    for (let i = 0; i < bytes.length; i += chunk)
        s += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
    return btoa(s);
}

function settingsFrom(json) {
    if (json === undefined || json === null || json === '') return {...state.settings};
    const s = typeof json === 'string' ? JSON.parse(json) : json;
    return {...state.settings, ...s};
}

// The test driver's frame: camera (JSON) at width x height, after the views it wants are
// resident; RGBA8 rows top-down, base64.
async function renderCamera(camera, width, height, settingsJson) {
    await ready;
    const c = typeof camera === 'string' ? JSON.parse(camera) : camera;
    const cam = width && height && (width !== c.width || height !== c.height) ? resized(c, width, height) : c;
    const settings = settingsFrom(settingsJson);
    state.busy = true;
    try {
        // The frame's views, nothing ahead of them: the driver renders one camera at a time.
        await Promise.all(want(cam, state.p.viewsPerFrame()).map(requestView));
        if (!drawFrame(cam, settings)) throw new Error('no view of the scene is resident for this camera');
        const rgba = state.renderer.readPixels();
        return {width: cam.width, height: cam.height, rgba: toBase64(rgba)};
    } finally {
        state.busy = false;
        state.dirty = !kTestMode;  // the page's own camera again
    }
}

// Mean milliseconds of `frames` frames of camera (each read back, so that the GPU work is in).
async function benchmark(camera, width, height, frames = 20, settingsJson) {
    await ready;
    const c = typeof camera === 'string' ? JSON.parse(camera) : camera;
    const cam = width && height ? resized(c, width, height) : c;
    const settings = settingsFrom(settingsJson);
    state.busy = true;
    try {
        await Promise.all(want(cam, state.p.viewsPerFrame()).map(requestView));
        drawFrame(cam, settings);
        state.renderer.readPixels();
        const start = performance.now();
        for (let i = 0; i < frames; ++i) {
            drawFrame(cam, settings);
            state.renderer.readPixels();
        }
        return {frameMs: (performance.now() - start) / frames, width: cam.width, height: cam.height};
    } finally {
        state.busy = false;
        state.dirty = !kTestMode;  // the page's own camera again
    }
}

// ---- interactive loop and controls ----

const keys = new Set();
let lastTime = performance.now(), step = 0.05;
// The frame rate: from the intervals between frames drawn back to back (a paused, unchanged
// camera draws nothing, which is not a slow frame).
let lastDrawn = null, fpsIntervals = 0, fpsSum = 0, fpsShown = performance.now();

function setPlaying(playing) {
    state.playing = playing;
    $('play').textContent = playing ? 'Pause' : 'Play';
}

function currentCamera() {
    if (state.playing) return state.walkthrough[state.frameIndex % state.walkthrough.length];
    return state.camera;
}

function loop(now) {
    if (state.failed) return;
    requestAnimationFrame(loop);
    if (state.busy) return;
    const dt = Math.min(0.1, (now - lastTime) / 1000);
    lastTime = now;
    try {
        if (!state.playing && keys.size === 0 && !state.dirty) {
            lastDrawn = null;
            return;
        }
        state.dirty = false;
        if (!state.playing && keys.size > 0) {
            const k = (a, b) => (keys.has(a) || keys.has(b) ? 1 : 0);
            const speed = step * 30 * dt;
            state.camera = moved(state.camera, (k('KeyD', 'ArrowRight') - k('KeyA', 'ArrowLeft')) * speed,
                                 (k('KeyF', 'PageDown') - k('KeyR', 'PageUp')) * speed,
                                 (k('KeyW', 'ArrowUp') - k('KeyS', 'ArrowDown')) * speed);
        }
        const camera = currentCamera();
        const wanted = want(camera);
        const frameViews = wanted.slice(0, state.p.viewsPerFrame());
        const arrived = frameViews.filter((v) => state.gpuViews.has(v)).length;
        $('progress').value = frameViews.length ? arrived / frameViews.length : 1;
        $('status').textContent = arrived < frameViews.length
            ? `views ${arrived}/${frameViews.length}, ${(state.bytesFetched / 1048576).toFixed(1)} MB`
            : `${state.gpuViews.size} views, ${(state.bytesFetched / 1048576).toFixed(1)} MB`;
        if (drawFrame(camera, state.settings)) {
            state.renderer.display(camera.width, camera.height);
            if (arrived === frameViews.length) {
                // The walkthrough waits for its views rather than running ahead of them.
                if (state.playing) ++state.frameIndex;
            }
            if (lastDrawn !== null) {
                fpsSum += now - lastDrawn;
                ++fpsIntervals;
            }
            lastDrawn = now;
        } else {
            lastDrawn = null;
        }
        if (fpsIntervals > 0 && now - fpsShown > 1000) {
            state.fps = (fpsIntervals * 1000) / fpsSum;
            $('fps').textContent = `${state.fps.toFixed(1)} fps (${(fpsSum / fpsIntervals).toFixed(0)} ms)`;
            fpsIntervals = 0;
            fpsSum = 0;
            fpsShown = now;
        }
    } catch (e) {
        fail(e.message || e);
    }
}

function freeCamera() {
    if (state.playing) {
        state.camera = currentCamera();
        setPlaying(false);
    }
}

function setupControls(canvas) {
    let drag = null;
    const look = (dx, dy) => {
        freeCamera();
        const scale = 1.5 / canvas.clientWidth;
        state.camera = turned(state.camera, -dx * scale, dy * scale);
        state.dirty = true;
    };
    canvas.addEventListener('pointerdown', (e) => {
        if (e.pointerType === 'touch') return;
        drag = {x: e.clientX, y: e.clientY};
        canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => {
        if (!drag) return;
        look(e.clientX - drag.x, e.clientY - drag.y);
        drag = {x: e.clientX, y: e.clientY};
    });
    canvas.addEventListener('pointerup', () => { drag = null; });
    // Touch: one finger looks, two move (apart / together: forward / back, both sideways:
    // across).
    let touches = null;
    const mid = (t) => ({x: (t[0].clientX + t[1].clientX) / 2, y: (t[0].clientY + t[1].clientY) / 2,
                         d: Math.hypot(t[0].clientX - t[1].clientX, t[0].clientY - t[1].clientY)});
    canvas.addEventListener('touchstart', (e) => {
        e.preventDefault();
        touches = e.touches.length >= 2 ? mid(e.touches) : {x: e.touches[0].clientX, y: e.touches[0].clientY};
    }, {passive: false});
    canvas.addEventListener('touchmove', (e) => {
        e.preventDefault();
        if (!touches) return;
        if (e.touches.length >= 2) {
            const m = mid(e.touches);
            if (touches.d !== undefined) {
                freeCamera();
                const scale = (step * 10) / canvas.clientWidth;
                state.camera = moved(state.camera, -(m.x - touches.x) * scale, -(m.y - touches.y) * scale,
                                     (m.d - touches.d) * scale * 2);
                state.dirty = true;
            }
            touches = m;
        } else {
            const t = e.touches[0];
            if (touches.d === undefined) look(t.clientX - touches.x, t.clientY - touches.y);
            touches = {x: t.clientX, y: t.clientY};
        }
    }, {passive: false});
    canvas.addEventListener('touchend', (e) => {
        touches = e.touches.length === 0 ? null
                : e.touches.length >= 2 ? mid(e.touches) : {x: e.touches[0].clientX, y: e.touches[0].clientY};
    });
    const movementKeys = ['KeyW', 'KeyA', 'KeyS', 'KeyD', 'KeyR', 'KeyF', 'ArrowUp', 'ArrowDown',
                          'ArrowLeft', 'ArrowRight', 'PageUp', 'PageDown'];
    window.addEventListener('keydown', (e) => {
        if (e.target && e.target.tagName === 'SELECT') return;
        if (e.code === 'Space') {
            setPlaying(!state.playing);
            if (!state.playing) state.camera = state.walkthrough[state.frameIndex % state.walkthrough.length];
            e.preventDefault();
            return;
        }
        if (movementKeys.includes(e.code)) {
            freeCamera();
            keys.add(e.code);
            e.preventDefault();
        }
    });
    window.addEventListener('keyup', (e) => keys.delete(e.code));
    window.addEventListener('blur', () => keys.clear());
    $('play').addEventListener('click', () => {
        if (state.playing) {
            state.camera = currentCamera();
            setPlaying(false);
        } else {
            setPlaying(true);
        }
    });
    $('mode').addEventListener('change', (e) => { state.settings.mode = e.target.value; state.dirty = true; });
    $('tint').addEventListener('change', (e) => { state.settings.labelTint = e.target.checked; state.dirty = true; });
}

// The npm decoders the core calls for zstd and Draco chunks (player/vendor, copied from
// web/node_modules by the build): fzstd is an ES module, draco3d's decoder a classic script
// that defines DracoDecoderModule and finds its .wasm beside itself.
async function loadCodecs() {
    const fzstd = await import('./vendor/fzstd.mjs').catch((e) => {
        throw new Error(`player/vendor/fzstd.mjs: cannot load the zstd decoder (${e.message})`);
    });
    const src = new URL('./vendor/draco/draco_decoder.js', import.meta.url).href;
    await new Promise((resolve, reject) => {
        const script = document.createElement('script');
        script.src = src;
        script.onload = resolve;
        script.onerror = () => reject(new Error('player/vendor/draco/draco_decoder.js: cannot load the Draco decoder'));
        document.head.appendChild(script);
    });
    const draco = await window.DracoDecoderModule();
    return {fzstd, draco};
}

async function start() {
    const canvas = $('canvas');
    const gl = canvas.getContext('webgl2', {antialias: false, depth: false, alpha: false,
                                            preserveDrawingBuffer: true});
    if (!gl) throw new Error('this browser has no WebGL2, which the player needs');
    canvas.addEventListener('webglcontextlost', () => fail('WebGL2: the browser took the GPU context away (reload the page)'));
    state.renderer = new Renderer(gl);
    state.renderer.profile = params.get('profile') === '1';
    let scene;
    const sceneBytes = await fetchBytes('scene/scene.json');
    try {
        scene = JSON.parse(new TextDecoder().decode(sceneBytes));
    } catch (e) {
        throw new Error(`scene/scene.json: not valid JSON (${e.message})`);
    }
    if (!scene || scene.format !== kWebFormat)
        throw new Error(`scene/scene.json: format ${JSON.stringify(scene && scene.format)}, ` +
                        `this player reads "${kWebFormat}"`);
    state.scene = scene;
    const [head, index, coreModule] = await Promise.all([
        fetchBytes('scene/head.bin'), fetchBytes('scene/index.bin'),
        import('./tessera-core.js').catch((e) => {
            throw new Error(`player/tessera-core.js: cannot load the core (${e.message})`);
        })]);
    const createCore = coreModule.default || coreModule.createTesseraCore;
    const core = await createCore(await loadCodecs());
    const p = new core.PlayerCore(String(scene.package || 'package'));
    const error = p.open(head, index);
    if (error) throw new Error(error);
    state.p = p;
    state.settings = JSON.parse(p.defaultSettings());
    $('mode').value = state.settings.mode || 'selective';
    $('tint').checked = !!state.settings.labelTint;
    // The walkthrough at the render size: the path's cameras scaled to kRenderWidth wide.
    const first = JSON.parse(p.cameraOf(0));
    if (!first) throw new Error(`${scene.package}: the package has no views`);
    const width = Math.min(kRenderWidth, first.width);
    const height = Math.max(1, Math.round((first.height * width) / first.width));
    const path = JSON.parse(p.walkthrough(kWalkthroughFrames, width, height));
    if (!path.length) throw new Error(`${scene.package}: the package has no camera path to walk through`);
    state.walkthrough = path;
    state.camera = path[0];
    if (path.length > 1) {
        const a = centreOf(path[0]), b = centreOf(path[1]);
        step = Math.max(1e-4, Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
    canvas.width = width;
    canvas.height = height;
    setupControls(canvas);
    setPlaying(state.playing);
    resolveReady(true);
    requestAnimationFrame(loop);
}

start().catch((e) => fail(e.message || e));
