#include "tools/cli/bem_run_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <Eigen/Core>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "physics/bem/body_generators.hpp"
#include "physics/bem/catamaran_mesh.hpp"
#include "physics/bem/gdf_format.hpp"

namespace ctvsim::cli {
namespace {

using nlohmann::json;

// A bad value in the run file: file, JSON path, value and what is allowed.
class RunFileError : public std::runtime_error {
 public:
  RunFileError(const std::string& file, const std::string& path, const json& value, const std::string& allowed)
      : std::runtime_error(file + ": " + path + ": " + (value.is_null() ? std::string("missing") : value.dump()) +
                           "; allowed: " + allowed) {}
};

// Reads the run file's values with their JSON paths for error messages.
class RunReader {
 public:
  explicit RunReader(std::string file) : file_(std::move(file)) {}

  // A number at path (required unless fallback given), within [lo, hi].
  double number(const json& j, const std::string& key, const std::string& path, double lo, double hi,
                std::optional<double> fallback = std::nullopt) const {
    if (!j.contains(key)) {
      if (fallback) return *fallback;
      throw RunFileError(file_, path + "/" + key, json(), range(lo, hi));
    }
    const json& v = j.at(key);
    if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
      throw RunFileError(file_, path + "/" + key, v, range(lo, hi));
    }
    return v.get<double>();
  }

