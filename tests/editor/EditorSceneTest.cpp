// The editor's logic on a real (tiny) baked package: edit, undo, redo, save as a new
// package, reload shows the edits and every other chunk is byte-identical; saving over the
// open file needs confirmation; an unwritable destination fails and leaves nothing; the
// geometric pick at an input camera finds the clicked pixel's own superpixel; the glTF
// export writes a valid GLB holding every superpixel.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>

#include "EditorTestPackage.h"
#include "tessera/editor/EditorScene.h"
#include "tessera/export/GltfExport.h"
#include "tessera/editor/LabelDocument.h"
#include "tessera/editor/LabelSave.h"
#include "tessera/editor/Pick.h"

namespace fs = std::filesystem;

namespace tessera::editor {
namespace {

class EditorScene_ : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(testPackage().error.empty()) << testPackage().error;
        auto scene = EditorScene::open(testPackage().package);
        ASSERT_TRUE(scene.ok()) << scene.error().message;
        m_scene = std::move(scene).value();
    }
    std::unique_ptr<EditorScene> m_scene;
};

TEST_F(EditorScene_, SaveWritesOnlyTheEditedLabels) {
    auto doc = LabelDocument::fromLabels(m_scene->storedLabels());
    ASSERT_TRUE(doc.ok());
    const auto& stored = m_scene->storedLabels();
    ASSERT_GE(stored.size(), 2u);
    ASSERT_GE(stored[1].size(), 3u);
    const auto other = [](uint8_t l) { return static_cast<format::RenderLabel>((l + 1) % 3); };
    ASSERT_TRUE(doc->setLabel(0, 0, other(stored[0][0])).ok());
    doc->beginStroke();
    ASSERT_TRUE(doc->paint(1, 1, other(stored[1][1])).ok());
    ASSERT_TRUE(doc->paint(1, 2, other(stored[1][2])).ok());
    doc->endStroke();
    ASSERT_TRUE(doc->setLabel(1, 0, other(stored[1][0])).ok());
    ASSERT_TRUE(doc->undo());   // the last edit is undone
    ASSERT_TRUE(doc->undo());   // and the stroke
    ASSERT_TRUE(doc->redo());   // the stroke again
    ASSERT_EQ(doc->changedCount(), 3u);

    const fs::path out = testPackage().dir / "edited.tpk";
    const Status saved = saveWithLabels(m_scene->reader(), m_scene->path(), doc->allLabels(), out);
    ASSERT_TRUE(saved.ok()) << saved.error().message;

    auto reloaded = EditorScene::open(out);
    ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
    const auto& labels = (*reloaded)->storedLabels();
    EXPECT_EQ(labels, doc->allLabels());
    EXPECT_NE(labels[0][0], stored[0][0]);
    EXPECT_NE(labels[1][1], stored[1][1]);
    EXPECT_NE(labels[1][2], stored[1][2]);
    EXPECT_EQ(labels[1][0], stored[1][0]);  // undone

    // Every chunk other than LABELS and LABEL_STATISTICS is byte-identical, at the same offset.
    const auto& a = m_scene->reader();
    const auto& b = (*reloaded)->reader();
    ASSERT_EQ(a.entries().size(), b.entries().size());
    EXPECT_EQ(a.fileSize(), b.fileSize());
    int rewritten = 0;
    for (size_t i = 0; i < a.entries().size(); ++i) {
        const auto& ea = a.entries()[i];
        const auto& eb = b.entries()[i];
        EXPECT_EQ(ea.offset, eb.offset);
        EXPECT_EQ(ea.type, eb.type);
        const auto sa = a.storedBytes(i);
        const auto sb = b.storedBytes(i);
        ASSERT_TRUE(sa.ok() && sb.ok());
        const bool same = std::equal(sa->begin(), sa->end(), sb->begin(), sb->end());
        const auto type = static_cast<format::ChunkType>(ea.type);
        if (type == format::ChunkType::Labels && (ea.view == 0 || ea.view == 1)) {
            EXPECT_FALSE(same) << a.describe(i);
            ++rewritten;
        } else if (type == format::ChunkType::LabelStatistics) {
            EXPECT_FALSE(same);
            auto statistics = b.labelStatistics();
            ASSERT_TRUE(statistics.ok());
            EXPECT_EQ(*statistics, countLabels(doc->allLabels()));
        } else {
            EXPECT_TRUE(same) << a.describe(i) << " changed";
        }
    }
    EXPECT_EQ(rewritten, 2);
}

