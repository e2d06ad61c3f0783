// The ODE adapter.
#include "engine/ode_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ode/ode.h>

namespace ctvsim::engine {

namespace {

// An ODE 3-vector as an Eigen vector.
Eigen::Vector3d to_eigen(const dReal* v) { return {v[0], v[1], v[2]}; }

// Per-tube contact joint of the current step and its feedback.
struct ContactSlot {
  dGeomID geom = nullptr;                                        // the tube's static capsule
  dJointID joint = nullptr;                                      // this step's contact joint, if any
  dJointFeedback feedback{};                                     // what the solver applied
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();            // contact normal (off the tube), W
};

// Allowed approach speed of the friction joint's own normal row, m/s: so large that the row never
// acts (a contact joint always has a normal row; the fender's normal forces are the tubes').
constexpr double kInertNormalSpeed_m_s = 1e4;

}  // namespace

// The ODE objects of one run.
struct OdeWorld::Handles {
  dWorldID world = nullptr;                                      // this run's world (gravity off)
  dThreadingImplementationID threading = nullptr;                // its own self-threaded implementation
  dJointGroupID contact_group = nullptr;                         // this step's contact joints
  dBodyID body = nullptr;                                        // the vessel (at G)
  dGeomID fender = nullptr;                                      // fender capsule on the body
  std::vector<ContactSlot> slots;                                // one per tube
  dJointID friction = nullptr;                                   // this step's friction joint, if any
  dJointFeedback friction_feedback{};                            // what its rows applied
  dJointID linear_lock = nullptr;                                // LMotor on the locked translations
  dJointFeedback linear_feedback{};                              // its reaction
  std::vector<int> linear_axes;                                  // W axis index of each LMotor row
  Eigen::Vector3d p_WG0_W = Eigen::Vector3d::Zero();             // locked translations hold this
  double lock_correction = 0.5;                                  // share of the position error removed per step
  double contact_margin_m = 0.0;                                 // collision radius of the fender beyond its own
  dJointID angular_lock = nullptr;                               // Euler AMotor with stops at 0
  dJointFeedback angular_feedback{};                             // its reaction
};

OdeWorld::OdeWorld(const OdeWorldSpec& spec) : tubes_(spec.tubes), ode_(std::make_unique<Handles>()) {
  if (!(spec.mass_kg > 0.0) || !std::isfinite(spec.mass_kg)) {
    throw std::invalid_argument("ODE body: mass " + std::to_string(spec.mass_kg) + " kg; allowed: > 0");
  }
  if (!(spec.fender_radius_m > 0.0) || !(spec.fender_length_m > 0.0)) {
    throw std::invalid_argument("ODE fender: radius and length must be > 0");
  }
  if (!(spec.contact_margin_m >= 0.0) || !std::isfinite(spec.contact_margin_m)) {
    throw std::invalid_argument("ODE contact margin: " + std::to_string(spec.contact_margin_m) + " m; allowed: >= 0");
  }
  if (!(spec.lock_correction > 0.0 && spec.lock_correction <= 1.0)) {
    throw std::invalid_argument("ODE locks: lock_correction must be in (0, 1]");
  }
  Handles& h = *ode_;
  h.world = dWorldCreate();
  // Own threading object per run: a shared default crashes under parallel stepping.
  h.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(h.world, dThreadingImplementationGetFunctions(h.threading), h.threading);
  // Weight and buoyancy are in the linear restoring: no gravity in ODE.
  dWorldSetGravity(h.world, 0.0, 0.0, 0.0);
  h.contact_group = dJointGroupCreate(0);

  h.body = dBodyCreate(h.world);
  dMass mass;
  const Eigen::Matrix3d& J = spec.inertia_G_B_kg_m2;
  dMassSetParameters(&mass, spec.mass_kg, 0.0, 0.0, 0.0, J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2));
  if (!dMassCheck(&mass)) {
    throw std::invalid_argument("ODE body: the inertia about G is not positive definite");
  }
  dBodySetMass(h.body, &mass);
  dBodySetPosition(h.body, spec.p_WG_W_m.x(), spec.p_WG_W_m.y(), spec.p_WG_W_m.z());
  dMatrix3 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      R[4 * i + j] = spec.R_WB(i, j);
    }
    R[4 * i + 3] = 0.0;
  }
  dBodySetRotation(h.body, R);

  // Fender: a capsule (axis along its local z) turned onto the body's y axis.
  // Its collision radius carries the margin, so tubes within the margin are found too.
  h.fender = dCreateCapsule(nullptr, spec.fender_radius_m + spec.contact_margin_m, spec.fender_length_m);
  dGeomSetBody(h.fender, h.body);
  dGeomSetOffsetPosition(h.fender, spec.p_GF_B_m.x(), spec.p_GF_B_m.y(), spec.p_GF_B_m.z());
  dMatrix3 R_local;
  dRFromAxisAndAngle(R_local, 1.0, 0.0, 0.0, -M_PI / 2.0);
  dGeomSetOffsetRotation(h.fender, R_local);

  for (const TubeGeometry& tube : tubes_) {
    const double length = tube.top_z_W_m - tube.bottom_z_W_m;
    if (!(tube.radius_m > 0.0) || !(length > 0.0)) {
      throw std::invalid_argument("ODE tube: radius and height must be > 0");
    }
    ContactSlot slot;
    slot.geom = dCreateCapsule(nullptr, tube.radius_m, length);
    dGeomSetPosition(slot.geom, tube.x_W_m, tube.y_W_m, 0.5 * (tube.bottom_z_W_m + tube.top_z_W_m));
    h.slots.push_back(slot);
  }

  h.p_WG0_W = spec.p_WG_W_m;
  h.lock_correction = spec.lock_correction;
  h.contact_margin_m = spec.contact_margin_m;
  for (int k = 0; k < 3; ++k) {
    if (spec.locked[static_cast<std::size_t>(k)]) {
      h.linear_axes.push_back(k);
    }
  }
  if (!h.linear_axes.empty()) {
    h.linear_lock = dJointCreateLMotor(h.world, nullptr);
    dJointAttach(h.linear_lock, h.body, nullptr);
    dJointSetLMotorNumAxes(h.linear_lock, static_cast<int>(h.linear_axes.size()));
    static constexpr std::array<int, 3> kVel{dParamVel1, dParamVel2, dParamVel3};
    static constexpr std::array<int, 3> kFMax{dParamFMax1, dParamFMax2, dParamFMax3};
    for (std::size_t a = 0; a < h.linear_axes.size(); ++a) {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[h.linear_axes[a]] = 1.0;
      dJointSetLMotorAxis(h.linear_lock, static_cast<int>(a), 0, axis.x(), axis.y(), axis.z());
      dJointSetLMotorParam(h.linear_lock, kVel[a], 0.0);
      dJointSetLMotorParam(h.linear_lock, kFMax[a], dInfinity);
    }
    dJointSetFeedback(h.linear_lock, &h.linear_feedback);
  }
  const bool any_rotation_locked = spec.locked[3] || spec.locked[4] || spec.locked[5];
  if (any_rotation_locked) {
    // Euler mode: axis 0 on the body (x, roll), axis 2 on the world (z, yaw), axis 1 between
    // (pitch); angles are zero at the pose the mode is set in, and a stop pair at zero holds one
    // exactly (ODE corrects its error with the stop ERP, so it does not drift).
    h.angular_lock = dJointCreateAMotor(h.world, nullptr);
    dJointAttach(h.angular_lock, h.body, nullptr);
    dJointSetAMotorMode(h.angular_lock, dAMotorEuler);
    const Eigen::Vector3d x_B_W = spec.R_WB.col(0);
    dJointSetAMotorAxis(h.angular_lock, 0, 1, x_B_W.x(), x_B_W.y(), x_B_W.z());
    dJointSetAMotorAxis(h.angular_lock, 2, 2, 0.0, 0.0, 1.0);
    static constexpr std::array<int, 3> kLo{dParamLoStop1, dParamLoStop2, dParamLoStop3};
    static constexpr std::array<int, 3> kHi{dParamHiStop1, dParamHiStop2, dParamHiStop3};
    static constexpr std::array<int, 3> kFMax{dParamFMax1, dParamFMax2, dParamFMax3};
    for (int a = 0; a < 3; ++a) {
      dJointSetAMotorParam(h.angular_lock, kFMax[static_cast<std::size_t>(a)], 0.0);
      if (spec.locked[static_cast<std::size_t>(3 + a)]) {
        dJointSetAMotorParam(h.angular_lock, kLo[static_cast<std::size_t>(a)], 0.0);
        dJointSetAMotorParam(h.angular_lock, kHi[static_cast<std::size_t>(a)], 0.0);
      }
    }
    dJointSetFeedback(h.angular_lock, &h.angular_feedback);
  }
}

