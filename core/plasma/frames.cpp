#include "plasma/frames.h"

#include "common/error.h"
#include "common/text.h"
#include "io/files.h"

#include <png.h>

#include <cstdio> // jpeglib.h needs FILE
#include <jpeglib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace verstak::plasma {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kDirections = 360; // caliper directions over 180°
constexpr std::size_t kMaxFrames = 500'000;

void requireSize(std::uint64_t width, std::uint64_t height, const std::string& name)
{
    if (width == 0 || height == 0 || width * height > kMaxFramePixels)
        throw InputError(name, "an image of " + std::to_string(width) + " × " + std::to_string(height) + " pixels (expected 1…" +
                                   std::to_string(kMaxFramePixels) + " pixels)");
}

GrayImage decodePng(const std::string& bytes, const std::string& name)
{
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
        throw InputError(name, std::string("not a readable PNG image: ") + image.message);
    try {
        requireSize(image.width, image.height, name);
    } catch (...) {
        png_image_free(&image);
        throw;
    }
    image.format = PNG_FORMAT_GRAY;
    std::vector<png_byte> buffer(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr))
        throw InputError(name, std::string("the PNG image is damaged: ") + image.message);
    GrayImage out{int(image.width), int(image.height), std::vector<float>(buffer.size())};
    for (std::size_t i = 0; i < buffer.size(); ++i)
        out.pixels[i] = float(buffer[i]) / 255.0f;
    return out;
}

struct JpegError
{
    jpeg_error_mgr manager;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpegFail(j_common_ptr info)
{
    auto* error = reinterpret_cast<JpegError*>(info->err);
    (*info->err->format_message)(info, error->message);
    std::longjmp(error->jump, 1);
}

void jpegQuiet(j_common_ptr) {}

GrayImage decodeJpeg(const std::string& bytes, const std::string& name)
{
    // Everything a longjmp may cross is created before setjmp (no destructor is skipped).
    jpeg_decompress_struct info;
    JpegError error;
    std::vector<float> pixels;
    std::vector<JSAMPLE> row;
    int width = 0, height = 0;
    info.err = jpeg_std_error(&error.manager);
    error.manager.error_exit = jpegFail;
    error.manager.output_message = jpegQuiet;
    error.message[0] = '\0';
    if (setjmp(error.jump)) {
        jpeg_destroy_decompress(&info);
        const std::string message = error.message;
        if (message == "size")
            throw InputError(name, "an image of " + std::to_string(width) + " × " + std::to_string(height) + " pixels (expected 1…" +
                                       std::to_string(kMaxFramePixels) + " pixels)");
        throw InputError(name, "not a readable JPEG image: " + message);
    }
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    width = int(info.image_width);
    height = int(info.image_height);
    if (width == 0 || height == 0 || std::uint64_t(width) * std::uint64_t(height) > kMaxFramePixels) {
        std::strcpy(error.message, "size");
        std::longjmp(error.jump, 1);
    }
    info.out_color_space = JCS_GRAYSCALE;
    jpeg_start_decompress(&info);
    pixels.resize(std::size_t(width) * std::size_t(height));
    row.resize(std::size_t(info.output_width) * std::size_t(info.output_components));
    while (info.output_scanline < info.output_height) {
        JSAMPROW rows[1] = {row.data()};
        const JDIMENSION y = info.output_scanline;
        if (jpeg_read_scanlines(&info, rows, 1) != 1)
            break;
        for (int x = 0; x < width; ++x)
            pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] = float(row[std::size_t(x)]) / 255.0f;
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    return GrayImage{width, height, std::move(pixels)};
}

std::vector<unsigned char> toBytes(const GrayImage& image)
{
    std::vector<unsigned char> bytes(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f));
    return bytes;
}

