// Placement of the body meshes and their lids in the world, and the generalised mode normals.
#include "physics/bem/panel_model.hpp"

#include <stdexcept>

#include "physics/bem/mesh_check.hpp"

namespace ctvsim::bem {

PanelModel build_panel_model(const std::vector<BemBody>& bodies, const BemSettings& settings, bool with_lids,
                             bool with_damping_lids) {
  PanelModel model;
  if (bodies.empty()) throw std::invalid_argument("panel solver: no bodies");
  std::vector<PanelMesh> lids;
  std::size_t total_body_panels = 0;
  for (const BemBody& body : bodies) total_body_panels += body.mesh.panels.size();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BemBody& body = bodies[b];
    check_body_mesh(body.mesh, body.position_m, settings.water_depth_m);
    model.reference_m.push_back(body.position_m);
    if (body.fixed) {
      model.first_mode_of_body.push_back(-1);
    } else {
      model.first_mode_of_body.push_back(model.mode_count);
      model.mode_count += 6;
    }
    PanelMesh world;
    world.name = body.mesh.name;
    for (const Panel& p : body.mesh.panels) {
      model.panels.push_back(panel_geometry(p, body.position_m));
      model.body_of_panel.push_back(static_cast<int>(b));
      Panel moved = p;
      for (auto& v : moved.vertex_m) v += body.position_m;
      world.panels.push_back(moved);
    }
    LidSpec lid = settings.lid;
    lid.max_panels = total_body_panels;
    lids.push_back(with_lids ? make_irregular_frequency_lid(world, lid) : PanelMesh{});
  }
  if (model.mode_count == 0) throw std::invalid_argument("panel solver: every body is fixed; nothing moves");
  model.body_panel_count = model.panels.size();
  for (std::size_t b = 0; b < lids.size(); ++b) {
    for (const Panel& p : lids[b].panels) {
      model.panels.push_back(panel_geometry(p, Eigen::Vector3d::Zero()));
      model.body_of_panel.push_back(static_cast<int>(b));
    }
  }
  model.damping_lid_begin = model.panels.size();
  for (std::size_t b = 0; with_damping_lids && b < bodies.size(); ++b) {
    if (!bodies[b].damping_lid) continue;
    for (const Panel& p : make_damping_lid(bodies[b].mesh, bodies[b].position_m, *bodies[b].damping_lid).panels) {
      model.panels.push_back(panel_geometry(p, Eigen::Vector3d::Zero()));
      model.body_of_panel.push_back(static_cast<int>(b));
      model.damping_epsilon.push_back(bodies[b].damping_lid->epsilon);
    }
  }
  model.mode_normal = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(model.body_panel_count), model.mode_count);
  for (std::size_t i = 0; i < model.body_panel_count; ++i) {
    const auto b = static_cast<std::size_t>(model.body_of_panel[i]);
    const int first = model.first_mode_of_body[b];
    if (first < 0) continue;
    const PanelGeometry& g = model.panels[i];
    const Eigen::Vector3d moment = (g.centroid_m - model.reference_m[b]).cross(g.normal);
    const auto row = static_cast<Eigen::Index>(i);
    for (int k = 0; k < 3; ++k) {
      model.mode_normal(row, first + k) = g.normal(k);
      model.mode_normal(row, first + 3 + k) = moment(k);
    }
  }
  return model;
}

}  // namespace ctvsim::bem
