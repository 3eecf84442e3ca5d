// The web core's smoke test (ctest web_core_smoke): bakes the synthetic street, splits it as
// export-web does and runs the native PlayerCore on it (web_core_reference), then opens the
// same files with the WebAssembly core in node and checks that it agrees: the JSON the API
// returns, every view's decoded image, label texels, quads and depth image, and each frame's
// view choice, uniform block and warp vertices. Bad input gives an error, never a crash.
//   node core-smoke.mjs --bake tessera-bake --reference web_core_reference --core PLAYER_DIR
//                       --node-modules web/node_modules --work DIR [--package PKG]
// --package: a package to split instead of the baked street (--bake is then not needed).
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import {createRequire} from 'node:module';
import path from 'node:path';
import {pathToFileURL} from 'node:url';

const args = {};
for (let i = 2; i + 1 < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const key of [args.package ? 'reference' : 'bake', 'reference', 'core', 'node-modules', 'work'])
    if (!args[key]) throw new Error(`core-smoke: --${key} is required`);

let failures = 0;
function check(ok, what) {
    if (!ok) {
        ++failures;
        console.error(`FAIL: ${what}`);
    }
}

// Floats computed by the same code on two targets: equal up to the last bits of libm and of
// double-to-float rounding.
function closeFloats(a, b, what, tolerance = 1e-4) {
    if (a.length !== b.length) return check(false, `${what}: ${a.length} values, native ${b.length}`);
    let worst = 0, at = -1;
    for (let i = 0; i < a.length; ++i) {
        if (Number.isNaN(a[i]) && Number.isNaN(b[i])) continue;
        const d = Math.abs(a[i] - b[i]) / Math.max(1, Math.abs(b[i]));
        if (!(d <= worst)) { worst = d; at = i; }
    }
    check(worst <= tolerance, `${what}: value ${at} is ${a[at]}, native ${b[at]}`);
}

function sameBytes(a, b, what) {
    const x = Buffer.from(a.buffer, a.byteOffset, a.byteLength), y = Buffer.from(b.buffer, b.byteOffset, b.byteLength);
    check(x.equals(y), `${what}: ${x.length} bytes differ from the native ${y.length}`);
}

function sameJson(a, b, what) {
    const close = (x, y) => {
        if (typeof x === 'number' && typeof y === 'number') return Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(y));
        if (Array.isArray(x) && Array.isArray(y)) return x.length === y.length && x.every((v, i) => close(v, y[i]));
        if (x && y && typeof x === 'object' && typeof y === 'object') {
            const keys = Object.keys(y);
            return Object.keys(x).length === keys.length && keys.every((k) => close(x[k], y[k]));
        }
        return x === y;
    };
    check(close(JSON.parse(a), JSON.parse(b)), `${what}: ${a} differs from the native ${b}`);
}

for (const file of ['fzstd/esm/index.mjs', 'draco3d/draco_decoder_nodejs.js'])
    if (!fs.existsSync(`${args['node-modules']}/${file}`))
        throw new Error(`core-smoke: ${args['node-modules']}/${file} is missing (run \`npm ci --prefix web\`)`);
for (const file of ['tessera-core.js', 'tessera-core.wasm'])
    if (!fs.existsSync(`${args.core}/${file}`))
        throw new Error(`core-smoke: ${args.core}/${file} is missing (build the target tessera_web)`);

const work = path.resolve(args.work);
fs.rmSync(work, {recursive: true, force: true});
fs.mkdirSync(work, {recursive: true});
const run = (exe, list) => execFileSync(exe, list, {stdio: ['ignore', 'ignore', 'inherit']});
let packagePath = args.package && path.resolve(args.package);
if (!packagePath) {
    packagePath = `${work}/street.tpk`;
    run(args.bake, ['synth', '--out', `${work}/capture`, '--views', '4', '--test-views', '2', '--size', '240x160',
                    '--samples', '1', '--seed', '1']);
    run(args.bake, ['bake', `${work}/capture`, '--out', packagePath]);
}
run(args.reference, [packagePath, work]);

const scene = (name) => new Uint8Array(fs.readFileSync(`${work}/scene/${name}`));
const reference = (name) => fs.readFileSync(`${work}/reference/${name}`);
const floats = (buffer) => new Float32Array(buffer.buffer, buffer.byteOffset, buffer.byteLength / 4);
const ref = JSON.parse(reference('reference.json'));

