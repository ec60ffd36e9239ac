// Internal to render/: a PLplot stream drawing through the "extcairo" device into a
// rectangle of a Canvas, with the project's palette and fonts. PLplot then owns the
// axes, ticks, labels, legends and colour bars; everything else is plain Cairo.
#pragma once

#include <plplot/plstream.h>

#include <memory>
#include <vector>

#include "render/canvas.hpp"
#include "render/colour_map.hpp"

namespace granpipe::render::internal {

/// A rectangle on the canvas in points, origin top left.
struct CanvasBox {
    double x = 0.0;
    double y = 0.0;
    double width = 0.0;
    double height = 0.0;
};

/// cmap0 indices set by PlotStream.
enum PlotColour : int {
    kBackground = 0,
    kBlack = 1,
    kBlue = 2,
    kRed = 3,
    kGrey = 4,
    kGreen = 5,
    kLightGrey = 6,
};

class PlotStream {
  public:
    /// The PLplot page covers `box`; one PLplot length unit is one point, so
    /// normalised viewport coordinates map onto `box` with y pointing up.
    /// font_scale multiplies PLplot's default character height.
    PlotStream(Canvas& canvas, CanvasBox box, double font_scale = 1.0);
    PlotStream(const PlotStream&) = delete;
    PlotStream& operator=(const PlotStream&) = delete;
    ~PlotStream();

    plstream& operator*() { return *stream_; }
    plstream* operator->() { return stream_.get(); }

    /// Normalised viewport coordinates of a canvas rectangle (for plvpor).
    struct Viewport {
        double xmin, xmax, ymin, ymax;
    };
    Viewport viewport_of(CanvasBox region) const;

    /// Loads `map` as PLplot's cmap1 (used by plimage and plcolorbar).
    void use_colour_map(const ColourMap& map);

  private:
    Canvas& canvas_;
    CanvasBox box_;
    std::unique_ptr<plstream> stream_;
};

/// `n` values evenly spaced from lo to hi, for a colour bar drawn as an image
/// (PL_COLORBAR_IMAGE). PLplot's gradient bars (PL_COLORBAR_GRADIENT) leave a Cairo pattern
/// allocated for every bar in SVG and PDF output.
std::vector<PLFLT> colour_bar_values(double lo, double hi, int n = 256);

}  // namespace granpipe::render::internal
