#pragma once
// PowerMeter: the power view of a coupled run (ergon-visual --pipe ... --power E1,E2,...). The
// simulation sends each joint's drive effort, and optionally its rate, among the values of
// every STEP, named in HELLO (docs/protocol.md); the meter finds them by name and computes the
// power each drive delivers, effort x rate, with the largest |power| seen so far for the
// colour bar (docs/visual-script.md, "Power view in a coupled run").

#include <cstddef>
#include <string>
#include <vector>

namespace ergon::visual {

/// The power of each joint's drive, from the values of the STEPs of one session.
class PowerMeter {
 public:
  /// `efforts` (dim n, in joint order): the HELLO names of the joints' drive efforts [N m]/[N];
  /// `rates` (empty, or dim n): the HELLO names of the joints' rates [rad/s]/[m/s]; empty: each
  /// rate is the difference quotient of the joint's values of the last two STEPs.
  PowerMeter(std::vector<std::string> efforts, std::vector<std::string> rates);

  /// True when `name` is one of the effort or rate names (a value that is not a joint).
  bool carries(const std::string& name) const;
  /// Finds every effort and rate among `names` (HELLO's, in the order of the STEP values) and
  /// starts a new session. Returns "" when all are there, else the message naming the first
  /// missing one and the names HELLO has.
  std::string bind(const std::vector<std::string>& names);
  /// One STEP at `t` [s]: `values` in HELLO's order, `joints` (dim n) the joint values
  /// [rad]/[m] in the script's order. At the first STEP of a session without rate names the
  /// rates are unknown and the power is 0; a later STEP at the previous one's time keeps the
  /// last power.
  void step(double t, const std::vector<double>& values, const std::vector<double>& joints);

  /// [W] (dim n) the power each joint's drive delivers at the last STEP: effort x rate,
  /// positive where the drive delivers power to the mechanism, negative where it absorbs it.
  const std::vector<double>& watts() const { return watts_; }
  /// [W] the largest |power| of any joint at any STEP of the session so far (0 before any).
  double largest() const { return largest_; }
  /// [W] the colour bar's half range: `range` when > 0 (--power-range), else the largest
  /// |power| so far (1 W while there is none).
  double scale(double range) const;
  /// The HELLO names of the efforts (dim n).
  const std::vector<std::string>& efforts() const { return efforts_; }
  /// True when the rates come from the simulation (rate names given).
  bool exactRates() const { return !rates_.empty(); }

 private:
  std::vector<std::string> efforts_;
  std::vector<std::string> rates_;
  std::vector<std::size_t> effortAt_;  // (dim n) index of each effort in the STEP values
  std::vector<std::size_t> rateAt_;    // (dim n or 0) index of each rate in the STEP values
  std::vector<double> watts_;          // (dim n) [W]
  std::vector<double> lastJoints_;     // the previous STEP's joint values (no rate names)
  double lastT_ = 0.0;                 // [s] the previous STEP's time
  bool stepped_ = false;               // a STEP of this session was seen
  double largest_ = 0.0;               // [W]
};

/// The power of each joint at the last STEP as text, "tau1 0.0123 W, tau2 -0.5 W, ..." (each
/// named by its effort), with `digits` significant digits.
std::string powerText(const PowerMeter& meter, int digits);

}  // namespace ergon::visual
