#pragma once
// The far side of an IPC block: another program the run exchanges values with at each
// output time (docs/file-format.md, kind "ipc"). The run sends the block's inputs and holds
// the values that come back as the block's outputs until the next output time.

#include <string>
#include <vector>

#include "ergon/dae/flatten.h"

namespace ergon::sim {

class Exchange {
 public:
  virtual ~Exchange() = default;
  /// Before the first exchange: connects to the peer for `block`. False, with `error` saying
  /// why, when the peer is not there or refuses the names; the run then goes on without it.
  virtual bool begin(const dae::IpcBlock& block, std::string& error) = 0;
  /// One exchange at output time `t` [s]: `sent` are the block's inputs (in inputNames
  /// order), `received` gets the returns (in returnNames order). False, with `error`, when the
  /// peer has gone or did not answer in time; no further exchange is then attempted.
  virtual bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                        std::string& error) = 0;
  /// After the run (finished, failed or cancelled): an orderly goodbye. Never throws.
  virtual void end() = 0;

  /// exchange() in two halves, so that the run integrates on to the next output time while
  /// the peer answers: post() sends, collect() receives what came back for the last post.
  /// Every post() is followed by one collect() before the next post(). By default post()
  /// keeps the values and collect() does the whole exchange.
  virtual bool post(double t, const std::vector<double>& sent, std::string& error) {
    (void)error;
    postedTime_ = t;
    posted_ = sent;
    return true;
  }
  virtual bool collect(std::vector<double>& received, std::string& error) {
    return exchange(postedTime_, posted_, received, error);
  }

 private:
  double postedTime_ = 0.0;
  std::vector<double> posted_;
};

}  // namespace ergon::sim
