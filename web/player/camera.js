// The free camera of the page: the core's camera JSON ({width, height, fx, fy, cx, cy,
// R: 9 row-major world -> camera, t: 3}) turned by drags and moved by keys and touch, in the
// camera's own axes (x right, y down, z forward, as engine/ibr's cameras).

export function centreOf(camera) {
    const R = camera.R, t = camera.t;
    // c = -R^T t
    return [-(R[0] * t[0] + R[3] * t[1] + R[6] * t[2]),
            -(R[1] * t[0] + R[4] * t[1] + R[7] * t[2]),
            -(R[2] * t[0] + R[5] * t[1] + R[8] * t[2])];
}

function withCentre(camera, R, c) {
    const t = [-(R[0] * c[0] + R[1] * c[1] + R[2] * c[2]),
               -(R[3] * c[0] + R[4] * c[1] + R[5] * c[2]),
               -(R[6] * c[0] + R[7] * c[1] + R[8] * c[2])];
    return {...camera, R, t};
}

function multiply(A, B) {
    const out = new Array(9);
    for (let r = 0; r < 3; ++r)
        for (let c = 0; c < 3; ++c)
            out[r * 3 + c] = A[r * 3] * B[c] + A[r * 3 + 1] * B[3 + c] + A[r * 3 + 2] * B[6 + c];
    return out;
}

// Turned by `yaw` about the camera's y axis and `pitch` about its x axis (radians), about its
// centre.
export function turned(camera, yaw, pitch) {
    const c = centreOf(camera);
    const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
    const Ry = [cy, 0, -sy, 0, 1, 0, sy, 0, cy];
    const Rx = [1, 0, 0, 0, cp, sp, 0, -sp, cp];
    return withCentre(camera, orthonormal(multiply(multiply(Rx, Ry), camera.R)), c);
}

// R's rows made orthonormal again (Gram-Schmidt), so that turns do not drift from a
// rotation (the core checks that R is one).
function orthonormal(R) {
    const norm = (v) => { const n = Math.hypot(v[0], v[1], v[2]); return v.map((x) => x / n); };
    const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const x = norm(R.slice(0, 3));
    let y = R.slice(3, 6);
    const d = dot(x, y);
    y = norm(y.map((v, i) => v - d * x[i]));
    const z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
    return [...x, ...y, ...z];
}

// Moved by (right, down, forward) in its own axes.
export function moved(camera, right, down, forward) {
    const R = camera.R, c = centreOf(camera);
    const d = [R[0] * right + R[3] * down + R[6] * forward,
               R[1] * right + R[4] * down + R[7] * forward,
               R[2] * right + R[5] * down + R[8] * forward];
    return withCentre(camera, R, [c[0] + d[0], c[1] + d[1], c[2] + d[2]]);
}

// The same camera at another image size (the intrinsics scaled).
export function resized(camera, width, height) {
    const sx = width / camera.width, sy = height / camera.height;
    return {...camera, width, height, fx: camera.fx * sx, fy: camera.fy * sy,
            cx: camera.cx * sx, cy: camera.cy * sy};
}
