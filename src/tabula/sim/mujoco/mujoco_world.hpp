// tabula::sim — a MuJoCo 2.2 world built from a scene, in memory (MJCF text through a virtual
// file system: no file is written or read).
//
// What is simulated: the table top (a static box), every object as a free body (box, cylinder,
// or the convex hull of a convex object's vertices) with its mass from a density, a bin beside
// the table, and the gripper as a body: a hand (mocap: it follows the pose it is given exactly,
// as an arm's controller would) with the palm and two fingers of predicates/gripper.hpp, each
// finger on a slide joint along G x driven by a position actuator with a force limit. The
// arm's links are not simulated (they neither collide nor limit the hand's speed).
//
// Frames: W (the scene's), G (the gripper frame of predicates/gripper.hpp: x = closing axis,
// z = approach, origin at the centre of the fingertip plane). Metres, seconds, kilograms, newtons.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabula/geometry/pose.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::sim {

/// MuJoCo cannot build or run the world of a scene (one line, "MuJoCo ...: why").
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The physical parameters of the world and of the executor's motions.
struct PhysicsParameters {
  /// Integration step: 2 ms, MuJoCo's default, stable for centimetre objects with the default
  /// contact softness (solref 0.02 s) and quick enough (about 0.2 ms of wall time a step here).
  double timestep = 0.002;
  /// Density of every object (kg/m³): wood (pine to beech, 500–750), the authors' objects are
  /// wooden blocks ("wood_cube_8cm"); a 10 × 5 × 7 cm block weighs 0.25 kg.
  double density = 700;
  /// Sliding friction coefficients (MuJoCo uses the larger of two touching geoms'): dry wood on
  /// wood or on a laminated table top is 0.3–0.5, so objects on the table and on each other 0.4;
  /// the fingers have rubber pads, about 1.0 on wood, so that a grasp holds with a few newtons.
  double table_friction = 0.4;
  double object_friction = 0.4;
  double finger_friction = 1.0;
  /// Torsional friction (m, about the contact patch's radius) resists spinning in a grasp and on
  /// the table; rolling friction (m) keeps a cylinder lying on its side from rolling forever.
  double torsional_friction = 0.005;
  double rolling_friction = 0.0001;
  /// MuJoCo's impratio with elliptic cones: 10 makes friction stiff against slip (its manual's
  /// advice for grasping), at a small cost per step.
  double impratio = 10;
  /// The table top's thickness (m): only its top face matters.
  double table_thickness = 0.04;
  /// The bin: inner size x, y and depth (m), beside the table (on the table's −y side, near
  /// the robot's end of it), its rim level with the table top; `bin_gap` from the table edge.
  double bin_size_x = 0.30;
  double bin_size_y = 0.30;
  double bin_depth = 0.20;
  double bin_gap = 0.05;
  /// The fingers: force limit per finger when grasping (N): 15 N with μ = 1 holds 3 kg, far more
  /// than a wooden block, and gives a firm grip without crushing anything a tabletop arm handles;
  /// when pushing the closed fingers are held with `push_finger_force`, so that they do not
  /// give way. Position gain (N/m) and joint damping (N·s/m) of the finger actuators.
  double grasp_force = 15;
  double push_finger_force = 100;
  double finger_gain = 2000;
  double finger_damping = 150;
  double finger_mass = 0.05;  ///< kg each
  /// A pull (ActionCommand::pull): the closed fingers press on the object's top with
  /// pull_press_weights times its weight, at most pull_max_force (N), while they drag it. The
  /// fingers' friction on the top (finger_friction · N) must beat the table's on the bottom
  /// (table_friction · (m g + N)): N > table_friction / (finger_friction − table_friction) · m g
  /// = 0.67 m g here; three weights leave a margin of 1.4 m g (about 3.4 N for a 0.25 kg
  /// block) for the object's inertia, a neighbour pushed along and the creep of MuJoCo's soft
  /// friction (a 1.2 kg block pressed with 20 N crept 13 mm behind the fingers in an 8 cm
  /// pull; with its three weights, 35 N, under 1 cm). 40 N is what a tabletop arm such as the
  /// WAM presses with at its wrist and crushes nothing wooden.
  double pull_press_weights = 3;
  double pull_max_force = 40;
};

/// The bin's inner box in W (axis-aligned with the table frame).
struct Bin {
  geometry::Pose X_WB = geometry::Pose::Identity();  ///< centre of the bin's floor (inner)
  geometry::Vec3 size = geometry::Vec3::Zero();      ///< inner x, y, depth
};

class MujocoWorld {
 public:
  /// Builds the world: objects at their scene poses, at rest, the hand at `X_WG_hand` with the
  /// fingers at the scene's gripper.opening. Throws SimulationError when MuJoCo cannot
  /// compile the model (the message says why).
  MujocoWorld(const scene::Scene& scene, const PhysicsParameters& parameters,
              const geometry::Pose& X_WG_hand);
  ~MujocoWorld();
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  const PhysicsParameters& parameters() const { return parameters_; }
  const Bin& bin() const { return bin_; }
  int object_count() const;
  /// The pose of object i's frame (the scene's X_WO), as simulated now.
  geometry::Pose object_pose(int i) const;
  /// Linear speed of object i's frame origin (m/s) and its angular speed (rad/s).
  double object_speed(int i) const;
  double object_angular_speed(int i) const;
  /// Object i's mass (kg), as simulated (its volume × density, at least 1 mg).
  double object_mass(int i) const;
  /// The force (N) with which the hand (palm and fingers) presses down on object i now: the
  /// downward component of the sum of their contact forces on it (0 when they do not touch).
  double hand_press_force(int i) const;
  /// The largest object_speed and angular speed × 0.1 m of the objects not parked.
  double max_object_speed() const;

  /// Removes object i from the simulation (it no longer collides or moves: an object in the bin
  /// or lost off the table), so that it costs nothing more.
  void park(int i);
  bool parked(int i) const;

  /// Sets the hand's pose (the mocap target) and the fingers' target opening (inner distance,
  /// m) with a force limit per finger (N).
  void set_hand(const geometry::Pose& X_WG);
  geometry::Pose hand() const { return X_WG_hand_; }
  void set_fingers(double opening, double force_limit);
  /// The fingers' inner distance now (m).
  double finger_opening() const;

  /// Advances by n steps. Throws SimulationError when the simulation became unstable
  /// (MuJoCo's bad-acceleration warning).
  void step(int n = 1);
  double time() const;

 private:
  struct Model;  // mjModel and mjData
  std::unique_ptr<Model> model_;
  PhysicsParameters parameters_;
  Bin bin_;
  geometry::Pose X_WG_hand_;
  double open_opening_ = 0;  // the opening at finger joint 0
  std::vector<bool> parked_;
  std::vector<geometry::Pose> parked_pose_;
};

/// The MJCF text of the world (for inspection and tests), the same MujocoWorld compiles.
std::string world_mjcf(const scene::Scene& scene, const PhysicsParameters& parameters,
                       const geometry::Pose& X_WG_hand);

/// Where the bin goes for this scene and these parameters.
Bin bin_for(const scene::Scene& scene, const PhysicsParameters& parameters);

}  // namespace tabula::sim
