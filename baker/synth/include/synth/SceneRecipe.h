#pragma once
// The recipe of a synthetic scene (assets/scenes/<name>.json): materials, facades, slanted
// planes, trees, glossy objects, lighting, sky and the camera path. Parsing is safe for
// untrusted input: errors name the file and the JSON key (e.g. "street.json: boxes[1].min:
// expected an array of 3 numbers").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "synth/SynthMath.h"
#include "tessera/core/Result.h"

namespace tessera::synth {

// Per-pixel class ids of gt/classes/*.png (documented in assets/scenes/README.md).
enum class SurfaceClass : uint8_t {
    Sky = 0,
    Facade = 1,
    Slanted = 2,
    Ground = 3,
    Foliage = 4,
    Glossy = 5,
    Opening = 6,  // windows and doors
};
inline constexpr int kSurfaceClassCount = 7;
const char* surfaceClassName(SurfaceClass c);

enum class Pattern { Brick, Plaster, Window, Door, Paving, Tiles, Leaf, Bark, Paint };

struct MaterialRecipe {
    std::string name;
    Pattern pattern = Pattern::Plaster;
    Vec3 colour{0.6f, 0.6f, 0.6f};       // base albedo (linear)
    Vec3 colour2{0.3f, 0.3f, 0.3f};      // mortar, frame, joints
    float cellU = 0.25f, cellV = 0.08f;  // pattern cell size in metres
    float contrast = 0.2f;               // amplitude of the noise modulating the albedo
    float specular = 0.0f;               // Fresnel reflectance at normal incidence (paint)
    float mvsReliability = 1.0f;         // chance a textured sample becomes a 3D point
    SurfaceClass surfaceClass = SurfaceClass::Facade;
};

struct OpeningsRecipe {  // a grid of windows and an optional door on a box's front face
    int rows = 0, columns = 0;
    float width = 1.0f, height = 1.4f;
    float firstX = 1.0f, firstY = 1.0f;      // lower-left of the first window on the face
    float spacingX = 2.0f, spacingY = 3.0f;  // between lower-left corners
    std::string windowMaterial;
    bool door = false;
    float doorX = 0, doorWidth = 1.2f, doorHeight = 2.2f;
    std::string doorMaterial;
};

struct BoxRecipe {
    Vec3 min, max;
    std::string material;
    OpeningsRecipe openings;  // on the +z face (towards the street)
};

struct QuadRecipe {  // parallelogram origin + s*u + t*v, s,t in [0,1]
    Vec3 origin, u, v;
    std::string material;
};

struct TreeRecipe {
    Vec3 base;
    float trunkHeight = 3, trunkWidth = 0.3f;
    Vec3 crownCentre, crownRadii;
    int leaves = 4000;
    float leafSize = 0.15f;
    std::string leafMaterial, trunkMaterial;
};

struct EllipsoidRecipe {
    Vec3 centre, radii;
    std::string material;
};

struct LightRecipe {
    Vec3 sunDirection{0.3f, 0.8f, 0.5f};  // towards the sun
    Vec3 sunColour{1, 1, 1};
    Vec3 ambient{0.3f, 0.3f, 0.35f};
    bool shadows = true;
};

struct SkyRecipe {
    Vec3 zenith{0.25f, 0.45f, 0.85f};
    Vec3 horizon{0.75f, 0.85f, 0.95f};
    Vec3 groundColour{0.25f, 0.23f, 0.2f};  // what reflections see below the horizon
};

struct CameraRecipe {
    Vec3 pathStart{-3, 1.6f, 0}, pathEnd{3, 1.6f, 0};  // sideways walk
    Vec3 lookAt{0, 2.5f, -10};                         // point the walk faces
    float fovXDegrees = 65;
    float jitterPosition = 0.04f;  // metres (hand-held)
    float jitterRotationDegrees = 1.0f;
    float offPathForward = 0.8f;          // free-viewpoint test cameras: metres forward
    float offPathSideways = 0.6f;         // and sideways off the path
    float offPathRotationDegrees = 8.0f;  // and yaw
};

// A street that grows with its views: the scene's geometry tiles every `period` along the
// walk's direction, and the walk is (views - 1) * viewSpacing long, so that each view sees
// the same amount of scene (and point tracks stay as long) whatever the view count.
struct RepeatRecipe {
    float period = 28;        // metres between copies of the geometry, along the walk
    float viewSpacing = 0.5f; // metres between consecutive input views
};

struct SceneRecipe {
    std::string name;
    std::filesystem::path file;
    std::vector<MaterialRecipe> materials;
    float groundHeight = 0;
    std::string groundMaterial;
    std::vector<BoxRecipe> boxes;
    std::vector<QuadRecipe> quads;
    std::vector<TreeRecipe> trees;
    std::vector<EllipsoidRecipe> ellipsoids;
    LightRecipe light;
    SkyRecipe sky;
    CameraRecipe camera;
    std::optional<RepeatRecipe> repeat;

    // Index of a material by name, or -1.
    int materialIndex(const std::string& name) const;
};

// Parses a recipe file; every material reference is resolved and checked.
Result<SceneRecipe> loadSceneRecipe(const std::filesystem::path& file);
Result<SceneRecipe> parseSceneRecipe(const std::string& text, const std::filesystem::path& file);

// <assets>/scenes/<name>.json, the assets found beside the program (installedAssetsDir()),
// or `scene` itself if it names a file.
std::filesystem::path sceneRecipePath(const std::string& scene);

}  // namespace tessera::synth