  // An integer at path with a default.
  int integer(const json& j, const std::string& key, const std::string& path, int lo, int hi, int fallback) const {
    if (!j.contains(key)) return fallback;
    const json& v = j.at(key);
    if (!v.is_number_integer() || v.get<int>() < lo || v.get<int>() > hi) {
      throw RunFileError(file_, path + "/" + key, v, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    }
    return v.get<int>();
  }

  // A boolean with a default.
  bool boolean(const json& j, const std::string& key, const std::string& path, bool fallback) const {
    if (!j.contains(key)) return fallback;
    const json& v = j.at(key);
    if (!v.is_boolean()) throw RunFileError(file_, path + "/" + key, v, "true or false");
    return v.get<bool>();
  }

  // A 3-vector of numbers with a default.
  Eigen::Vector3d vector3(const json& j, const std::string& key, const std::string& path,
                          const Eigen::Vector3d& fallback) const {
    if (!j.contains(key)) return fallback;
    const json& v = j.at(key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) {
      throw RunFileError(file_, path + "/" + key, v, "an array of three numbers (m)");
    }
    return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  }

  // A non-empty list of numbers within [lo, hi].
  std::vector<double> list(const json& j, const std::string& key, double lo, double hi) const {
    if (!j.contains(key) || !j.at(key).is_array() || j.at(key).empty()) {
      throw RunFileError(file_, "/" + key, j.contains(key) ? j.at(key) : json(),
                         "a non-empty array of numbers in " + range(lo, hi));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < j.at(key).size(); ++i) {
      const json& v = j.at(key)[i];
      if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
        throw RunFileError(file_, "/" + key + "/" + std::to_string(i), v, range(lo, hi));
      }
      out.push_back(v.get<double>());
    }
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  static std::string range(double lo, double hi) {
    return fmt::format("a number from {:g} to {:g}", lo, hi);
  }
  std::string file_;
};

// The mesh of body i from a .gdf path or a generator object (water_depth_m: a bottom-mounted
// cylinder's draft).
bem::PanelMesh read_mesh(const RunReader& r, const json& mesh, const std::string& path,
                         const std::filesystem::path& base, double water_depth_m, bool& generated) {
  generated = false;
  if (mesh.is_string()) {
    const std::filesystem::path file = base / mesh.get<std::string>();
    std::ifstream in(file);
    if (!in) throw RunFileError(r.file(), path, mesh, "the path of a readable WAMIT .gdf file (relative to the run file)");
    const bem::GdfMesh gdf = bem::read_gdf(in, file.string());
    return bem::full_mesh(gdf);
  }
  if (!mesh.is_object() || !mesh.contains("generator") || !mesh.at("generator").is_string()) {
    throw RunFileError(r.file(), path, mesh, "a .gdf path or an object with \"generator\": \"catamaran\", "
                                             "\"vertical_cylinder\" or \"hemisphere\"");
  }
  generated = true;
  const std::string kind = mesh.at("generator").get<std::string>();
  const double big = 1e4;
  if (kind == "vertical_cylinder") {
    bem::VerticalCylinderSpec c;
    c.radius_m = r.number(mesh, "radius_m", path, 1e-6, big);
    c.bottom_mounted = r.boolean(mesh, "bottom_mounted", path, false);
    if (c.bottom_mounted) {
      // A bottom-mounted cylinder stands on the sea bed: its draft is the water depth.
      if (!std::isfinite(water_depth_m)) {
        throw RunFileError(r.file(), path + "/bottom_mounted", mesh.at("bottom_mounted"),
                           "false in infinite depth (a bottom-mounted cylinder needs a finite water_depth_m)");
      }
      c.draft_m = water_depth_m;
      if (mesh.contains("draft_m") && !(mesh.at("draft_m").is_number() && mesh.at("draft_m").get<double>() == water_depth_m)) {
        throw RunFileError(r.file(), path + "/draft_m", mesh.at("draft_m"),
                           fmt::format("the water depth {:g} m, or no draft_m (bottom_mounted takes the water depth)",
                                       water_depth_m));
      }
    } else {
      c.draft_m = r.number(mesh, "draft_m", path, 1e-6, big);
    }
    c.panels_around = r.integer(mesh, "panels_around", path, 3, 2000, c.panels_around);
    c.panels_down = r.integer(mesh, "panels_down", path, 1, 2000, c.panels_down);
    c.panels_radial = r.integer(mesh, "panels_radial", path, 1, 2000, c.panels_radial);
    return bem::make_vertical_cylinder_mesh(c);
  }
  if (kind == "hemisphere") {
    return bem::make_hemisphere_mesh(r.number(mesh, "radius_m", path, 1e-6, big),
                                     r.integer(mesh, "panels_around", path, 3, 2000, 32),
                                     r.integer(mesh, "panels_down", path, 1, 2000, 8));
  }
  if (kind == "catamaran") {
    bem::CatamaranSpec c;
    c.length_m = r.number(mesh, "length_m", path, 1e-3, big, c.length_m);
    c.demihull_beam_m = r.number(mesh, "demihull_beam_m", path, 1e-3, big, c.demihull_beam_m);
    c.draft_m = r.number(mesh, "draft_m", path, 1e-3, big, c.draft_m);
    c.hull_separation_m = r.number(mesh, "hull_separation_m", path, 1e-3, big, c.hull_separation_m);
    c.bilge_radius_m = r.number(mesh, "bilge_radius_m", path, 0.0, big, c.bilge_radius_m);
    c.deadrise_deg = r.number(mesh, "deadrise_deg", path, 0.0, 59.0, c.deadrise_deg);
    c.bow_length_m = r.number(mesh, "bow_length_m", path, 1e-3, big, c.bow_length_m);
    c.bow_exponent = r.number(mesh, "bow_exponent", path, 0.1, 10.0, c.bow_exponent);
    c.forefoot_rise = r.number(mesh, "forefoot_rise", path, 0.0, 0.99, c.forefoot_rise);
    c.stern_length_m = r.number(mesh, "stern_length_m", path, 0.0, big, c.stern_length_m);
    c.stern_beam_fraction = r.number(mesh, "stern_beam_fraction", path, 0.01, 1.0, c.stern_beam_fraction);
    c.stations = r.integer(mesh, "stations", path, 2, 2000, c.stations);
    c.panels_side = r.integer(mesh, "panels_side", path, 1, 200, c.panels_side);
    c.panels_bilge = r.integer(mesh, "panels_bilge", path, 1, 200, c.panels_bilge);
    c.panels_bottom = r.integer(mesh, "panels_bottom", path, 1, 200, c.panels_bottom);
    return bem::make_catamaran_mesh(c);
  }
  throw RunFileError(r.file(), path + "/generator", mesh.at("generator"), "\"catamaran\", \"vertical_cylinder\" or \"hemisphere\"");
}

// A body's damping lid, "damping_lid": {"epsilon": eps, "x_min_m": .., "x_max_m": .., "panel_size_m": ..}
// (x in the body's mesh frame; unset x ends: the demi-hulls' waterline overlap).
bem::DampingLidSpec read_damping_lid(const RunReader& r, const json& lid, const std::string& path) {
  if (!lid.is_object()) {
    throw RunFileError(r.file(), path, lid, "an object with epsilon and optional x_min_m, x_max_m, panel_size_m");
  }
  static const std::vector<std::string> known{"epsilon", "x_min_m", "x_max_m", "panel_size_m"};
  for (const auto& [key, value] : lid.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw RunFileError(r.file(), path + "/" + key, value, "one of the keys epsilon, x_min_m, x_max_m, panel_size_m");
    }
  }
  bem::DampingLidSpec spec;
  spec.epsilon = r.number(lid, "epsilon", path, 0.0, bem::kMaxDampingLidEpsilon);
  const double big = 1e4;
  if (lid.contains("x_min_m")) spec.x_min_m = r.number(lid, "x_min_m", path, -big, big);
  if (lid.contains("x_max_m")) spec.x_max_m = r.number(lid, "x_max_m", path, -big, big);
  if (spec.x_min_m && spec.x_max_m && !(*spec.x_max_m > *spec.x_min_m)) {
    throw RunFileError(r.file(), path + "/x_max_m", lid.at("x_max_m"),
                       fmt::format("a number above x_min_m = {:g}", *spec.x_min_m));
  }
  spec.panel_size_m = r.number(lid, "panel_size_m", path, 1e-3, big, 0.0);
  return spec;
}

}  // namespace

