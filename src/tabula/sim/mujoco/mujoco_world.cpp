#include "tabula/sim/mujoco/mujoco_world.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/predicates/gripper.hpp"

namespace tabula::sim {

namespace {

using geometry::Pose;
using geometry::Vec3;

/// The model's name in the virtual file system (never a file on disk).
constexpr const char* kModelName = "tabula_world.xml";
/// The hand: its mass (kg; a parallel gripper weighs 0.5–1.5 kg) and how softly it follows its
/// mocap target (MuJoCo solref time constant, s: at least twice the step for stability; 10 ms
/// keeps it within a fraction of a millimetre under pushing forces of a few newtons).
constexpr double kHandMass = 1.0;
constexpr double kHandWeldTimeConstant = 0.01;
/// The gripper's contacts: stiffer than MuJoCo's default (solref time constant 0.02 s), so that
/// the fingers pressing with the grasp force sink well under a millimetre into what they hold
/// (at the default, a 0.05 kg finger at 15 N sinks 4 mm); 0.004 s is the least that is stable
/// at the 2 ms step. priority 1: these contacts use the gripper's friction and stiffness.
constexpr const char* kGripperContact = "priority=\"1\" solref=\"0.004 1\"";
/// Standard gravity (m/s²), MuJoCo's default.
constexpr double kGravity = 9.81;
/// A parked object is kept this far below the floor, apart from the others (m).
constexpr double kParkDepth = 10.0;
constexpr double kParkSpacing = 1.0;
/// The bin's walls (m). Its floor is the floor of the whole world, a plane at the bin's bottom:
/// MuJoCo 2.2 collides a cylinder with a box through its general convex test (MPR, one contact
/// point), and a cylinder landing flat on a box at 2 m/s was kicked sideways through the bin's
/// wall; cylinder–plane contacts are exact. What falls off the table lands on the same floor.
constexpr double kBinWall = 0.02;
/// Contact "feet" of cylinders and convex objects: MuJoCo 2.2 collides a cylinder or a mesh with
/// a box through its general convex test (MPR), one contact point per pair, so a cylinder
/// standing on the table rocks, spins and walks (seen: 13° turns and a cylinder walking off the
/// table while its neighbour was grasped). Small massless spheres inside the solid, touching its
/// surface at the rims of a cylinder's end faces (kRimSpheres on each) and at a convex object's
/// vertices, give the several contact points a resting face needs (sphere–box is exact) and do
/// not change the shape: radius kFootRadius (at most a quarter of the radius or height).
constexpr int kRimSpheres = 8;
constexpr double kFootRadius = 0.002;
/// The least mass (kg) and principal inertia (kg·m²) of a body: 1 mg, and that of a 1 mg cube
/// of 0.1 mm.
constexpr double kMinMass = 1e-6;
constexpr double kMinInertia = 1e-15;
/// Contact buffers (see world_mjcf): enough for every object touching several others.
constexpr std::size_t kMinContacts = 100;
constexpr std::size_t kContactsPerObject = 40;
constexpr std::size_t kRowsPerContact = 6;
/// Error messages of MuJoCo's XML compiler (bytes).
constexpr int kErrorSize = 1000;
/// MuJoCo 2.2's box–box collider (mjc_BoxBox) returns, for two boxes face to face at (near)
/// zero penetration, besides the true contacts a phantom one as deep as a box's whole width
/// along the normal (google-deepmind/mujoco#3476, still in 3.11): every generated box standing
/// exactly on the table was a candidate, and some (seeds 144, 192: dist −0.58 m and −0.93 m at
/// points off the box) were kicked off the table while the world was built. No contact the
/// solver keeps goes deeper than half the thinner box along its normal (the collider then takes
/// the other side's normal), so a box–box contact deeper than this share of either box's extent
/// along the normal is dropped.
constexpr double kPhantomShare = 0.5;

std::string num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string pose_attributes(const Pose& X) {
  return "pos=\"" + vec(X.translation()) + "\" quat=\"" + quat(X.linear()) + "\"";
}

std::string box_geom(const Vec3& size, const Pose& X, const std::string& extra) {
  return "<geom type=\"box\" size=\"" + vec(size / 2) + "\" " + pose_attributes(X) + " " + extra +
         "/>\n";
}

std::string foot_geom(const Vec3& centre, double radius) {
  return "<geom type=\"sphere\" size=\"" + num(radius) + "\" pos=\"" + vec(centre) +
         "\" density=\"0\"/>";
}

/// Feet of a convex object: at each hull vertex a sphere inside the hull, touching the faces
/// that meet there (its centre moved from the vertex towards the hull's centroid until it is
/// its radius inside every face plane); a vertex too sharp for even a small foot gets none.
std::vector<std::pair<Vec3, double>> convex_feet(const std::vector<Vec3>& vertices_O) {
  constexpr int kShrinks = 4;             // radius halvings tried at a sharp vertex
  constexpr double kMaxInset = 0.5;       // at most half-way to the centroid
  const geometry::ConvexSolid hull = geometry::ConvexSolid::hull_of(vertices_O);
  const Vec3 centroid = hull.centroid();
  std::vector<std::pair<Vec3, double>> planes;  // outward unit normal n, offset: n·p ≤ offset
  for (const auto& t : hull.triangles()) {
    const Vec3& a = hull.vertices()[t[0]];
    Vec3 n = (hull.vertices()[t[1]] - a).cross(hull.vertices()[t[2]] - a);
    if (n.norm() == 0) continue;
    n.normalize();
    if (n.dot(centroid - a) > 0) n = -n;
    planes.emplace_back(n, n.dot(a));
  }
  std::vector<std::pair<Vec3, double>> feet;
  for (const Vec3& v : hull.vertices()) {
    const double reach = (centroid - v).norm();
    if (reach == 0) continue;
    const Vec3 u = (centroid - v) / reach;
    for (double radius = kFootRadius, k = 0; k <= kShrinks; radius /= 2, ++k) {
      double t = 0;
      for (const auto& [n, offset] : planes) {
        const double slack = offset - n.dot(v);  // ≥ 0: v is inside
        if (slack >= radius) continue;
        const double approach = -n.dot(u);       // how fast moving along u goes inside
        t = approach > 0 ? std::max(t, (radius - slack) / approach) : reach;
      }
      if (t <= kMaxInset * reach) {
        feet.emplace_back(v + t * u, radius);
        break;
      }
    }
  }
  return feet;
}

// MuJoCo reports warnings through a global hook; without one it prints them and appends them
// to MUJOCO_LOG.TXT in the working directory. tabula checks mjData's warning counters instead
// and leaves no file behind. Errors (only on exhausted memory here) become exceptions.
void quiet_warning(const char*) {}
void throwing_error(const char* message) {
  throw SimulationError(std::string("MuJoCo: ") + message);
}
void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = quiet_warning;
    mju_user_error = throwing_error;
  });
}

