#pragma once
// The error codes of the ERROR message and the description of one protocol error.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ergon::ipc {

/// Error codes carried by an ERROR message; the wire name of each is given in quotes
/// (docs/protocol.md, "Error codes").
enum class ErrorCode {
  Syntax,       ///< "syntax": not a well-formed line (characters, spaces, missing fields)
  Keyword,      ///< "keyword": unknown message keyword
  Count,        ///< "count": wrong number of values or names
  Number,       ///< "number": a field that must be a number is not one (or out of range)
  NonFinite,    ///< "non-finite": NaN or infinity
  Sequence,     ///< "sequence": sequence number or time out of order
  Unexpected,   ///< "unexpected": a message that is not allowed in the current state
  TooLong,      ///< "too-long": a line longer than kMaxLineLength bytes
  Version,      ///< "version": unknown protocol name or version
  Name,         ///< "name": an invalid or duplicate name in HELLO
  Unsupported,  ///< "unsupported": the receiver cannot provide what was asked for
  Internal,     ///< "internal": the receiver failed on its own side
};

/// The wire name of `code` ("syntax", "too-long", ...).
std::string_view toString(ErrorCode code);

/// The code whose wire name is `name`, or nothing when no code has that name.
std::optional<ErrorCode> errorCodeFromString(std::string_view name);

/// One protocol error found in a received line: what is wrong and which STEP/REPLY it
/// concerns.
struct ProtocolError {
  ErrorCode code = ErrorCode::Syntax;  ///< the error code sent back in the ERROR reply
  std::uint64_t seq = 0;               ///< seq of the offending message, 0 when unknown
  std::string text;                    ///< one-line human-readable explanation
};

}  // namespace ergon::ipc
