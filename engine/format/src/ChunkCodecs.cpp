#include "ChunkCodecs.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <zstd.h>

#include <cmath>

#include "tessera/format/ZstdFrame.h"

namespace tessera::format::detail {

std::vector<std::byte> zstdCompress(std::span<const std::byte> raw, int level) {
    std::vector<std::byte> out(ZSTD_compressBound(raw.size()));
    // ZSTD_compress writes the content size into the frame and uses one thread: the same
    // input and level always give the same bytes.
    const size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), level);
    assert(!ZSTD_isError(n));
    out.resize(n);
    return out;
}

Result<std::vector<std::byte>> zstdDecompress(std::span<const std::byte> stored, uint64_t rawSize) {
    // One standard frame: libzstd also decodes the legacy formats (other magic numbers), which
    // no writer produces and the web build's decoder refuses, so both refuse them.
    if (!isStandardZstdFrame(stored)) return makeError("not a zstd frame");
    const unsigned long long declared = ZSTD_getFrameContentSize(stored.data(), stored.size());
    if (declared == ZSTD_CONTENTSIZE_ERROR) return makeError("not a zstd frame");
    if (declared == ZSTD_CONTENTSIZE_UNKNOWN)
        return makeError("zstd frame does not declare its size");
    if (declared != rawSize)
        return makeError("zstd frame declares {} bytes, entry says {}", declared, rawSize);
    const size_t frameSize = ZSTD_findFrameCompressedSize(stored.data(), stored.size());
    if (ZSTD_isError(frameSize) || frameSize != stored.size())
        return makeError("zstd frame size does not match the stored size {}", stored.size());
    std::vector<std::byte> raw(rawSize);
    const size_t n = ZSTD_decompress(raw.data(), raw.size(), stored.data(), stored.size());
    if (ZSTD_isError(n)) return makeError("zstd: {}", ZSTD_getErrorName(n));
    if (n != rawSize) return makeError("zstd produced {} bytes, expected {}", n, rawSize);
    return raw;
}

Result<std::vector<std::byte>> dracoEncode(std::span<const std::array<float, 2>> vertices,
                                           std::span<const std::array<uint32_t, 3>> triangles,
                                           int positionBits) {
    // Draco stores indices in as few bytes as the vertex count needs: an index past the end
    // would be silently truncated into another, valid-looking vertex.
    for (size_t f = 0; f < triangles.size(); ++f)
        for (uint32_t index : triangles[f])
            if (index >= vertices.size())
                return makeError("triangle {} index {} >= vertex count {}", f, index, vertices.size());
    // Draco quantises over the positions' bounding box: a non-finite coordinate makes its
    // symbol table unboundedly large (it throws std::length_error from inside the encoder).
    for (size_t i = 0; i < vertices.size(); ++i)
        if (!std::isfinite(vertices[i][0]) || !std::isfinite(vertices[i][1]))
            return makeError("vertex {} is not finite", i);
    if (vertices.empty()) return std::vector<std::byte>{};
    draco::Mesh mesh;
    mesh.set_num_points(static_cast<uint32_t>(vertices.size()));
    draco::GeometryAttribute position;
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 2, draco::DT_FLOAT32, false,
                  sizeof(float) * 2, 0);
    const int attribute = mesh.AddAttribute(position, true, static_cast<uint32_t>(vertices.size()));
    for (size_t i = 0; i < vertices.size(); ++i)
        mesh.attribute(attribute)->SetAttributeValue(
            draco::AttributeValueIndex(static_cast<uint32_t>(i)), vertices[i].data());
    mesh.SetNumFaces(triangles.size());
    for (size_t f = 0; f < triangles.size(); ++f) {
        draco::Mesh::Face face;
        for (int k = 0; k < 3; ++k) face[k] = draco::PointIndex(triangles[f][k]);
        mesh.SetFace(draco::FaceIndex(static_cast<uint32_t>(f)), face);
    }
    draco::Encoder encoder;
    // Sequential encoding keeps vertex and face order, so the superpixel ranges stay valid.
    encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, positionBits);
    encoder.SetSpeedOptions(5, 5);
    draco::EncoderBuffer buffer;
    draco::Status status;
    try {
        status = encoder.EncodeMeshToBuffer(mesh, &buffer);
    } catch (const std::exception& e) {  // the encoder's allocations, on extreme ranges
        return makeError("draco encoding failed: {}", e.what());
    }
    if (!status.ok()) return makeError("draco encoding failed: {}", status.error_msg());
    const auto* data = reinterpret_cast<const std::byte*>(buffer.data());
    return std::vector<std::byte>(data, data + buffer.size());
}

Result<DecodedMesh> dracoDecode(std::span<const std::byte> stored, uint32_t vertexCount,
                                uint32_t triangleCount) {
    DecodedMesh out;
    if (vertexCount == 0) {
        if (triangleCount != 0 || !stored.empty())
            return makeError("mesh without vertices has triangles or Draco bytes");
        return out;
    }
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(stored.data()), stored.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return makeError("draco: {}", decoded.status().error_msg());
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (mesh->num_points() != vertexCount || mesh->num_faces() != triangleCount)
        return makeError("draco mesh has {} vertices and {} triangles, header says {} and {}",
                         mesh->num_points(), mesh->num_faces(), vertexCount, triangleCount);
    const draco::PointAttribute* position =
        mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (position == nullptr || position->num_components() != 2)
        return makeError("draco mesh has no 2D position attribute");
    out.vertices.resize(vertexCount);
    for (uint32_t i = 0; i < vertexCount; ++i) {
        if (!position->ConvertValue<float>(position->mapped_index(draco::PointIndex(i)), 2,
                                           out.vertices[i].data()))
            return makeError("draco vertex {} cannot be read", i);
        if (!std::isfinite(out.vertices[i][0]) || !std::isfinite(out.vertices[i][1]))
            return makeError("vertex {} is not finite", i);
    }
    out.triangles.resize(triangleCount);
    for (uint32_t f = 0; f < triangleCount; ++f) {
        const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
        for (int k = 0; k < 3; ++k) {
            const uint32_t index = face[k].value();
            if (index >= vertexCount)
                return makeError("triangle {} index {} >= vertex count {}", f, index, vertexCount);
            out.triangles[f][k] = index;
        }
    }
    return out;
}

}  // namespace tessera::format::detail