/// Extent (m) of box geom g along the unit world direction n: twice its support there.
double box_extent_along(const mjModel* m, const mjData* d, int g, const mjtNum* n) {
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major; column i is the box's axis i in W
  const mjtNum* half = m->geom_size + 3 * g;
  double extent = 0;
  for (int i = 0; i < 3; ++i) {
    extent += 2 * half[i] * std::abs(n[0] * R[i] + n[1] * R[3 + i] + n[2] * R[6 + i]);
  }
  return extent;
}

/// Removes the phantom contacts of the box–box collider (kPhantomShare) from d's contact list
/// and returns how many it removed.
int drop_phantom_contacts(const mjModel* m, mjData* d) {
  int kept = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const int g1 = contact.geom1;
    const int g2 = contact.geom2;
    const bool phantom =
        m->geom_type[g1] == mjGEOM_BOX && m->geom_type[g2] == mjGEOM_BOX &&
        -contact.dist > kPhantomShare * std::min(box_extent_along(m, d, g1, contact.frame),
                                                 box_extent_along(m, d, g2, contact.frame));
    if (!phantom) d->contact[kept++] = contact;
  }
  const int dropped = d->ncon - kept;
  d->ncon = kept;
  return dropped;
}

}  // namespace

Bin bin_for(const scene::Scene& scene, const PhysicsParameters& p) {
  Bin bin;
  bin.size = Vec3(p.bin_size_x, p.bin_size_y, p.bin_depth);
  // In the table frame T: at the robot's end of the table (−x), beside its −y edge.
  const Vec3 p_T(-scene.table.size.x() / 2 + p.bin_size_x / 2 + p.bin_gap,
                 -(scene.table.size.y() / 2 + p.bin_gap + kBinWall + p.bin_size_y / 2),
                 -p.bin_depth);
  bin.X_WB = scene.table.X_WT * Eigen::Translation3d(p_T);
  return bin;
}