OdeWorld::~OdeWorld() {
  Handles& h = *ode_;
  dJointGroupDestroy(h.contact_group);
  for (ContactSlot& slot : h.slots) {
    dGeomDestroy(slot.geom);
  }
  dGeomDestroy(h.fender);
  dWorldSetStepThreadingImplementation(h.world, nullptr, nullptr);
  dWorldDestroy(h.world);
  dThreadingFreeImplementation(h.threading);
}

Eigen::Vector3d OdeWorld::p_WG_W() const { return to_eigen(dBodyGetPosition(ode_->body)); }

Eigen::Matrix3d OdeWorld::R_WB() const {
  const dReal* R = dBodyGetRotation(ode_->body);
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out(i, j) = R[4 * i + j];
    }
  }
  return out;
}

Eigen::Vector3d OdeWorld::v_WG_W() const { return to_eigen(dBodyGetLinearVel(ode_->body)); }

Eigen::Vector3d OdeWorld::w_WB_W() const { return to_eigen(dBodyGetAngularVel(ode_->body)); }

Eigen::Vector3d OdeWorld::point_velocity_W(const Eigen::Vector3d& p_W_m) const {
  dVector3 v;
  dBodyGetPointVel(ode_->body, p_W_m.x(), p_W_m.y(), p_W_m.z(), v);
  return to_eigen(v);
}

