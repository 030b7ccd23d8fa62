// libFuzzer entry point for the IPC message parser (libs/ipc, docs/protocol.md section 3):
// the input is split into lines at LF as a reader would, and each line is parsed strictly.
// A line that parses must format to a line that parses to the same message and formats to
// the same bytes again; a line that is refused must yield an ERROR answer that is itself a
// valid line carrying the same code and seq. Any exception, a crash or a mismatch aborts.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "ergon/ipc/error_code.h"
#include "ergon/ipc/message.h"

namespace {

using namespace ergon::ipc;

// Aborts with a message: libFuzzer (or fuzz_replay) records the input.
[[noreturn]] void fail(const std::string& what, std::string_view line) {
  std::fprintf(stderr, "fuzz_ipc_message: %s\nline: %.*s\n", what.c_str(),
               static_cast<int>(line.size() > 400 ? 400 : line.size()), line.data());
  std::abort();
}

// Bit-for-bit equality of two doubles (so that -0 and 0 differ, as on the wire).
bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Two parsed messages carry the same fields of their kind.
bool sameMessage(const Message& a, const Message& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case MessageKind::Hello:
      return a.version == b.version && a.jointNames == b.jointNames &&
             a.returnNames == b.returnNames;
    case MessageKind::Ready:
      return a.version == b.version;
    case MessageKind::Step:
    case MessageKind::Reply:
      if (a.seq != b.seq || !sameBits(a.t, b.t) || a.values.size() != b.values.size()) return false;
      for (std::size_t i = 0; i < a.values.size(); ++i)
        if (!sameBits(a.values[i], b.values[i])) return false;
      return true;
    case MessageKind::Error:
      return a.seq == b.seq && a.code == b.code && a.text == b.text;
    case MessageKind::Bye:
      return true;
  }
  return false;
}

// The formatted line of `m` without its LF.
std::string lineOf(const Message& m, std::string_view source) {
  std::string out;
  try {
    m.appendTo(out);
  } catch (const std::exception& e) {
    fail(std::string("a parsed message cannot be formatted: ") + e.what(), source);
  }
  if (out.empty() || out.back() != '\n') fail("a formatted message does not end with LF", source);
  out.pop_back();
  return out;
}

// One received line (without its LF): parse, then check the round trip or the error answer.
void checkLine(std::string_view line) {
  Message parsed;
  ProtocolError error;
  if (Message::parse(line, parsed, error)) {
    // Round trip: format, parse again, same message; formatting is then a fixed point. (Numbers
    // may be respelled, e.g. 1e22 as 1e+22, so a formatted line may be longer than the input.)
    const std::string once = lineOf(parsed, line);
    if (once.size() + 1 > kMaxLineLength) return;
    Message again;
    ProtocolError againError;
    if (!Message::parse(once, again, againError))
      fail("the formatted line does not parse: " + againError.text + "\nformatted: " + once, line);
    if (parsed.kind == MessageKind::Error) {
      // ERROR texts are sanitized (cut to 1024 characters) when sent: compare the lines.
      if (lineOf(again, line) != once) fail("ERROR round trip changed the line", line);
    } else if (!sameMessage(parsed, again)) {
      fail("format and parse again changed the message\nformatted: " + once, line);
    }
    return;
  }

  // Refused: the ERROR answer is a valid line naming the same code and seq.
  if (error.text.empty()) fail("a refusal without a text", line);
  const std::string answer = lineOf(Message::error(error.seq, error.code, error.text), line);
  if (answer.size() + 1 > kMaxLineLength) fail("the ERROR answer is too long", line);
  Message reply;
  ProtocolError replyError;
  if (!Message::parse(answer, reply, replyError))
    fail("the ERROR answer does not parse: " + replyError.text + "\nanswer: " + answer, line);
  if (reply.kind != MessageKind::Error || reply.code != error.code || reply.seq != error.seq)
    fail("the ERROR answer carries another code or seq\nanswer: " + answer, line);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Lines as a reader splits them; a final piece without LF is a line too (the peer closed).
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start < bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    checkLine(bytes.substr(start, end - start));
    start = end + 1;
  }
  return 0;
}
