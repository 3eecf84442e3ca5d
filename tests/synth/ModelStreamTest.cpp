// The streaming COLMAP text writer that synth writes its sparse model with: the bytes of
// writeTextModel on the same model, whatever the sort's bucket size (several images a
// bucket, an image alone over it, images without observations), no temporary file left
// behind, and errors that name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <vector>

#include "colmap/ColmapModel.h"
#include "colmap/ColmapTextStream.h"
#include "tessera/core/FileIO.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

constexpr uint64_t kRecordBytes = 28;  // ObservationSort's record on disk

fs::path outputDir(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "model-stream" / name;
    fs::remove_all(dir);
    return dir;
}

// Cameras and images, no points; image ids with gaps.
colmap::Model frame() {
    colmap::Model model;
    colmap::Camera camera;
    camera.id = 1;
    camera.width = 640;
    camera.height = 480;
    camera.params = {500.25, 501.5, 320, 240.125};
    model.cameras.emplace(camera.id, camera);
    for (uint32_t id : {2u, 3u, 5u, 9u, 10u, 11u, 40u}) {
        colmap::Image image;
        image.id = id;
        image.cameraId = 1;
        image.name = "view_" + std::to_string(id) + ".png";
        image.rotation = Eigen::Quaterniond(1, 0.01 * id, -0.02, 0.003).normalized();
        image.translation = Eigen::Vector3d(0.1 * id, -1.0 / 3.0, 2);
        model.images.emplace(id, std::move(image));
    }
    return model;
}

struct Point {
    uint64_t id = 0;
    Eigen::Vector3d position;
    std::array<uint8_t, 3> colour{};
    double error = 0;
    std::vector<colmap::TextModelStream::TrackPixel> track;
};

// Points with ascending ids (with gaps), tracks that may see an image twice; image 9 sees
// most of them, images 3 and 40 none.
std::vector<Point> points(size_t count) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const std::vector<uint32_t> seen = {2, 5, 10, 11};
    std::vector<Point> out;
    uint64_t id = 0;
    for (size_t i = 0; i < count; ++i) {
        Point p;
        p.id = id += 1 + rng() % 3;
        p.position = Eigen::Vector3d(u(rng), u(rng) * 1e3, -u(rng) / 7);
        p.colour = {uint8_t(rng()), uint8_t(rng()), uint8_t(rng())};
        p.error = u(rng);
        if (u(rng) < 0.9) p.track.push_back({9, {u(rng) * 640, u(rng) * 480}});
        const size_t more = 1 + rng() % 3;
        for (size_t k = 0; k < more; ++k)
            p.track.push_back({seen[rng() % seen.size()], {u(rng) * 640, u(rng) * 480}});
        out.push_back(std::move(p));
    }
    return out;
}

// The same points appended to a Model, as a whole-model writer's caller would.
colmap::Model wholeModel(const std::vector<Point>& pts) {
    colmap::Model model = frame();
    for (const Point& p : pts) {
        colmap::Point3D point;
        point.id = p.id;
        point.position = p.position;
        point.colour = p.colour;
        point.error = p.error;
        for (const auto& pixel : p.track) {
            colmap::Image& image = model.images.at(pixel.imageId);
            point.track.push_back({pixel.imageId, uint32_t(image.observations.size())});
            image.observations.push_back({pixel.xy, p.id});
        }
        model.points.emplace(p.id, std::move(point));
    }
    return model;
}

Status stream(const std::vector<Point>& pts, const fs::path& dir, uint64_t bucketBytes) {
    TESSERA_TRY(colmap::TextModelStream writer,
                colmap::TextModelStream::create(frame(), dir, bucketBytes));
    for (const Point& p : pts)
        TESSERA_CHECK(writer.addPoint(p.id, p.position, p.colour, p.error, p.track));
    return writer.finish();
}

std::vector<std::string> namesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST(ModelStream, WritesTheBytesOfTheWholeModelWriterWhateverTheBucketSize) {
    const std::vector<Point> pts = points(3000);
    const fs::path whole = outputDir("whole");
    ASSERT_TRUE(colmap::writeTextModel(wholeModel(pts), whole).ok());
    // One bucket for all; a few images a bucket (image 9 alone, over it); one record a bucket.
    for (uint64_t records : {uint64_t{1} << 30, uint64_t{2500}, uint64_t{1}}) {
        const fs::path dir = outputDir(fmt::format("stream-{}", records));
        const Status written = stream(pts, dir, records * kRecordBytes);
        ASSERT_TRUE(written.ok()) << written.error().message;
        EXPECT_EQ(namesIn(dir),
                  (std::vector<std::string>{"cameras.txt", "images.txt", "points3D.txt"}));
        for (const char* file : {"cameras.txt", "images.txt", "points3D.txt"}) {
            auto a = readFile(whole / file);
            auto b = readFile(dir / file);
            ASSERT_TRUE(a.ok() && b.ok());
            EXPECT_TRUE(*a == *b) << file << " differs at " << records << " records a bucket";
        }
    }
}

TEST(ModelStream, AModelWithoutPointsIsTheWholeWritersToo) {
    const fs::path whole = outputDir("empty-whole"), dir = outputDir("empty-stream");
    ASSERT_TRUE(colmap::writeTextModel(frame(), whole).ok());
    ASSERT_TRUE(stream({}, dir, 1).ok());
    for (const char* file : {"cameras.txt", "images.txt", "points3D.txt"})
        EXPECT_TRUE(*readFile(whole / file) == *readFile(dir / file)) << file;
}

TEST(ModelStream, RefusesAnUnknownImageAndIdsThatDoNotAscend) {
    const fs::path dir = outputDir("refused");
    auto writer = colmap::TextModelStream::create(frame(), dir);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    const std::vector<colmap::TextModelStream::TrackPixel> track = {{2, {1, 1}}, {4, {2, 2}}};
    const Status unknown = writer->addPoint(5, {0, 0, 0}, {}, 0, track);
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("points3D.txt"), std::string::npos)
        << unknown.error().message;
    EXPECT_NE(unknown.error().message.find("image 4"), std::string::npos)
        << unknown.error().message;
    ASSERT_TRUE(writer->addPoint(5, {0, 0, 0}, {}, 0, std::span(track).first(1)).ok());
    EXPECT_FALSE(writer->addPoint(5, {0, 0, 0}, {}, 0, std::span(track).first(1)).ok());
    EXPECT_FALSE(writer->addPoint(3, {0, 0, 0}, {}, 0, std::span(track).first(1)).ok());
    // The refused points added nothing: one point, one observation.
    ASSERT_TRUE(writer->finish().ok());
    auto model = colmap::readTextModel(dir);
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_EQ(model->points.size(), 1u);
    EXPECT_EQ(model->images.at(2).observations.size(), 1u);
}

TEST(ModelStream, RefusesANameTheTextFormatCannotHold) {
    colmap::Model bad = frame();
    bad.images.at(5).name = "two words.png";
    const fs::path dir = outputDir("bad-name");
    auto writer = colmap::TextModelStream::create(std::move(bad), dir);
    ASSERT_FALSE(writer.ok());
    EXPECT_NE(writer.error().message.find("images.txt"), std::string::npos)
        << writer.error().message;
}
