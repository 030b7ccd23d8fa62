#pragma once
// The RRP robot of the reference page (shared/design/reference-robot.md) as MuJoCo's MJCF,
// shared by the MuJoCo programs (robot_mujoco_benchmark: inverse dynamics along Eq. 3;
// robot_mujoco_forward: forward dynamics from effort tables with MuJoCo's RK4). No Ergon
// library: the references link MuJoCo only.
//
// The bodies' frames are the DH frames of the home pose (theta1 = theta2 = d3 = 0); each joint
// is written in its body's frame: joint i moves about or along z_{i-1} through o_{i-1}.
//   link1: o1 = (0, 0, L1), x1 = +y0, y1 = +z0, z1 = +x0; joint 1 about y1 (= z0) through
//          (0, -L1, 0) in frame 1 (the base origin);
//   link2: o2 = o1 + L2 y1, frame 2 from frame 1 by the same rotation (x2 = +z0, y2 = +x0,
//          z2 = +y0); joint 2 about y2 (= z1) through (-L2, 0, 0) in frame 2 (o1);
//   link3: o3 = o2 + L3 z2, axes of frame 2; joint 3 along z3 (= z2); the tip is o3.
// The rotation x -> y -> z -> x of frames 1 and 2 is the quaternion (1/2, 1/2, 1/2, 1/2),
// written exactly.

#include <mujoco/mujoco.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace ergon::bench {

// Geometry, material and gravity of the reference page.
constexpr double kPi = 3.14159265358979323846;
constexpr double kL1 = 0.093;      // [m] DH d1
constexpr double kL2 = 0.045;      // [m] DH a2
constexpr double kL3 = 0.2;        // [m] joint 3 to the tip at d3 = 0
constexpr double kRho = 2710.0;    // [kg/m^3] aluminium
constexpr double kGravity = 9.81;  // [m/s^2] along -z0

// Trajectory of Eq. 3: q_i(t) = A_i sin(w t).
constexpr double kAmplitude[3] = {-160.0 * kPi / 180.0, -30.0 * kPi / 180.0,
                                  -0.150};  // [rad, rad, m]
constexpr double kOmega = kPi / 10.0;       // [rad/s]

/// A link's mass [kg], centre of mass [m] and principal inertia about it [kg m^2], in its
/// DH frame (the products of inertia are zero there).
struct Link {
  double mass;
  double com[3];
  double inertia[3];
};

/// Solid cylinder of radius r and length h [m]: mass, axial and transverse inertia.
inline void cylinder(double r, double h, double& mass, double& axial, double& transverse) {
  mass = kRho * kPi * r * r * h;
  axial = mass * r * r / 2;
  transverse = mass * (3 * r * r + h * h) / 12;
}

/// The three links of the reference table, from the solid formulas.
inline void referenceLinks(Link links[3]) {
  double m, axial, transverse;
  // Link 1: cylinder r = 0.020 m, h = L1, axis y1, y1 in [-L1, 0].
  cylinder(0.020, kL1, m, axial, transverse);
  links[0] = {m, {0.0, -kL1 / 2, 0.0}, {transverse, axial, transverse}};
  // Link 2: box 0.075 x 0.030 x 0.030 m along x2, x2 in [-L2 - 0.015, 0.015].
  const double a = 0.075, b = 0.030, c = 0.030;  // [m]
  m = kRho * a * b * c;
  links[1] = {m,
              {-kL2 / 2, 0.0, 0.0},
              {m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12}};
  // Link 3: cylinder r = 0.008 m, h = 0.300 m, axis z3, z3 in [-0.300, 0].
  cylinder(0.008, 0.300, m, axial, transverse);
  links[2] = {m, {0.0, 0.0, -0.150}, {transverse, transverse, axial}};
}

/// Shortest text that reads back exactly.
inline std::string number(double v) {
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}
inline std::string vector3(const double v[3]) {
  return number(v[0]) + " " + number(v[1]) + " " + number(v[2]);
}

