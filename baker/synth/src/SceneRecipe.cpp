#include "synth/SceneRecipe.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

#include "tessera/core/FileIO.h"
#include "tessera/core/InstallPaths.h"

namespace tessera::synth {
namespace {

using nlohmann::json;

// Thrown inside this file only, turned into an Error naming the file at the top.
struct RecipeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& key, const std::string& what) {
    throw RecipeError(key + ": " + what);
}

const json* member(const json& obj, const std::string& key) {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

float toFloat(const json& v, const std::string& key) {
    if (!v.is_number()) fail(key, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::abs(d) > 1e6) fail(key, "number out of range");
    return static_cast<float>(d);
}

Vec3 toVec3(const json& v, const std::string& key) {
    if (!v.is_array() || v.size() != 3) fail(key, "expected an array of 3 numbers");
    return {toFloat(v[0], key), toFloat(v[1], key), toFloat(v[2], key)};
}

float getFloat(const json& obj, const std::string& key, const std::string& path, float def) {
    const json* v = member(obj, key);
    return v ? toFloat(*v, path + key) : def;
}
float requireFloat(const json& obj, const std::string& key, const std::string& path) {
    const json* v = member(obj, key);
    if (!v) fail(path + key, "missing");
    return toFloat(*v, path + key);
}
Vec3 getVec3(const json& obj, const std::string& key, const std::string& path, Vec3 def) {
    const json* v = member(obj, key);
    return v ? toVec3(*v, path + key) : def;
}
Vec3 requireVec3(const json& obj, const std::string& key, const std::string& path) {
    const json* v = member(obj, key);
    if (!v) fail(path + key, "missing");
    return toVec3(*v, path + key);
}
int getInt(const json& obj, const std::string& key, const std::string& path, int def, int lo,
           int hi) {
    const json* v = member(obj, key);
    if (!v) return def;
    if (!v->is_number_integer()) fail(path + key, "expected an integer");
    const int64_t i = v->get<int64_t>();
    if (i < lo || i > hi) fail(path + key, fmt::format("must be in [{}, {}]", lo, hi));
    return static_cast<int>(i);
}
bool getBool(const json& obj, const std::string& key, const std::string& path, bool def) {
    const json* v = member(obj, key);
    if (!v) return def;
    if (!v->is_boolean()) fail(path + key, "expected true or false");
    return v->get<bool>();
}
std::string requireString(const json& obj, const std::string& key, const std::string& path) {
    const json* v = member(obj, key);
    if (!v) fail(path + key, "missing");
    if (!v->is_string()) fail(path + key, "expected a string");
    return v->get<std::string>();
}
const json& requireObject(const json& v, const std::string& key) {
    if (!v.is_object()) fail(key, "expected an object");
    return v;
}
const json& arrayOrEmpty(const json& obj, const std::string& key) {
    static const json kEmpty = json::array();
    const json* v = member(obj, key);
    if (!v) return kEmpty;
    if (!v->is_array()) fail(key, "expected an array");
    return *v;
}

Pattern patternFromName(const std::string& name, const std::string& key) {
    static const std::pair<const char*, Pattern> kNames[] = {
        {"brick", Pattern::Brick}, {"plaster", Pattern::Plaster}, {"window", Pattern::Window},
        {"door", Pattern::Door},   {"paving", Pattern::Paving},   {"tiles", Pattern::Tiles},
        {"leaf", Pattern::Leaf},   {"bark", Pattern::Bark},       {"paint", Pattern::Paint}};
    for (const auto& [n, p] : kNames)
        if (name == n) return p;
    fail(key, "unknown pattern '" + name +
                  "' (brick, plaster, window, door, paving, tiles, leaf, bark, paint)");
}

SurfaceClass classFromName(const std::string& name, const std::string& key) {
    for (int c = 0; c < kSurfaceClassCount; ++c)
        if (name == surfaceClassName(static_cast<SurfaceClass>(c)))
            return static_cast<SurfaceClass>(c);
    fail(key,
         "unknown class '" + name + "' (sky, facade, slanted, ground, foliage, glossy, opening)");
}

MaterialRecipe parseMaterial(const std::string& name, const json& j, const std::string& path) {
    requireObject(j, path);
    const std::string p = path + ".";
    MaterialRecipe m;
    m.name = name;
    m.pattern = patternFromName(requireString(j, "pattern", p), p + "pattern");
    m.surfaceClass = classFromName(requireString(j, "class", p), p + "class");
    m.colour = requireVec3(j, "colour", p);
    m.colour2 = getVec3(j, "colour2", p, m.colour * 0.5f);
    m.cellU = getFloat(j, "cellU", p, m.cellU);
    m.cellV = getFloat(j, "cellV", p, m.cellV);
    if (m.cellU <= 0 || m.cellV <= 0) fail(p + "cellU", "cell sizes must be positive");
    m.contrast = getFloat(j, "contrast", p, m.contrast);
    m.specular = getFloat(j, "specular", p, m.specular);
    m.mvsReliability = getFloat(j, "mvsReliability", p, m.mvsReliability);
    if (m.mvsReliability < 0 || m.mvsReliability > 1)
        fail(p + "mvsReliability", "must be in [0, 1]");
    return m;
}

void checkMaterial(const SceneRecipe& r, const std::string& name, const std::string& key) {
    if (r.materialIndex(name) < 0) fail(key, "unknown material '" + name + "'");
}

// One of "boxes" (its key prefix p, e.g. "boxes[2]."), with its openings.
BoxRecipe parseBox(const json& box, const std::string& p, const SceneRecipe& r) {
    requireObject(box, p);
    BoxRecipe b;
    b.min = requireVec3(box, "min", p);
    b.max = requireVec3(box, "max", p);
    if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        fail(p + "max", "must be greater than min on every axis");
    b.material = requireString(box, "material", p);
    checkMaterial(r, b.material, p + "material");
    if (const json* o = member(box, "openings")) {
        const std::string q = p + "openings.";
        requireObject(*o, q);
        OpeningsRecipe& op = b.openings;
        op.rows = getInt(*o, "rows", q, 0, 0, 50);
        op.columns = getInt(*o, "columns", q, 0, 0, 50);
        op.width = getFloat(*o, "width", q, op.width);
        op.height = getFloat(*o, "height", q, op.height);
        op.firstX = getFloat(*o, "firstX", q, op.firstX);
        op.firstY = getFloat(*o, "firstY", q, op.firstY);
        op.spacingX = getFloat(*o, "spacingX", q, op.spacingX);
        op.spacingY = getFloat(*o, "spacingY", q, op.spacingY);
        if (op.rows * op.columns > 0) {
            op.windowMaterial = requireString(*o, "windowMaterial", q);
            checkMaterial(r, op.windowMaterial, q + "windowMaterial");
        }
        op.door = getBool(*o, "door", q, false);
        if (op.door) {
            op.doorX = requireFloat(*o, "doorX", q);
            op.doorWidth = getFloat(*o, "doorWidth", q, op.doorWidth);
            op.doorHeight = getFloat(*o, "doorHeight", q, op.doorHeight);
            op.doorMaterial = requireString(*o, "doorMaterial", q);
            checkMaterial(r, op.doorMaterial, q + "doorMaterial");
        }
    }
    return b;
}

// The "camera" object over the defaults in cam.
void parseCamera(const json& c, CameraRecipe& cam) {
    requireObject(c, "camera");
    cam.pathStart = getVec3(c, "pathStart", "camera.", cam.pathStart);
    cam.pathEnd = getVec3(c, "pathEnd", "camera.", cam.pathEnd);
    cam.lookAt = getVec3(c, "lookAt", "camera.", cam.lookAt);
    cam.fovXDegrees = getFloat(c, "fovXDegrees", "camera.", cam.fovXDegrees);
    if (cam.fovXDegrees < 5 || cam.fovXDegrees > 150)
        fail("camera.fovXDegrees", "must be in [5, 150]");
    cam.jitterPosition = getFloat(c, "jitterPosition", "camera.", cam.jitterPosition);
    cam.jitterRotationDegrees =
        getFloat(c, "jitterRotationDegrees", "camera.", cam.jitterRotationDegrees);
    cam.offPathForward = getFloat(c, "offPathForward", "camera.", cam.offPathForward);
    cam.offPathSideways = getFloat(c, "offPathSideways", "camera.", cam.offPathSideways);
    cam.offPathRotationDegrees =
        getFloat(c, "offPathRotationDegrees", "camera.", cam.offPathRotationDegrees);
}

SceneRecipe parse(const json& root, const std::filesystem::path& file) {
    requireObject(root, "(root)");
    SceneRecipe r;
    r.file = file;
    r.name = requireString(root, "name", "");
    const json* mats = member(root, "materials");
    if (!mats || !mats->is_object() || mats->empty())
        fail("materials", "expected a non-empty object of named materials");
    for (auto it = mats->begin(); it != mats->end(); ++it)
        r.materials.push_back(parseMaterial(it.key(), it.value(), "materials." + it.key()));

    const json* ground = member(root, "ground");
    if (!ground) fail("ground", "missing");
    requireObject(*ground, "ground");
    r.groundHeight = getFloat(*ground, "height", "ground.", 0);
    r.groundMaterial = requireString(*ground, "material", "ground.");
    checkMaterial(r, r.groundMaterial, "ground.material");

    const json& boxes = arrayOrEmpty(root, "boxes");
    for (size_t i = 0; i < boxes.size(); ++i) {
        const std::string p = fmt::format("boxes[{}].", i);
        r.boxes.push_back(parseBox(boxes[i], p, r));
    }
    const json& quads = arrayOrEmpty(root, "quads");
    for (size_t i = 0; i < quads.size(); ++i) {
        const std::string p = fmt::format("quads[{}].", i);
        requireObject(quads[i], p);
        QuadRecipe q{requireVec3(quads[i], "origin", p), requireVec3(quads[i], "u", p),
                     requireVec3(quads[i], "v", p), requireString(quads[i], "material", p)};
        if (length(cross(q.u, q.v)) < 1e-6f) fail(p + "v", "u and v must span a plane");
        checkMaterial(r, q.material, p + "material");
        r.quads.push_back(q);
    }
    const json& trees = arrayOrEmpty(root, "trees");
    for (size_t i = 0; i < trees.size(); ++i) {
        const std::string p = fmt::format("trees[{}].", i);
        const json& t = requireObject(trees[i], p);
        TreeRecipe tr;
        tr.base = requireVec3(t, "base", p);
        tr.trunkHeight = getFloat(t, "trunkHeight", p, tr.trunkHeight);
        tr.trunkWidth = getFloat(t, "trunkWidth", p, tr.trunkWidth);
        tr.crownCentre = requireVec3(t, "crownCentre", p);
        tr.crownRadii = requireVec3(t, "crownRadii", p);
        tr.leaves = getInt(t, "leaves", p, tr.leaves, 0, 200000);
        tr.leafSize = getFloat(t, "leafSize", p, tr.leafSize);
        tr.leafMaterial = requireString(t, "leafMaterial", p);
        tr.trunkMaterial = requireString(t, "trunkMaterial", p);
        checkMaterial(r, tr.leafMaterial, p + "leafMaterial");
        checkMaterial(r, tr.trunkMaterial, p + "trunkMaterial");
        r.trees.push_back(tr);
    }
    const json& ells = arrayOrEmpty(root, "ellipsoids");
    for (size_t i = 0; i < ells.size(); ++i) {
        const std::string p = fmt::format("ellipsoids[{}].", i);
        requireObject(ells[i], p);
        EllipsoidRecipe e{requireVec3(ells[i], "centre", p), requireVec3(ells[i], "radii", p),
                          requireString(ells[i], "material", p)};
        if (e.radii.x <= 0 || e.radii.y <= 0 || e.radii.z <= 0)
            fail(p + "radii", "must be positive");
        checkMaterial(r, e.material, p + "material");
        r.ellipsoids.push_back(e);
    }
    if (const json* l = member(root, "light")) {
        requireObject(*l, "light");
        r.light.sunDirection =
            normalize(getVec3(*l, "sunDirection", "light.", r.light.sunDirection));
        r.light.sunColour = getVec3(*l, "sunColour", "light.", r.light.sunColour);
        r.light.ambient = getVec3(*l, "ambient", "light.", r.light.ambient);
        r.light.shadows = getBool(*l, "shadows", "light.", r.light.shadows);
    }
    if (const json* s = member(root, "sky")) {
        requireObject(*s, "sky");
        r.sky.zenith = getVec3(*s, "zenith", "sky.", r.sky.zenith);
        r.sky.horizon = getVec3(*s, "horizon", "sky.", r.sky.horizon);
        r.sky.groundColour = getVec3(*s, "groundColour", "sky.", r.sky.groundColour);
    }
    if (const json* c = member(root, "camera")) parseCamera(*c, r.camera);
    if (const json* rep = member(root, "repeat")) {
        requireObject(*rep, "repeat");
        RepeatRecipe repeat;
        repeat.period = getFloat(*rep, "period", "repeat.", repeat.period);
        repeat.viewSpacing = getFloat(*rep, "viewSpacing", "repeat.", repeat.viewSpacing);
        if (!(repeat.period >= 1 && repeat.period <= 1000)) fail("repeat.period", "must be in [1, 1000] metres");
        if (!(repeat.viewSpacing > 0.01f && repeat.viewSpacing <= 100))
            fail("repeat.viewSpacing", "must be in (0.01, 100] metres");
        r.repeat = repeat;
    }
    return r;
}

// A recipe that says {"extends": "other.json", ...} is that recipe with its own keys laid
// over it (a JSON merge patch): a variant of a scene without a copy of it. Bases resolve
// relative to the file that names them.
json resolveExtends(json root, const std::filesystem::path& file, int depth) {
    if (!root.is_object() || !root.contains("extends")) return root;
    if (depth >= 4) fail("extends", "more than 4 levels of recipes extending recipes");
    if (!root["extends"].is_string()) fail("extends", "expected a file name");
    const std::filesystem::path basePath = file.parent_path() / root["extends"].get<std::string>();
    auto text = readTextFile(basePath);
    if (!text) fail("extends", text.error().message);
    json base = json::parse(*text, nullptr, /*allow_exceptions=*/false);
    if (base.is_discarded()) fail("extends", basePath.string() + ": not valid JSON");
    base = resolveExtends(std::move(base), basePath, depth + 1);
    root.erase("extends");
    base.merge_patch(root);
    return base;
}

}  // namespace

const char* surfaceClassName(SurfaceClass c) {
    switch (c) {
        case SurfaceClass::Sky:
            return "sky";
        case SurfaceClass::Facade:
            return "facade";
        case SurfaceClass::Slanted:
            return "slanted";
        case SurfaceClass::Ground:
            return "ground";
        case SurfaceClass::Foliage:
            return "foliage";
        case SurfaceClass::Glossy:
            return "glossy";
        case SurfaceClass::Opening:
            return "opening";
    }
    return "?";
}

int SceneRecipe::materialIndex(const std::string& materialName) const {
    for (size_t i = 0; i < materials.size(); ++i)
        if (materials[i].name == materialName) return static_cast<int>(i);
    return -1;
}

Result<SceneRecipe> parseSceneRecipe(const std::string& text, const std::filesystem::path& file) {
    const json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) return makeError("{}: not valid JSON", file.string());
    try {
        return parse(resolveExtends(root, file, 0), file);
    } catch (const RecipeError& e) {
        return makeError("{}: {}", file.string(), e.what());
    } catch (const json::exception& e) {
        return makeError("{}: {}", file.string(), e.what());
    }
}

Result<SceneRecipe> loadSceneRecipe(const std::filesystem::path& file) {
    TESSERA_TRY(std::string text, readTextFile(file));
    return parseSceneRecipe(text, file);
}

std::filesystem::path sceneRecipePath(const std::string& scene) {
    if (scene.find('/') != std::string::npos || scene.ends_with(".json")) return scene;
    return installedAssetsDir() / "scenes" / (scene + ".json");
}

}  // namespace tessera::synth
