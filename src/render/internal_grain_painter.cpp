#include "render/internal_grain_painter.hpp"

#include <cmath>

#include "render/colour_map.hpp"

namespace granpipe::render::internal {

void paint_grains(cairo_t* cr, const ParticleTable& particles, double pipe_length_m,
                  const PipeWindow& w, SpeedScale speed) {
    const double scale = w.box.width / (w.x1 - w.x0);  // points per m (same for y)
    const ColourMap map = speed_colour_map();
    const double span = speed.max_m_s - speed.min_m_s;
    cairo_save(cr);
    cairo_rectangle(cr, w.box.x, w.box.y, w.box.width, w.box.height);
    cairo_clip(cr);
    cairo_set_line_width(cr, std::max(0.3, 0.04 * 0.01 * scale));
    const double images[] = {-pipe_length_m, 0.0, pipe_length_m};
    for (const ParticleRecord& p : particles) {
        for (double shift : images) {
            const double x = p.x + shift;
            if (x + p.radius < w.x0 || x - p.radius > w.x1) continue;
            const double cx = w.box.x + (x - w.x0) * scale;
            const double cy = w.box.y + w.box.height - (p.y - w.y0) * scale;
            const double r = p.radius * scale;
            cairo_new_path(cr);
            cairo_arc(cr, cx, cy, r, 0.0, 2.0 * M_PI);
            if (p.fixed) {
                cairo_set_source_rgb(cr, 0.62, 0.62, 0.62);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
                cairo_stroke(cr);
                continue;
            }
            const Rgb c = map.at(span > 0.0 ? (p.vx - speed.min_m_s) / span : 0.5);
            cairo_set_source_rgb(cr, c.r, c.g, c.b);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
            cairo_stroke(cr);
            // Radial line at the rotation angle; y is up on paper, so the canvas
            // y component flips sign.
            const double shade = luminance(c) < 0.45 ? 1.0 : 0.0;
            cairo_set_source_rgb(cr, shade, shade, shade);
            cairo_move_to(cr, cx, cy);
            cairo_line_to(cr, cx + 0.9 * r * std::cos(p.angle), cy - 0.9 * r * std::sin(p.angle));
            cairo_stroke(cr);
        }
    }
    cairo_restore(cr);
}

void paint_gravity_arrow(cairo_t* cr, double x, double y, double length, double font_size) {
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + length - 6.0, y);
    cairo_stroke(cr);
    cairo_move_to(cr, x + length, y);
    cairo_line_to(cr, x + length - 9.0, y - 4.0);
    cairo_line_to(cr, x + length - 9.0, y + 4.0);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_ITALIC, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, font_size);
    cairo_move_to(cr, x + length + 4.0, y + 0.35 * font_size);
    cairo_show_text(cr, "g");
    cairo_restore(cr);
}

}  // namespace granpipe::render::internal
