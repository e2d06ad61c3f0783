# Tests of tools/report (report_site_test opens index.html in headless Chromium: Debian package chromium).
ctvsim_add_doctest(test_report
  SOURCES statistics_test.cpp case_summary_test.cpp report_json_test.cpp report_text_test.cpp
          plot_canvas_test.cpp line_plot_test.cpp p_plot_test.cpp rao_plot_test.cpp operability_test.cpp
          campaign_plots_test.cpp time_series_plot_test.cpp html_page_test.cpp report_site_test.cpp
          store_source_test.cpp series_choice_test.cpp report_warnings_test.cpp
          campaign_inputs_test.cpp
  LIBS ctvsim_report
  TIMEOUT 300)
