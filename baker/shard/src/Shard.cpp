#include "shard/Shard.h"

#include <charconv>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "tessera/core/Hash.h"

namespace tessera::baker {
namespace fs = std::filesystem;

namespace {

bool parseUint(std::string_view text, uint32_t& out) {
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

// Appends a value's bytes to a hash input.
template <class T>
void put(std::string& bytes, const T& value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void putCamera(std::string& bytes, const std::string& name, const ibr::Camera& camera) {
    put(bytes, name.size());
    bytes += name;
    const auto& k = camera.intrinsics();
    for (double v : {k.fx, k.fy, k.cx, k.cy}) put(bytes, v);
    put(bytes, k.width);
    put(bytes, k.height);
    const Eigen::Quaterniond q = camera.quaternion();
    for (double v : {q.w(), q.x(), q.y(), q.z()}) put(bytes, v);
    for (int i = 0; i < 3; ++i) put(bytes, camera.translation()[i]);
}

}  // namespace

Result<ShardSpec> parseShardSpec(const std::string& text) {
    const auto slash = text.find('/');
    ShardSpec spec;
    if (slash == std::string::npos || !parseUint(std::string_view(text).substr(0, slash), spec.index) ||
        !parseUint(std::string_view(text).substr(slash + 1), spec.count))
        return makeError("--shard: '{}' is not I/N (shard I of N, I counted from 0)", text);
    if (spec.count < 1) return makeError("--shard: '{}': N must be at least 1", text);
    if (spec.index >= spec.count)
        return makeError("--shard: '{}': I must be in [0, N), counted from 0 like SLURM_ARRAY_TASK_ID", text);
    return spec;
}

nlohmann::json ShardRecord::toJson() const {
    return {{"index", spec.index},
            {"count", spec.count},
            {"view_count", viewCount},
            {"views", views},
            {"capture_fingerprint", captureFingerprint},
            {"options_hash", optionsHash}};
}

Result<ShardRecord> ShardRecord::fromJson(const nlohmann::json& json, const std::string& where) {
    if (!json.is_object() || !json.contains("shard"))
        return makeError("{}: not a shard package (its metadata has no shard record; a package "
                         "from a single bake cannot be merged)",
                         where);
    const nlohmann::json& s = json["shard"];
    ShardRecord r;
    try {
        r.spec.index = s.at("index").get<uint32_t>();
        r.spec.count = s.at("count").get<uint32_t>();
        r.viewCount = s.at("view_count").get<uint64_t>();
        r.views = s.at("views").get<std::vector<uint64_t>>();
        r.captureFingerprint = s.at("capture_fingerprint").get<std::string>();
        r.optionsHash = s.at("options_hash").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
        return makeError("{}: malformed shard record in the metadata: {}", where, e.what());
    }
    if (r.spec.count < 1 || r.spec.index >= r.spec.count)
        return makeError("{}: shard record says shard {} of {}", where, r.spec.index, r.spec.count);
    for (uint64_t v : r.views)
        if (v >= r.viewCount)
            return makeError("{}: shard record names view {} of a {}-view bake", where, v, r.viewCount);
    return r;
}

Result<uint64_t> captureFingerprint(const Capture& capture) {
    // Per view a hash of its bytes, then a hash of those: never more than one view's
    // observations in a buffer (a dense capture has millions).
    std::string hashes;
    put(hashes, capture.views.size());
    for (const InputView& v : capture.views) {
        std::string bytes;
        putCamera(bytes, v.name, v.camera);
        std::error_code ec;
        const auto size = fs::file_size(v.imagePath, ec);
        if (ec) return makeError("{}: cannot read its size: {}", v.imagePath.string(), ec.message());
        put(bytes, static_cast<uint64_t>(size));
        TESSERA_TRY(const auto observations, loadObservations(v));
        put(bytes, observations.size());
        for (const PointObservation& o : observations) {
            put(bytes, o.pointId);
            for (int i = 0; i < 3; ++i) put(bytes, o.world[i]);
            for (int i = 0; i < 2; ++i) put(bytes, o.pixel[i]);
            put(bytes, o.views);
        }
        put(hashes, hash64(std::string_view(bytes)));
    }
    put(hashes, capture.heldOut.size());
    for (const HeldOutView& h : capture.heldOut) putCamera(hashes, h.name, h.camera);
    put(hashes, capture.pointCount);
    return hash64(std::string_view(hashes));
}

std::string hex64(uint64_t value) {
    return fmt::format("{:016x}", value);
}

}  // namespace tessera::baker
