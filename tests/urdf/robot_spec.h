#pragma once
// The test robots as numbers: each test writes its URDF from them and builds its oracle (KDL,
// MuJoCo) from the same numbers, then imports the URDF (as `ergon import-urdf` does) and runs the
// model.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ergon/urdf/urdf_import.h"
#include "model_run.h"
#include "temp_dir.h"

namespace ergon::urdf_test {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// A link: mass [kg], its <inertial> origin (xyz [m], rpy [rad]) and the inertia tensor in that
/// frame [kg m^2]; mass 0 for a massless link (no <inertial>).
struct LinkSpec {
  std::string name;
  double mass = 0.0;
  Vec3 com, rpy;
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
};

/// A link without mass (a frame).
inline LinkSpec massless(const std::string& name) {
  LinkSpec l;
  l.name = name;
  return l;
}

/// A joint with its motion q(t) = offset + speed t + amplitude sin(omega t + phase) [rad or m].
struct JointSpec {
  std::string name, type, parent, child;
  Vec3 xyz, rpy, axis{0, 0, 1};
  double offset = 0.0, amplitude = 0.0, omega = 0.0, phase = 0.0;
  double speed = 0.0;  ///< [rad/s or m/s]

  bool moving() const { return type != "fixed"; }
  double q(double t) const { return offset + speed * t + amplitude * std::sin(omega * t + phase); }
  double qd(double t) const { return speed + amplitude * omega * std::cos(omega * t + phase); }
  double qdd(double t) const { return -amplitude * omega * omega * std::sin(omega * t + phase); }
};

struct RobotSpec {
  std::string name;
  std::vector<LinkSpec> links;  ///< the root first
  std::vector<JointSpec> joints;
  std::string extra;  ///< more URDF inside <robot> (the <mujoco> compiler settings)
  std::map<std::string, std::string> visuals;  ///< link name -> its <visual> elements (URDF)
};

/// Shortest round-trip text of a number.
inline std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

inline std::string vec(const Vec3& v) {
  return num(v.x) + " " + num(v.y) + " " + num(v.z);
}

/// The URDF text of a spec.
inline std::string urdfText(const RobotSpec& spec) {
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"" + spec.name + "\">\n" + spec.extra;
  for (const LinkSpec& l : spec.links) {
    s += "  <link name=\"" + l.name + "\">\n";
    if (l.mass > 0)
      s += "    <inertial><origin xyz=\"" + vec(l.com) + "\" rpy=\"" + vec(l.rpy) +
           "\"/><mass value=\"" + num(l.mass) + "\"/><inertia ixx=\"" + num(l.ixx) + "\" ixy=\"" +
           num(l.ixy) + "\" ixz=\"" + num(l.ixz) + "\" iyy=\"" + num(l.iyy) + "\" iyz=\"" +
           num(l.iyz) + "\" izz=\"" + num(l.izz) + "\"/></inertial>\n";
    auto v = spec.visuals.find(l.name);
    s += (v == spec.visuals.end() ? "" : v->second) + "  </link>\n";
  }
  for (const JointSpec& j : spec.joints) {
    s += "  <joint name=\"" + j.name + "\" type=\"" + j.type + "\"><parent link=\"" + j.parent +
         "\"/><child link=\"" + j.child + "\"/><origin xyz=\"" + vec(j.xyz) + "\" rpy=\"" +
         vec(j.rpy) + "\"/><axis xyz=\"" + vec(j.axis) + "\"/>";
    if (j.type == "revolute" || j.type == "prismatic")
      s += "<limit lower=\"-10\" upper=\"10\" effort=\"1000\" velocity=\"10\"/>";
    s += "<dynamics damping=\"0\" friction=\"0\"/></joint>\n";
  }
  return s + "</robot>\n";
}

/// The --motion expressions of a spec's moving joints.
inline std::map<std::string, std::string> motions(const RobotSpec& spec) {
  std::map<std::string, std::string> m;
  for (const JointSpec& j : spec.joints)
    if (j.moving())
      m[j.name] = num(j.offset) + " + " + num(j.speed) + "*t + " + num(j.amplitude) + "*sin(" +
                  num(j.omega) + "*t + " + num(j.phase) + ")";
  return m;
}

/// Imports the spec's URDF into `dir` as ergon import-urdf does, with the library found through
/// ERGON_LIBRARY_PATH, and runs the model at its own settings.
inline test::ModelRun importAndRun(const RobotSpec& spec, const test::TempDir& dir,
                                   const std::string& tip,
                                   urdf::Drive drive = urdf::Drive::Velocity,
                                   const std::function<void(sim::RunRequest&)>& adjust = {}) {
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  const std::string urdfFile = dir.file(spec.name + ".urdf");
  {
    FILE* f = std::fopen(urdfFile.c_str(), "w");
    const std::string text = urdfText(spec);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  urdf::ImportSettings settings;
  settings.tipLink = tip;
  settings.drive = drive;
  settings.motions = motions(spec);
  const urdf::ImportOutput output = urdf::importUrdf(urdfFile, {}, settings);
  urdf::writeImport(output, dir.file("out"));
  return test::runModelFile(dir.file("out/" + output.modelFile), {}, adjust);
}

/// Prints and records a measured quantity.
inline void report(const std::string& what, double value) {
  std::printf("[measured] %s: %.3g\n", what.c_str(), value);
  ::testing::Test::RecordProperty(what, num(value));
}

}  // namespace ergon::urdf_test
