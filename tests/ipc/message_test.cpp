// Round trips and malformed lines of ergon::ipc::Message.

#include "ergon/ipc/message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "ergon/base/error.h"

namespace ergon::ipc {
namespace {

// Parses `line` (LF stripped when present) and expects success.
Message parseOk(std::string line) {
  if (!line.empty() && line.back() == '\n') line.pop_back();
  Message m;
  ProtocolError e;
  EXPECT_TRUE(Message::parse(line, m, e)) << line << " -> " << toString(e.code) << ": " << e.text;
  return m;
}

// Parses `line` and expects failure with `code`; returns the error.
ProtocolError parseBad(const std::string& line, ErrorCode code) {
  Message m;
  ProtocolError e;
  EXPECT_FALSE(Message::parse(line, m, e)) << line;
  EXPECT_EQ(toString(e.code), toString(code)) << line << " -> " << e.text;
  EXPECT_FALSE(e.text.empty());
  return e;
}

// True when a and b are the same double bit for bit.
bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Message, HelloRoundTrip) {
  Message hello = Message::hello({"theta1", "theta2", "d3"}, {"px", "py", "pz"});
  EXPECT_EQ(hello.format(), "HELLO ergon-ipc 1 joints 3 theta1 theta2 d3 returns 3 px py pz\n");
  Message back = parseOk(hello.format());
  EXPECT_EQ(back.kind, MessageKind::Hello);
  EXPECT_EQ(back.jointNames, hello.jointNames);
  EXPECT_EQ(back.returnNames, hello.returnNames);
  EXPECT_EQ(parseOk("HELLO ergon-ipc 1 joints 0 returns 0").jointNames.size(), 0u);
  EXPECT_EQ(parseOk("HELLO ergon-ipc 1 joints 1 arm.j[1]:a/b-c_d returns 0").jointNames[0],
            "arm.j[1]:a/b-c_d");
}

TEST(Message, OtherKindsRoundTrip) {
  EXPECT_EQ(Message::ready().format(), "READY ergon-ipc 1\n");
  EXPECT_EQ(parseOk("READY ergon-ipc 1").kind, MessageKind::Ready);
  EXPECT_EQ(Message::bye().format(), "BYE\n");
  EXPECT_EQ(parseOk("BYE").kind, MessageKind::Bye);
  EXPECT_EQ(Message::step(7, 0.25, {1, -0.5}).format(), "STEP 7 0.25 1 -0.5\n");
  EXPECT_EQ(Message::reply(7, 0.25, {}).format(), "REPLY 7 0.25\n");
  Message err = parseOk(Message::error(3, ErrorCode::TooLong, "a  b\tc\x01").format());
  EXPECT_EQ(err.kind, MessageKind::Error);
  EXPECT_EQ(err.seq, 3u);
  EXPECT_EQ(err.code, ErrorCode::TooLong);
  EXPECT_EQ(err.text, "a b c?");
  EXPECT_EQ(parseOk("ERROR 0 internal").text, "");
}

TEST(Message, NumbersAreExact) {
  // Awkward doubles and seeded random bit patterns read back bit for bit.
  std::vector<double> values = {0.1,
                                -0.0,
                                1e-7,
                                6.02214076e23,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -M_PI,
                                1.0 / 3.0};
  std::mt19937_64 rng(12345);
  while (values.size() < 2000) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  Message m = parseOk(Message::step(1, 0.1, values).format());
  ASSERT_EQ(m.values.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_TRUE(sameBits(m.values[i], values[i])) << i << ": " << values[i];
  // Texts other peers may write (printf %.17g) are read as well.
  EXPECT_EQ(parseOk("STEP 1 0.10000000000000001 1E+05 2e-3 007").values,
            (std::vector<double>{1e5, 2e-3, 7}));
}

TEST(Message, SendingNonFiniteIsAnInternalError) {
  EXPECT_THROW(Message::step(1, 0, {std::nan("")}).format(), InternalError);
  EXPECT_THROW(Message::step(1, INFINITY, {}).format(), InternalError);
  EXPECT_THROW(Message::hello({"bad name"}, {}).format(), InternalError);
}

TEST(Message, BadKeyword) {
  parseBad("HELO ergon-ipc 1 joints 0 returns 0", ErrorCode::Keyword);
  parseBad("step 1 0 1", ErrorCode::Keyword);
  parseBad("REPLIES 1 0", ErrorCode::Keyword);
}

TEST(Message, BadCharactersAndSpaces) {
  parseBad("", ErrorCode::Syntax);
  parseBad(" STEP 1 0", ErrorCode::Syntax);
  parseBad("STEP 1 0 ", ErrorCode::Syntax);
  parseBad("STEP 1  0", ErrorCode::Syntax);
  parseBad("STEP 1\t0", ErrorCode::Syntax);
  parseBad("STEP 1 0\r", ErrorCode::Syntax);
  parseBad("STEP 1 0 \xc3\xa9", ErrorCode::Syntax);
  parseBad("STEP", ErrorCode::Syntax);
  parseBad("STEP 1", ErrorCode::Syntax);
  parseBad("BYE now", ErrorCode::Syntax);
  parseBad("READY ergon-ipc 1 x", ErrorCode::Syntax);
  parseBad("ERROR 1 nosuchcode text", ErrorCode::Syntax);
}

TEST(Message, NonNumeric) {
  parseBad("STEP x 0 1", ErrorCode::Number);
  parseBad("STEP -1 0 1", ErrorCode::Number);
  parseBad("STEP 01 0 1", ErrorCode::Number);
  parseBad("STEP 18446744073709551616 0 1", ErrorCode::Number);
  EXPECT_EQ(parseBad("STEP 4 0 1 abc", ErrorCode::Number).seq, 4u);
  for (const char* v : {"+1", ".5", "5.", "1e", "0x1p3", "1,5", "1e+", "--1", "1.2.3"})
    parseBad(std::string("STEP 1 0 ") + v, ErrorCode::Number);
  parseBad("STEP 1 1e999 0", ErrorCode::Number);
  parseBad("HELLO ergon-ipc 1 joints x returns 0", ErrorCode::Number);
}

TEST(Message, NaNAndInfinity) {
  for (const char* v : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "+INF", "nan(0x1)"})
    EXPECT_EQ(parseBad(std::string("REPLY 2 0 ") + v, ErrorCode::NonFinite).seq, 2u) << v;
  parseBad("STEP 1 nan 0", ErrorCode::NonFinite);
}

TEST(Message, UnknownVersion) {
  parseBad("HELLO ergon-ipc 2 joints 0 returns 0", ErrorCode::Version);
  parseBad("HELLO other-ipc 1 joints 0 returns 0", ErrorCode::Version);
  parseBad("READY ergon-ipc 0", ErrorCode::Version);
  parseBad("READY ergon-ipc 01", ErrorCode::Version);
}

// A line that ends before a required field is a syntax error (section 5), whatever the
// field: protocol name, version, a count, a list keyword, a seq or a code.
TEST(Message, MissingFieldsAreSyntax) {
  for (const char* line :
       {"HELLO", "HELLO ergon-ipc", "HELLO ergon-ipc 1", "HELLO ergon-ipc 1 joints",
        "HELLO ergon-ipc 1 joints 0", "HELLO ergon-ipc 1 joints 1 a",
        "HELLO ergon-ipc 1 joints 1 a returns", "READY", "READY ergon-ipc", "STEP", "STEP 1",
        "REPLY", "REPLY 3", "ERROR", "ERROR 1"})
    parseBad(line, ErrorCode::Syntax);
  // A field that is there but wrong keeps its own code.
  parseBad("HELLO ergon-ipc 2 joints 0 returns 0", ErrorCode::Version);
  parseBad("HELLO ergon-ipc 1 joints x returns 0", ErrorCode::Number);
  parseBad("ERROR x syntax", ErrorCode::Number);
}

TEST(Message, HelloCountsAndNames) {
  parseBad("HELLO ergon-ipc 1 joints 3 a b returns 0", ErrorCode::Count);
  parseBad("HELLO ergon-ipc 1 joints 1 a b returns 0", ErrorCode::Count);
  parseBad("HELLO ergon-ipc 1 joints 1 a returns 2 x", ErrorCode::Count);
  parseBad("HELLO ergon-ipc 1 joints 1 a returns 1 x y", ErrorCode::Count);
  parseBad("HELLO ergon-ipc 1 joints 2 a a returns 0", ErrorCode::Name);
  parseBad("HELLO ergon-ipc 1 joints 1 a=b returns 0", ErrorCode::Name);
  parseBad("HELLO ergon-ipc 1 joints 1 " + std::string(129, 'a') + " returns 0", ErrorCode::Name);
  parseBad("HELLO ergon-ipc 1 1 a returns 0", ErrorCode::Syntax);
}

TEST(Message, OverLongLine) {
  // 65535 characters plus the LF is the limit; one more is too long.
  std::string fits = "STEP 1 0";
  while (fits.size() < kMaxLineLength - 1)
    fits += " 1";
  fits.resize(kMaxLineLength - 1);
  if (fits.back() == ' ') fits.back() = '1';
  parseOk(fits);
  parseBad(fits + "1", ErrorCode::TooLong);
}

TEST(Message, SanitizeText) {
  EXPECT_EQ(sanitizeText("  a\n\nb  "), "a b");
  EXPECT_EQ(sanitizeText(std::string(5000, 'x')).size(), 1024u);
}

}  // namespace
}  // namespace ergon::ipc
