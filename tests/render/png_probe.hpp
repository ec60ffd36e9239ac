// Test helper: read a PNG written by render/ and look at its pixels.
#pragma once

#include <cairo.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace granpipe::render::test {

struct Pixel {
    int r = 0, g = 0, b = 0;
    double grey() const { return (r + g + b) / 3.0; }
};

class PngProbe {
  public:
    explicit PngProbe(const std::filesystem::path& path)
        : surface_(cairo_image_surface_create_from_png(path.c_str())) {
        if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(surface_);
            throw std::runtime_error("cannot read PNG " + path.string());
        }
        cairo_surface_flush(surface_);
    }
    ~PngProbe() { cairo_surface_destroy(surface_); }
    PngProbe(const PngProbe&) = delete;
    PngProbe& operator=(const PngProbe&) = delete;

    int width() const { return cairo_image_surface_get_width(surface_); }
    int height() const { return cairo_image_surface_get_height(surface_); }
    Pixel at(int x, int y) const {
        const unsigned char* row =
            cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
        const auto v = *reinterpret_cast<const std::uint32_t*>(row + 4 * x);
        return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff),
                static_cast<int>(v & 0xff)};
    }
    /// How many pixels of the rectangle [x0, x1) x [y0, y1) satisfy `pred`.
    template <class Pred>
    int count_where(int x0, int y0, int x1, int y1, Pred pred) const {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) n += pred(at(x, y)) ? 1 : 0;
        return n;
    }
    /// Mean grey level over a rectangle of pixels.
    double mean_grey(int x0, int y0, int x1, int y1) const {
        double sum = 0.0;
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x, ++n) sum += at(x, y).grey();
        return n > 0 ? sum / n : 0.0;
    }

  private:
    cairo_surface_t* surface_;
};

inline std::filesystem::path scratch_dir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("granpipe-render-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string first_bytes(const std::filesystem::path& p, std::size_t n) {
    std::ifstream in(p, std::ios::binary);
    std::string s(n, '\0');
    in.read(s.data(), static_cast<std::streamsize>(n));
    s.resize(static_cast<std::size_t>(in.gcount()));
    return s;
}

}  // namespace granpipe::render::test