std::string world_mjcf(const scene::Scene& scene, const PhysicsParameters& p, const Pose& X_WG) {
  const std::string friction = num(p.object_friction) + " " + num(p.torsional_friction) + " " +
                               num(p.rolling_friction);
  const std::string finger_friction = num(p.finger_friction) + " " + num(p.torsional_friction) +
                                      " " + num(p.rolling_friction);
  // Bounds on mass and inertia: the smallest objects a scene may hold (0.1 mm) weigh 1e-9 kg,
  // less than MuJoCo accepts for a moving body; they are simulated as 1 mg (they still do
  // nothing that matters to their neighbours).
  std::string xml = "<mujoco model=\"tabula\">\n<compiler angle=\"radian\" boundmass=\"" +
                    num(kMinMass) + "\" boundinertia=\"" + num(kMinInertia) + "\"/>\n";
  xml += "<option timestep=\"" + num(p.timestep) + "\" cone=\"elliptic\" impratio=\"" +
         num(p.impratio) + "\" gravity=\"0 0 " + num(-kGravity) + "\"/>\n";
  // Room for contacts and constraint rows: kContactsPerObject per object (a box on the table
  // has 4–8, feet add some), kRowsPerContact rows each (elliptic cones, condim 4).
  const std::size_t contacts = kMinContacts + kContactsPerObject * scene.objects.size();
  xml += "<size nconmax=\"" + std::to_string(contacts) + "\" njmax=\"" +
         std::to_string(kRowsPerContact * contacts) + "\"/>\n";
  xml += "<default><geom condim=\"4\" friction=\"" + friction + "\" density=\"" + num(p.density) +
         "\"/></default>\n";
  std::string assets;
  std::string bodies;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    const std::string name = "o" + std::to_string(i);
    std::string geom;
    switch (object.shape.kind) {
      case scene::ShapeKind::Box:
        geom = "<geom type=\"box\" size=\"" + vec(object.shape.size / 2) + "\"/>";
        break;
      case scene::ShapeKind::Cylinder: {
        const double r = object.shape.radius;
        const double h = object.shape.height / 2;
        geom = "<geom type=\"cylinder\" size=\"" + num(r) + " " + num(h) + "\"/>";
        const double foot = std::min({kFootRadius, r / 4, h / 2});
        for (int k = 0; k < kRimSpheres; ++k) {
          const double a = 2 * M_PI * k / kRimSpheres;
          for (const double z : {-(h - foot), h - foot}) {
            geom += foot_geom(Vec3((r - foot) * std::cos(a), (r - foot) * std::sin(a), z), foot);
          }
        }
        break;
      }
      case scene::ShapeKind::Convex: {
        std::string vertices;
        for (const Vec3& v : object.shape.vertices_O) vertices += vec(v) + " ";
        assets += "<mesh name=\"m" + name + "\" vertex=\"" + vertices + "\"/>\n";
        geom = "<geom type=\"mesh\" mesh=\"m" + name + "\"/>";
        for (const auto& [centre, radius] : convex_feet(object.shape.vertices_O)) {
          geom += foot_geom(centre, radius);
        }
        break;
      }
    }
    bodies += "<body name=\"" + name + "\" " + pose_attributes(object.X_WO) + "><freejoint/>" +
              geom + "</body>\n";
  }
  if (!assets.empty()) xml += "<asset>\n" + assets + "</asset>\n";
  xml += "<worldbody>\n";
  // The table top: its top face at X_WT.
  const Pose X_W_table = scene.table.X_WT * Eigen::Translation3d(0, 0, -p.table_thickness / 2);
  xml += box_geom(Vec3(scene.table.size.x(), scene.table.size.y(), p.table_thickness), X_W_table,
                  "friction=\"" + num(p.table_friction) + " " + num(p.torsional_friction) + " " +
                      num(p.rolling_friction) + "\"");
  // The bin: the floor (a plane through its bottom) and four walls around its inner box.
  const Bin bin = bin_for(scene, p);
  xml += "<geom type=\"plane\" size=\"0 0 1\" " + pose_attributes(bin.X_WB) + "/>\n";
  const Vec3 s = bin.size;
  const double w = kBinWall;
  const auto at = [&](double x, double y, double z) {
    return bin.X_WB * Pose(Eigen::Translation3d(x, y, z));
  };
  xml += box_geom(Vec3(w, s.y() + 2 * w, s.z()), at(-(s.x() + w) / 2, 0, s.z() / 2), "");
  xml += box_geom(Vec3(w, s.y() + 2 * w, s.z()), at((s.x() + w) / 2, 0, s.z() / 2), "");
  xml += box_geom(Vec3(s.x(), w, s.z()), at(0, -(s.y() + w) / 2, s.z() / 2), "");
  xml += box_geom(Vec3(s.x(), w, s.z()), at(0, (s.y() + w) / 2, s.z() / 2), "");
  xml += bodies;
  // The hand: a mocap target and a free body welded to it (so that the hand has a velocity and
  // friction carries what it holds), palm and two fingers as predicates/gripper.hpp defines.
  const scene::GripperParameters& g = scene.gripper;
  const predicates::GripperParts parts =
      predicates::gripper_parts(g, Pose::Identity(), g.opening);
  xml += "<body name=\"hand_target\" mocap=\"true\" " + pose_attributes(X_WG) + "/>\n";
  xml += "<body name=\"hand\" " + pose_attributes(X_WG) + "><freejoint/>\n";
  xml += "<inertial pos=\"" + vec(parts[2].X_WP.translation()) + "\" mass=\"" + num(kHandMass) +
         "\" diaginertia=\"0.002 0.002 0.002\"/>\n";
  xml += box_geom(parts[2].size, parts[2].X_WP,
                  "friction=\"" + finger_friction + "\" " + kGripperContact);
  const double travel = g.opening / 2;
  for (int f = 0; f < 2; ++f) {
    const std::string name = f == 0 ? "finger_l" : "finger_r";
    xml += "<body name=\"" + name + "\" " + pose_attributes(parts[f].X_WP) + ">\n";
    xml += "<joint name=\"j" + name + "\" type=\"slide\" axis=\"" + (f == 0 ? "1 0 0" : "-1 0 0") +
           "\" limited=\"true\" range=\"0 " + num(travel) + "\" damping=\"" +
           num(p.finger_damping) + "\"/>\n";
    xml += "<geom type=\"box\" size=\"" + vec(parts[f].size / 2) + "\" mass=\"" +
           num(p.finger_mass) + "\" friction=\"" + finger_friction + "\" " + kGripperContact +
           "/>\n</body>\n";
  }
  xml += "</body>\n</worldbody>\n";
  xml += "<equality><weld body1=\"hand_target\" body2=\"hand\" solref=\"" +
         num(kHandWeldTimeConstant) + " 1\"/></equality>\n";
  xml += "<actuator>\n";
  for (const char* name : {"finger_l", "finger_r"}) {
    xml += std::string("<position name=\"a") + name + "\" joint=\"j" + name + "\" kp=\"" +
           num(p.finger_gain) + "\" ctrllimited=\"true\" ctrlrange=\"0 " + num(travel) +
           "\" forcelimited=\"true\" forcerange=\"" + num(-p.grasp_force) + " " +
           num(p.grasp_force) + "\"/>\n";
  }
  xml += "</actuator>\n</mujoco>\n";
  return xml;
}

