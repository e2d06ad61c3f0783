// Tests of tools/report/rao_plot: two panels, the natural frequency marked, phase wraps broken.
#include "tools/report/rao_plot.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/tools/report/test_files.hpp"

using namespace ctvsim::report;

TEST_CASE("RAO figure: amplitude over phase, natural frequency as a dashed marker on both") {
  const RaoCurve heave{"heading 0 deg", {0.5, 1.0, 1.5, 2.0}, {1.0, 1.4, 2.5, 0.8}, {-10.0, -60.0, -170.0, 175.0}};
  const LineFigure figure = rao_figure("Heave RAO", "|X3|/A [m/m]", {heave}, 1.6);
  REQUIRE(figure.panels.size() == 2);
  CHECK(figure.panels[0].y_label == "|X3|/A [m/m]");
  REQUIRE(figure.panels[0].x_markers.size() == 1);
  CHECK(figure.panels[0].x_markers[0].x == 1.6);
  CHECK(figure.panels[1].x_markers.size() == 1);
  // -170 -> 175 deg is a wrap, not a swing: a NaN point breaks the line there.
  const LineSeries& phase = figure.panels[1].series[0];
  REQUIRE(phase.y.size() == 5);
  CHECK(std::isnan(phase.y[3]));
  CHECK(phase.y[4] == 175.0);
  CHECK(*figure.panels[1].y_tick_step == 90.0);

  const testing::ScratchDir dir;
  write_rao_plot("Heave RAO", "|X3|/A [m/m]", {heave}, 1.6, dir.path() / "rao");
  const testing::PngImage png(dir.path() / "rao.png");
  CHECK(png.height() == static_cast<int>(line_figure_height(figure)));
  CHECK(png.find(series_colour(0), 0.08).count > 100);
  CHECK(testing::is_svg(dir.path() / "rao.svg"));
}

TEST_CASE("RAO figure without a natural frequency has no marker") {
  const LineFigure figure = rao_figure("Pitch RAO", "deg/m", {}, std::nullopt);
  CHECK(figure.panels[0].x_markers.empty());
}

TEST_CASE("the database's missing frequency bands: gaps wider than twice the median spacing") {
  const std::vector<double> even{0.5, 0.6, 0.7, 0.8, 0.9};
  CHECK(missing_frequency_bands(even).empty());
  const std::vector<double> gapped{0.5, 0.6, 0.7, 1.2, 1.3, 1.4, 1.65};
  const std::vector<XBand> bands = missing_frequency_bands(gapped);
  REQUIRE(bands.size() == 2);
  CHECK(bands[0].from == 0.7);
  CHECK(bands[0].to == 1.2);
  CHECK(bands[1].from == 1.4);  // 0.25 > 2 x 0.1
  const LineFigure figure = rao_figure("t", "heave [m/m]", {{"h", gapped, {1, 1, 1, 1, 1, 1, 1}, {0, 0, 0, 0, 0, 0, 0}}}, std::nullopt);
  REQUIRE(figure.panels.size() == 2);
  CHECK(figure.panels[0].x_bands.size() == 2);
  CHECK(figure.panels[1].x_bands.size() == 2);
  // The amplitude line breaks across each gap instead of bridging it.
  const auto& y = figure.panels[0].series[0].y;
  CHECK(std::count_if(y.begin(), y.end(), [](double v) { return std::isnan(v); }) == 2);
}

TEST_CASE("phase masked where the amplitude is below 1% of the figure's largest, one legend for both panels") {
  const RaoCurve beam{"beam", {1.0, 2.0, 3.0}, {2.0, 0.5, 0.01}, {10.0, 20.0, 30.0}};
  const RaoCurve head{"head", {1.0, 2.0, 3.0}, {0.001, 0.002, 0.001}, {-170.0, 170.0, -170.0}};
  const std::vector<double> shown = masked_phase_deg(beam, 2.0);
  CHECK(shown[0] == 10.0);
  CHECK(shown[1] == 20.0);
  CHECK(std::isnan(shown[2]));  // 0.01 < 0.01 x 2
  const LineFigure figure = rao_figure("t", "roll [deg/m]", {beam, head}, 2.0);
  CHECK(figure.shared_legend);
  const auto& head_phase = figure.panels[1].series[1].y;
  CHECK(std::all_of(head_phase.begin(), head_phase.end(), [](double v) { return std::isnan(v); }));
  CHECK(figure.panels[1].x_max == 3.0);  // the phase panel keeps the amplitude's frequency range
  CHECK(figure.panels[0].x_max == 3.0);
  const std::vector<LegendEntry> legend = shared_legend_entries(figure);
  REQUIRE(legend.size() == 2);  // each heading once, though both panels draw it
  CHECK(legend[0].label == "beam");
  CHECK(legend[1].label == "head");
  CHECK(kPhaseMaskFraction == 0.01);
}
