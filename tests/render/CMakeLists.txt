# Render tests read the figures back (PNG pixels, magic bytes), one executable per figure.
foreach(concept spacetime_diagram pipe_snapshot energy_history_plot output_format pipe_movie
        analysis_plots)
  granpipe_test(test_render_${concept}
    SOURCES ${concept}_test.cpp
    LIBS granpipe_render PkgConfig::CAIRO
    LABELS unit)
endforeach()