struct MujocoWorld::Model {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int hand_body = -1;
  int hand_mocap = -1;
  int first_object_body = -1;
  std::vector<int> object_qpos;  // qpos address of each object's free joint
  std::vector<int> object_qvel;
  int finger_qpos[2] = {-1, -1};
  ~Model() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }
};

MujocoWorld::MujocoWorld(const scene::Scene& scene, const PhysicsParameters& parameters,
                         const Pose& X_WG_hand)
    : model_(std::make_unique<Model>()),
      parameters_(parameters),
      bin_(bin_for(scene, parameters)),
      X_WG_hand_(X_WG_hand),
      open_opening_(scene.gripper.opening),
      parked_(scene.objects.size(), false),
      parked_pose_(scene.objects.size(), Pose::Identity()) {
  install_handlers();
  const std::string xml = world_mjcf(scene, parameters, X_WG_hand);
  // mjVFS holds 2000 file names of 1000 bytes: about 2 MB, so never on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelName, static_cast<int>(xml.size())) != 0) {
    throw SimulationError("MuJoCo: cannot hold the model in memory");
  }
  const int file = mj_findFileVFS(vfs.get(), kModelName);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[kErrorSize] = "";
  model_->m = mj_loadXML(kModelName, vfs.get(), error, kErrorSize);
  mj_deleteVFS(vfs.get());
  if (model_->m == nullptr) {
    std::string message = error;  // one line: MuJoCo's has "\nObject name = ..."
    std::replace(message.begin(), message.end(), '\n', ' ');
    throw SimulationError("MuJoCo cannot build the world: " + message);
  }
  model_->d = mj_makeData(model_->m);
  if (model_->d == nullptr) throw SimulationError("MuJoCo: cannot allocate the simulation");
  mjModel* m = model_->m;
  model_->hand_body = mj_name2id(m, mjOBJ_BODY, "hand");
  model_->hand_mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "hand_target")];
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const int body = mj_name2id(m, mjOBJ_BODY, ("o" + std::to_string(i)).c_str());
    const int joint = m->body_jntadr[body];
    model_->object_qpos.push_back(m->jnt_qposadr[joint]);
    model_->object_qvel.push_back(m->jnt_dofadr[joint]);
    if (i == 0) model_->first_object_body = body;
  }
  for (int f = 0; f < 2; ++f) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, f == 0 ? "jfinger_l" : "jfinger_r");
    model_->finger_qpos[f] = m->jnt_qposadr[joint];
  }
  // Gravity compensation of the hand and fingers (an arm's controller holds them up): a constant
  // upward force on the hand body equal to their weight.
  model_->d->xfrc_applied[6 * model_->hand_body + 2] = kGravity * m->body_subtreemass[model_->hand_body];
  set_fingers(open_opening_, parameters_.grasp_force);
  mj_forward(m, model_->d);
}

