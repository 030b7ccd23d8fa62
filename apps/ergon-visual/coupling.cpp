#include "coupling.h"

#include <algorithm>
#include <ostream>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/scene/joint_values.h"

namespace ergon::visual {

Coupling::Coupling(const scene::Scene& scene, std::ostream& out, std::ostream& err)
    : scene_(scene),
      out_(out),
      err_(err),
      joints_(scene::homeValues(scene)),
      outside_(scene.joints.size(), false),
      pose_(scene::poseAt(scene, joints_)) {}

void Coupling::measurePower(const std::vector<std::string>& efforts,
                            const std::vector<std::string>& rates) {
  power_.emplace(efforts, rates);
}

ipc::Status Coupling::connect(const std::string& directory, std::chrono::milliseconds timeout) {
  return endpoint_.connect(directory, timeout);
}

Coupling::Event Coupling::poll(std::chrono::milliseconds timeout) {
  if (!endpoint_.connected()) return Event::Ended;
  const ipc::VisualEvent e = endpoint_.receive(timeout);
  switch (e.kind) {
    case ipc::VisualEventKind::Handshake:
      return handshake(e) ? Event::Ready : Event::Nothing;
    case ipc::VisualEventKind::Step:
      step(e);
      return Event::Step;
    case ipc::VisualEventKind::Goodbye:
      out_ << "disconnected: the simulation said goodbye after " << steps_ << " steps" << std::endl;
      summarizeLimits();
      return Event::Ended;
    case ipc::VisualEventKind::Disconnected:
      out_ << "disconnected: " << (e.message.empty() ? "simulation gone" : e.message) << " after "
           << steps_ << " steps" << std::endl;
      summarizeLimits();
      return Event::Ended;
    case ipc::VisualEventKind::ProtocolError:
    case ipc::VisualEventKind::PeerError:
      err_ << "ergon-visual: " << e.message << std::endl;
      return Event::Nothing;
    case ipc::VisualEventKind::Timeout:
      break;
  }
  return Event::Nothing;
}

bool Coupling::handshake(const ipc::VisualEvent& e) {
  // Refuses the handshake with `code` and `text`, also on stderr.
  auto refuse = [&](const std::string& text) {
    err_ << "ergon-visual: refused the handshake: " << text << std::endl;
    endpoint_.replyError(0, ipc::ErrorCode::Unsupported, text);
    return false;
  };
  // The joints are matched by name: every value the simulation sends must be one of the
  // script's (a joint's name; a ball or free joint's name with the suffix of each of its
  // values, docs/protocol.md), or an effort or rate of the power view; a value it does not
  // send stays at its home value.
  returnAxes_.clear();
  if (power_) {
    const std::string missing = power_->bind(e.jointNames);
    if (!missing.empty()) return refuse(missing);
  }
  const std::vector<std::string> names = scene::valueNames(scene_);
  std::vector<int> slots;
  std::vector<bool> sent(names.size(), false);
  for (const std::string& name : e.jointNames) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end() && power_ && power_->carries(name)) {
      slots.push_back(kPowerSlot);
      continue;
    }
    if (it == names.end()) {
      std::string known;
      for (const std::string& n : names)
        known += (known.empty() ? "" : ", ") + n;
      return refuse("the script '" + scene_.source + "' has no joint '" + name + "' (it has " +
                    (known.empty() ? "none" : known) + ")");
    }
    const int found = static_cast<int>(it - names.begin());
    slots.push_back(found);
    sent[static_cast<std::size_t>(found)] = true;
  }
  // The tip coordinates in the base frame (px, py, pz; a named tip's also NAME_x, NAME_y,
  // NAME_z), and the number of joints outside their limits.
  std::vector<int> axes;
  for (const std::string& name : e.returnNames) {
    const int slot = returnSlot(name);
    if (slot == kUnknownSlot) {
      std::string known = "px, py, pz, limits";
      for (const std::string& tip : tipNames())
        known += ", " + tip + "_x, " + tip + "_y, " + tip + "_z";
      return refuse("cannot compute returned value '" + name + "' (only " + known + ")");
    }
    axes.push_back(slot);
  }
  const ipc::Status s = endpoint_.accept();
  if (!s.ok()) {
    err_ << "ergon-visual: " << s.message() << std::endl;
    return false;
  }
  // A script joint (or a value of one) the simulation does not drive is worth a note.
  const std::vector<double> home = scene::homeValues(scene_);
  for (int j = 0; j < scene_.jointCount(); ++j) {
    const scene::Joint& joint = scene_.joints[static_cast<std::size_t>(j)];
    const int first = scene::firstValue(scene_, j), count = scene::valueCount(joint.type);
    for (int k = first; k < first + count; ++k) {
      if (sent[static_cast<std::size_t>(k)]) continue;
      err_ << "ergon-visual: note: the simulation does not send joint " << j + 1 << " '"
           << names[static_cast<std::size_t>(k)] << "'; it stays at "
           << home[static_cast<std::size_t>(k)] << std::endl;
    }
  }
  jointSlots_ = slots;
  returnAxes_ = axes;
  reply_.assign(axes.size(), 0.0);
  joints_ = home;
  std::fill(outside_.begin(), outside_.end(), false);
  return true;
}