/// Natural order: runs of digits compare as numbers (frame9 < frame10).
bool naturalLess(const std::string& a, const std::string& b)
{
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
            std::size_t ie = i, je = j;
            while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])))
                ++ie;
            while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])))
                ++je;
            std::string_view da(a.data() + i, ie - i), db(b.data() + j, je - j);
            while (da.size() > 1 && da.front() == '0')
                da.remove_prefix(1);
            while (db.size() > 1 && db.front() == '0')
                db.remove_prefix(1);
            if (da.size() != db.size())
                return da.size() < db.size();
            if (da != db)
                return da < db;
            i = ie;
            j = je;
        } else {
            if (a[i] != b[j])
                return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

} // namespace

GrayImage decodeImage(const std::string& bytes, const std::string& name)
{
    static const unsigned char pngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), pngSignature, 8) == 0)
        return decodePng(bytes, name);
    if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xff && static_cast<unsigned char>(bytes[1]) == 0xd8 &&
        static_cast<unsigned char>(bytes[2]) == 0xff)
        return decodeJpeg(bytes, name);
    throw InputError(name, "not a PNG or JPEG image (unknown signature)");
}

std::string encodePng(const GrayImage& image)
{
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(image.width);
    png.height = png_uint_32(image.height);
    png.format = PNG_FORMAT_GRAY;
    const std::vector<unsigned char> bytes = toBytes(image);
    png_alloc_size_t size = 0;
    if (!png_image_write_to_memory(&png, nullptr, &size, 0, bytes.data(), 0, nullptr))
        throw std::runtime_error(std::string("PNG encoding failed: ") + png.message);
    std::string out(size, '\0');
    if (!png_image_write_to_memory(&png, out.data(), &size, 0, bytes.data(), 0, nullptr))
        throw std::runtime_error(std::string("PNG encoding failed: ") + png.message);
    out.resize(size);
    return out;
}

std::string encodeJpeg(const GrayImage& image, int quality)
{
    jpeg_compress_struct info;
    jpeg_error_mgr error;
    info.err = jpeg_std_error(&error);
    jpeg_create_compress(&info);
    unsigned char* memory = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&info, &memory, &size);
    info.image_width = JDIMENSION(image.width);
    info.image_height = JDIMENSION(image.height);
    info.input_components = 1;
    info.in_color_space = JCS_GRAYSCALE;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, std::clamp(quality, 1, 100), TRUE);
    jpeg_start_compress(&info, TRUE);
    std::vector<unsigned char> bytes = toBytes(image);
    while (info.next_scanline < info.image_height) {
        JSAMPROW row[1] = {bytes.data() + std::size_t(info.next_scanline) * std::size_t(image.width)};
        jpeg_write_scanlines(&info, row, 1);
    }
    jpeg_finish_compress(&info);
    std::string out(reinterpret_cast<const char*>(memory), size);
    jpeg_destroy_compress(&info);
    std::free(memory);
    return out;
}