// The module as the page loads it, with the npm decoders it is given there.
const nodeModules = path.resolve(args['node-modules']);
const fzstd = await import(pathToFileURL(`${nodeModules}/fzstd/esm/index.mjs`).href);
const require = createRequire(import.meta.url);
const draco = await require(`${nodeModules}/draco3d/draco_decoder_nodejs.js`)();
// An .mjs copy: the core is an ES module, and a node that does not guess a .js file's module
// type from its syntax (Debian's node 18) would load it as CommonJS.
fs.mkdirSync(work, {recursive: true});
fs.copyFileSync(`${args.core}/tessera-core.js`, `${work}/tessera-core.mjs`);
const {default: createTesseraCore} = await import(pathToFileURL(path.resolve(`${work}/tessera-core.mjs`)).href);
const core = await createTesseraCore({fzstd, draco, wasmBinary: fs.readFileSync(`${args.core}/tessera-core.wasm`)});

const p = new core.PlayerCore('street.tpk');
check(p.open(scene('head.bin'), scene('index.bin')) === '', 'open');
check(p.viewCount() === ref.viewCount, `viewCount ${p.viewCount()}, native ${ref.viewCount}`);
check(p.viewsPerFrame() === ref.viewsPerFrame, `viewsPerFrame ${p.viewsPerFrame()}, native ${ref.viewsPerFrame}`);
sameJson(p.testCameras(), ref.testCameras, 'testCameras');
sameJson(p.walkthrough(5, 0, 0), ref.walkthrough, 'walkthrough');
const settings = JSON.parse(p.defaultSettings());
check(settings.mode === 'selective' && settings.fillHoles === true, `defaultSettings ${p.defaultSettings()}`);

// A view not loaded yet: null and an error, not a crash.
check(p.viewImage(0) === null, 'viewImage of a view not loaded is null');
check(p.frame(ref.frames[0].camera, 64, 48, '', '[0]').error.includes('view 0 is not loaded'),
      'a frame drawing a view not loaded fails');
check(p.loadView(0, new Uint8Array(3)).includes('view-00000.bin has 3 bytes'), 'a short view file fails');
const corrupt = scene('view-00000.bin');
corrupt[corrupt.length >> 1] ^= 0x40;
check(p.loadView(0, corrupt).includes('content hash mismatch'), 'a corrupt view file fails');

for (let v = 0; v < ref.viewCount; ++v) {
    const expect = ref.views[v];
    sameJson(p.cameraOf(v), ref.cameras[v], `cameraOf(${v})`);
    check(p.viewGroupBytes(v) === expect.groupBytes, `viewGroupBytes(${v})`);
    const error = p.loadView(v, scene(`view-${String(v).padStart(5, '0')}.bin`));
    check(error === '', `loadView(${v}): ${error}`);
    if (error) continue;
    const image = p.viewImage(v);
    check(image.width === expect.width && image.height === expect.height, `view ${v} size`);
    sameBytes(image.rgba, reference(`view-${v}.rgba`), `view ${v} image`);
    sameBytes(p.viewLabels(v), reference(`view-${v}.labels`), `view ${v} label texels`);
    closeFloats(p.viewQuads(v), floats(reference(`view-${v}.quads`)), `view ${v} quads`, 1e-5);
    const depth = p.viewDepthImage(v);
    closeFloats(depth.depth, floats(reference(`view-${v}.depth`)), `view ${v} depth image`, 1e-5);
    for (const [mode, batches] of Object.entries(expect.batches))
        sameJson(JSON.stringify(p.viewBatches(v, mode)), JSON.stringify(batches), `view ${v} ${mode} batches`);
    check(p.viewHostBytes(v) > 0, `viewHostBytes(${v})`);
}

