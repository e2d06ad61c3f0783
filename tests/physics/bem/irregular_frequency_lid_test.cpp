// Interior free-surface lids: they cover exactly the waterplane inside each waterline loop, on z = 0
// with normals +z; strips on slender loops, polar grids on round ones.
#include "physics/bem/irregular_frequency_lid.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "physics/bem/body_generators.hpp"
#include "physics/bem/catamaran_mesh.hpp"
#include "tests/physics/bem/bem_test_support.hpp"

namespace ctvsim::bem {
namespace {

// Area (m^2) of the lid panels whose centroid lies on the side y > 0 (side = +1) or y < 0 (-1).
double lid_area_m2(const PanelMesh& lid, int side) {
  double area = 0.0;
  for (const Panel& p : lid.panels) {
    const PanelGeometry g = panel_geometry(p, Eigen::Vector3d::Zero());
    if (side * g.centroid_m.y() > 0.0) area += g.area_m2;
  }
  return area;
}

}  // namespace

TEST_CASE("strip lid of a catamaran: each demi-hull's waterplane exactly, on z = 0, normals up") {
  // Box sections with a linear bow taper: waterplane b (L - Lb) + b Lb / 2 per demi-hull.
  CatamaranSpec spec = test::box_catamaran(25.0, 2.0, 1.5, 7.0, 5.0);
  spec.stations = 40;
  const PanelMesh hull = make_catamaran_mesh(spec);
  LidSpec lid_spec;
  lid_spec.panel_size_m = 0.8;
  const PanelMesh lid = make_irregular_frequency_lid(hull, lid_spec);
  // Straight lines between stations cut the corner where the taper starts (between two stations):
  // 0.03 m^2 of 45 m^2.
  const double waterplane = 2.0 * (25.0 - 5.0) + 0.5 * 2.0 * 5.0;
  CHECK(lid_area_m2(lid, +1) == doctest::Approx(waterplane).epsilon(1e-3));
  CHECK(lid_area_m2(lid, -1) == doctest::Approx(waterplane).epsilon(1e-3));
  // 32 stations of 0.78 m along each hull, 3 panels across its 2 m: strips, not a polar grid
  // (whose 2 x 99 sectors about the centroid would meet the sides at grazing angles).
  CHECK(lid.panels.size() == 2u * 32u * 3u);
  for (const Panel& p : lid.panels) {
    const PanelGeometry g = panel_geometry(p, Eigen::Vector3d::Zero());
    CHECK(g.normal.z() == doctest::Approx(1.0));
    CHECK(std::abs(g.centroid_m.z()) < 1e-12);
    CHECK(g.radius_m < 0.8);
  }
}

TEST_CASE("polar lid of a vertical cylinder: a 12-gon in the 24-gon waterline, on z = 0") {
  VerticalCylinderSpec spec;
  spec.radius_m = 2.0;
  spec.draft_m = 3.0;
  spec.panels_around = 24;
  spec.panels_down = 4;
  const PanelMesh lid = make_irregular_frequency_lid(make_vertical_cylinder_mesh(spec), LidSpec{});
  // Twice the waterline edge: 12 sectors whose rays end on every second waterline vertex.
  const double polygon = 0.5 * 12.0 * 4.0 * std::sin(2.0 * std::numbers::pi / 12.0);
  CHECK(lid_area_m2(lid, +1) + lid_area_m2(lid, -1) == doctest::Approx(polygon).epsilon(1e-9));
  CHECK(lid.panels.size() == 12u * 2u);  // 12 sectors x 2 rings (radius / lid panel)
  for (const Panel& p : lid.panels) {
    const PanelGeometry g = panel_geometry(p, Eigen::Vector3d::Zero());
    CHECK(g.normal.z() == doctest::Approx(1.0));
    CHECK(std::abs(g.centroid_m.z()) < 1e-12);
  }
}

TEST_CASE("short waves refine the lid to a tenth of the wavelength, within the panel cap") {
  VerticalCylinderSpec spec;
  spec.radius_m = 2.0;
  spec.draft_m = 3.0;
  spec.panels_around = 24;
  spec.panels_down = 4;
  const PanelMesh cylinder = make_vertical_cylinder_mesh(spec);
  const std::size_t nominal = make_irregular_frequency_lid(cylinder, LidSpec{}).panels.size();
  LidSpec long_waves;  // 2 pi / K = 30 m: the nominal lid (panel twice the 0.52 m waterline edge)
  long_waves.wavenumber_K_1_m = 2.0 * std::numbers::pi / 30.0;
  CHECK(make_irregular_frequency_lid(cylinder, long_waves).panels.size() == nominal);
  LidSpec short_waves;  // 2 pi / K = 6 m: panels of 0.6 m, 21 around x 4 rings
  short_waves.wavenumber_K_1_m = 2.0 * std::numbers::pi / 6.0;
  short_waves.max_panels = 1000;
  CHECK(make_irregular_frequency_lid(cylinder, short_waves).panels.size() == 21u * 4u);
  LidSpec capped = short_waves;  // K = 20 /m would ask for half the waterline edge: 48 x 8 panels
  capped.wavenumber_K_1_m = 20.0;
  const std::size_t fine = make_irregular_frequency_lid(cylinder, capped).panels.size();
  CHECK(fine == 48u * 8u);
  capped.max_panels = 100;
  const std::size_t kept = make_irregular_frequency_lid(cylinder, capped).panels.size();
  CHECK(kept <= 100u);
  CHECK(kept > nominal);
}

TEST_CASE("a mesh without a waterline has no lid") {
  VerticalCylinderSpec spec;
  spec.radius_m = 1.0;
  spec.draft_m = 2.0;
  PanelMesh submerged = make_vertical_cylinder_mesh(spec);
  for (Panel& p : submerged.panels) {
    for (Eigen::Vector3d& v : p.vertex_m) v.z() -= 1.0;
  }
  CHECK(make_irregular_frequency_lid(submerged, LidSpec{}).panels.empty());
}

}  // namespace ctvsim::bem