CloudMeasurement measureCloud(const GrayImage& image, double threshold)
{
    CloudMeasurement m;
    const int w = image.width, h = image.height;
    if (w < 3 || h < 3)
        return m;
    // 3×3 box smoothing (edges: the pixels that exist).
    std::vector<float> smooth(image.pixels.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float sum = 0;
            int n = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && yy >= 0 && xx < w && yy < h) {
                        sum += image.at(xx, yy);
                        ++n;
                    }
                }
            smooth[std::size_t(y) * std::size_t(w) + std::size_t(x)] = sum / float(n);
        }
    std::vector<float> border;
    for (int x = 0; x < w; ++x) {
        border.push_back(image.at(x, 0));
        border.push_back(image.at(x, h - 1));
    }
    for (int y = 1; y + 1 < h; ++y) {
        border.push_back(image.at(0, y));
        border.push_back(image.at(w - 1, y));
    }
    std::nth_element(border.begin(), border.begin() + std::ptrdiff_t(border.size() / 2), border.end());
    m.background = border[border.size() / 2];
    m.peak = *std::max_element(smooth.begin(), smooth.end());
    if (m.peak - m.background < 0.02)
        return m; // no cloud in this frame
    m.level = m.background + threshold * (m.peak - m.background);
    const auto index = [w](int x, int y) { return std::size_t(y) * std::size_t(w) + std::size_t(x); };
    // Largest 4-connected region above the level.
    std::vector<int> label(smooth.size(), 0);
    std::vector<std::size_t> stack;
    int best = 0, next = 0;
    std::size_t bestSize = 0;
    for (std::size_t start = 0; start < smooth.size(); ++start) {
        if (label[start] || smooth[start] <= m.level)
            continue;
        label[start] = ++next;
        std::size_t size = 0;
        stack.assign(1, start);
        while (!stack.empty()) {
            const std::size_t p = stack.back();
            stack.pop_back();
            ++size;
            const int x = int(p % std::size_t(w)), y = int(p / std::size_t(w));
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k)
                if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < w && ny[k] < h) {
                    const std::size_t q = index(nx[k], ny[k]);
                    if (!label[q] && smooth[q] > m.level) {
                        label[q] = next;
                        stack.push_back(q);
                    }
                }
        }
        if (size > bestSize) {
            bestSize = size;
            best = next;
        }
    }
    // Sub-pixel edge points: between an inside pixel and each outside 4-neighbour, where
    // the smoothed brightness crosses the level.
    std::vector<std::pair<double, double>> edge;
    double sx = 0, sy = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t p = index(x, y);
            if (label[p] != best)
                continue;
            sx += x;
            sy += y;
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) {
                    edge.emplace_back(x + 0.5 * (nx[k] - x), y + 0.5 * (ny[k] - y)); // cut by the frame
                    continue;
                }
                const std::size_t q = index(nx[k], ny[k]);
                if (label[q] == best)
                    continue;
                const double inside = smooth[p], outside = smooth[q];
                const double f = inside > outside ? std::clamp((inside - m.level) / (inside - outside), 0.0, 1.0) : 0.5;
                edge.emplace_back(x + f * (nx[k] - x), y + f * (ny[k] - y));
            }
        }
    m.found = true;
    m.area_px = double(bestSize);
    m.cx = sx / double(bestSize);
    m.cy = sy / double(bestSize);
    m.max_px = 0;
    m.min_px = std::numeric_limits<double>::infinity();
    for (int d = 0; d < kDirections; ++d) {
        const double a = kPi * d / kDirections, c = std::cos(a), s = std::sin(a);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& [x, y] : edge) {
            const double p = x * c + y * s;
            lo = std::min(lo, p);
            hi = std::max(hi, p);
        }
        m.max_px = std::max(m.max_px, hi - lo);
        m.min_px = std::min(m.min_px, hi - lo);
    }
    return m;
}

std::vector<std::string> frameFiles(const std::string& folder)
{
    std::error_code ec;
    const std::string name = toValidUtf8(folder);
    if (!std::filesystem::is_directory(folder, ec))
        throw InputError(name, std::filesystem::exists(folder, ec) ? "not a folder (expected the folder of the frames)"
                                                                  : "no such folder (the frames)");
    std::vector<std::string> files;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        std::string ext = it->path().extension().string();
        for (char& c : ext)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") {
            files.push_back(it->path().filename().string());
            if (files.size() > kMaxFrames)
                throw InputError(name, "more than " + std::to_string(kMaxFrames) + " frames");
        }
    }
    if (ec)
        throw InputError(name, "cannot list the frames: " + ec.message());
    if (files.empty())
        throw InputError(name, "no PNG or JPEG frames in the folder");
    std::sort(files.begin(), files.end(), naturalLess);
    for (std::string& f : files)
        f = (std::filesystem::path(folder) / f).string();
    return files;
}