MujocoWorld::~MujocoWorld() = default;

int MujocoWorld::object_count() const { return static_cast<int>(parked_.size()); }

Pose MujocoWorld::object_pose(int i) const {
  if (parked_[i]) return parked_pose_[i];
  const mjtNum* q = model_->d->qpos + model_->object_qpos[i];
  Pose X = Pose::Identity();
  X.translation() = Vec3(q[0], q[1], q[2]);
  X.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return X;
}

double MujocoWorld::object_speed(int i) const {
  if (parked_[i]) return 0;
  const mjtNum* v = model_->d->qvel + model_->object_qvel[i];
  return Vec3(v[0], v[1], v[2]).norm();
}

double MujocoWorld::object_angular_speed(int i) const {
  if (parked_[i]) return 0;
  const mjtNum* v = model_->d->qvel + model_->object_qvel[i];
  return Vec3(v[3], v[4], v[5]).norm();
}

double MujocoWorld::object_mass(int i) const {
  return model_->m->body_mass[model_->first_object_body + i];
}

double MujocoWorld::hand_press_force(int i) const {
  const mjModel* m = model_->m;
  const mjData* d = model_->d;
  const int object = model_->first_object_body + i;
  double down = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const int b1 = m->geom_bodyid[contact.geom1];
    const int b2 = m->geom_bodyid[contact.geom2];
    const bool hand1 = m->body_rootid[b1] == model_->hand_body;
    const bool hand2 = m->body_rootid[b2] == model_->hand_body;
    if (!((hand1 && b2 == object) || (hand2 && b1 == object))) continue;
    // mj_contactForce: the force on geom2 in the contact frame (rows of `frame`: the normal,
    // from geom1 to geom2, then two tangents); z is its vertical component in W. The object
    // feels it (hand = geom1) or its opposite (object = geom1); pressing down is −z on it.
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    double z = 0;
    for (int k = 0; k < 3; ++k) z += contact.frame[3 * k + 2] * f[k];
    down += hand1 ? -z : z;
  }
  return std::max(0.0, down);
}

