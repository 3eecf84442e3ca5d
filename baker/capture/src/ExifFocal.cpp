#include "ExifFocal.h"

#include <libexif/exif-data.h>

#include <algorithm>
#include <memory>

namespace tessera::capture {

namespace {

struct ExifDataDeleter {
    void operator()(ExifData* d) const { exif_data_unref(d); }
};

ExifEntry* findEntry(ExifData* data, ExifTag tag) {
    for (ExifIfd ifd : {EXIF_IFD_EXIF, EXIF_IFD_0})
        if (ExifEntry* e = exif_content_get_entry(data->ifd[ifd], tag)) return e;
    return nullptr;
}

std::optional<double> rationalValue(ExifData* data, ExifTag tag) {
    ExifEntry* e = findEntry(data, tag);
    if (!e || e->format != EXIF_FORMAT_RATIONAL || e->components < 1) return std::nullopt;
    const ExifRational r = exif_get_rational(e->data, exif_data_get_byte_order(data));
    if (r.denominator == 0 || r.numerator == 0) return std::nullopt;
    return static_cast<double>(r.numerator) / r.denominator;
}

std::optional<long> integerValue(ExifData* data, ExifTag tag) {
    ExifEntry* e = findEntry(data, tag);
    if (!e || e->components < 1) return std::nullopt;
    const ExifByteOrder order = exif_data_get_byte_order(data);
    if (e->format == EXIF_FORMAT_SHORT) return exif_get_short(e->data, order);
    if (e->format == EXIF_FORMAT_LONG) return static_cast<long>(exif_get_long(e->data, order));
    return std::nullopt;
}

}  // namespace

std::optional<double> exifFocalPixels(const std::filesystem::path& photo, int width, int height) {
    std::unique_ptr<ExifData, ExifDataDeleter> data(exif_data_new_from_file(photo.c_str()));
    if (!data) return std::nullopt;
    const double longSide = std::max(width, height);
    if (auto f35 = integerValue(data.get(), EXIF_TAG_FOCAL_LENGTH_IN_35MM_FILM); f35 && *f35 > 0)
        return static_cast<double>(*f35) / 36.0 * longSide;  // 35 mm film is 36 mm wide
    auto focalMm = rationalValue(data.get(), EXIF_TAG_FOCAL_LENGTH);
    auto planeRes = rationalValue(data.get(), EXIF_TAG_FOCAL_PLANE_X_RESOLUTION);
    auto exifWidth = integerValue(data.get(), EXIF_TAG_PIXEL_X_DIMENSION);
    if (!focalMm || !planeRes || !exifWidth || *exifWidth <= 0) return std::nullopt;
    const long unit = integerValue(data.get(), EXIF_TAG_FOCAL_PLANE_RESOLUTION_UNIT).value_or(2);
    const double mmPerUnit = unit == 3 ? 10.0 : unit == 4 ? 1.0 : 25.4;  // cm, mm, inch
    const double pixelsPerMm = *planeRes / mmPerUnit;
    // The resolution refers to the sensor at the EXIF width; rescale to the used width.
    return *focalMm * pixelsPerMm * (static_cast<double>(width) / static_cast<double>(*exifWidth));
}

}  // namespace tessera::capture
