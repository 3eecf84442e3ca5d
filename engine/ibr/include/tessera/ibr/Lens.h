#pragma once
// A photo's lens distortion, as COLMAP's camera models define it (src/colmap/sensor/
// models.h), on normalized camera coordinates (x/z, y/z): the baker undistorts the input
// photos with it, and the evaluation resamples a pinhole render onto a held-out photo's own
// pixels with it, so that a render is scored against the photo as it was taken. The model
// numbering is COLMAP's; the two pinhole models have no distortion.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string_view>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

enum class LensModel : int {
    SimplePinhole = 0,
    Pinhole = 1,
    SimpleRadial = 2,
    Radial = 3,
    OpenCV = 4,
    OpenCVFisheye = 5,
    FullOpenCV = 6,
    FOV = 7,
    SimpleRadialFisheye = 8,
    RadialFisheye = 9,
    ThinPrismFisheye = 10,
};

// COLMAP's name of a model ("SIMPLE_RADIAL"), and back (nullopt for an unknown name).
std::string_view lensModelName(LensModel model);
std::optional<LensModel> lensModelFromName(std::string_view name);
// The number of distortion coefficients of a model (COLMAP's parameters after the focal
// lengths and principal point: SIMPLE_RADIAL 1, OPENCV 4, ...).
int lensCoefficientCount(LensModel model);

struct Lens {
    LensModel model = LensModel::Pinhole;
    std::vector<double> coefficients;  // lensCoefficientCount(model) of them, in COLMAP's order

    // No distortion: a pinhole model, or every coefficient 0.
    bool isPinhole() const;
    // Undistorted normalized coordinates -> distorted (identity for a pinhole).
    Eigen::Vector2d distort(const Eigen::Vector2d& undistorted) const;
    // Distorted -> undistorted, inverting distort() by Newton iteration; nullopt where it
    // does not converge (outside the model's valid domain).
    std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& distorted) const;
};

// A photo's frame, undistorted, in the pixels of the pinhole camera with the photo's own
// focal lengths and principal point (`photo`): `inner` is the box every pixel of which sees
// into the photo (each edge at the innermost point of the photo's edge, undistorted: exact
// for radial models, whose undistorted edges bow one way), `outer` the box that holds all of
// the photo. Found from every pixel of the photo's border; nothing where one of them is
// outside the model's domain.
struct LensFrame {
    Eigen::AlignedBox2d inner, outer;
};
std::optional<LensFrame> undistortedFrame(const Lens& lens, const Intrinsics& photo);

}  // namespace tessera::ibr
