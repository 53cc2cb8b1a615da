// The binary encoding's bytes for the record that makes up most of a full trace, against the
// layout docs/trace-format.md gives field by field: what keeps a faster encoder writing the
// same trace.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "fdit/trace/binary_codec.h"

namespace fdit::trace {
namespace {

void varintBytes(std::uint64_t v, std::string& out) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7F) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

void doubleBytes(double x, std::string& out) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  for (int i = 0; i < 8; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xFF);
}

// A charge list as the format describes it: a count, then per charge the id (varint), the sign
// (one byte), both distances (little-endian doubles) and the force (a count and its doubles).
std::string documentedCharges(const std::vector<Charge>& charges) {
  std::string out;
  varintBytes(charges.size(), out);
  for (const Charge& c : charges) {
    varintBytes(c.id, out);
    out += static_cast<char>(c.sign);
    doubleBytes(c.distance, out);
    doubleBytes(c.metric_distance, out);
    varintBytes(c.force.size(), out);
    for (double f : c.force) doubleBytes(f, out);
  }
  return out;
}

std::string body(const QueryEvent& q, bool charges) {
  std::string out;
  appendBinary(out, 42, q, EncodeOptions{charges});
  return out.substr(kFrameHeaderSize);
}

TEST(BinaryLayout, ChargesAreWrittenFieldByFieldAsDocumented) {
  QueryEvent q;
  q.vertex = 7;
  q.centre = {0.25, -0.5};
  RefinementStep step;
  step.direction = {1, 1};
  // Ids of one to five varint bytes, both signs, forces of every length a record has.
  for (std::uint32_t id : {0u, 127u, 128u, 16384u, 300000u, 4294967295u}) {
    Charge c;
    c.id = id;
    c.sign = id % 2 ? -1 : 1;
    c.distance = 0.1 * id + 1e-300;
    c.metric_distance = -0.0;
    c.force.assign(id % 4, 1.0 / (id + 3));
    step.charges.push_back(c);
  }
  step.charges.emplace_back();  // every field at its default
  q.steps = {step};
  // The charge list is the body's last field (of the last step), so the body with charges is
  // the summary body with its empty list (one 0 byte) replaced by the whole list.
  const std::string with = body(q, true), without = body(q, false);
  ASSERT_EQ(without.back(), '\0');
  const std::string head = without.substr(0, without.size() - 1);
  ASSERT_EQ(with.substr(0, head.size()), head);
  EXPECT_EQ(with.substr(head.size()), documentedCharges(step.charges));
}

}  // namespace
}  // namespace fdit::trace
