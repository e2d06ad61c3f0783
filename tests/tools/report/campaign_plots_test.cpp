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
  CHECK(png.find(colours::kRed, 0.1).count > 100);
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