Eigen::Vector3d OdeWorld::p_WF_W() const { return to_eigen(dGeomGetPosition(ode_->fender)); }

void OdeWorld::set_velocity(const Eigen::Vector3d& v_WG_W_m_s, const Eigen::Vector3d& w_WB_W_rad_s) {
  dBodySetLinearVel(ode_->body, v_WG_W_m_s.x(), v_WG_W_m_s.y(), v_WG_W_m_s.z());
  dBodySetAngularVel(ode_->body, w_WB_W_rad_s.x(), w_WB_W_rad_s.y(), w_WB_W_rad_s.z());
}

void OdeWorld::add_wrench_at_G(const Eigen::Vector3d& F_W_N, const Eigen::Vector3d& T_W_N_m) {
  dBodyAddForce(ode_->body, F_W_N.x(), F_W_N.y(), F_W_N.z());
  dBodyAddTorque(ode_->body, T_W_N_m.x(), T_W_N_m.y(), T_W_N_m.z());
}

std::optional<ContactGeometry> OdeWorld::collide(int tube) const {
  dContactGeom geom;
  const int n = dCollide(ode_->fender, ode_->slots[static_cast<std::size_t>(tube)].geom, 1, &geom,
                         sizeof(dContactGeom));
  if (n == 0) {
    return std::nullopt;
  }
  // Back from the inflated capsule to the fender's surface: ODE puts the point midway through the
  // overlap, which the margin moved towards the tube by half its size.
  const double margin = ode_->contact_margin_m;
  const Eigen::Vector3d normal = to_eigen(geom.normal);
  return ContactGeometry{to_eigen(geom.pos) + 0.5 * margin * normal, normal, geom.depth - margin};
}

void OdeWorld::clear_contacts() {
  dJointGroupEmpty(ode_->contact_group);
  for (ContactSlot& slot : ode_->slots) {
    slot.joint = nullptr;
  }
  ode_->friction = nullptr;
}

void OdeWorld::add_contact(int tube, const ContactGeometry& geometry, const ContactSurface& surface) {
  ContactSlot& slot = ode_->slots[static_cast<std::size_t>(tube)];
  const Eigen::Vector3d n = geometry.normal_W;
  slot.normal_W = n;

  dContact contact{};
  contact.surface.mode = 0;
  contact.surface.mu = 0.0;  // a normal row only
  if (surface.soft_erp && surface.soft_cfm) {
    contact.surface.mode |= dContactSoftERP | dContactSoftCFM;
    contact.surface.soft_erp = *surface.soft_erp;
    contact.surface.soft_cfm = *surface.soft_cfm;
  }
  contact.geom.pos[0] = geometry.p_W_m.x();
  contact.geom.pos[1] = geometry.p_W_m.y();
  contact.geom.pos[2] = geometry.p_W_m.z();
  contact.geom.normal[0] = n.x();
  contact.geom.normal[1] = n.y();
  contact.geom.normal[2] = n.z();
  if (geometry.depth_m < 0.0) {
    // A gap: no push-out, and the constraint acts only on an approach faster than closing it.
    contact.surface.mode |= dContactMotionN;
    contact.surface.motionN = -surface.gap_closing_speed_m_s;
  }
  contact.geom.depth = std::max(0.0, geometry.depth_m);
  contact.geom.g1 = ode_->fender;
  contact.geom.g2 = slot.geom;
  slot.joint = dJointCreateContact(ode_->world, ode_->contact_group, &contact);
  dJointAttach(slot.joint, ode_->body, nullptr);
  slot.feedback = dJointFeedback{};
  dJointSetFeedback(slot.joint, &slot.feedback);
}

