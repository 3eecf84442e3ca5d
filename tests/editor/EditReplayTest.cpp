// tessera-edit driven by real input under Xvfb (lavapipe): one --replay script, played into
// the GUI frame by frame, does what a user would — hover a superpixel, click to pin it, set
// its label with the inspector's button, paint a brush stroke over several superpixels,
// undo and redo, click a pixel of the novel view, add / move / delete keyframes and save the
// path, save the package as a new file, try to save over the open file and into a place that
// cannot be written — and dumps the editor state at each step. The test reads the package
// itself to know what each step must give: the superpixel under the hovered pixel, the
// superpixels the stroke passes over, the CPU pick of the clicked novel pixel; tessera-view's
// path loader reads the saved path back; the saved package differs from the open one in
// exactly the edited labels; the open file and the unwritable place are left untouched.
// Screenshots of the pinned inspector, the brush and the pick go to test-output/screenshots.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "EditorProcess.h"
#include "EditorTestPackage.h"
#include "tessera/core/FileIO.h"
#include "tessera/editor/EditorScene.h"
#include "tessera/editor/Pick.h"
#include "tessera/ibr/CameraPath.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace tessera::editor {
namespace {

const char* const kNames[3] = {"FPLAN", "PLAN", "SWARP"};

Json overlayPx(int x, int y) { return {{"panel", "overlay"}, {"image_px", {x, y}}}; }
Json widget(const std::string& name) { return {{"widget", name}}; }

Json readJson(const fs::path& file) {
    std::ifstream in(file);
    if (!in) return nullptr;
    try {
        return Json::parse(in);
    } catch (...) {
        return nullptr;
    }
}

// The interior pixel of the largest superpixel of the view nearest its centroid: pointing
// there must hover that superpixel.
std::pair<int, int> interiorPixel(const ViewData& d, uint32_t& id) {
    id = 0;
    for (uint32_t i = 0; i < d.superpixels.size(); ++i)
        if (d.superpixels[i].pixelCount > d.superpixels[id].pixelCount) id = i;
    double cx = 0, cy = 0, n = 0;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x)
            if (d.labelMap.ids[size_t(y) * size_t(d.width) + size_t(x)] == id) cx += x, cy += y, n += 1;
    cx /= n, cy /= n;
    std::pair<int, int> best{-1, -1};
    double bestDistance = 1e30;
    for (int y = 3; y < d.height - 3; ++y)
        for (int x = 3; x < d.width - 3; ++x) {
            bool inside = true;
            for (int dy = -3; dy <= 3 && inside; ++dy)
                for (int dx = -3; dx <= 3; ++dx)
                    inside = inside && d.labelMap.ids[size_t(y + dy) * size_t(d.width) + size_t(x + dx)] == id;
            const double dist = (x - cx) * (x - cx) + (y - cy) * (y - cy);
            if (inside && dist < bestDistance) best = {x, y}, bestDistance = dist;
        }
    return best;
}

std::map<std::pair<uint32_t, uint32_t>, std::string> changes(const Json& dump) {
    std::map<std::pair<uint32_t, uint32_t>, std::string> out;
    for (const auto& c : dump.at("labels_changed"))
        out[{c.at("view").get<uint32_t>(), c.at("superpixel").get<uint32_t>()}] = c.at("to").get<std::string>();
    return out;
}

ibr::Camera cameraOf(const Json& j) {
    ibr::Intrinsics k{j.at("fx"), j.at("fy"), j.at("cx"), j.at("cy"), j.at("width"), j.at("height")};
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 3; ++c) r(i, c) = j.at("rotation").at(i).at(c);
    const Eigen::Vector3d t(j.at("translation").at(0), j.at("translation").at(1), j.at("translation").at(2));
    return ibr::Camera(k, r, t);
}

