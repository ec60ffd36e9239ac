# One run from scenario to run directory (samplers, checkpoints, progress, signals,
# figures, post-run analysis). Without figures (GRANPIPE_BUILD_RENDER=OFF) the files that
# draw give way to figures_unavailable.cpp, whose functions say so (exit 3).
set(drawing figures.cpp analysis_figures.cpp twin_figures.cpp)
if(GRANPIPE_BUILD_RENDER)
  granpipe_layer(run EXCLUDE figures_unavailable.cpp)
else()
  granpipe_layer(run EXCLUDE ${drawing})
endif()
target_link_libraries(granpipe_run PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
