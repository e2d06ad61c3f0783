// The ODE adapter: the only place that touches ODE. One run's world (own threading object), the
// vessel body, the fender and tube geoms, the drift-free locks of the locked DOFs, the per-step
// fender contacts, and the reactions read back by joint feedback (docs/design/ARCHITECTURE.md,
// "ODE rules").
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ctvsim::engine {

// One vertical landing tube, a static capsule of the world frame W.
struct TubeGeometry {
  double x_W_m = 0.0;                                            // axis x
  double y_W_m = 0.0;                                            // axis y
  double bottom_z_W_m = 0.0;                                     // lower end of the straight part
  double top_z_W_m = 0.0;                                        // upper end of the straight part
  double radius_m = 0.0;                                         // tube radius, m
};

// Everything the ODE world of one run is made of.
struct OdeWorldSpec {
  double mass_kg = 0.0;                                          // ODE body mass (rigid + the added-mass share)
  Eigen::Matrix3d inertia_G_B_kg_m2 = Eigen::Matrix3d::Identity();  // ODE inertia about G, B axes
  Eigen::Vector3d p_WG_W_m = Eigen::Vector3d::Zero();            // initial position of G in W
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();            // initial orientation of B in W
  Eigen::Vector3d p_GF_B_m = Eigen::Vector3d::Zero();            // fender axis centre from G, B frame
  double fender_radius_m = 0.2;                                  // fender capsule radius
  double fender_length_m = 0.6;                                  // straight part of the capsule, along B y
  std::vector<TubeGeometry> tubes;                               // landing tubes (may be empty: no contact)
  std::array<bool, 6> locked{};                                  // DOFs to lock at the initial pose (WAMIT order;
                                                                 // translations of G along W axes, rotations as
                                                                 // Euler angles roll-pitch-yaw about body x / world z)
  double lock_correction = 0.5;                                  // share of a translation lock's position error
                                                                 // removed per step (0..1]
  double contact_margin_m = 0.0;                                 // collision also reports tubes this close to the
                                                                 // fender (a gap, as a negative depth): the
                                                                 // speculative contacts of a rigid fender
};

// Contact geometry of the fender against one tube, as collision found it.
struct ContactGeometry {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();               // contact point in W
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();            // unit normal pushing the fender off the tube
  double depth_m = 0.0;                                          // penetration; negative: a gap (within the margin)
};

// Normal-contact parameters of one tube for one step (the tube contacts carry no friction: the
// fender's friction is one set of rows of its own, FrictionRows).
struct ContactSurface {
  std::optional<double> soft_erp;                                // compliant normal: error reduction (else world's)
  std::optional<double> soft_cfm;                                // compliant normal: compliance (else world's)
  double gap_closing_speed_m_s = 0.0;                            // speculative contact across a gap: the normal
                                                                 // approach speed allowed this step (gap / dt),
                                                                 // so the fender lands on the tube, no deeper
};

// What the solver applied at one tube's contact during the last step (on the vessel, W frame).
struct ContactForces {
  double normal_N = 0.0;                                         // along the contact normal, >= 0
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();           // total force on the vessel
};

// The fender's friction for one step: one or two rows at one point of the fender, each bounded by
// a fixed force (ODE honours a fixed bound exactly; FenderContact makes it mu N of the same step).
struct FrictionRows {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();               // where the friction acts on the fender, W
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitX();           // unit contact normal there (off the landing)
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();        // unit first friction direction, tangent
  double limit_N = 0.0;                                          // bound of the first row, N
  double second_limit_N = 0.0;                                   // bound of the row along normal x direction
                                                                 // (0: no second row)
};

// The vessel body's state, enough to solve one step again from the same start.
struct BodyState {
  std::array<double, 3> p_WG_W_m{};                              // position of G
  std::array<double, 4> q_WB{};                                  // orientation quaternion (w, x, y, z)
  std::array<double, 3> v_WG_W_m_s{};                            // velocity of G
  std::array<double, 3> w_WB_W_rad_s{};                          // angular velocity
  std::array<double, 3> force_W_N{};                             // accumulated force for the step
  std::array<double, 3> torque_W_N_m{};                          // accumulated torque for the step
};

// Reactions of the locks during the last step, on the vessel, W frame.
struct LockReactions {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();           // translation locks (at G)
  Eigen::Vector3d torque_W_N_m = Eigen::Vector3d::Zero();        // rotation locks
};

// One run's ODE world. Not copyable; destroys every ODE object it made.
class OdeWorld {
 public:
  // Builds world, body, geoms and locks. The calling thread must hold an OdeThread.
  // @throws std::invalid_argument for a non-positive mass, inertia or geometry size.
  explicit OdeWorld(const OdeWorldSpec& spec);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  // Position of G in W, m.
  [[nodiscard]] Eigen::Vector3d p_WG_W() const;
  // Orientation of B in W.
  [[nodiscard]] Eigen::Matrix3d R_WB() const;
  // Velocity of G in W, m/s.
  [[nodiscard]] Eigen::Vector3d v_WG_W() const;
  // Angular velocity of B in W, rad/s.
  [[nodiscard]] Eigen::Vector3d w_WB_W() const;
  // Velocity of the body point now at P_W_M, m/s.
  [[nodiscard]] Eigen::Vector3d point_velocity_W(const Eigen::Vector3d& p_W_m) const;
  // Fender axis centre in W, m.
  [[nodiscard]] Eigen::Vector3d p_WF_W() const;
  // Sets the body's linear (of G) and angular velocity.
  void set_velocity(const Eigen::Vector3d& v_WG_W_m_s, const Eigen::Vector3d& w_WB_W_rad_s);
  // Adds a force at G and a torque for the next step (W frame).
  void add_wrench_at_G(const Eigen::Vector3d& F_W_N, const Eigen::Vector3d& T_W_N_m);

  // Number of tubes.
  [[nodiscard]] int tube_count() const { return static_cast<int>(tubes_.size()); }
  // The fender's contact with tube TUBE at the current pose, if they touch.
  [[nodiscard]] std::optional<ContactGeometry> collide(int tube) const;
  // Removes the contact and friction joints (the previous step's, or this step's to solve it again).
  void clear_contacts();
  // Creates this step's normal contact joint for TUBE (at most one per tube per step; no friction).
  void add_contact(int tube, const ContactGeometry& geometry, const ContactSurface& surface);
  // Force the solver applied at TUBE's contact in the last step (zero when it had none).
  [[nodiscard]] ContactForces contact_forces(int tube) const;
  // Creates this step's friction joint of the fender (at most one per step).
  void add_friction(const FrictionRows& rows);
  // Force the friction rows applied on the vessel in the last step, W (zero when there were none).
  [[nodiscard]] Eigen::Vector3d friction_force_W_N() const;

  // The body's state now (before a step: what solving it again starts from).
  [[nodiscard]] BodyState body_state() const;
  // Puts the body back into STATE (position, orientation, velocities, accumulated loads).
  void restore(const BodyState& state);

  // Advances by DT_S with dWorldStep (lock position corrections first).
  void step(double dt_s);
  // Reactions of the locks in the last step.
  [[nodiscard]] LockReactions lock_reactions() const;

 private:
  struct Handles;                                                // ODE ids (kept out of this header)
  std::vector<TubeGeometry> tubes_;                              // the landing's tubes, W frame
  std::unique_ptr<Handles> ode_;                                 // the ODE objects this world owns
};

}  // namespace ctvsim::engine
