// One output file as a Cairo drawing surface, in points (1/72 inch), y pointing down.
// The format follows the file extension: .png (also when there is none), .svg, .pdf.
// PNG pixels per point is a parameter so that a figure laid out in points keeps its
// proportions (fonts included) at any resolution.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <memory>

namespace granpipe::render {

namespace internal {
class TempOutput;
}

enum class ImageFormat { png, svg, pdf };

/// .png or no extension -> png, .svg -> svg, .pdf -> pdf (case-insensitive);
/// any other extension throws granpipe::InputError naming the accepted ones.
ImageFormat image_format_for(const std::filesystem::path& path);

class Canvas {
  public:
    /// width_pt x height_pt drawing area for `path`; the file appears (atomically)
    /// only on finish().
    Canvas(std::filesystem::path path, double width_pt, double height_pt,
           double png_pixels_per_point = 2.0);
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;
    ~Canvas();

    cairo_t* context() { return context_; }
    double width_pt() const { return width_pt_; }
    double height_pt() const { return height_pt_; }
    ImageFormat format() const { return format_; }

    /// Fills the whole canvas with white (the figures' background).
    void clear_white();

    /// Writes the file under a temporary name and renames it into place.
    void finish();

  private:
    std::filesystem::path path_;
    double width_pt_;
    double height_pt_;
    ImageFormat format_;
    std::unique_ptr<internal::TempOutput> output_;
    cairo_surface_t* surface_ = nullptr;
    cairo_t* context_ = nullptr;
    bool finished_ = false;
};

}  // namespace granpipe::render