TEST_F(EditorScene_, SaveRefusesTheOpenFileAndUnwritablePlaces) {
    const auto& labels = m_scene->storedLabels();
    const Status over = saveWithLabels(m_scene->reader(), m_scene->path(), labels, m_scene->path());
    ASSERT_FALSE(over.ok());
    EXPECT_NE(over.error().message.find("confirm"), std::string::npos) << over.error().message;

    const fs::path bad = testPackage().dir / "no-such-dir" / "out.tpk";
    const Status unwritable = saveWithLabels(m_scene->reader(), m_scene->path(), labels, bad);
    ASSERT_FALSE(unwritable.ok());
    EXPECT_FALSE(fs::exists(bad));
    // A folder or a device is never replaced (as root a rename would replace /dev/full).
    const Status folder = saveWithLabels(m_scene->reader(), m_scene->path(), labels, testPackage().dir);
    ASSERT_FALSE(folder.ok());
    EXPECT_NE(folder.error().message.find("folder"), std::string::npos) << folder.error().message;
    const Status device = saveWithLabels(m_scene->reader(), m_scene->path(), labels, "/dev/full");
    ASSERT_FALSE(device.ok());
    EXPECT_NE(device.error().message.find("/dev/full"), std::string::npos) << device.error().message;
    EXPECT_TRUE(fs::is_character_file("/dev/full"));

    // Confirmed: written over the open package (the mapping keeps the old bytes readable).
    const fs::path copy = testPackage().dir / "copy.tpk";
    fs::copy_file(testPackage().package, copy, fs::copy_options::overwrite_existing);
    auto scene = EditorScene::open(copy);
    ASSERT_TRUE(scene.ok());
    auto edited = labels;
    edited[0][0] = static_cast<uint8_t>((edited[0][0] + 1) % 3);
    ASSERT_TRUE(saveWithLabels((*scene)->reader(), copy, edited, copy, {true}).ok());
    auto again = EditorScene::open(copy);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ((*again)->storedLabels(), edited);
}

TEST_F(EditorScene_, PickAtAnInputCameraFindsThePixelsSuperpixel) {
    const uint32_t v = 0;
    auto data = m_scene->view(v);
    ASSERT_TRUE(data.ok()) << data.error().message;
    const ViewData& d = **data;
    const PickView pv{v, &m_scene->cameras()[v], &d.labelMap, d.superpixels, m_scene->storedLabels()[v]};
    int tried = 0, found = 0;
    // Every superpixel (the tiny test package has a few dozen per view).
    for (size_t s = 0; s < d.superpixels.size(); ++s) {
        const auto& r = d.superpixels[s];
        // A pixel of the superpixel: the first in its box that carries its id.
        bool done = false;
        for (int y = r.y0; y < r.y1 && !done; ++y)
            for (int x = r.x0; x < r.x1 && !done; ++x)
                if (d.labelMap.ids[size_t(y) * d.labelMap.width + size_t(x)] == s) {
                    ++tried;
                    const auto hit = pickNovelPixel(m_scene->cameras()[v], {x + 0.5, y + 0.5}, std::span(&pv, 1));
                    found += hit && hit->superpixel == s ? 1 : 0;
                    done = true;
                }
    }
    ASSERT_GT(tried, 10);
    // A nearer superpixel plane can cover the pixel (a plane extends past its superpixel),
    // but at its own camera nearly every pixel picks its own superpixel.
    EXPECT_GE(found, tried * 9 / 10) << found << " of " << tried;
}

TEST_F(EditorScene_, GltfExportHoldsEveryLabelledSuperpixel) {
    const fs::path out = testPackage().dir / "view0.glb";
    auto stats = exporter::exportPackageViewGltf(m_scene->reader(), 0, m_scene->storedLabels()[0], out);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    std::array<uint32_t, 4> counts{};
    for (uint8_t l : m_scene->storedLabels()[0]) ++counts[l];
    EXPECT_EQ(stats->superpixels[0] + stats->superpixels[1] + stats->superpixels[2] + stats->superpixels[3],
              counts[0] + counts[1] + counts[2] + counts[3]);
    EXPECT_EQ(stats->superpixels[2], counts[2]);
    EXPECT_EQ(stats->superpixels[3], counts[3]);  // every MESH superpixel has its grid

    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, out.string())) << err;
    ASSERT_EQ(model.materials.size(), 4u);
    EXPECT_EQ(model.materials[3].name, "MESH");
    EXPECT_EQ(model.materials[1].name, "PLAN");
    EXPECT_EQ(model.materials[2].alphaMode, "MASK");
    ASSERT_EQ(model.images.size(), 1u);
    EXPECT_EQ(model.images[0].width, stats->atlasWidth);
    EXPECT_EQ(model.images[0].component, 4);
    // The atlas alpha is the superpixel mask: both opaque and transparent texels exist.
    size_t opaque = 0;
    for (size_t i = 3; i < model.images[0].image.size(); i += 4) opaque += model.images[0].image[i] == 255;
    EXPECT_GT(opaque, 0u);
    EXPECT_LT(opaque, model.images[0].image.size() / 4);
    size_t triangles = 0;
    for (const auto& mesh : model.meshes)
        for (const auto& p : mesh.primitives) triangles += model.accessors[size_t(p.indices)].count / 3;
    EXPECT_EQ(triangles, stats->triangles);

    // Bad input: a view that does not exist.
    EXPECT_FALSE(exporter::exportPackageViewGltf(m_scene->reader(), 99, {}, testPackage().dir / "bad.glb").ok());
    EXPECT_FALSE(fs::exists(testPackage().dir / "bad.glb"));
}

TEST(EditorSceneOpen, BadPackageIsAnErrorNamingTheFile) {
    const fs::path bad = fs::path(TESSERA_TEST_OUTPUT_DIR) / "editor-bad.tpk";
    std::ofstream(bad) << "not a package";
    auto scene = EditorScene::open(bad);
    ASSERT_FALSE(scene.ok());
    EXPECT_NE(scene.error().message.find("editor-bad.tpk"), std::string::npos) << scene.error().message;
}

}  // namespace
}  // namespace tessera::editor