TEST(EditReplay, GuiInteractionsDoWhatTheySay) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    ASSERT_TRUE(testPackage().error.empty()) << testPackage().error;
    const fs::path package = testPackage().package;
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "editor-replay";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path shots = fs::path(TESSERA_TEST_OUTPUT_DIR) / "screenshots";
    fs::create_directories(shots);
    auto opened = EditorScene::open(package);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    const EditorScene& scene = **opened;
    auto view0 = scene.view(0);
    ASSERT_TRUE(view0.ok());
    const ViewData& d = **view0;
    const auto& stored = scene.storedLabels();

    uint32_t hoverId = 0;
    const auto [hx, hy] = interiorPixel(d, hoverId);
    ASSERT_GE(hx, 0) << "no interior pixel";
    const int hoverLabel = stored[0][hoverId], newLabel = (hoverLabel + 1) % 3;
    // The stroke: across the lower part of the image, painting SWARP.
    const int sy = d.height * 3 / 4, sx0 = d.width / 10, sx1 = d.width * 9 / 10, steps = 10;
    std::set<uint32_t> underStroke;  // superpixels at the mouse positions of the stroke
    for (int k = 0; k <= steps; ++k) {
        const int x = sx0 + (sx1 - sx0) * k / steps;
        underStroke.insert(d.labelMap.ids[size_t(sy) * size_t(d.width) + size_t(x)]);
    }
    const fs::path blocker = dir / "not-a-directory";
    std::ofstream(blocker) << "a file where a directory would have to be";
    const fs::path saved = dir / "edited.tpk", unwritable = blocker / "edited.tpk", pathFile = dir / "walk.json";
    const auto dump = [&](const std::string& name) { return Json{{"dump", (dir / (name + ".json")).string()}}; };
    const auto novelMove = Json{{"move", {{"panel", "novel"}, {"image_px", {200, 150}}}}};
    const auto typeInto = [](Json& events, const std::string& field, const std::string& text) {
        events.push_back({{"click", widget(field)}});
        events.push_back({{"key", "ctrl+a"}});
        events.push_back({{"text", text}});
    };

    Json e = Json::array();
    e.push_back({{"move", overlayPx(hx, hy)}});
    e.push_back(dump("hover"));
    e.push_back({{"click", overlayPx(hx, hy)}});
    e.push_back(dump("pinned"));
    e.push_back({{"click", widget(std::string("inspector.") + kNames[newLabel])}});
    e.push_back({{"screenshot", (shots / "tessera-edit-pinned.png").string()}});
    e.push_back(dump("label"));
    e.push_back({{"key", "b"}});
    e.push_back({{"key", "3"}});
    e.push_back({{"drag", {{"from", overlayPx(sx0, sy)}, {"to", overlayPx(sx1, sy)}, {"steps", steps}}}});
    e.push_back({{"screenshot", (shots / "tessera-edit-brush.png").string()}});
    e.push_back(dump("brush"));
    e.push_back({{"key", "ctrl+z"}});
    e.push_back(dump("undo"));
    e.push_back({{"key", "ctrl+y"}});
    e.push_back(dump("redo"));
    e.push_back({{"key", "b"}});
    e.push_back({{"click", {{"panel", "novel"}, {"image_px", {200, 150}}}}});
    e.push_back({{"screenshot", (shots / "tessera-edit-pick.png").string()}});
    e.push_back(dump("pick"));
    // Keyframes: add three from three camera positions, move the first, delete the second.
    e.push_back({{"click", widget("path.add")}});
    for (const char* key : {"w", "d"}) {
        e.push_back(novelMove);
        e.push_back({{"key", key}, {"hold", 2}});
        e.push_back({{"click", widget("path.add")}});
    }
    e.push_back(dump("keys3"));
    e.push_back({{"click", widget("path.key.0")}});
    e.push_back(novelMove);
    e.push_back({{"key", "s"}, {"hold", 2}});
    e.push_back({{"click", widget("path.move")}});
    e.push_back({{"click", widget("path.key.1")}});
    e.push_back({{"click", widget("path.delete")}});
    typeInto(e, "path.file", pathFile.string());
    e.push_back({{"click", widget("path.save")}});
    e.push_back(dump("path"));
    // Save as a new file, then over the open file (asks; cancelled), then where it cannot.
    typeInto(e, "package.save-path", saved.string());
    e.push_back({{"click", widget("package.save-as")}});
    e.push_back(dump("saved"));
    typeInto(e, "package.save-path", package.string());
    e.push_back({{"click", widget("package.save-as")}});
    e.push_back(dump("overwrite"));
    e.push_back({{"click", widget("package.cancel")}});
    typeInto(e, "package.save-path", unwritable.string());
    e.push_back({{"click", widget("package.save-as")}});
    e.push_back(dump("unwritable"));
    e.push_back({{"click", widget("error.ok")}});
    const fs::path script = dir / "script.json";
    std::ofstream(script) << Json{{"events", e}}.dump(1);

    auto before = readFile(package);
    ASSERT_TRUE(before.ok());
    const fs::path finalDump = dir / "final.json";
    // --target-fps 1000: no frame meets it, so dynamic resolution would scale the novel view
    // down within a few frames if it were on; a replay must leave it off.
    const CommandResult r = runCommand(editorCommand(fmt::format("'{}' --replay '{}' --dump-state '{}' --target-fps 1000",
                                                                 package.string(), script.string(), finalDump.string())));
    if (r.output.find("no Vulkan device") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.output;

    // Hover, pin, set the label with the inspector's button.
    const Json hover = readJson(dir / "hover.json"), pinned = readJson(dir / "pinned.json"),
               label = readJson(dir / "label.json");
    ASSERT_FALSE(hover.is_null() || pinned.is_null() || label.is_null()) << r.output;
    EXPECT_EQ(hover["hovered"], (Json{{"view", 0}, {"superpixel", hoverId}}));
    EXPECT_TRUE(hover["pinned"].is_null());
    EXPECT_EQ(hover["inspector"]["superpixel"], hoverId);
    EXPECT_EQ(hover["inspector"]["label"], kNames[hoverLabel]);
    EXPECT_FALSE(hover["inspector"]["pinned"].get<bool>());
    EXPECT_EQ(pinned["pinned"], (Json{{"view", 0}, {"superpixel", hoverId}}));
    EXPECT_TRUE(pinned["inspector"]["pinned"].get<bool>());
    EXPECT_EQ(label["inspector"]["label"], kNames[newLabel]);
    EXPECT_EQ(changes(label), (std::map<std::pair<uint32_t, uint32_t>, std::string>{{{0, hoverId}, kNames[newLabel]}}));
    EXPECT_EQ(label["undo_depth"], 1);
    EXPECT_EQ(label["renderer_refresh"]["views"], 1) << "the renderer did not get the new label";

    // The stroke: one undo step; every superpixel it passed over is SWARP now.
    const Json brush = readJson(dir / "brush.json"), undo = readJson(dir / "undo.json"), redo = readJson(dir / "redo.json");
    ASSERT_FALSE(brush.is_null() || undo.is_null() || redo.is_null());
    EXPECT_TRUE(brush["brush"]["on"].get<bool>());
    EXPECT_EQ(brush["brush"]["label"], "SWARP");
    EXPECT_EQ(brush["undo_depth"], 2);
    const auto painted = changes(brush);
    size_t stroke = 0;
    for (const auto& [ref, to] : painted) {
        if (ref == std::pair<uint32_t, uint32_t>{0, hoverId} && to == kNames[newLabel]) continue;
        EXPECT_EQ(ref.first, 0u);
        EXPECT_EQ(to, "SWARP") << "superpixel " << ref.second;
        ++stroke;
    }
    for (uint32_t id : underStroke) {
        if (stored[0][id] != 2 && id != hoverId) {
            EXPECT_EQ(painted.count({0, id}), 1u) << "the stroke passed over superpixel " << id;
        }
    }
    EXPECT_GE(stroke, 3u) << "the stroke should paint several superpixels";
    EXPECT_EQ(changes(undo), changes(label)) << "undo takes back the whole stroke";
    EXPECT_EQ(undo["redo_depth"], 1);
    EXPECT_EQ(changes(redo), painted);
    EXPECT_EQ(redo["undo_depth"], 2);
    EXPECT_EQ(redo["redo_depth"], 0);

    // The novel-view pick: from the start camera (view 0's), the CPU pick of the same pixel.
    const Json pick = readJson(dir / "pick.json");
    ASSERT_FALSE(pick.is_null());
    ASSERT_FALSE(pick["last_pick"].is_null());
    const Json& lp = pick["last_pick"];
    const ibr::Camera novel = cameraOf(lp["camera"]);
    EXPECT_LT((novel.centre() - scene.cameras()[0].centre()).norm(), 1e-6);
    const Eigen::Vector2d pixel(lp["pixel"][0].get<double>(), lp["pixel"][1].get<double>());
    EXPECT_NEAR(pixel.x(), 200.5, 0.01);
    EXPECT_NEAR(pixel.y(), 150.5, 0.01);
    auto labels = stored;
    for (const auto& [ref, to] : changes(pick))
        labels[ref.first][ref.second] = uint8_t(std::find(kNames, kNames + 3, to) - kNames);
    std::vector<PickView> views;
    ASSERT_FALSE(lp["views"].empty());
    for (const auto& v : lp["views"]) {
        const uint32_t index = v.get<uint32_t>();
        auto data = scene.view(index);
        ASSERT_TRUE(data.ok());
        views.push_back({index, &scene.cameras()[index], &(*data)->labelMap, (*data)->superpixels, labels[index]});
    }
    const auto cpu = pickNovelPixel(novel, pixel, views);
    ASSERT_TRUE(cpu.has_value()) << "the CPU pick finds nothing at the clicked pixel";
    EXPECT_EQ(lp["hit"], (Json{{"view", cpu->view}, {"superpixel", cpu->superpixel}}));
    EXPECT_EQ(pick["pinned"], lp["hit"]);
    EXPECT_EQ(pick["current_view"], cpu->view);

    // Keyframes, and the saved path as tessera-view reads it.
    const Json keys3 = readJson(dir / "keys3.json"), path = readJson(dir / "path.json");
    ASSERT_FALSE(keys3.is_null() || path.is_null());
    ASSERT_EQ(keys3["keyframes"].size(), 3u);
    EXPECT_NE(keys3["keyframes"][0]["position"], keys3["keyframes"][1]["position"]) << "W did not move the camera";
    EXPECT_NE(keys3["keyframes"][1]["position"], keys3["keyframes"][2]["position"]) << "D did not move the camera";
    ASSERT_EQ(path["keyframes"].size(), 2u) << path.dump();
    EXPECT_EQ(path["keyframes"][0]["time"], keys3["keyframes"][0]["time"]);
    EXPECT_NE(path["keyframes"][0]["position"], keys3["keyframes"][0]["position"]) << "Move here did not move it";
    EXPECT_EQ(path["keyframes"][1]["position"], keys3["keyframes"][2]["position"]) << "the second was not the one deleted";
    auto loaded = ibr::CameraPath::load(pathFile);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->keyframes().size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        const auto& k = loaded->keyframes()[i];
        const auto& want = path["keyframes"][i];
        EXPECT_NEAR(k.time, want["time"].get<double>(), 1e-9);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(k.position[c], want["position"][size_t(c)].get<double>(), 1e-9);
    }

    // The package saved from the GUI differs in exactly the edited labels.
    const Json savedDump = readJson(dir / "saved.json");
    ASSERT_FALSE(savedDump.is_null());
    EXPECT_EQ(savedDump["status"].get<std::string>().rfind("saved ", 0), 0u) << savedDump["status"];
    EXPECT_EQ(savedDump["unsaved_changes"], 0);
    auto reloaded = EditorScene::open(saved);
    ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
    const auto edited = changes(savedDump);
    EXPECT_EQ(edited, painted);
    for (uint32_t v = 0; v < stored.size(); ++v)
        for (uint32_t i = 0; i < stored[v].size(); ++i) {
            const auto it = edited.find({v, i});
            const uint8_t want = it == edited.end() ? stored[v][i] : uint8_t(std::find(kNames, kNames + 3, it->second) - kNames);
            EXPECT_EQ((*reloaded)->storedLabels()[v][i], want) << "view " << v << " superpixel " << i;
        }

    // Over the open file: asked, cancelled, nothing written. Into a file's "directory": an error.
    const Json overwrite = readJson(dir / "overwrite.json"), refused = readJson(dir / "unwritable.json"),
               last = readJson(finalDump);
    ASSERT_FALSE(overwrite.is_null() || refused.is_null() || last.is_null());
    EXPECT_TRUE(overwrite["confirm_overwrite"].get<bool>());
    auto after = readFile(package);
    ASSERT_TRUE(after.ok());
    EXPECT_TRUE(*before == *after) << "the open package changed";
    EXPECT_FALSE(refused["error"].get<std::string>().empty());
    EXPECT_NE(refused["error"].get<std::string>().find("edited.tpk"), std::string::npos) << refused["error"];
    EXPECT_FALSE(refused["confirm_overwrite"].get<bool>());
    EXPECT_FALSE(fs::exists(unwritable));
    EXPECT_TRUE(last["error"].get<std::string>().empty()) << "the error dialog's OK did not close it";
    // Every dump on the way is of the full-size novel view (dynamic resolution off).
    for (const Json* dumped : {&hover, &pick, &keys3, &path, &last}) {
        const Json& render = (*dumped)["novel_render"];
        EXPECT_FALSE(render["dynamic_resolution"].get<bool>()) << render;
        EXPECT_EQ(render["scale"].get<double>(), 1.0) << render;
        EXPECT_EQ(render["width"], (*dumped)["novel_camera"]["width"]) << dumped->dump();
        EXPECT_EQ(render["height"], (*dumped)["novel_camera"]["height"]) << dumped->dump();
    }
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) files += entry.path().extension() == ".tpk" ? 1 : 0;
    EXPECT_EQ(files, 1u) << "only the package saved as a new file";
    for (const char* shot : {"tessera-edit-pinned.png", "tessera-edit-brush.png", "tessera-edit-pick.png"}) {
        const Png png = readPng(shots / shot);
        EXPECT_EQ(png.w, 1280) << shot;
        std::cout << "screenshot: " << (shots / shot).string() << "\n";
    }
}

}  // namespace
}  // namespace tessera::editor