/// The robot as MJCF: no geometry (so no contacts), inertias as given (the compiler neither
/// derives them from geoms nor bounds nor balances them), no armature, damping or friction.
/// Lengths [m], masses [kg], inertias [kg m^2], gravity [m/s^2].
inline std::string robotMjcf(const Link links[3]) {
  std::string xml = R"(<mujoco model="robot-rrp">
  <compiler angle="radian" inertiafromgeom="false" balanceinertia="false"
            boundmass="0" boundinertia="0"/>
  <option gravity="0 0 @g"><flag contact="disable"/></option>
  <worldbody>
    <body name="link1" pos="0 0 @L1" quat="0.5 0.5 0.5 0.5">
      <joint name="joint1" type="hinge" pos="0 @-L1 0" axis="0 1 0"/>
      <inertial pos="@com1" mass="@m1" diaginertia="@I1"/>
      <body name="link2" pos="0 @L2 0" quat="0.5 0.5 0.5 0.5">
        <joint name="joint2" type="hinge" pos="@-L2 0 0" axis="0 1 0"/>
        <inertial pos="@com2" mass="@m2" diaginertia="@I2"/>
        <body name="link3" pos="0 0 @L3">
          <joint name="joint3" type="slide" axis="0 0 1"/>
          <inertial pos="@com3" mass="@m3" diaginertia="@I3"/>
          <site name="tip" pos="0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";
  // The numbers in place of their @names (longest names first, so @-L1 before @L1).
  const std::pair<std::string, std::string> values[] = {{"@-L1", number(-kL1)},
                                                        {"@-L2", number(-kL2)},
                                                        {"@L1", number(kL1)},
                                                        {"@L2", number(kL2)},
                                                        {"@L3", number(kL3)},
                                                        {"@g", number(-kGravity)},
                                                        {"@com1", vector3(links[0].com)},
                                                        {"@com2", vector3(links[1].com)},
                                                        {"@com3", vector3(links[2].com)},
                                                        {"@m1", number(links[0].mass)},
                                                        {"@m2", number(links[1].mass)},
                                                        {"@m3", number(links[2].mass)},
                                                        {"@I1", vector3(links[0].inertia)},
                                                        {"@I2", vector3(links[1].inertia)},
                                                        {"@I3", vector3(links[2].inertia)}};
  for (const auto& [name, value] : values)
    for (std::size_t at = xml.find(name); at != std::string::npos;
         at = xml.find(name, at + value.size()))
      xml.replace(at, name.size(), value);
  if (xml.find('@') != std::string::npos)
    throw std::logic_error("robotMjcf: a placeholder is left");
  return xml;
}

/// Loads an MJCF text through MuJoCo's virtual file system; throws with the parser's message.
inline mjModel* loadMjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "robot.xml", static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("robot.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  return m;
}

/// Throws unless `got` equals `want` to rounding (relative 1e-15, absolute 1e-300).
inline void expectKept(const char* what, int index, double got, double want) {
  if (std::abs(got - want) > 1e-15 * std::abs(want) + 1e-300)
    throw std::runtime_error(std::string("MuJoCo changed ") + what + "[" + std::to_string(index) +
                             "]: " + number(got) + " instead of " + number(want));
}

/// Checks that the compiled model is the one written: three joints of the right kinds,
/// bodies with the given mass, centre of mass, principal inertia and frames, no armature,
/// damping, friction loss or stiffness, gravity along -z.
inline void checkModel(const mjModel* m, const Link links[3]) {
  if (m->nbody != 4 || m->njnt != 3 || m->nq != 3 || m->nv != 3 || m->nsite != 1)
    throw std::runtime_error("unexpected model size");
  const int kinds[3] = {mjJNT_HINGE, mjJNT_HINGE, mjJNT_SLIDE};
  for (int j = 0; j < 3; ++j) {
    if (m->jnt_type[j] != kinds[j] || m->jnt_bodyid[j] != j + 1)
      throw std::runtime_error("unexpected joints");
    expectKept("dof_armature", j, m->dof_armature[j], 0.0);
    expectKept("dof_damping", j, m->dof_damping[j], 0.0);
    expectKept("dof_frictionloss", j, m->dof_frictionloss[j], 0.0);
    expectKept("jnt_stiffness", j, m->jnt_stiffness[j], 0.0);
  }
  for (int i = 0; i < 3; ++i) {
    const int b = i + 1;  // body 0 is the world
    expectKept("body_mass", b, m->body_mass[b], links[i].mass);
    for (int k = 0; k < 3; ++k) {
      expectKept("body_inertia", 3 * b + k, m->body_inertia[3 * b + k], links[i].inertia[k]);
      expectKept("body_ipos", 3 * b + k, m->body_ipos[3 * b + k], links[i].com[k]);
    }
    const double identity[4] = {1.0, 0.0, 0.0, 0.0};
    const double cycle[4] = {0.5, 0.5, 0.5, 0.5};
    for (int k = 0; k < 4; ++k) {
      expectKept("body_iquat", 4 * b + k, m->body_iquat[4 * b + k], identity[k]);
      expectKept("body_quat", 4 * b + k, m->body_quat[4 * b + k], i < 2 ? cycle[k] : identity[k]);
    }
  }
  for (int k = 0; k < 3; ++k)
    expectKept("opt.gravity", k, m->opt.gravity[k], k == 2 ? -kGravity : 0.0);
}

}  // namespace ergon::bench
