// Tests of tools/report/time_series_plot: the paper's Figure 7 lines, shaded slips, bad input.
#include "tools/report/time_series_plot.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

#include "tests/tools/report/sample_series.hpp"
#include "tests/tools/report/test_files.hpp"
#include "tools/report/plot_canvas.hpp"

using namespace ctvsim::report;
namespace engine = ctvsim::engine;

TEST_CASE("contact height in blue, elevation in orange, slips shaded") {
  const testing::ScratchDir dir;
  const PlotFile file = write_time_series_plot(testing::sample_series(), "seed 3", dir.path(), "series");
  CHECK(file.stem == "series");
  CHECK(file.title == "Time series, seed 3");
  const testing::PngImage png(dir.path() / "series.png");
  CHECK(png.width() == 1200);
  const auto blue = png.find(colours::kBlue, 0.08);
  const auto orange = png.find(colours::kOrange, 0.08);
  CHECK(blue.count > 300);
  CHECK(orange.count > 300);
  // Two slips of 2 s and 1 s out of 60 s: two shaded stripes in each of the two panels.
  const Rgb shade{0.84 * 0.22 + 0.78, 0.15 * 0.22 + 0.78, 0.16 * 0.22 + 0.78};
  const auto stripes = png.find(shade, 0.03);
  CHECK(stripes.count > 1000);
  CHECK(stripes.x_max - stripes.x_min > 400);
}

TEST_CASE("a series with channels of different lengths is refused") {
  engine::TimeSeries broken = testing::sample_series();
  broken.z_contact_W_m.pop_back();
  const testing::ScratchDir dir;
  CHECK_THROWS_WITH_AS(write_time_series_plot(broken, "x", dir.path(), "x"), doctest::Contains("differ in length"),
                       std::invalid_argument);
  CHECK_THROWS_AS(write_time_series_plot(engine::TimeSeries{}, "x", dir.path(), "x"), std::invalid_argument);
}

TEST_CASE("the time-series axes name their quantities and one legend lists every curve and the shading") {
  const LineFigure figure = time_series_figure(testing::sample_series(), "seed 3");
  REQUIRE(figure.panels.size() == 2);
  CHECK(figure.panels[0].x_label == "time t [s]");
  CHECK(figure.panels[0].y_label == "z_c, eta_f [m]");
  CHECK(figure.panels[1].y_label == "normal force N [kN]");
  CHECK(figure.panels[1].series[0].y.front() == doctest::Approx(140.0));  // 1.4e5 N in kN
  REQUIRE(figure.shared_legend);
  const std::vector<LegendEntry> legend = shared_legend_entries(figure);
  REQUIRE(legend.size() == 4);
  CHECK(legend[0].label == "fender not stuck (sliding or off the landing)");
  CHECK(legend[0].series == nullptr);  // the shading, as a patch
  CHECK(legend[1].label == "fender contact height z_c");
  CHECK(legend[2].label == "wave elevation eta_f");
  CHECK(legend[3].label == "fender normal force N");
}