double MujocoWorld::max_object_speed() const {
  // An angular speed counts as the speed of a point 0.1 m from the centre (an object's size).
  constexpr double kLever = 0.1;
  double fastest = 0;
  for (int i = 0; i < object_count(); ++i) {
    fastest = std::max({fastest, object_speed(i), kLever * object_angular_speed(i)});
  }
  return fastest;
}

void MujocoWorld::park(int i) {
  if (parked_[i]) return;
  parked_pose_[i] = object_pose(i);
  parked_[i] = true;
  mjModel* m = model_->m;
  const int body = model_->first_object_body + i;
  for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
    m->geom_contype[g] = 0;
    m->geom_conaffinity[g] = 0;
  }
  step(0);
}

bool MujocoWorld::parked(int i) const { return parked_[i]; }

void MujocoWorld::set_hand(const Pose& X_WG) {
  X_WG_hand_ = X_WG;
  mjData* d = model_->d;
  const Vec3 p = X_WG.translation();
  const Eigen::Quaterniond q(X_WG.linear());
  mjtNum* pos = d->mocap_pos + 3 * model_->hand_mocap;
  mjtNum* quat = d->mocap_quat + 4 * model_->hand_mocap;
  pos[0] = p.x();
  pos[1] = p.y();
  pos[2] = p.z();
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
}

void MujocoWorld::set_fingers(double opening, double force_limit) {
  const double target = std::clamp((open_opening_ - opening) / 2, 0.0, open_opening_ / 2);
  for (int a = 0; a < 2; ++a) {
    model_->d->ctrl[a] = target;
    model_->m->actuator_forcerange[2 * a] = -force_limit;
    model_->m->actuator_forcerange[2 * a + 1] = force_limit;
  }
}

double MujocoWorld::finger_opening() const {
  const mjtNum* q = model_->d->qpos;
  return open_opening_ - q[model_->finger_qpos[0]] - q[model_->finger_qpos[1]];
}

void MujocoWorld::step(int n) {
  mjModel* m = model_->m;
  mjData* d = model_->d;
  for (int k = 0; k <= n; ++k) {
    // Parked objects stay where they were put, at rest, far below everything.
    for (int i = 0; i < object_count(); ++i) {
      if (!parked_[i]) continue;
      mjtNum* q = d->qpos + model_->object_qpos[i];
      q[0] = kParkSpacing * i;
      q[1] = 0;
      q[2] = -kParkDepth;
      q[3] = 1;
      q[4] = q[5] = q[6] = 0;
      std::fill(d->qvel + model_->object_qvel[i], d->qvel + model_->object_qvel[i] + 6, 0.0);
    }
    if (k == n) break;
    // mj_step, split where the contacts are known: drop the box–box collider's phantom contacts
    // (drop_phantom_contacts) and rebuild the constraints from the others.
    mj_step1(m, d);
    if (drop_phantom_contacts(m, d) > 0) {
      mj_makeConstraint(m, d);
      mj_transmission(m, d);
      mj_projectConstraint(m, d);
      mj_fwdVelocity(m, d);
    }
    mj_step2(m, d);
    if (d->warning[mjWARN_CONTACTFULL].number > 0 || d->warning[mjWARN_CNSTRFULL].number > 0) {
      throw SimulationError("MuJoCo: more contacts than the model has room for at t = " +
                               num(d->time) + " s");
    }
    if (d->warning[mjWARN_BADQACC].number > 0) {
      throw SimulationError("MuJoCo: the simulation became unstable at t = " +
                               num(d->time) + " s");
    }
  }
}

double MujocoWorld::time() const { return model_->d->time; }

}  // namespace tabula::sim
