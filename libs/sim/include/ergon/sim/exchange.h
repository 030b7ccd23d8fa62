#pragma once
// The far side of an IPC block: another program the run exchanges values with at each
// output time (docs/file-format.md, kind "ipc"). The run sends the block's inputs and holds
// the values that come back as the block's outputs for that output time.
//
// A run calls a peer from a thread of its own (begin, then the exchanges in time order, then
// end), so that the integration goes on while the peer starts and answers; a peer is used by
// one run at a time and needs no locking of its own.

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
  /// order), `received` gets the returns (in returnNames order). Three outcomes:
  /// - true with `error` empty: `received` holds the peer's answer;
  /// - true with `error` set: this sample failed but the session goes on (a bad reply, or an
  ///   ERROR about this STEP: docs/protocol.md section 6); `received` holds one NaN per
  ///   return, the run records that sample's outputs as empty and makes the next exchange;
  /// - false with `error`: the peer has gone or did not answer in time; no further exchange
  ///   is then attempted.
  virtual bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                        std::string& error) = 0;
  /// After the run (finished, failed or cancelled): an orderly goodbye. Never throws.
  virtual void end() = 0;
};

}  // namespace ergon::sim
