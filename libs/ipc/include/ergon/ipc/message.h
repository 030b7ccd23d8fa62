#pragma once
// One protocol message: its fields, its text form and the strict parser of that form.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ergon/ipc/error_code.h"

namespace ergon::ipc {

/// The protocol name sent in HELLO and READY.
inline constexpr std::string_view kProtocolName = "ergon-ipc";
/// The protocol version this library speaks.
inline constexpr int kProtocolVersion = 1;
/// The longest line allowed, in bytes, counting the terminating LF.
inline constexpr std::size_t kMaxLineLength = 65536;
/// The longest name (joint or returned value) allowed, in bytes.
inline constexpr std::size_t kMaxNameLength = 128;

/// The kinds of message (docs/protocol.md, "Messages").
enum class MessageKind {
  Hello,  ///< simulation -> visualizer: version, joint names, returned-value names
  Ready,  ///< visualizer -> simulation: handshake accepted
  Step,   ///< simulation -> visualizer: seq, time, joint values
  Reply,  ///< visualizer -> simulation: seq, time, returned values
  Error,  ///< either way: seq, error code, text
  Bye,    ///< either way: orderly end of the session
};

/// The keyword of `kind` on the wire ("HELLO", "STEP", ...).
std::string_view toString(MessageKind kind);

/// One message. Only the fields of its kind are meaningful.
struct Message {
  MessageKind kind = MessageKind::Bye;   ///< which message
  int version = kProtocolVersion;        ///< Hello, Ready: protocol version
  std::vector<std::string> jointNames;   ///< Hello: names of the joint values (dim n)
  std::vector<std::string> returnNames;  ///< Hello: names of the returned values (dim m)
  std::uint64_t seq = 0;                 ///< Step, Reply, Error: sequence number
  double t = 0.0;                        ///< Step, Reply: simulation time [s]
  std::vector<double> values;            ///< Step: joint values (dim n); Reply: (dim m)
  ErrorCode code = ErrorCode::Internal;  ///< Error: what went wrong
  std::string text;                      ///< Error: one-line explanation

  /// A HELLO declaring the joint names and the returned-value names.
  static Message hello(std::vector<std::string> jointNames, std::vector<std::string> returnNames);
  /// A READY (handshake accepted).
  static Message ready();
  /// A STEP: sequence number, time [s] and joint values.
  static Message step(std::uint64_t seq, double t, std::vector<double> values);
  /// A REPLY: sequence number of the answered STEP, its time [s] and the returned values.
  static Message reply(std::uint64_t seq, double t, std::vector<double> values);
  /// An ERROR about message `seq` (0: none or unknown).
  static Message error(std::uint64_t seq, ErrorCode code, std::string text);
  /// A BYE.
  static Message bye();

  /// Appends the line of this message, LF included, to `out`. Throws InternalError when a
  /// field cannot be sent (a non-finite number, an invalid name).
  void appendTo(std::string& out) const;
  /// The line of this message, LF included.
  std::string format() const;

  /// Appends a STEP or REPLY line (LF included) to `out` without building a Message, for the
  /// per-exchange path. Throws InternalError for another kind or a non-finite number.
  static void appendValues(std::string& out, MessageKind kind, std::uint64_t seq, double t,
                           const std::vector<double>& values);

  /// Parses one line (without its LF) strictly by the grammar of docs/protocol.md into `out`
  /// (whose vectors are reused). Returns false and fills `error` when the line is malformed.
  static bool parse(std::string_view line, Message& out, ProtocolError& error);
};

/// True when `name` is a valid joint or returned-value name (1 to kMaxNameLength characters
/// out of letters, digits and `_ . - : / [ ]`).
bool isValidName(std::string_view name);

/// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars).
void appendNumber(std::string& out, double value);

/// Makes `text` fit into an ERROR line: non-printable characters become '?', runs of spaces
/// collapse to one, leading and trailing spaces go, and it is cut to 1024 characters.
std::string sanitizeText(std::string_view text);

}  // namespace ergon::ipc