DiameterSeries measureFrames(const std::string& folder, double mm_per_px, double threshold, double fps, Progress& progress,
                             std::string* note)
{
    const std::vector<std::string> files = frameFiles(folder);
    DiameterSeries s;
    int missing = 0, width = 0, height = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string name = toValidUtf8(files[i]);
        const GrayImage image = decodeImage(readInputFile(files[i], kMaxDataFileBytes, "frame"), name);
        if (i == 0) {
            width = image.width;
            height = image.height;
        } else if (image.width != width || image.height != height)
            throw InputError(name, "a frame of " + std::to_string(image.width) + " × " + std::to_string(image.height) +
                                       " pixels among frames of " + std::to_string(width) + " × " + std::to_string(height));
        const CloudMeasurement m = measureCloud(image, threshold);
        missing += !m.found;
        s.t_s.push_back(double(i) / fps);
        s.max_mm.push_back(m.max_px * mm_per_px);
        s.min_mm.push_back(m.min_px * mm_per_px);
        if (i % 16 == 0)
            progress.report(double(i) / double(files.size()), "measuring the cloud in the frames");
    }
    if (note)
        *note = std::to_string(files.size()) + " frames of " + std::to_string(width) + " × " + std::to_string(height) + " px, " +
                std::to_string(missing) + " without a cloud; threshold " + std::to_string(int(std::lround(threshold * 100))) +
                " % of the peak over the background";
    return s;
}

GrayImage renderCloud(int width, int height, const CloudSpec& c, std::mt19937_64& rng)
{
    GrayImage image{width, height, std::vector<float>(std::size_t(width) * std::size_t(height))};
    std::normal_distribution<double> noise(0.0, 1.0);
    const double a = 0.5 * c.max_px, b = 0.5 * c.min_px;
    const double ca = std::cos(c.angle_rad), sa = std::sin(c.angle_rad);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double v = c.background;
            if (a > 0 && b > 0) {
                // Signed distance to the ellipse, to first order: (F − 1) / |∇F|.
                const double dx = x - c.cx, dy = y - c.cy;
                const double u = dx * ca + dy * sa, w = -dx * sa + dy * ca;
                const double F = std::sqrt(u * u / (a * a) + w * w / (b * b));
                const double grad = F > 0 ? std::sqrt(u * u / (a * a * a * a) + w * w / (b * b * b * b)) / F : 1.0 / b;
                const double distance = (F - 1.0) / grad;
                v += (c.peak - c.background) * 0.5 * std::erfc(distance / (c.blur_px * std::sqrt(2.0)));
            }
            image.pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] = float(std::clamp(v + c.noise * noise(rng), 0.0, 1.0));
        }
    return image;
}

std::size_t writeCloudFrames(const DiameterSeries& d, const std::string& folder, double mm_per_px, int width, int height, unsigned seed,
                             int jpegQuality)
{
    std::filesystem::create_directories(folder);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> wobble(-1.0, 1.0);
    double angle = 0.3;
    for (std::size_t i = 0; i < d.max_mm.size(); ++i) {
        CloudSpec c;
        c.max_px = d.max_mm[i] / mm_per_px;
        c.min_px = (d.min_mm.empty() ? 0.7 * d.max_mm[i] : d.min_mm[i]) / mm_per_px;
        angle += 0.02 * wobble(rng); // the cloud turns slowly
        c.angle_rad = angle;
        c.cx = 0.5 * width + wobble(rng);
        c.cy = 0.5 * height + wobble(rng);
        char file[32];
        std::snprintf(file, sizeof file, jpegQuality > 0 ? "frame_%06zu.jpg" : "frame_%06zu.png", i);
        const std::string path = (std::filesystem::path(folder) / file).string();
        std::ofstream out(path, std::ios::binary);
        const GrayImage frame = renderCloud(width, height, c, rng);
        const std::string bytes = jpegQuality > 0 ? encodeJpeg(frame, jpegQuality) : encodePng(frame);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        if (!out)
            throw std::runtime_error(path + ": cannot write the frame");
    }
    return d.max_mm.size();
}

} // namespace verstak::plasma
