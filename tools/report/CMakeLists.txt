# tools/report: statistics per (sea state, heading, criterion), text formats, plots and the HTML page.
# fontconfig (cairo's font back end; libfontconfig-dev comes with libcairo2-dev) to release its caches.
pkg_check_modules(FONTCONFIG QUIET IMPORTED_TARGET fontconfig)
ctvsim_require(FONTCONFIG_FOUND "fontconfig" libfontconfig-dev)
add_library(ctvsim_report STATIC
  statistics.cpp
  criteria_catalogue.cpp
  case_summary.cpp
  labels.cpp
  report_json.cpp
  report_text.cpp
  plot_canvas.cpp
  line_plot.cpp
  p_plot.cpp
  campaign_plots.cpp
  time_series_plot.cpp
  slip_events_plot.cpp
  rao_plot.cpp
  operability.cpp
  html_page.cpp
  series_choice.cpp
  report_warnings.cpp
  campaign_inputs.cpp
  results_fingerprint.cpp
  report_site.cpp
  store_source.cpp)
target_link_libraries(ctvsim_report PUBLIC ctvsim_scheduler ctvsim_store ctvsim_campaign ctvsim_criteria Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt PkgConfig::CAIRO PkgConfig::FONTCONFIG)
