// Internal to render/: Cairo drawing of grains in a window of the pipe, mapped onto
// a rectangle of the canvas with x to the right and y up (so counter-clockwise
// angles stay counter-clockwise on paper).
#pragma once

#include <cairo.h>

#include "render/internal_plot_stream.hpp"
#include "render/pipe_snapshot.hpp"
#include "state/particle_table.hpp"

namespace granpipe::render::internal {

/// World window [x0, x1] x [y0, y1] (m) shown in the canvas rectangle `box` (points).
struct PipeWindow {
    double x0, x1, y0, y1;
    CanvasBox box;
};

/// Draws the grains overlapping the window, periodic images along x (period L)
/// included, clipped to the box.
void paint_grains(cairo_t* cr, const ParticleTable& particles, double pipe_length_m,
                  const PipeWindow& window, SpeedScale speed);

/// A labelled arrow "g" pointing in +x, starting at (x, y) in canvas points.
void paint_gravity_arrow(cairo_t* cr, double x, double y, double length, double font_size);

}  // namespace granpipe::render::internal
