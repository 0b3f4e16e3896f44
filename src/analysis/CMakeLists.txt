# analysis: host-only mixing analysis of body-frame particle snapshots
# (Lacey / RSD indices, mixing-rate fit, time-series and rates files, plots,
# pattern pictures). Reads nothing of the engine; reads and writes files only
# through io/ (CSV tables, PNG pictures, atomic writes).
set(analysis_sources
  axis_frame.cpp
  cell_statistics.cpp
  mixing_indices.cpp
  mixing_rate.cpp
  time_series.cpp
  drive_series.cpp
  pattern_picture.cpp
  section_outline.cpp
  pattern_figure.cpp
  gnuplot_runner.cpp
  plots.cpp)
target_sources(tumble_host PRIVATE ${analysis_sources})
tumble_host_only(${analysis_sources})
