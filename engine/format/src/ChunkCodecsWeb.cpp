// The web build's codecs (web/wasm): the reader's zstd and Draco decoding done by the
// browser's JavaScript libraries (npm fzstd and draco3d), which the player hands to the module
// as Module.tesseraCodecs before it opens a package (web/wasm/src/codecs.js). The checks
// around the decoding are the native ones (ChunkCodecs.cpp): a zstd frame must declare
// exactly the entry's size and fill the stored bytes; a mesh must have the counts its header
// gives, a 2D position attribute, finite vertices and indices in range. The encoders are not
// built: the web player only reads.
#include <emscripten.h>

#include <cmath>
#include <cstring>

#include "ChunkCodecs.h"
#include "tessera/format/ZstdFrame.h"

namespace {

// Returns 0, or 1 with a message in err.
EM_JS(int, tessera_zstd_decompress,
      (const void* src, uint32_t srcLength, void* dst, uint32_t dstLength, char* err, uint32_t errLength), {
    try {
        const codecs = Module["tesseraCodecs"];
        if (!codecs || !codecs.zstdDecompress)
            throw new Error("no zstd decoder: createTesseraCore was given no tesseraCodecs");
        const out = codecs.zstdDecompress(HEAPU8.slice(src, src + srcLength));
        if (out.length !== dstLength)
            throw new Error("zstd produced " + out.length + " bytes, expected " + dstLength);
        HEAPU8.set(out, dst);
        return 0;
    } catch (e) {
        stringToUTF8("zstd: " + (e && e.message ? e.message : String(e)), err, errLength);
        return 1;
    }
});

// Decodes into vertices (2 floats each) and triangles (3 indices each) when the mesh has
// exactly the given counts; returns 0, or 1 with a message in err.
EM_JS(int, tessera_draco_decode,
      (const void* src, uint32_t srcLength, uint32_t vertexCount, uint32_t triangleCount, float* vertices,
       uint32_t* triangles, char* err, uint32_t errLength), {
    const codecs = Module["tesseraCodecs"];
    if (!codecs || !codecs.draco) {
        stringToUTF8("no Draco decoder: createTesseraCore was given no tesseraCodecs", err, errLength);
        return 1;
    }
    const draco = codecs.draco;
    const decoder = new draco.Decoder();
    const mesh = new draco.Mesh();
    let scratch = 0;
    try {
        const status = decoder.DecodeArrayToMesh(HEAP8.slice(src, src + srcLength), srcLength, mesh);
        if (!status.ok()) throw new Error("draco: " + status.error_msg());
        const points = mesh.num_points();
        const faces = mesh.num_faces();
        if (points !== vertexCount || faces !== triangleCount)
            throw new Error("draco mesh has " + points + " vertices and " + faces + " triangles, header says " +
                            vertexCount + " and " + triangleCount);
        const id = decoder.GetAttributeId(mesh, draco.POSITION);
        const position = id < 0 ? null : decoder.GetAttribute(mesh, id);
        if (!position || position.num_components() !== 2) throw new Error("draco mesh has no 2D position attribute");
        const vertexBytes = points * 2 * 4;
        const triangleBytes = faces * 3 * 4;
        scratch = draco._malloc(Math.max(vertexBytes, triangleBytes, 4));
        if (!decoder.GetAttributeDataArrayForAllPoints(mesh, position, draco.DT_FLOAT32, vertexBytes, scratch))
            throw new Error("draco vertices cannot be read");
        HEAPU8.set(draco.HEAPU8.subarray(scratch, scratch + vertexBytes), vertices);
        if (!decoder.GetTrianglesUInt32Array(mesh, triangleBytes, scratch))
            throw new Error("draco triangles cannot be read");
        HEAPU8.set(draco.HEAPU8.subarray(scratch, scratch + triangleBytes), triangles);
        return 0;
    } catch (e) {
        stringToUTF8(e && e.message ? e.message : String(e), err, errLength);
        return 1;
    } finally {
        if (scratch) draco._free(scratch);
        draco.destroy(mesh);
        draco.destroy(decoder);
    }
});

}  // namespace

namespace tessera::format::detail {

Result<std::vector<std::byte>> zstdDecompress(std::span<const std::byte> stored, uint64_t rawSize) {
    const ZstdFrame frame = parseZstdFrame(stored);
    if (!frame.valid) return makeError("not a zstd frame");
    if (!frame.sizeDeclared) return makeError("zstd frame does not declare its size");
    if (frame.contentSize != rawSize)
        return makeError("zstd frame declares {} bytes, entry says {}", frame.contentSize, rawSize);
    if (frame.frameSize != stored.size())
        return makeError("zstd frame size does not match the stored size {}", stored.size());
    std::vector<std::byte> raw(rawSize);
    char err[256] = {};
    if (tessera_zstd_decompress(stored.data(), uint32_t(stored.size()), raw.data(), uint32_t(raw.size()), err,
                                sizeof(err)) != 0)
        return makeError("{}", err);
    return raw;
}

Result<DecodedMesh> dracoDecode(std::span<const std::byte> stored, uint32_t vertexCount,
                                uint32_t triangleCount) {
    DecodedMesh out;
    if (vertexCount == 0) {
        if (triangleCount != 0 || !stored.empty())
            return makeError("mesh without vertices has triangles or Draco bytes");
        return out;
    }
    out.vertices.resize(vertexCount);
    out.triangles.resize(triangleCount);
    char err[256] = {};
    if (tessera_draco_decode(stored.data(), uint32_t(stored.size()), vertexCount, triangleCount,
                             reinterpret_cast<float*>(out.vertices.data()),
                             reinterpret_cast<uint32_t*>(out.triangles.data()), err, sizeof(err)) != 0)
        return makeError("{}", err);
    for (uint32_t i = 0; i < vertexCount; ++i)
        if (!std::isfinite(out.vertices[i][0]) || !std::isfinite(out.vertices[i][1]))
            return makeError("vertex {} is not finite", i);
    for (uint32_t f = 0; f < triangleCount; ++f)
        for (uint32_t index : out.triangles[f])
            if (index >= vertexCount)
                return makeError("triangle {} index {} >= vertex count {}", f, index, vertexCount);
    return out;
}

}  // namespace tessera::format::detail
