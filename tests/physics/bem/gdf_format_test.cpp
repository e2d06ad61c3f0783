// .gdf reader and writer against the WAMIT validation meshes and hand-made files.
#include "physics/bem/gdf_format.hpp"

#include <doctest/doctest.h>

#include <sstream>
#include <stdexcept>

#include "tests/physics/bem/bem_test_support.hpp"

namespace ctvsim::bem {

TEST_CASE("gdf reader reads the WAMIT validation meshes") {
  REQUIRE_MESSAGE(test::have_wamit(), "missing: the WAMIT reference runs (tests/data/wamit)");
  struct Case {
    const char* folder;
    const char* file;
    std::size_t panels;
    double z_min, z_max;
  };
  for (const Case& c : {Case{"Sphere", "sphere.gdf", 5000, -3.0, 2.0}, Case{"Cylinder", "cyl.gdf", 1344, -0.63, 0.0},
                        Case{"Ellipsoid", "ellipsoid.gdf", 5000, -1.8, 0.0}, Case{"RM3", "float.gdf", 2736, -2.28, 0.72},
                        Case{"RM3", "spar.gdf", 4320, -7.71, 21.29}}) {
    const GdfMesh gdf = test::load_gdf(c.folder, c.file);
    CHECK(gdf.length_scale_m == 1.0);
    CHECK(gdf.gravity_m_s2 == doctest::Approx(9.81));
    CHECK_FALSE(gdf.symmetric_about_x0);
    CHECK_FALSE(gdf.symmetric_about_y0);
    REQUIRE(gdf.mesh.panels.size() == c.panels);
    double lo = 1e9, hi = -1e9;
    for (const Panel& p : gdf.mesh.panels) {
      for (int k = 0; k < p.vertex_count; ++k) {
        lo = std::min(lo, p.vertex_m[static_cast<std::size_t>(k)].z());
        hi = std::max(hi, p.vertex_m[static_cast<std::size_t>(k)].z());
      }
    }
    CHECK(lo == doctest::Approx(c.z_min));
    CHECK(hi == doctest::Approx(c.z_max));
  }
}

TEST_CASE("gdf writer and reader round-trip, symmetry flags expand the mesh") {
  GdfMesh gdf;
  gdf.header = "quarter box";
  gdf.length_scale_m = 2.0;
  gdf.gravity_m_s2 = 9.80665;
  gdf.symmetric_about_x0 = true;
  gdf.symmetric_about_y0 = true;
  gdf.mesh.panels.push_back(make_panel({Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, -1),
                                        Eigen::Vector3d(1, 1, -1), Eigen::Vector3d(1, 0, -1)}));
  gdf.mesh.panels.push_back(make_panel({Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, -1),
                                        Eigen::Vector3d(1, 1, -1), Eigen::Vector3d(1, 1, -1)}));
  std::stringstream file;
  write_gdf(file, gdf);
  const GdfMesh back = read_gdf(file, "box.gdf");
  CHECK(back.header == "quarter box");
  CHECK(back.length_scale_m == 2.0);
  CHECK(back.gravity_m_s2 == doctest::Approx(9.80665));
  CHECK(back.symmetric_about_x0);
  CHECK(back.symmetric_about_y0);
  REQUIRE(back.mesh.panels.size() == 2);
  CHECK(back.mesh.panels[1].vertex_count == 3);
  CHECK((back.mesh.panels[0].vertex_m[2] - Eigen::Vector3d(1, 1, -1)).norm() < 1e-12);
  const PanelMesh full = full_mesh(back);
  REQUIRE(full.panels.size() == 8);
  // Mirrored panels keep their normals pointing out of the body: the bottom stays -z.
  for (std::size_t i = 0; i < full.panels.size(); i += 2) {
    CHECK(panel_geometry(full.panels[i], Eigen::Vector3d::Zero()).normal.z() == doctest::Approx(-1.0));
  }
}

TEST_CASE("gdf reader names the file and line of a bad number") {
  std::stringstream file("header\n1 9.81\n0 0\n1\n0 0 0\n1 0 x\n");
  CHECK_THROWS_WITH_AS(read_gdf(file, "bad.gdf"), doctest::Contains("bad.gdf:6"), std::runtime_error);
  std::stringstream short_file("header\n1 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n");
  CHECK_THROWS_WITH_AS(read_gdf(short_file, "short.gdf"), doctest::Contains("panel 2"), std::runtime_error);
}

}  // namespace ctvsim::bem