BemRun read_bem_run(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open the run file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number beyond a double
    throw std::runtime_error(file + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw RunFileError(file, "/", j, "a JSON object");
  static const std::vector<std::string> known{"water_depth_m", "water_density_kg_m3", "gravity_m_s2", "bodies",
                                              "periods_s", "headings_deg", "drift", "output_prefix",
                                              "irregular_frequency_lid", "lid_panel_size_m", "comment"};
  for (const auto& [key, value] : j.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw RunFileError(file, "/" + key, value, "one of the keys water_depth_m, water_density_kg_m3, gravity_m_s2, "
                                                 "bodies, periods_s, headings_deg, drift, output_prefix, "
                                                 "irregular_frequency_lid, lid_panel_size_m, comment");
    }
  }
  const RunReader r(file);
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  BemRun run;
  if (!j.contains("water_depth_m")) throw RunFileError(file, "/water_depth_m", json(), "a depth in m or \"infinite\"");
  const json& depth = j.at("water_depth_m");
  if (depth.is_string() && depth.get<std::string>() == "infinite") {
    run.settings.water_depth_m = std::numeric_limits<double>::infinity();
  } else {
    run.settings.water_depth_m = r.number(j, "water_depth_m", "", 1e-3, 1e5);
  }
  run.settings.water_density_kg_m3 = r.number(j, "water_density_kg_m3", "", 1.0, 1e5, 1025.0);
  run.settings.gravity_m_s2 = r.number(j, "gravity_m_s2", "", 0.1, 100.0, 9.81);
  run.settings.remove_irregular_frequencies = r.boolean(j, "irregular_frequency_lid", "", true);
  run.settings.lid.panel_size_m = r.number(j, "lid_panel_size_m", "", 0.0, 1e4, 0.0);
  run.periods_s = r.list(j, "periods_s", 1e-3, 1e5);
  for (double h : r.list(j, "headings_deg", -360.0, 360.0)) run.headings_rad.push_back(h * std::numbers::pi / 180.0);
  run.drift = r.boolean(j, "drift", "", false);
  if (!j.contains("output_prefix") || !j.at("output_prefix").is_string() || j.at("output_prefix").get<std::string>().empty()) {
    throw RunFileError(file, "/output_prefix", j.contains("output_prefix") ? j.at("output_prefix") : json(),
                       "a non-empty path prefix (relative to the run file)");
  }
  run.output_prefix = base / j.at("output_prefix").get<std::string>();
  if (!j.contains("bodies") || !j.at("bodies").is_array() || j.at("bodies").empty()) {
    throw RunFileError(file, "/bodies", j.contains("bodies") ? j.at("bodies") : json(), "a non-empty array of bodies");
  }
  for (std::size_t b = 0; b < j.at("bodies").size(); ++b) {
    const json& body = j.at("bodies")[b];
    const std::string path = "/bodies/" + std::to_string(b);
    if (!body.is_object()) throw RunFileError(file, path, body, "an object with mesh, position_m, fixed");
    bem::BemBody out;
    out.name = body.contains("name") && body.at("name").is_string() ? body.at("name").get<std::string>()
                                                                    : "body" + std::to_string(b + 1);
    if (!body.contains("mesh")) throw RunFileError(file, path + "/mesh", json(), "a .gdf path or a generator object");
    bool generated = false;
    out.position_m = r.vector3(body, "position_m", path, Eigen::Vector3d::Zero());
    const bem::PanelMesh mesh = read_mesh(r, body.at("mesh"), path + "/mesh", base, run.settings.water_depth_m, generated);
    out.mesh = bem::without_waterplane_panels(mesh, out.position_m);
    out.mesh.name = out.name + " (" + mesh.name + ")";
    out.fixed = r.boolean(body, "fixed", path, false);
    out.mass.mass_kg = r.number(body, "mass_kg", path, 0.0, 1e12, 0.0);
    out.mass.cog_m = r.vector3(body, "cog_m", path, Eigen::Vector3d::Zero());
    out.radii_of_gyration_m = r.vector3(body, "radii_of_gyration_m", path, Eigen::Vector3d::Zero());
    if (body.contains("damping_lid")) out.damping_lid = read_damping_lid(r, body.at("damping_lid"), path + "/damping_lid");
    run.bodies.push_back(out);
    run.generated.push_back(generated);
  }
  return run;
}

}  // namespace ctvsim::cli