void OdeWorld::add_friction(const FrictionRows& rows) {
  Handles& h = *ode_;
  // A contact joint whose normal row never acts and whose friction rows have fixed bounds
  // (no dContactApprox1: ODE then bounds each row by mu as a force, exactly).
  dContact contact{};
  contact.surface.mode = dContactFDir1 | dContactMu2 | dContactMotionN;
  contact.surface.mu = rows.limit_N;
  contact.surface.mu2 = rows.second_limit_N;
  contact.surface.motionN = -kInertNormalSpeed_m_s;
  contact.geom.pos[0] = rows.p_W_m.x();
  contact.geom.pos[1] = rows.p_W_m.y();
  contact.geom.pos[2] = rows.p_W_m.z();
  contact.geom.normal[0] = rows.normal_W.x();
  contact.geom.normal[1] = rows.normal_W.y();
  contact.geom.normal[2] = rows.normal_W.z();
  contact.geom.depth = 0.0;
  contact.geom.g1 = h.fender;
  contact.geom.g2 = nullptr;
  contact.fdir1[0] = rows.direction_W.x();
  contact.fdir1[1] = rows.direction_W.y();
  contact.fdir1[2] = rows.direction_W.z();
  h.friction = dJointCreateContact(h.world, h.contact_group, &contact);
  dJointAttach(h.friction, h.body, nullptr);
  h.friction_feedback = dJointFeedback{};
  dJointSetFeedback(h.friction, &h.friction_feedback);
}

Eigen::Vector3d OdeWorld::friction_force_W_N() const {
  return ode_->friction == nullptr ? Eigen::Vector3d::Zero() : to_eigen(ode_->friction_feedback.f1);
}

BodyState OdeWorld::body_state() const {
  const dBodyID b = ode_->body;
  BodyState s;
  const auto copy3 = [](const dReal* from, std::array<double, 3>& to) { std::copy(from, from + 3, to.begin()); };
  copy3(dBodyGetPosition(b), s.p_WG_W_m);
  const dReal* q = dBodyGetQuaternion(b);
  std::copy(q, q + 4, s.q_WB.begin());
  copy3(dBodyGetLinearVel(b), s.v_WG_W_m_s);
  copy3(dBodyGetAngularVel(b), s.w_WB_W_rad_s);
  copy3(dBodyGetForce(b), s.force_W_N);
  copy3(dBodyGetTorque(b), s.torque_W_N_m);
  return s;
}

void OdeWorld::restore(const BodyState& s) {
  const dBodyID b = ode_->body;
  dBodySetPosition(b, s.p_WG_W_m[0], s.p_WG_W_m[1], s.p_WG_W_m[2]);
  const dQuaternion q{s.q_WB[0], s.q_WB[1], s.q_WB[2], s.q_WB[3]};
  dBodySetQuaternion(b, q);
  dBodySetLinearVel(b, s.v_WG_W_m_s[0], s.v_WG_W_m_s[1], s.v_WG_W_m_s[2]);
  dBodySetAngularVel(b, s.w_WB_W_rad_s[0], s.w_WB_W_rad_s[1], s.w_WB_W_rad_s[2]);
  dBodySetForce(b, s.force_W_N[0], s.force_W_N[1], s.force_W_N[2]);
  dBodySetTorque(b, s.torque_W_N_m[0], s.torque_W_N_m[1], s.torque_W_N_m[2]);
}

ContactForces OdeWorld::contact_forces(int tube) const {
  const ContactSlot& slot = ode_->slots[static_cast<std::size_t>(tube)];
  ContactForces out;
  if (slot.joint == nullptr) {
    return out;
  }
  out.force_W_N = to_eigen(slot.feedback.f1);
  out.normal_N = out.force_W_N.dot(slot.normal_W);
  return out;
}

void OdeWorld::step(double dt_s) {
  Handles& h = *ode_;
  if (h.linear_lock != nullptr) {
    // Velocity target that removes a share of the position error this step: drift-free.
    static constexpr std::array<int, 3> kVel{dParamVel1, dParamVel2, dParamVel3};
    const Eigen::Vector3d p = p_WG_W();
    for (std::size_t a = 0; a < h.linear_axes.size(); ++a) {
      const int k = h.linear_axes[a];
      dJointSetLMotorParam(h.linear_lock, kVel[a], -h.lock_correction * (p[k] - h.p_WG0_W[k]) / dt_s);
    }
  }
  dWorldStep(h.world, dt_s);
}

LockReactions OdeWorld::lock_reactions() const {
  LockReactions out;
  if (ode_->linear_lock != nullptr) {
    out.force_W_N = to_eigen(ode_->linear_feedback.f1);
  }
  if (ode_->angular_lock != nullptr) {
    out.torque_W_N_m = to_eigen(ode_->angular_feedback.t1);
  }
  return out;
}

}  // namespace ctvsim::engine