ref.frames.forEach((f, i) => {
    const what = `frame ${i} (${f.settings || 'default settings'})`;
    sameJson(p.wantedViews(f.camera, ref.viewsPerFrame + 2), f.wanted, `${what} wantedViews`);
    const frame = p.frame(f.camera, f.width, f.height, f.settings, f.resident);
    check(frame.error === '', `${what}: ${frame.error}`);
    if (frame.error) return;
    sameJson(JSON.stringify(frame.views), JSON.stringify(f.views), `${what} views`);
    // sizeof(gpu::FrameUniforms), as the native build writes it.
    const uniforms = reference(`frame-${i}.uniforms`);
    check(frame.uniforms.byteLength === uniforms.length,
          `${what}: uniforms of ${frame.uniforms.byteLength} bytes, native ${uniforms.length}`);
    closeFloats(floats(frame.uniforms), floats(uniforms), `${what} uniforms`);
    sameJson(JSON.stringify(frame.warpCount), JSON.stringify(f.warpCount), `${what} warp counts`);
    sameJson(JSON.stringify(frame.warpFirst), JSON.stringify(f.warpFirst), `${what} warp firsts`);
    sameJson(JSON.stringify(frame.superpixelsDrawn), JSON.stringify(f.superpixelsDrawn), `${what} superpixels`);
    // WarpVertex: 5 floats and the id's bits.
    const native = reference(`frame-${i}.warp`);
    const ids = (b) => new Uint32Array(b.buffer, b.byteOffset, b.byteLength / 4).filter((_, k) => k % 6 === 5);
    sameBytes(ids(frame.warp), ids(floats(native)), `${what} warp ids`);
    closeFloats(frame.warp.filter((_, k) => k % 6 !== 5), floats(native).filter((_, k) => k % 6 !== 5),
                `${what} warp vertices`, 1e-3);
});

// Bad input to the API: errors that name the problem.
check(p.frame('{"width": 4}', 64, 48, '', '[0]').error.includes('no "height"'), 'a bad camera fails');
check(p.frame(ref.frames[0].camera, 64, 48, '{"mode": "paint"}', '[0]').error.includes('unknown render mode'),
      'a bad mode fails');
p.dropView(0);
check(p.viewImage(0) === null, 'a dropped view is gone');
const bad = new core.PlayerCore('bad.tpk');
const head = scene('head.bin');
head[70] ^= 1;
check(bad.open(head, scene('index.bin')).startsWith('bad.tpk: table of contents checksum mismatch'),
      'a corrupt head fails by name');

// Corrupt chunks with resealed hashes (web_core_reference writes them): the WebAssembly
// decoders (fzstd, draco3d, stb_image, the records' checks) refuse what the native ones refuse,
// with an error, never a crash. fzstd is stricter than libzstd: a damaged frame that libzstd
// still decodes (to other bytes) fzstd may refuse, which is the better answer for a package
// whose hashes were forged.
let stricter = 0;
for (const c of ref.corrupt) {
    const q = new core.PlayerCore('corrupt.tpk');
    const read = (name) => new Uint8Array(fs.readFileSync(`${c.dir}/${name}`));
    check(q.open(read('head.bin'), read('index.bin')) === '', `corrupt ${c.chunk} of view ${c.view}: open`);
    const error = q.loadView(c.view, read(`view-${String(c.view).padStart(5, '0')}.bin`));
    if (error !== '' && c.error === '' && error.includes(': zstd: ')) ++stricter;
    else check((error === '') === (c.error === ''), `corrupt ${c.chunk} of view ${c.view}: "${error}", native "${c.error}"`);
    q.delete();
}
// Metadata that makes nlohmann::json throw: a message, as natively, not an abort.
{
    const q = new core.PlayerCore('bad-metadata.tpk');
    const read = (name) => new Uint8Array(fs.readFileSync(`${ref.badMetadata.dir}/${name}`));
    let error;
    try {
        error = q.open(read('head.bin'), read('index.bin'));
    } catch (e) {
        error = `threw ${e}`;  // an exception the module did not catch: it is dead now
    }
    check(error === ref.badMetadata.error, `bad metadata: "${error}", native "${ref.badMetadata.error}"`);
    q.delete();
}
const refused = ref.corrupt.filter((c) => c.error !== '').length;

if (failures > 0) {
    console.error(`core-smoke: ${failures} checks failed`);
    process.exit(1);
}
console.log(`core-smoke: the WebAssembly core agrees with the native one (${ref.viewCount} views, ` +
            `${ref.frames.length} frames, ${ref.corrupt.length} corrupt views of which ${refused} refused, ${stricter} more by fzstd)`);
