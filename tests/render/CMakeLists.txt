# Render tests read the figures back (PNG pixels, magic bytes), one executable per figure.
foreach(concept spacetime_diagram pipe_snapshot energy_history_plot output_format pipe_movie
        analysis_plots regime_map)
  granpipe_test(test_render_${concept}
    SOURCES ${concept}_test.cpp
    LIBS granpipe_render PkgConfig::CAIRO
    LABELS unit)
endforeach()
# The data the run layer draws the analysis figures from (analysis.json -> charts).
granpipe_test(test_render_analysis_figures
  SOURCES analysis_figures_test.cpp
  LIBS granpipe_run
  LABELS unit)
