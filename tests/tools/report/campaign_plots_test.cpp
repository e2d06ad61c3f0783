// Tests of tools/report/campaign_plots: one P-plot and one convergence plot per sea state.
#include "tools/report/campaign_plots.hpp"

#include <doctest/doctest.h>

#include "tests/tools/report/sample_input.hpp"
#include "tests/tools/report/test_files.hpp"
#include "tools/report/line_plot.hpp"

using namespace ctvsim::report;

TEST_CASE("P-plots: one file per sea state with the four criteria side by side") {
  const ReportInput input = testing::sample_input();
  const testing::ScratchDir dir;
  const std::vector<PlotFile> files = write_p_plots(summarise_report(input), dir.path());
  REQUIRE(files.size() == 2);
  CHECK(files[0].stem == "p_plot_sea_state_0");
  CHECK(files[1].stem == "p_plot_sea_state_1");
  CHECK(files[1].title == "P-plots, Sea state 1: Hs 1.75 m, Tp 11.3 s");
  const testing::PngImage png(dir.path() / "p_plot_sea_state_0.png");
  CHECK(png.width() == 4 * 380);
  CHECK(png.find(colours::kRed, 0.1).count > 50);  // min-max segments, short on axes that reach the limits
  CHECK(testing::is_svg(dir.path() / "p_plot_sea_state_1.svg"));
}

TEST_CASE("convergence plots: one file per sea state, a line per heading in each of eight panels") {
  const ReportInput input = testing::sample_input();
  const testing::ScratchDir dir;
  const std::vector<PlotFile> files = write_convergence_plots(input, dir.path());
  REQUIRE(files.size() == 2);
  CHECK(files[0].stem == "convergence_sea_state_0");
  const testing::PngImage png(dir.path() / "convergence_sea_state_0.png");
  CHECK(png.width() == 1000);
  // Three headings: the first three palette colours are all drawn.
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(png.find(series_colour(i), 0.08).count > 100);
  }
  CHECK(png.find(series_colour(3), 0.02).count < 20);
}

TEST_CASE("P-plot panels in the paper's order, every heading a spoke, gamma and spreading in the title") {
  ReportInput input = testing::sample_input();
  // The sample's sea states: gamma 3.3 (the default), long-crested.
  std::erase_if(input.runs, [](const ReportRun& r) { return r.case_id == 1; });  // heading 45 of sea state 0 not run
  const ReportSummary summary = summarise_report(input);
  const std::vector<PolarPanel> panels = p_plot_panels(summary, 0);
  REQUIRE(panels.size() == 4);
  CHECK(panels[0].title == "Friction Gamma_f [%]");
  CHECK(panels[1].title == "Lateral Gamma_l [%]");
  CHECK(panels[2].title == "Roll RMS Gamma_r [deg]");
  CHECK(panels[3].title == "Friction, Carbon Trust form [%]");
  CHECK(panels[0].heading_deg == std::vector<double>{0.0, 45.0, 90.0});  // the heading not run keeps its spoke
  CHECK(panels[0].stats[1].n == 0);
  CHECK(panels[1].limit == summary.cases[0].criteria[3].limit);
  ReportSummary spread = summary;
  for (CaseSummary& c : spread.cases) {
    c.case_info.sea_state.spreading_s = 10.0;
  }
  CHECK(p_plot_title(spread, 1) == "Sea state 1: Hs 1.75 m, Tp 11.3 s, gamma 3.3, spreading s = 10; 6 runs per heading");
  CHECK(p_plot_title(summary, 0).find("long-crested") != std::string::npos);
  CHECK(p_plot_title(summary, 0).find("; 0 to 6 runs per heading") != std::string::npos);  // heading 45 not run
}
