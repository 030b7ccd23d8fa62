#pragma once
// The test robots of the oracle tests, as numbers (robot_spec.h).

#include "robot_spec.h"

namespace ergon::urdf_test {

// Two links swinging in the x-z plane about y, hanging from a point 1 m up; a massless tool
// frame on the lower link.
inline RobotSpec pendulum() {
  RobotSpec s;
  s.name = "pendulum";
  s.links = {massless("base"),
             {"upper", 1.5, {0, 0, -0.25}, {}, 0.03, 0, 0, 0.03, 0, 0.002},
             {"lower", 1.0, {0, 0, -0.2}, {}, 0.015, 0, 0, 0.015, 0, 0.001},
             massless("tool")};
  s.joints = {
      {"shoulder", "revolute", "base", "upper", {0, 0, 1}, {}, {0, 1, 0}, 0.2, 0.8, 1.1, 0.0},
      {"elbow", "continuous", "upper", "lower", {0, 0, -0.5}, {}, {0, 1, 0}, -0.3, 1.2, 0.7, 0.5},
      {"tool_joint", "fixed", "lower", "tool", {0, 0, -0.4}, {}, {0, 0, 1}}};
  return s;
}

// Six revolute joints with offset and rotated joint frames, oblique axes, links with offset and
// rotated inertial frames and full inertia tensors, and a massless tool frame.
inline RobotSpec arm6() {
  RobotSpec s;
  s.name = "arm6";
  s.links = {
      massless("base"),
      {"l1", 4.0, {0.01, -0.02, 0.08}, {0.1, -0.2, 0.3}, 0.05, 0.004, -0.003, 0.04, 0.002, 0.03},
      {"l2", 3.5, {0.2, 0.01, 0.02}, {-0.4, 0.1, 0.25}, 0.02, -0.002, 0.001, 0.09, 0.003, 0.085},
      {"l3", 2.5, {0.15, -0.01, -0.03}, {0.3, 0.5, -0.1}, 0.015, 0.001, 0.002, 0.05, -0.001, 0.045},
      {"l4",
       1.2,
       {0.02, 0.03, 0.01},
       {1.2, -0.3, 0.7},
       0.004,
       0.0005,
       -0.0003,
       0.005,
       0.0004,
       0.003},
      {"l5",
       0.9,
       {-0.01, 0.04, 0.0},
       {-0.6, 0.9, 0.2},
       0.002,
       -0.0002,
       0.0001,
       0.0025,
       0.0003,
       0.0018},
      {"l6",
       0.4,
       {0.03, 0.0, 0.01},
       {0.2, 0.2, -1.0},
       0.0006,
       0.00005,
       -0.00004,
       0.0008,
       0.00003,
       0.0007},
      massless("tool0")};
  s.joints = {
      {"j1", "revolute", "base", "l1", {0, 0, 0.15}, {0, 0, 0}, {0, 0, 1}, 0.2, 0.9, 0.8, 0.0},
      {"j2",
       "revolute",
       "l1",
       "l2",
       {0, 0.12, 0.05},
       {1.5707963267948966, 0, 0},
       {0, 0, 1},
       -0.4,
       0.6,
       1.1,
       0.3},
      {"j3", "revolute", "l2", "l3", {0.4, 0, 0}, {0, 0, 0.3}, {0, 0, 1}, 0.5, 0.7, 0.9, -0.2},
      {"j4",
       "revolute",
       "l3",
       "l4",
       {0.35, 0, -0.1},
       {0, 0.2, 0},
       {0, 0.6, 0.8},
       0.0,
       1.0,
       1.3,
       0.1},
      {"j5",
       "revolute",
       "l4",
       "l5",
       {0.05, 0.1, 0},
       {-1.5707963267948966, 0, 0.1},
       {0, 0, 1},
       0.3,
       0.8,
       0.7,
       0.9},
      {"j6",
       "revolute",
       "l5",
       "l6",
       {0, 0.08, 0.02},
       {0.3, -0.2, 0.5},
       {1, 0, 0},
       -0.1,
       1.5,
       1.6,
       0.0},
      {"tool", "fixed", "l6", "tool0", {0.05, 0.01, 0.03}, {0.1, 0.2, 0.3}, {0, 0, 1}}};
  return s;
}

// A revolute, a prismatic (oblique axis, rotated frame) and a continuous joint, then a flange
// with mass on a fixed joint (a locked joint in the model) and a massless tool frame.
inline RobotSpec prismaticContinuousFlange() {
  RobotSpec s;
  s.name = "slider";
  s.links = {
      massless("base"),
      {"column", 3.0, {0.0, 0.02, 0.3}, {0.2, 0.0, -0.1}, 0.08, 0.002, 0.0, 0.08, -0.001, 0.01},
      {"carriage",
       2.0,
       {0.05, 0.0, 0.01},
       {0.0, 0.4, 0.3},
       0.01,
       0.001,
       0.0005,
       0.02,
       -0.0004,
       0.015},
      {"wheel",
       1.0,
       {0.0, 0.01, 0.05},
       {0.5, -0.2, 0.1},
       0.004,
       0.0003,
       -0.0002,
       0.005,
       0.0001,
       0.006},
      {"flange",
       0.5,
       {0.01, -0.02, 0.03},
       {-0.3, 0.6, 0.2},
       0.001,
       0.0001,
       0.00005,
       0.0012,
       -0.00008,
       0.0009},
      massless("tool0")};
  s.joints = {
      {"turn", "revolute", "base", "column", {0, 0, 0.1}, {}, {0, 0, 1}, 0.3, 1.0, 0.6, 0.2},
      {"slide",
       "prismatic",
       "column",
       "carriage",
       {0.1, 0.0, 0.5},
       {0.0, 0.3, 0.2},
       {1, 0, 1},
       0.05,
       0.15,
       0.9,
       0.4},
      {"spin",
       "continuous",
       "carriage",
       "wheel",
       {0.2, 0.05, 0.0},
       {1.5707963267948966, 0, 0},
       {0, 0, 1},
       0.0,
       0.0,
       0.0,
       0.0},
      {"mount", "fixed", "wheel", "flange", {0.0, 0.0, 0.1}, {0.1, -0.2, 0.3}, {0, 0, 1}},
      {"tool", "fixed", "flange", "tool0", {0.02, 0.0, 0.05}, {0, 0, 0.5}, {0, 0, 1}}};
  // The continuous joint turns on and on (about 2.5 turns in 10 s), with a wobble.
  s.joints[2].speed = 1.5;
  s.joints[2].amplitude = 0.4;
  s.joints[2].omega = 2.0;
  return s;
}

// Two arms on one torso: the torso turns, each arm has a shoulder and an elbow (the right one
// prismatic), each ends in a massless hand frame.
inline RobotSpec twoArms() {
  RobotSpec s;
  s.name = "twoarms";
  s.links = {
      massless("base"),
      {"torso", 10.0, {0.0, 0.0, 0.3}, {0.0, 0.0, 0.2}, 0.4, 0.01, 0.0, 0.35, 0.02, 0.2},
      {"left_upper", 2.0, {0.0, 0.15, 0.0}, {0.3, 0, 0}, 0.02, 0.001, 0.0, 0.005, 0.0, 0.02},
      {"left_lower", 1.0, {0.0, 0.12, 0.01}, {0, 0.2, 0}, 0.01, 0.0, 0.0005, 0.002, 0.0, 0.01},
      massless("left_hand"),
      {"right_upper", 2.2, {0.0, -0.15, 0.02}, {0, 0, 0.4}, 0.022, -0.001, 0.0, 0.006, 0.0, 0.021},
      {"right_lower", 0.8, {0.0, -0.1, 0.0}, {0.1, 0.1, 0.1}, 0.008, 0.0, 0.0, 0.0015, 0.0, 0.008},
      massless("right_hand")};
  s.joints = {
      {"waist", "revolute", "base", "torso", {0, 0, 0.8}, {}, {0, 0, 1}, 0.1, 0.7, 0.5, 0.0},
      {"left_shoulder",
       "revolute",
       "torso",
       "left_upper",
       {0.0, 0.2, 0.5},
       {0.2, 0, 0},
       {1, 0, 0},
       0.3,
       0.6,
       0.9,
       0.1},
      {"left_elbow",
       "revolute",
       "left_upper",
       "left_lower",
       {0.0, 0.3, 0.0},
       {},
       {1, 0, 0},
       -0.5,
       0.8,
       1.2,
       0.3},
      {"left_wrist", "fixed", "left_lower", "left_hand", {0.0, 0.25, 0.0}, {}, {0, 0, 1}},
      {"right_shoulder",
       "revolute",
       "torso",
       "right_upper",
       {0.0, -0.2, 0.5},
       {-0.2, 0, 0},
       {1, 0, 0},
       -0.2,
       0.5,
       0.8,
       0.7},
      {"right_elbow",
       "prismatic",
       "right_upper",
       "right_lower",
       {0.0, -0.3, 0.0},
       {},
       {0, -1, 0},
       0.05,
       0.08,
       1.1,
       0.2},
      {"right_wrist", "fixed", "right_lower", "right_hand", {0.0, -0.2, 0.0}, {}, {0, 0, 1}}};
  return s;
}

// A hub carrying four joints (two branch instances in the model): a revolute at an offset, a
// revolute whose origin is a pure rotation, a prismatic and a fixed tool frame; the hub turns
// on a pedestal with mass fixed to the root (ground), and the root also carries a massless
// camera frame.
inline RobotSpec star() {
  RobotSpec s;
  s.name = "star";
  s.links = {
      massless("base"),
      {"pedestal", 5.0, {0.0, 0.0, 0.1}, {}, 0.05, 0.0, 0.0, 0.05, 0.0, 0.02},
      massless("camera"),
      {"hub", 3.0, {0.01, 0.02, 0.05}, {0.1, 0.0, 0.2}, 0.02, 0.001, 0.0, 0.025, 0.0, 0.03},
      {"arm1", 1.0, {0.1, 0.0, 0.0}, {}, 0.001, 0.0, 0.0, 0.004, 0.0, 0.004},
      {"arm2", 0.8, {0.0, 0.0, 0.12}, {0.0, 0.3, 0.0}, 0.003, 0.0, 0.0002, 0.003, 0.0, 0.0008},
      {"arm3", 0.6, {0.05, 0.0, 0.0}, {}, 0.0005, 0.0, 0.0, 0.002, 0.0, 0.002},
      massless("tool")};
  s.joints = {
      {"mount", "fixed", "base", "pedestal", {0, 0, 0.2}, {}, {0, 0, 1}},
      {"lens", "fixed", "base", "camera", {0.5, 0, 1.0}, {0, 0.4, 0}, {0, 0, 1}},
      {"yaw", "revolute", "pedestal", "hub", {0, 0, 0.3}, {}, {0, 0, 1}, 0.2, 0.8, 0.9, 0.0},
      {"a1", "revolute", "hub", "arm1", {0.2, 0, 0.05}, {}, {0, 1, 0}, 0.3, 0.6, 1.2, 0.4},
      {"a2", "revolute", "hub", "arm2", {0, 0, 0}, {0.4, 0.2, 0}, {1, 0, 0}, -0.2, 0.5, 0.7, 0.1},
      {"a3", "prismatic", "hub", "arm3", {-0.2, 0, 0.1}, {0, 0, 3.0}, {1, 0, 0}, 0.05, 0.05, 1.5},
      {"a4", "fixed", "hub", "tool", {0, 0.2, 0}, {0.3, 0, 0}, {0, 0, 1}}};
  return s;
}

}  // namespace ergon::urdf_test
