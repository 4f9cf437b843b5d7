// Plasma-cloud diameters measured from video frames (PNG or JPEG, decoded by libpng and
// libjpeg-turbo, Qt-free), and the frame generator the tests and `plasma run --frames`
// use (a synthetic camera of the simulated cloud).
//
// Measurement of one frame: background = median of the border pixels, peak = maximum of
// the 3×3-smoothed image; the cloud is the largest 4-connected region of the smoothed
// image above background + threshold · (peak − background); its edge is located to a
// fraction of a pixel by linear interpolation between each edge pixel and its outside
// neighbour; the maximum and minimum diameters are the largest and smallest caliper
// (Feret) widths of those edge points over 360 directions. A frame without a cloud
// (contrast below 2 % of full scale) has diameter 0.
#pragma once

#include "common/progress.h"
#include "plasma/series.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace verstak::plasma {

/// A grey image, values 0…1, row-major.
struct GrayImage
{
    int width = 0, height = 0;
    std::vector<float> pixels;
    float at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

/// Largest frame decoded (pixels), so a hostile header cannot ask for gigabytes.
inline constexpr std::uint64_t kMaxFramePixels = 40'000'000;

/// Decode PNG or JPEG bytes (by their signature) to grey. Throws InputError naming `name`.
GrayImage decodeImage(const std::string& bytes, const std::string& name);
/// 8-bit grey PNG / JPEG (quality 1…100) of an image (the generator's output).
std::string encodePng(const GrayImage& image);
std::string encodeJpeg(const GrayImage& image, int quality);

struct CloudMeasurement
{
    bool found = false;
    double max_px = 0, min_px = 0;   ///< Feret diameters
    double area_px = 0;
    double cx = 0, cy = 0;           ///< centroid
    double background = 0, peak = 0, level = 0;
};
CloudMeasurement measureCloud(const GrayImage& image, double threshold);

/// The frames of `folder` (*.png, *.jpg, *.jpeg in natural name order: frame9 before
/// frame10), measured at `mm_per_px`; frame i is at time i / frames_per_s.
DiameterSeries measureFrames(const std::string& folder, double mm_per_px, double threshold, double framesPerSecond,
                             Progress& progress, std::string* note = nullptr);
/// The frame files of a folder in the order measureFrames takes them. Throws InputError.
std::vector<std::string> frameFiles(const std::string& folder);

/// The synthetic camera: an elliptical cloud (diameters, orientation, centre in pixels)
/// whose edge is blurred by a Gaussian of `blur_px` (half of the peak lies on the ellipse),
/// on a background, with Gaussian pixel noise; values 0…1.
struct CloudSpec
{
    double max_px = 40, min_px = 28;
    double angle_rad = 0.0;
    double cx = 80, cy = 60;
    double blur_px = 1.5;
    double background = 0.08, peak = 0.85, noise = 0.01;
};
GrayImage renderCloud(int width, int height, const CloudSpec& spec, std::mt19937_64& rng);

/// The synthetic camera of `plasma run --frames`: 160 × 120 px at this scale, JPEG frames
/// (as a video camera's MJPEG stream gives them).
inline constexpr double kSyntheticCameraMmPerPx = 0.3;
inline constexpr int kSyntheticCameraJpegQuality = 90;

/// Frames of a diameter series (mm, at `mm_per_px`) written as PNG files frame_000000.png…
/// (or JPEG frame_000000.jpg… of `jpegQuality` 1…100) into `folder` (created); returns how many.
std::size_t writeCloudFrames(const DiameterSeries& diameters, const std::string& folder, double mm_per_px, int width, int height,
                             unsigned seed, int jpegQuality = 0);

} // namespace verstak::plasma
