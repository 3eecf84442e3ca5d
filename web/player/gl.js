// Small WebGL2 helpers for the renderer: programs from the cross-compiled shaders, textures
// and framebuffers. Every failure throws an Error with a message that names what failed.

// A linked program from two GLSL ES 3.00 sources (shaders.js keys), with its active uniforms
// looked up once. spirv-cross names a push constant block's instance per stage (_143, _268,
// ...), so a push constant member is found by its name's end ("push.params").
export function createProgram(gl, shaders, vertexName, fragmentName) {
    const compile = (type, name) => {
        const source = shaders[name];
        if (source === undefined) throw new Error(`shaders.js has no shader ${name}`);
        const shader = gl.createShader(type);
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
            throw new Error(`shader ${name} does not compile: ${gl.getShaderInfoLog(shader)}`);
        return shader;
    };
    const program = gl.createProgram();
    gl.attachShader(program, compile(gl.VERTEX_SHADER, vertexName));
    gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragmentName));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(`shaders ${vertexName} + ${fragmentName} do not link: ` +
                        gl.getProgramInfoLog(program));
    const uniforms = new Map();
    const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < count; ++i) {
        const info = gl.getActiveUniform(program, i);
        const location = gl.getUniformLocation(program, info.name);
        if (location !== null) uniforms.set(info.name, location);
    }
    const frameBlock = gl.getUniformBlockIndex(program, 'Frame');
    if (frameBlock !== gl.INVALID_INDEX) gl.uniformBlockBinding(program, frameBlock, 0);
    return {
        program,
        name: `${vertexName} + ${fragmentName}`,
        // Every location whose name ends in `suffix` (one per stage that declares it).
        locations(suffix) {
            const out = [];
            for (const [name, location] of uniforms)
                if (name === suffix || name.endsWith('.' + suffix)) out.push(location);
            return out;
        },
        location(name) {
            return uniforms.has(name) ? uniforms.get(name) : null;
        },
    };
}

// Sampler `name` of the bound program reads texture unit `unit`.
export function setSampler(gl, prog, name, unit) {
    const location = prog.location(name);
    if (location !== null) gl.uniform1i(location, unit);
}

// A texture with nearest filtering and no mipmaps: integer and 32-bit float textures are
// incomplete with linear filtering (and so read as 0) without extensions.
export function createTexture(gl, target = gl.TEXTURE_2D, filter = gl.NEAREST) {
    const texture = gl.createTexture();
    gl.bindTexture(target, texture);
    gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(target, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(target, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texParameteri(target, gl.TEXTURE_MAX_LEVEL, 0);
    return texture;
}

// A 2D texture of the given sized format with storage only (render targets).
export function createTarget(gl, internalFormat, width, height) {
    const texture = createTexture(gl);
    gl.texStorage2D(gl.TEXTURE_2D, 1, internalFormat, width, height);
    return texture;
}

// A framebuffer with the given colour attachments (textures, or [textureArray, layer]) and
// an optional depth renderbuffer; checked complete.
export function createFramebuffer(gl, colours, depth = null, what = 'framebuffer') {
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    const buffers = [];
    colours.forEach((c, i) => {
        if (Array.isArray(c))
            gl.framebufferTextureLayer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, c[0], 0, c[1]);
        else
            gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, c, 0);
        buffers.push(gl.COLOR_ATTACHMENT0 + i);
    });
    if (depth) gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    gl.drawBuffers(buffers);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE)
        throw new Error(`WebGL2: the ${what} is not complete (status 0x${status.toString(16)})`);
    return fb;
}
