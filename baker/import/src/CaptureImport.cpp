#include "import/CaptureImport.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "colmap/CameraModels.h"
#include "colmap/ColmapModel.h"
#include "colmap/ModelScan.h"
#include "import/DensePoints.h"
#include "import/DenseVisibility.h"
#include "import/Undistort.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/ibr/CameraCheck.h"

namespace tessera::baker {
namespace fs = std::filesystem;

namespace {

// An image of the model without its observations (those are in the observation file).
struct ImageEntry {
    colmap::Image image;
    size_t record = 0;
};

struct ImageSlot {
    const colmap::Image* image = nullptr;
    const colmap::Camera* camera = nullptr;
    size_t record = 0;
};

// The scale from original pixels to baked pixels for a max-size policy.
double scaleFor(uint64_t width, uint64_t height, int maxSize) {
    const uint64_t longSide = std::max(width, height);
    if (maxSize <= 0 || longSide <= static_cast<uint64_t>(maxSize)) return 1.0;
    return static_cast<double>(maxSize) / static_cast<double>(longSide);
}

// A camera's image size, checked before any photo is decoded: what the bake can cut into
// superpixels, within the pixel limit. The caller names the model, image and camera.
Status checkCameraSize(const colmap::Camera& camera, const ImportOptions& options) {
    constexpr uint64_t kMaxSide = 1u << 20;  // keeps the product below from overflowing
    if (camera.width == 0 || camera.height == 0 || camera.width > kMaxSide ||
        camera.height > kMaxSide)
        return makeError("the camera claims {}x{} pixels", camera.width, camera.height);
    const uint64_t pixels = camera.width * camera.height;
    if (pixels > options.maxImagePixels)
        return makeError("the camera is {}x{} ({:.3g} megapixels), above the limit of {:.3g} "
                         "megapixels per image: raise it with --max-image-pixels (--max-size "
                         "then bakes the photos downscaled)",
                         camera.width, camera.height, double(pixels) / 1e6,
                         double(options.maxImagePixels) / 1e6);
    const double scale = scaleFor(camera.width, camera.height, options.maxSize);
    const double side = std::min(camera.width, camera.height) * scale;
    if (side < options.minImageSide)
        return makeError("the camera is {}x{}{}: too small to bake (each side must be at least "
                         "the superpixel size, {} pixels)",
                         camera.width, camera.height,
                         scale != 1.0 ? fmt::format(" ({:.0f} pixels on its short side at "
                                                    "--max-size {})",
                                                    side, options.maxSize)
                                      : std::string(),
                         options.minImageSide);
    return {};
}

ibr::Camera pinholeCamera(const colmap::Camera& camera, const colmap::Image& image,
                          double scale) {
    ibr::Intrinsics in = undistortedIntrinsics(camera);
    if (scale != 1.0) {
        const int w = std::max(1, static_cast<int>(std::lround(in.width * scale)));
        const int h = std::max(1, static_cast<int>(std::lround(in.height * scale)));
        in = in.scaled(w, h);
    }
    return ibr::Camera::fromColmap(in, image.rotation, image.translation);
}

// A held-out photo's camera: the pinhole one the renders are made with, and its own lens.
HeldOutView heldOutView(const std::string& name, const fs::path& photo, const colmap::Camera& camera,
                        const colmap::Image& image, double scale) {
    HeldOutView view{name, photo, pinholeCamera(camera, image, scale), {}, {}};
    if (!colmap::isPinholeModel(camera.model)) {
        view.lens = colmap::lensOf(camera);
        const colmap::PinholeIntrinsics k = colmap::pinholeIntrinsics(camera);
        view.photo = ibr::Intrinsics{k.fx, k.fy, k.cx, k.cy, static_cast<int>(camera.width),
                                     static_cast<int>(camera.height)};
        if (scale != 1.0)
            view.photo = view.photo.scaled(std::max(1, static_cast<int>(std::lround(camera.width * scale))),
                                           std::max(1, static_cast<int>(std::lround(camera.height * scale))));
    }
    return view;
}

fs::path findDenseCloud(const fs::path& dir, const ImportOptions& options) {
    if (!options.useDense) return {};
    if (!options.densePoints.empty()) return options.densePoints;
    for (const char* name : {"dense/points.ply", "dense/fused.ply"})
        if (fs::exists(dir / name)) return dir / name;
    return {};
}

// A view's camera and where its image comes from; the pixels are decoded by loadImage().
InputView describeView(const fs::path& dir, const ImageSlot& slot, const ImportOptions& options) {
    InputView view;
    view.name = slot.image->name;
    view.imagePath = dir / "images" / slot.image->name;
    view.source.camera = *slot.camera;
    view.source.scale = scaleFor(slot.camera->width, slot.camera->height, options.maxSize);
    view.source.maxPixels = options.maxImagePixels;
    view.camera = pinholeCamera(*slot.camera, *slot.image, view.source.scale);
    return view;
}

// The sparse model as the import holds it: the cameras, the points' positions (in a mapped
// temporary file), and the images without their observations (those are in `store`).
struct SparseModel {
    std::map<uint32_t, colmap::Camera> cameras;
    std::optional<PointTable> points;
    std::shared_ptr<ObservationStore> store;
    std::map<uint32_t, ImageEntry> images;  // by id: the .vis order of dense points
};

Status checkCaptureFolder(const fs::path& dir) {
    if (!fs::is_directory(dir)) return makeError("{}: not a capture folder", dir.string());
    if (!fs::is_directory(dir / "images"))
        return makeError("{}: capture has no images/ folder", dir.string());
    if (!fs::is_directory(dir / "sparse"))
        return makeError("{}: capture has no sparse/ folder (a COLMAP model)", dir.string());
    return {};
}

// One image of the model: checked, and its observations mapped into its pinhole pixels at
// the baked scale and written to the observation file.
Status addModelImage(colmap::Image&& image, SparseModel& model, const ImportOptions& options) {
    if (model.images.contains(image.id)) return makeError("duplicate IMAGE_ID {}", image.id);
    auto cam = model.cameras.find(image.cameraId);
    if (cam == model.cameras.end())
        return makeError("image {} ({}) refers to unknown camera {}", image.id, image.name, image.cameraId);
    if (Status supported = checkSupported(cam->second); !supported) return supported;
    // What the runtime could not render is refused here, not after the bake; what is too
    // large or too small before any photo is decoded.
    Status usable = checkCameraSize(cam->second, options);
    const ibr::Intrinsics undistorted = undistortedIntrinsics(cam->second);
    if (usable) usable = ibr::checkCamera(undistorted, image.rotation, image.translation);
    if (!usable)
        return usable.error().withContext(
            fmt::format("image {} ({}), camera {}", image.id, image.name, image.cameraId));
    // Sparse observations, mapped into the image's pinhole pixels at the baked scale.
    const double baseScale = scaleFor(cam->second.width, cam->second.height, options.maxSize);
    const ibr::Camera pinhole = pinholeCamera(cam->second, image, baseScale);
    const double scale = pinhole.width() / static_cast<double>(undistorted.width);
    const PointTable& points = *model.points;
    std::vector<PointObservation> kept;
    for (size_t i = 0; i < image.observations.size(); ++i) {
        const colmap::Observation& obs = image.observations[i];
        if (obs.point3DId == colmap::kInvalidPoint3D) continue;
        const std::optional<size_t> point = points.find(obs.point3DId);
        if (!point)
            return makeError("image {} ({}) observation {} refers to unknown point {}", image.id, image.name, i,
                             obs.point3DId);
        const Eigen::Vector3d position = points.positionAt(*point);
        auto projected = pinhole.project(position);
        const Eigen::Vector2d pixel = undistortPoint(obs.xy, cam->second, undistorted) * scale;
        if (!projected || (*projected - pixel).norm() > options.maxReprojectionError * scale) continue;
        kept.push_back(PointObservation{obs.point3DId, position, pixel});
    }
    points.dropPages();  // what this image read of the table
    const size_t record = model.store->addRecord();
    TESSERA_CHECK(model.store->append(record, kept));
    std::vector<colmap::Observation>().swap(image.observations);  // '= {}' would keep the capacity
    model.images.emplace(image.id, ImageEntry{std::move(image), record});
    return {};
}

// The model in one pass per file: the cameras, the points' positions, then the images one
// at a time (addModelImage).
Status scanSparseModel(const fs::path& sparse, const ImportOptions& options, SparseModel& model) {
    colmap::ModelSinks sinks;
    sinks.camera = [&](colmap::Camera&& camera) -> Status {
        const uint32_t id = camera.id;
        if (!model.cameras.emplace(id, std::move(camera)).second) return makeError("duplicate CAMERA_ID {}", id);
        return {};
    };
    TESSERA_CHECK(colmap::scanModelFile(sparse, colmap::ModelFile::Cameras, sinks));
    TESSERA_TRY(PointTable points, PointTable::create());
    model.points.emplace(std::move(points));
    sinks.point = [&](colmap::Point3D&& point) { return model.points->add(point.id, point.position); };
    TESSERA_CHECK(colmap::scanModelFile(sparse, colmap::ModelFile::Points, sinks));
    TESSERA_CHECK(model.points->finish(sparse / "points3D"));
    TESSERA_TRY(model.store, ObservationStore::create());
    sinks.image = [&](colmap::Image&& image) { return addModelImage(std::move(image), model, options); };
    TESSERA_CHECK(colmap::scanModelFile(sparse, colmap::ModelFile::Images, sinks));
    if (model.images.empty()) return makeError("{}: the model has no registered images", sparse.string());
    return {};
}

// The images sorted by name: the order of views in the package and of the every-8th
// holdout. One photo registered twice would be baked as two views of the same pixels.
Result<std::vector<ImageSlot>> sortedImageSlots(const SparseModel& model, const fs::path& sparse) {
    std::vector<ImageSlot> slots;
    for (const auto& [id, entry] : model.images)
        slots.push_back({&entry.image, &model.cameras.at(entry.image.cameraId), entry.record});
    std::sort(slots.begin(), slots.end(),
              [](const ImageSlot& a, const ImageSlot& b) { return a.image->name < b.image->name; });
    for (size_t i = 1; i < slots.size(); ++i)
        if (slots[i].image->name == slots[i - 1].image->name)
            return makeError("{}: images {} and {} both name the photo {}", sparse.string(),
                             std::min(slots[i - 1].image->id, slots[i].image->id),
                             std::max(slots[i - 1].image->id, slots[i].image->id),
                             slots[i].image->name);
    return slots;
}

// The images baked (all but the held-out ones, thinned to maxViews); the held-out ones go
// to capture.heldOut.
Result<std::vector<ImageSlot>> chooseBakedImages(const std::vector<ImageSlot>& slots, const fs::path& dir,
                                                 const ImportOptions& options, Capture& capture) {
    std::vector<std::string> names;
    for (const auto& s : slots) names.push_back(s.image->name);
    TESSERA_TRY(auto heldOut, heldOutNames(names, options.holdout));
    const std::set<std::string> heldOutSet(heldOut.begin(), heldOut.end());

    std::vector<ImageSlot> baked;
    for (const auto& s : slots) {
        if (heldOutSet.count(s.image->name)) {
            const double scale = scaleFor(s.camera->width, s.camera->height, options.maxSize);
            capture.heldOut.push_back(heldOutView(s.image->name, fs::absolute(dir / "images" / s.image->name),
                                                  *s.camera, *s.image, scale));
        } else {
            baked.push_back(s);
        }
    }
    if (options.maxViews > 0 && baked.size() > static_cast<size_t>(options.maxViews)) {
        std::vector<ImageSlot> kept;
        for (int k = 0; k < options.maxViews; ++k)
            kept.push_back(baked[static_cast<size_t>(k) * baked.size() / static_cast<size_t>(options.maxViews)]);
        baked = std::move(kept);
    }
    if (baked.size() < 2)
        return makeError("{}: need at least 2 views to bake, have {}", (dir / "sparse").string(),
                         baked.size());
    return baked;
}

// The points with a baked observation, one bit per point of the table: their count.
Result<uint64_t> countObservedPoints(const Capture& capture, const PointTable& points) {
    std::vector<bool> usedPoints(points.size(), false);
    uint64_t pointCount = 0;
    for (const InputView& view : capture.views) {
        TESSERA_TRY(const auto observations, loadObservations(view));
        for (const PointObservation& o : observations) {
            const size_t index = *points.find(o.pointId);  // checked in the pass over the images
            if (!usedPoints[index]) usedPoints[index] = true, ++pointCount;
        }
        points.dropPages();
    }
    return pointCount;
}

// Dense points: their observation is their projection. A view's go to the observation file
// after its sparse ones, in point order, a few thousand at a time. Returns the number of
// dense points a baked view observes.
Result<uint64_t> addDensePoints(const fs::path& dense, const SparseModel& model,
                                const std::map<uint32_t, size_t>& viewOfImageId, const ImportOptions& options,
                                Capture& capture) {
    ObservationStore& store = *model.store;
    const PointTable& points = *model.points;
    uint64_t pointCount = 0;
    TESSERA_TRY(DensePointReader densePoints, DensePointReader::open(dense));
    std::vector<uint32_t> idsInOrder;  // COLMAP dense workspace order: by image id
    for (const auto& [id, entry] : model.images) idsInOrder.push_back(id);
    const uint64_t firstId = points.size() == 0 ? 1 : points.maxId() + 1;
    // Each view's observations wait in `pending` until all views' together reach a
    // bound, then go to the observation file: what is held does not grow with the views.
    constexpr size_t kPendingObservations = 1 << 18;
    std::vector<std::vector<PointObservation>> pending(capture.views.size());
    size_t pendingCount = 0;
    auto flushAll = [&]() -> Status {
        for (size_t v = 0; v < pending.size(); ++v)
            if (!pending[v].empty()) {
                TESSERA_CHECK(store.append(capture.views[v].observationRecord, pending[v]));
                std::vector<PointObservation>().swap(pending[v]);
            }
        pendingCount = 0;
        densePoints.dropPages();
        return {};
    };
    DensePoint point;
    std::vector<bool> observed;  // per dense point: a baked view observes it
    observed.reserve(densePoints.size());
    for (uint64_t p = 0;; ++p) {
        TESSERA_TRY(const bool more, densePoints.next(point));
        if (!more) break;
        bool used = false;
        for (uint32_t index : point.visibleIn) {
            if (index >= idsInOrder.size())
                return makeError("{}.vis: point {} names image index {} of {}", dense.string(),
                                 p, index, idsInOrder.size());
            auto v = viewOfImageId.find(idsInOrder[index]);
            if (v == viewOfImageId.end()) continue;  // held out
            const InputView& view = capture.views[v->second];
            auto projected = view.camera.project(point.position);
            if (!projected || !view.camera.inImage(*projected)) continue;
            pending[v->second].push_back(PointObservation{firstId + p, point.position, *projected,
                                                         static_cast<uint32_t>(point.visibleIn.size())});
            used = true;
            if (++pendingCount >= kPendingObservations) TESSERA_CHECK(flushAll());
        }
        pointCount += used;
        observed.push_back(used);
    }
    TESSERA_CHECK(flushAll());
    logInfo("import: {} dense points from {}", densePoints.size(), dense.string());
    TESSERA_TRY(const DenseVisibilityReport extended,
                extendDenseVisibility(dense, capture, store, firstId, observed, options.denseVisibility));
    pointCount += extended.newPoints;
    if (extended.added > 0)
        logInfo("import: {} dense observations added where a view sees a point its stereo did not list "
                "({} points no view had listed)",
                extended.added, extended.newPoints);
    return pointCount;
}

// A synthetic capture's ground-truth test cameras, into capture.heldOut.
Status addGroundTruthCameras(const fs::path& dir, const ImportOptions& options, Capture& capture) {
    const fs::path gt = dir / "gt";
    if (!fs::is_directory(gt / "sparse")) return {};
    capture.hasGroundTruth = true;
    TESSERA_TRY(colmap::Model gtModel, colmap::readModel(gt / "sparse"));
    for (const auto& [id, image] : gtModel.images) {
        auto cam = gtModel.cameras.find(image.cameraId);
        if (cam == gtModel.cameras.end())
            return makeError("{}: test image {} refers to unknown camera {}",
                             (gt / "sparse").string(), image.name, image.cameraId);
        if (Status usable = ibr::checkCamera(undistortedIntrinsics(cam->second),
                                             image.rotation, image.translation);
            !usable)
            return usable.error().withContext(fmt::format(
                "{}: test image {} ({}), camera {}", (gt / "sparse").string(), image.id,
                image.name, image.cameraId));
        const double scale = scaleFor(cam->second.width, cam->second.height, options.maxSize);
        capture.heldOut.push_back(
            heldOutView(image.name, fs::absolute(gt / "images" / image.name), cam->second, image, scale));
    }
    return {};
}

}  // namespace

Result<cv::Mat> loadImage(const InputView& view) {
    const ImageSource& source = view.source;
    ImageExpectations expect;
    expect.width = static_cast<uint32_t>(source.camera.width);  // bounded by checkCameraSize()
    expect.height = static_cast<uint32_t>(source.camera.height);
    expect.maxPixels = source.maxPixels;
    TESSERA_TRY(cv::Mat raw, readColourImage(view.imagePath, expect));
    TESSERA_TRY(cv::Mat pinhole, undistortImage(raw, source.camera));
    if (source.scale == 1.0) return pinhole;
    cv::Mat resized;
    cv::resize(pinhole, resized, cv::Size(view.camera.width(), view.camera.height()), 0, 0,
               cv::INTER_AREA);
    return resized;
}


Status loadImages(Capture& capture, std::span<const size_t> views) {
    // Decoded, undistorted and resized in parallel; errors reported in view order.
    std::vector<std::optional<Result<cv::Mat>>> loaded(views.size());
    {
        Progress progress("import", views.size(), "views");
        tbb::parallel_for(size_t{0}, views.size(), [&](size_t i) {
            loaded[i].emplace(loadImage(capture.views[views[i]]));
            progress.advance();
        });
    }
    for (size_t i = 0; i < views.size(); ++i) {
        if (!loaded[i]->ok()) return loaded[i]->error();
        capture.views[views[i]].image = std::move(*loaded[i]).value();
    }
    return {};
}

Result<std::vector<std::string>> heldOutNames(const std::vector<std::string>& sortedNames,
                                              const std::string& policy) {
    std::vector<std::string> out;
    if (policy.empty() || policy == "none") return out;
    if (policy == "every8") {
        for (size_t i = 0; i < sortedNames.size(); i += 8) out.push_back(sortedNames[i]);
        return out;
    }
    std::stringstream list(policy);
    std::string name;
    const std::set<std::string> known(sortedNames.begin(), sortedNames.end());
    while (std::getline(list, name, ',')) {
        if (name.empty()) continue;
        if (!known.count(name))
            return makeError("--holdout: '{}' is not an image of the model", name);
        out.push_back(name);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

Result<std::vector<PointObservation>> loadObservations(const InputView& view) {
    if (!view.observationStore) return view.observations;
    return view.observationStore->read(view.observationRecord);
}

Result<Capture> importCapture(const fs::path& dir, const ImportOptions& options) {
    TESSERA_CHECK(checkCaptureFolder(dir));
    const fs::path sparse = dir / "sparse";
    SparseModel model;
    TESSERA_CHECK(scanSparseModel(sparse, options, model));
    TESSERA_TRY(const std::vector<ImageSlot> slots, sortedImageSlots(model, sparse));

    Capture capture;
    capture.root = dir;
    TESSERA_TRY(const std::vector<ImageSlot> baked, chooseBakedImages(slots, dir, options, capture));
    std::map<uint32_t, size_t> viewOfImageId;
    for (size_t i = 0; i < baked.size(); ++i) {
        InputView& view = capture.views.emplace_back(describeView(dir, baked[i], options));
        view.observationStore = model.store;
        view.observationRecord = baked[i].record;
        view.modelIndex =
            static_cast<uint32_t>(std::distance(model.images.begin(), model.images.find(baked[i].image->id)));
        viewOfImageId[baked[i].image->id] = i;
    }
    if (options.loadImages) {
        std::vector<size_t> all(capture.views.size());
        for (size_t i = 0; i < all.size(); ++i) all[i] = i;
        TESSERA_CHECK(loadImages(capture, all));
    }

    TESSERA_TRY(uint64_t pointCount, countObservedPoints(capture, *model.points));
    const fs::path dense = findDenseCloud(dir, options);
    if (!dense.empty()) {
        TESSERA_TRY(const uint64_t densePointCount, addDensePoints(dense, model, viewOfImageId, options, capture));
        pointCount += densePointCount;
    }
    if (options.loadObservations) {
        for (InputView& view : capture.views) {
            TESSERA_TRY(view.observations, model.store->read(view.observationRecord));
            view.observationStore.reset();
        }
    }
    capture.pointCount = pointCount;
    capture.modelPoints = model.points->size();

    TESSERA_CHECK(addGroundTruthCameras(dir, options, capture));
    std::sort(capture.heldOut.begin(), capture.heldOut.end(),
              [](const HeldOutView& a, const HeldOutView& b) { return a.name < b.name; });
    return capture;
}

}  // namespace tessera::baker
