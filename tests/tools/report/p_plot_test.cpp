// Tests of tools/report/p_plot: orientation (0 deg at the top, 90 deg on the right) and symbols.
#include "tools/report/p_plot.hpp"

#include <doctest/doctest.h>

#include <utility>
#include <vector>

#include "tests/tools/report/test_files.hpp"

using namespace ctvsim::report;

namespace {

// One panel with a single heading: mean 2, std 0.5, deciles 1.5 / 2.6, min 1 / max 3.
PolarPanel single_heading_panel(double heading_deg) {
  PolarPanel panel;
  panel.title = "test";
  panel.heading_deg = {heading_deg};
  SampleStatistics s;
  s.n = 10;
  s.mean = 2.0;
  s.std = 0.5;
  s.p10 = 1.5;
  s.p90 = 2.6;
  s.min = 1.0;
  s.max = 3.0;
  panel.stats = {s};
  return panel;
}

}  // namespace

TEST_CASE("head seas are drawn straight up from the centre, beam seas to the right") {
  const testing::ScratchDir dir;
  write_p_plot("head", {single_heading_panel(0.0)}, dir.path() / "head");
  write_p_plot("beam", {single_heading_panel(90.0)}, dir.path() / "beam");
  const testing::PngImage head(dir.path() / "head.png");
  const testing::PngImage beam(dir.path() / "beam.png");
  CHECK(head.width() == static_cast<int>(p_plot_width(1, true)));
  CHECK(head.height() == static_cast<int>(p_plot_height(true)));
  // The red min-max segment: tall and narrow for 0 deg, wide and flat for 90 deg (tolerance for
  // antialiased edges, still far from the orange band and the black bars).
  // The legend's red sample lies in the bottom 40 px: look above it.
  const auto up = head.find(colours::kRed, 0.2, head.height() - 40);
  const auto right = beam.find(colours::kRed, 0.2, beam.height() - 40);
  REQUIRE(up.count > 10);
  REQUIRE(right.count > 10);
  CHECK(up.y_max - up.y_min > 5 * (up.x_max - up.x_min + 1));
  CHECK(right.x_max - right.x_min > 5 * (right.y_max - right.y_min + 1));
  // The 90 deg segment lies right of the 0 deg one (the centre's vertical), above it in the 0 deg plot.
  CHECK(right.x_min > up.x_max);
  CHECK(up.y_max < right.y_min);
}

TEST_CASE("bands of p10-mean (orange) and mean-p90 (blue) are filled between headings") {
  PolarPanel panel{"Friction [%]", {}, {}, 100.0, 0.05, "%"};
  for (double h : {0.0, 45.0, 90.0, 135.0, 180.0}) {
    SampleStatistics s;
    s.n = 20;
    s.mean = 0.03;
    s.std = 0.01;
    s.p10 = 0.015;
    s.p90 = 0.045;
    s.min = 0.01;
    s.max = 0.06;
    panel.heading_deg.push_back(h);
    panel.stats.push_back(s);
  }
  const testing::ScratchDir dir;
  write_p_plot("bands", {panel, panel, panel}, dir.path() / "bands");
  const testing::PngImage png(dir.path() / "bands.png");
  CHECK(png.width() == static_cast<int>(p_plot_width(3, true)));
  // Band colours are the palette colours blended on white at the plot's opacity.
  const Rgb orange{1.0 * 0.55 + 0.45, 0.50 * 0.55 + 0.45, 0.05 * 0.55 + 0.45};
  const Rgb blue{0.12 * 0.45 + 0.55, 0.47 * 0.45 + 0.55, 0.71 * 0.45 + 0.55};
  CHECK(png.find(orange, 0.03).count > 1000);
  CHECK(png.find(blue, 0.03).count > 1000);
  CHECK(testing::is_svg(dir.path() / "bands.svg"));
}

TEST_CASE("headings beyond 180 deg use full discs") {
  PolarPanel panel = single_heading_panel(270.0);
  CHECK_FALSE(p_plot_half_disc({panel}));
  CHECK(p_plot_half_disc({single_heading_panel(180.0)}));
  const testing::ScratchDir dir;
  write_p_plot("full", {panel}, dir.path() / "full");
  const testing::PngImage png(dir.path() / "full.png");
  CHECK(png.height() == static_cast<int>(p_plot_height(false)));
  // 270 deg (waves from port) points left.
  const auto red = png.find(colours::kRed, 0.2, png.height() - 40);
  REQUIRE(red.count > 10);
  CHECK(red.x_max < png.width() / 2);
}

TEST_CASE("the mean line and the bands share one interpolation: radius linear in heading") {
  const auto open = radial_polyline({0.0, 90.0}, {1.0, 3.0}, false);
  REQUIRE(open.size() == 13);  // 12 samples per gap and the last spoke
  CHECK(open.front() == std::pair(0.0, 1.0));
  CHECK(open[6].first == doctest::Approx(45.0));
  CHECK(open[6].second == doctest::Approx(2.0));  // the straight chord crosses 45 deg at radius 1.06
  CHECK(open.back() == std::pair(90.0, 3.0));
  const auto closed = radial_polyline({0.0, 90.0, 180.0, 270.0}, {1.0, 1.0, 1.0, 3.0}, true);
  REQUIRE(closed.size() == 48);
  CHECK(closed[42].first == doctest::Approx(315.0));  // across 360 deg: from 270 back to 0
  CHECK(closed[42].second == doctest::Approx(2.0));
}

TEST_CASE("the radial axis always reaches the limit, however small the data") {
  PolarPanel friction = single_heading_panel(0.0);
  friction.display_factor = 100.0;
  friction.stats[0].mean = 0.001;  // 0.1 % against a 5 % limit
  friction.stats[0].std = 0.0005;
  friction.stats[0].p10 = 0.0005;
  friction.stats[0].p90 = 0.002;
  friction.stats[0].min = 0.0;
  friction.stats[0].max = 0.003;
  friction.limit = 0.05;
  CHECK(p_plot_radial_max(friction) >= 5.0);
  CHECK(p_plot_radial_max(friction) < 7.5);
  friction.limit.reset();
  CHECK(p_plot_radial_max(friction) < 1.0);  // without a limit the data set the scale
  friction.limit = 0.001;                    // data beyond the limit keep their reach
  CHECK(p_plot_radial_max(friction) >= 0.3);
}

TEST_CASE("tick labels go between the data spokes") {
  const double half = tick_label_heading({0.0, 45.0, 90.0, 135.0, 180.0}, true);
  CHECK(half == doctest::Approx(22.5));
  const double uneven = tick_label_heading({0.0, 30.0, 60.0, 180.0}, true);
  CHECK(uneven == doctest::Approx(120.0));
  const double full = tick_label_heading({0.0, 90.0, 180.0, 210.0, 240.0, 270.0}, false);
  CHECK(full == doctest::Approx(45.0));
  CHECK(tick_label_heading({350.0, 10.0, 90.0, 180.0, 270.0}, false) == doctest::Approx(135.0));
}