void Coupling::step(const ipc::VisualEvent& e) {
  // The kinematics; a failure (not expected: the endpoint checked count and finiteness) is
  // reported to the simulation for this step only.
  // The values in the script's joint order (the endpoint checked their count).
  std::vector<double> joints = joints_;
  for (std::size_t i = 0; i < jointSlots_.size(); ++i)
    if (jointSlots_[i] != kPowerSlot)
      joints[static_cast<std::size_t>(jointSlots_[i])] = e.values[i];
  try {
    pose_ = scene::poseAt(scene_, joints);
  } catch (const Error& error) {
    endpoint_.replyError(e.seq, ipc::ErrorCode::Internal, error.what());
    return;
  }
  for (std::size_t i = 0; i < returnAxes_.size(); ++i) {
    const int slot = returnAxes_[i];
    if (slot == kLimitsSlot)
      reply_[i] = static_cast<double>(pose_.outsideLimits.size());
    else if (slot < 3)
      reply_[i] = pose_.tipInBase[slot];
    else
      reply_[i] = pose_.moreTipsInBase[static_cast<std::size_t>(slot / 3 - 1)][slot % 3];
  }
  const ipc::Status s = endpoint_.reply(e.seq, e.t, reply_);
  if (!s.ok()) err_ << "ergon-visual: " << s.message() << std::endl;
  if (power_) power_->step(e.t, e.values, joints);
  joints_ = std::move(joints);
  t_ = e.t;
  ++steps_;
  stepsOutside_ += pose_.outsideLimits.empty() ? 0 : 1;
  reportLimits(e.t);
}

std::vector<std::string> Coupling::tipNames() const {
  std::vector<std::string> names;
  if (!scene_.tipName.empty()) names.push_back(scene_.tipName);
  for (const scene::Tip& tip : scene_.moreTips)
    names.push_back(tip.name);
  return names;
}

int Coupling::returnSlot(const std::string& name) const {
  // The tip's coordinates, the limit count, then NAME_x, NAME_y, NAME_z of a named tip: the
  // tip itself (slots 0..2) or further tip k (slots 3 (k + 1) + axis).
  if (name == "px") return 0;
  if (name == "py") return 1;
  if (name == "pz") return 2;
  if (name == "limits") return kLimitsSlot;
  if (name.size() < 3 || name[name.size() - 2] != '_') return kUnknownSlot;
  const std::string tip = name.substr(0, name.size() - 2);
  const char axis = name.back();
  if (axis != 'x' && axis != 'y' && axis != 'z') return kUnknownSlot;
  const int offset = axis - 'x';
  if (!tip.empty() && tip == scene_.tipName) return offset;
  for (std::size_t k = 0; k < scene_.moreTips.size(); ++k)
    if (scene_.moreTips[k].name == tip) return 3 * static_cast<int>(k + 1) + offset;
  return kUnknownSlot;
}

void Coupling::reportLimits(double t) {
  std::vector<bool> now(outside_.size(), false);
  for (const scene::LimitViolation& v : pose_.outsideLimits) {
    const std::size_t i = static_cast<std::size_t>(v.joint - 1);
    now[i] = true;
    if (outside_[i]) continue;
    const bool revolute = scene_.joints[i].type == scene::JointType::kRevolute;
    err_ << "ergon-visual: t = " << t << " s: joint " << v.joint << " '" << v.name
         << "' = " << v.value << (revolute ? " rad" : " m") << " is outside its limits [" << v.lower
         << ", " << v.upper << "]" << std::endl;
  }
  for (std::size_t i = 0; i < now.size(); ++i)
    if (outside_[i] && !now[i])
      err_ << "ergon-visual: t = " << t << " s: joint " << i + 1 << " '" << scene_.joints[i].name
           << "' is back within its limits" << std::endl;
  outside_ = now;
}

void Coupling::summarizeLimits() {
  if (stepsOutside_ > 0)
    err_ << "ergon-visual: " << stepsOutside_ << " of " << steps_
         << " steps had a joint out of its limits" << std::endl;
}

void Coupling::goodbye() {
  if (endpoint_.connected()) endpoint_.goodbye(std::chrono::milliseconds(1000));
}

}  // namespace ergon::visual
