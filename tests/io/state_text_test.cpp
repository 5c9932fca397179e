#include "chatter/io/state_text.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "chatter/error.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

std::string message_of(const std::vector<std::string>& lines) {
  try {
    parse_states<double>(lines);
  } catch (const error& e) {
    return e.what();
  }
  return "";
}

TEST(StateText, ReadsLinesWithoutCarriageReturns) {
  std::istringstream in("tau,w\r\n0.5,1\r\n\n2,3");
  EXPECT_EQ(read_lines(in), (std::vector<std::string>{"tau,w", "0.5,1", "", "2,3"}));
}

TEST(StateText, ALineBeyondTheLimitStopsTheReadWithItsNumber) {
  std::istringstream in("1,2\n" + std::string(50, '0'));
  try {
    read_lines(in, {10, 100});
    ADD_FAILURE() << "no error";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: longer than 10 characters"), std::string::npos) << e.what();
  }
  std::istringstream many("1,1\n1,1\n1,1\n");
  EXPECT_THROW(read_lines(many, {10, 2}), error);
  std::istringstream enough("1,1\n1,1\n");
  EXPECT_EQ(read_lines(enough, {10, 2}).size(), 2U);
}

// Found by fuzz/fuzz_state_text.cpp: a last line without its newline is a line, so it can be one past the limit.
TEST(StateText, ALastLineWithoutNewlineCountsAgainstTheLimit) {
  std::istringstream over("1,1\n1,1\n1,1");
  EXPECT_THROW(read_lines(over, {10, 2}), error);
  std::istringstream enough("1,1\n1,1");
  EXPECT_EQ(read_lines(enough, {10, 2}).size(), 2U);
}

TEST(StateText, ParsesHeaderBlanksAndSpaces) {
  const auto s = parse_states<double>({"tau,w", "", " 0.25 , 1.5 ", "\t-3,0"});
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0], (impact_state<double>{0.25, 1.5}));
  EXPECT_EQ(s[1], (impact_state<double>{-3, 0}));
  // At the type's precision, not through double.
  EXPECT_NE(parse_states<quad>({"0.1,0"})[0].tau, quad(0.1));
}

TEST(StateText, ErrorsNameTheLineAndTheRule) {
  EXPECT_NE(message_of({"tau,w", "1,-2"}).find("line 2: w '-2': w must be >= 0"), std::string::npos);
  EXPECT_NE(message_of({"1;2"}).find("line 1: '1;2' is not of the form tau,w"), std::string::npos);
  EXPECT_NE(message_of({"1,2,3"}).find("not of the form"), std::string::npos);
  EXPECT_NE(message_of({"0,1", "nan,1"}).find("line 2: tau: 'nan'"), std::string::npos);
  EXPECT_NE(message_of({"tau,w", "tau,w"}).find("line 2: tau: 'tau'"), std::string::npos);  // one header only
}

// Found by fuzz/fuzz_state_text.cpp: '-1e-400' rounds to -0 in double, which passed w >= 0,
// while quad refused it; the rule is on the number as typed, in every precision.
TEST(StateText, ANegativeVelocityIsRefusedEvenWhereItRoundsToZero) {
  EXPECT_NE(message_of({"0,-1e-400"}).find("line 1: w '-1e-400': w must be >= 0"), std::string::npos);
  EXPECT_THROW(parse_states<quad>({"0,-1e-5000"}), error);
  EXPECT_THROW(parse_states<long double>({"0,-0.0001e-5000"}), error);
  // Zero keeps its sign as typed and is allowed.
  for (const char* zero : {"0,-0", "0,-0.000e-99999", "0,0e-400"}) {
    const auto s = parse_states<double>({zero});
    ASSERT_EQ(s.size(), 1U) << zero;
    EXPECT_EQ(s[0].w, 0.0) << zero;
  }
}

}  // namespace
}  // namespace chatter
