// Hydrostatics against closed forms for a polygonal cylinder and against WAMIT's own .out values.
#include "physics/bem/hydrostatics.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "physics/bem/bem_problem.hpp"
#include "physics/bem/body_generators.hpp"
#include "tests/physics/bem/bem_test_support.hpp"

namespace ctvsim::bem {

TEST_CASE("hydrostatics of a polygonal cylinder equal the closed forms of the prism") {
  VerticalCylinderSpec spec;
  spec.radius_m = 2.0;
  spec.draft_m = 3.0;
  spec.panels_around = 12;
  const PanelMesh mesh = make_vertical_cylinder_mesh(spec);
  const double rho = 1025.0, g = 9.81;
  const Eigen::Vector3d position(1.0, -2.0, 0.0);  // reference point moved with the body
  MassProperties mass;
  mass.cog_m = Eigen::Vector3d(0.0, 0.0, -0.5);
  const Hydrostatics h = compute_hydrostatics(mesh, position, position, rho, g, mass);
  const double alpha = 2.0 * std::numbers::pi / spec.panels_around;
  const double area = 0.5 * spec.panels_around * spec.radius_m * spec.radius_m * std::sin(alpha);
  const double inertia = spec.panels_around * std::pow(spec.radius_m, 4) * std::sin(alpha) * (2.0 + std::cos(alpha)) / 24.0;
  const double volume = area * spec.draft_m;
  for (int k = 0; k < 3; ++k) CHECK(h.volume_m3(k) == doctest::Approx(volume).epsilon(1e-12));
  CHECK(h.centre_of_buoyancy_m.z() == doctest::Approx(-1.5).epsilon(1e-12));
  CHECK(std::abs(h.centre_of_buoyancy_m.x()) < 1e-12);
  CHECK(h.waterplane_area_m2 == doctest::Approx(area).epsilon(1e-12));
  CHECK(h.waterplane_inertia_m4.x() == doctest::Approx(inertia).epsilon(1e-12));
  CHECK(h.mass_kg == doctest::Approx(rho * volume));
  CHECK(h.restoring(2, 2) == doctest::Approx(rho * g * area).epsilon(1e-12));
  const double c44 = rho * g * (inertia + volume * -1.5) - rho * volume * g * -0.5;
  CHECK(h.restoring(3, 3) == doctest::Approx(c44).epsilon(1e-12));
  CHECK(h.restoring(4, 4) == doctest::Approx(c44).epsilon(1e-12));
  CHECK(std::abs(h.restoring(2, 3)) < 1e-9 * h.restoring(2, 2));
  // About a reference point 1 m aft of the axis: C35 = -rho g int x dA = -rho g Awp * (+1 m).
  const Hydrostatics shifted = compute_hydrostatics(mesh, position, position - Eigen::Vector3d(1, 0, 0), rho, g, mass);
  CHECK(shifted.restoring(2, 4) == doctest::Approx(-rho * g * area).epsilon(1e-12));
}

TEST_CASE("hydrostatics of the WAMIT validation meshes match WAMIT's .out within 0.1%") {
  REQUIRE_MESSAGE(test::have_wamit(), "missing: the WAMIT reference runs (tests/data/wamit)");
  struct Case {
    const char* folder;
    const char* file;
    double z_body, volume, zb, c33, c44;  // WAMIT .out, nondimensional with rho = g = L = 1
  };
  for (const Case& c : {Case{"Sphere", "sphere.gdf", -2.0, 261.364, 0.126361, 78.488, 522.92},
                        Case{"Cylinder", "cyl.gdf", 0.0, 0.241761, -0.315, 0.38375, -0.064492},
                        Case{"Ellipsoid", "ellipsoid.gdf", 0.0, 76.2139, -0.674509, 63.575, 270.01},
                        Case{"RM3", "float.gdf", -0.72, 725.833, -0.572734, 285.52, 7347.0 * 1.0005},
                        Case{"RM3", "spar.gdf", -21.29, 886.687, 5.686012, 28.238, 5104.0}}) {
    CAPTURE(c.file);
    const Eigen::Vector3d position(0, 0, c.z_body);
    const PanelMesh wetted = without_waterplane_panels(test::load_gdf(c.folder, c.file).mesh, position);
    const Hydrostatics h = compute_hydrostatics(wetted, position, position, 1.0, 1.0, MassProperties{});
    CHECK(h.volume_m3.x() == doctest::Approx(c.volume).epsilon(1e-3));
    CHECK(h.centre_of_buoyancy_m.z() == doctest::Approx(c.zb).epsilon(1e-3));
    CHECK(h.restoring(2, 2) == doctest::Approx(c.c33).epsilon(1e-3));
    CHECK(h.restoring(3, 3) == doctest::Approx(c.c44).epsilon(1e-3));
    CHECK(h.restoring(4, 4) == doctest::Approx(c.c44).epsilon(1e-3));
  }
}

}  // namespace ctvsim::bem
