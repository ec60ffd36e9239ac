#include "render/canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "render/internal_temp_output.hpp"

namespace granpipe::render {

ImageFormat image_format_for(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext.empty() || ext == ".png") return ImageFormat::png;
    if (ext == ".svg") return ImageFormat::svg;
    if (ext == ".pdf") return ImageFormat::pdf;
    throw InputError(fmt::format("figure {}: unknown extension '{}'; use .png, .svg or .pdf",
                                 path.string(), ext));
}

Canvas::Canvas(std::filesystem::path path, double width_pt, double height_pt,
               double png_pixels_per_point)
    : path_(std::move(path)),
      width_pt_(width_pt),
      height_pt_(height_pt),
      format_(image_format_for(path_)) {
    if (!(width_pt > 0.0 && height_pt > 0.0 && png_pixels_per_point > 0.0)) {
        throw std::invalid_argument("Canvas: sizes and pixels per point must be positive");
    }
    output_ = std::make_unique<internal::TempOutput>(path_);
    const std::string temp = output_->temp_path().string();
    switch (format_) {
        case ImageFormat::png: {
            const int w = static_cast<int>(std::lround(width_pt * png_pixels_per_point));
            const int h = static_cast<int>(std::lround(height_pt * png_pixels_per_point));
            surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
            break;
        }
        case ImageFormat::svg:
            surface_ = cairo_svg_surface_create(temp.c_str(), width_pt, height_pt);
            break;
        case ImageFormat::pdf:
            surface_ = cairo_pdf_surface_create(temp.c_str(), width_pt, height_pt);
            break;
    }
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
        const std::string why = cairo_status_to_string(cairo_surface_status(surface_));
        cairo_surface_destroy(surface_);
        throw std::runtime_error(fmt::format("cannot create {}: {}", path_.string(), why));
    }
    context_ = cairo_create(surface_);
    if (format_ == ImageFormat::png) {
        cairo_scale(context_, png_pixels_per_point, png_pixels_per_point);
    }
    clear_white();
}

Canvas::~Canvas() {
    if (context_ != nullptr) cairo_destroy(context_);
    if (surface_ != nullptr) {
        cairo_surface_finish(surface_);
        cairo_surface_destroy(surface_);
    }
}

void Canvas::clear_white() {
    cairo_save(context_);
    cairo_set_source_rgb(context_, 1.0, 1.0, 1.0);
    cairo_paint(context_);
    cairo_restore(context_);
}

void Canvas::finish() {
    if (finished_) return;
    const std::string temp = output_->temp_path().string();
    cairo_status_t status = cairo_status(context_);
    if (status == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(surface_);
        if (format_ == ImageFormat::png) {
            status = cairo_surface_write_to_png(surface_, temp.c_str());
        } else {
            cairo_show_page(context_);
            cairo_surface_finish(surface_);
            status = cairo_surface_status(surface_);
        }
    }
    if (status != CAIRO_STATUS_SUCCESS) {
        throw std::runtime_error(
            fmt::format("cannot write {}: {}", path_.string(), cairo_status_to_string(status)));
    }
    output_->commit();
    finished_ = true;
}

}  // namespace granpipe::render
