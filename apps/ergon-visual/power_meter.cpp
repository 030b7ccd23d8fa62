#include "power_meter.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace ergon::visual {

PowerMeter::PowerMeter(std::vector<std::string> efforts, std::vector<std::string> rates)
    : efforts_(std::move(efforts)), rates_(std::move(rates)), watts_(efforts_.size(), 0.0) {}

bool PowerMeter::carries(const std::string& name) const {
  return std::find(efforts_.begin(), efforts_.end(), name) != efforts_.end() ||
         std::find(rates_.begin(), rates_.end(), name) != rates_.end();
}

std::string PowerMeter::bind(const std::vector<std::string>& names) {
  // Each effort and rate by name among the values of every STEP.
  const auto find = [&](const std::vector<std::string>& wanted, const char* option,
                        std::vector<std::size_t>& at) -> std::string {
    at.clear();
    for (const std::string& name : wanted) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        std::string known;
        for (const std::string& n : names)
          known += (known.empty() ? "" : ", ") + n;
        return std::string(option) + ": the simulation sends no value '" + name +
               "' (its HELLO names " + (known.empty() ? "none" : known) + ")";
      }
      at.push_back(static_cast<std::size_t>(it - names.begin()));
    }
    return "";
  };
  std::string error = find(efforts_, "--power", effortAt_);
  if (error.empty()) error = find(rates_, "--power-rates", rateAt_);
  // A new session: no previous STEP, nothing seen yet.
  std::fill(watts_.begin(), watts_.end(), 0.0);
  lastJoints_.clear();
  stepped_ = false;
  largest_ = 0.0;
  return error;
}

void PowerMeter::step(double t, const std::vector<double>& values,
                      const std::vector<double>& joints) {
  // Each joint's rate: the simulation's value, else the backward difference quotient of the
  // last two STEPs (unknown, so 0, at the first; a STEP at the previous one's time keeps the
  // last power).
  if (rateAt_.empty() && stepped_ && !(t > lastT_)) return;
  for (std::size_t j = 0; j < efforts_.size(); ++j) {
    double rate = 0.0;
    if (!rateAt_.empty())
      rate = values[rateAt_[j]];
    else if (stepped_)
      rate = (joints[j] - lastJoints_[j]) / (t - lastT_);
    watts_[j] = values[effortAt_[j]] * rate;
    largest_ = std::max(largest_, std::abs(watts_[j]));
  }
  lastJoints_ = joints;
  lastT_ = t;
  stepped_ = true;
}

double PowerMeter::scale(double range) const {
  if (range > 0.0) return range;
  return largest_ > 0.0 ? largest_ : 1.0;
}

std::string powerText(const PowerMeter& meter, int digits) {
  std::ostringstream text;
  text.precision(digits);
  for (std::size_t j = 0; j < meter.efforts().size(); ++j)
    text << (j == 0 ? "" : ", ") << meter.efforts()[j] << " " << meter.watts()[j] << " W";
  return text.str();
}

}  // namespace ergon::visual
