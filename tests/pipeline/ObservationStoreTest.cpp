// The import's out-of-memory observations (pipeline/ObservationStore.h): a view's
// observations read back from the temporary file are those the in-memory import holds, and
// the point table finds ids added in any order and refuses a repeated one.
#include <gtest/gtest.h>

#include <fstream>

#include "PipelineTestUtil.h"
#include "import/CaptureImport.h"
#include "import/ObservationStore.h"
#include "tessera/core/Progress.h"

using namespace tessera;
using namespace tessera::baker;
namespace fs = std::filesystem;

TEST(ObservationStore, ViewsReadBackWhatTheInMemoryImportHolds) {
    Progress::setQuiet(true);
    const fs::path dir = pipeline_test::makeTinyCapture("observation-store");
    // Dense points too: a view's are appended after its sparse ones.
    fs::create_directories(dir / "dense");
    std::ofstream(dir / "dense" / "points.ply")
        << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n0 0 2\n0.1 0.05 2.5\n";
    {
        std::ofstream vis(dir / "dense" / "points.ply.vis", std::ios::binary);
        const uint64_t n = 2;
        vis.write(reinterpret_cast<const char*>(&n), 8);
        for (const std::vector<uint32_t>& list : {std::vector<uint32_t>{0, 1}, std::vector<uint32_t>{1, 2}}) {
            const uint32_t count = static_cast<uint32_t>(list.size());
            vis.write(reinterpret_cast<const char*>(&count), 4);
            vis.write(reinterpret_cast<const char*>(list.data()), static_cast<std::streamsize>(4 * list.size()));
        }
    }
    auto inMemory = importCapture(dir, {});
    ImportOptions streamed;
    streamed.loadObservations = false;
    auto onDisk = importCapture(dir, streamed);
    ASSERT_TRUE(inMemory.ok()) << inMemory.error().message;
    ASSERT_TRUE(onDisk.ok()) << onDisk.error().message;
    ASSERT_EQ(inMemory->views.size(), onDisk->views.size());
    EXPECT_EQ(inMemory->pointCount, onDisk->pointCount);
    size_t total = 0;
    for (size_t v = 0; v < onDisk->views.size(); ++v) {
        EXPECT_TRUE(onDisk->views[v].observations.empty());
        auto read = loadObservations(onDisk->views[v]);
        ASSERT_TRUE(read.ok()) << read.error().message;
        const auto& expected = inMemory->views[v].observations;
        ASSERT_EQ(read->size(), expected.size());
        for (size_t k = 0; k < expected.size(); ++k) {
            EXPECT_EQ((*read)[k].pointId, expected[k].pointId);
            EXPECT_EQ((*read)[k].world, expected[k].world);
            EXPECT_EQ((*read)[k].pixel, expected[k].pixel);
        }
        total += expected.size();
    }
    EXPECT_GE(total, 4u);  // the dense observations at least were compared
}

TEST(ObservationStore, PointTableSortsIdsAndRefusesRepeats) {
    auto table = PointTable::create();
    ASSERT_TRUE(table.ok()) << table.error().message;
    for (uint64_t id : {7u, 3u, 11u, 5u}) ASSERT_TRUE(table->add(id, Eigen::Vector3d(double(id), 0, -1)).ok());
    ASSERT_TRUE(table->finish("points3D.txt").ok());
    EXPECT_EQ(table->size(), 4u);
    EXPECT_EQ(table->maxId(), 11u);
    for (uint64_t id : {3u, 5u, 7u, 11u}) {
        auto at = table->find(id);
        ASSERT_TRUE(at.has_value()) << id;
        EXPECT_EQ(table->positionAt(*at), Eigen::Vector3d(double(id), 0, -1));
    }
    EXPECT_FALSE(table->find(4).has_value());
    EXPECT_FALSE(table->find(12).has_value());

    auto repeated = PointTable::create();
    ASSERT_TRUE(repeated.ok());
    for (uint64_t id : {5u, 2u, 4u, 2u}) ASSERT_TRUE(repeated->add(id, Eigen::Vector3d::Zero()).ok());
    const Status status = repeated->finish("points3D.txt");
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("points3D.txt: duplicate POINT3D_ID 2"), std::string::npos)
        << status.error().message;
    auto inOrder = PointTable::create();
    ASSERT_TRUE(inOrder.ok());
    ASSERT_TRUE(inOrder->add(1, Eigen::Vector3d::Zero()).ok());
    EXPECT_FALSE(inOrder->add(1, Eigen::Vector3d::Zero()).ok());  // repeated at once
}
