#include "render/internal_plot_stream.hpp"

#include <cmath>
#include <vector>

namespace granpipe::render::internal {

PlotStream::PlotStream(Canvas& canvas, CanvasBox box, double font_scale)
    : canvas_(canvas), box_(box) {
    cairo_t* cr = canvas_.context();
    cairo_save(cr);
    cairo_translate(cr, box.x, box.y);
    stream_ = std::make_unique<plstream>();
    plstream& pls = *stream_;
    pls.sdev("extcairo");
    pls.spage(72.0, 72.0, static_cast<PLINT>(std::lround(box.width)),
              static_cast<PLINT>(std::lround(box.height)), 0, 0);
    // cmap0: white background, then black and a few distinguishable line colours.
    pls.scol0(kBackground, 255, 255, 255);
    pls.scol0(kBlack, 0, 0, 0);
    pls.scol0(kBlue, 31, 90, 180);
    pls.scol0(kRed, 200, 40, 40);
    pls.scol0(kGrey, 110, 110, 110);
    pls.scol0(kGreen, 20, 130, 60);
    pls.scol0(kLightGrey, 200, 200, 200);
    pls.init();
    pls.cmd(PLESC_DEVINIT, cr);
    pls.schr(0.0, font_scale);
    pls.col0(kBlack);
    pls.adv(0);
}

PlotStream::~PlotStream() {
    stream_.reset();  // plend1: flushes the stream; the context stays ours
    cairo_restore(canvas_.context());
}

PlotStream::Viewport PlotStream::viewport_of(CanvasBox region) const {
    const double x0 = (region.x - box_.x) / box_.width;
    const double x1 = (region.x + region.width - box_.x) / box_.width;
    // PLplot's y points up from the bottom of the box.
    const double y1 = 1.0 - (region.y - box_.y) / box_.height;
    const double y0 = 1.0 - (region.y + region.height - box_.y) / box_.height;
    return {x0, x1, y0, y1};
}

void PlotStream::use_colour_map(const ColourMap& map) {
    const std::size_t n = map.anchors.size();
    std::vector<PLFLT> pos(n), r(n), g(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        pos[i] = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
        r[i] = map.anchors[i].r;
        g[i] = map.anchors[i].g;
        b[i] = map.anchors[i].b;
    }
    stream_->scmap1n(256);
    stream_->scmap1l(true, static_cast<PLINT>(n), pos.data(), r.data(), g.data(), b.data());
}

std::vector<PLFLT> colour_bar_values(double lo, double hi, int n) {
    std::vector<PLFLT> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (n - 1.0);
    return v;
}

}  // namespace granpipe::render::internal
