#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

#include "gaitforge/protocol/number_format.hpp"

namespace gaitforge::protocol {
namespace {

std::string printf_format(const char* format, double v) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string fixed2(double v) {
  std::string out;
  append_fixed2(out, v);
  return out;
}

std::string stream_default(double v) {
  std::string out;
  append_stream_default(out, v);
  return out;
}

std::vector<double> sample_values() {
  std::vector<double> values = {0.0, -0.0, 0.001, -0.001, 0.005, -0.005, 0.125, 0.375, 2.675, 1.005,
                                9.81, -61.32, 22.63, 0.042, 30, -14.2, 1e-05, 4.37114e-08, 1e15, -1e15,
                                123456789.125, 1e300, -1e-300, 0.5, 1.5, 2.5, 1e9, 1e9 + 0.005, 999.995,
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()};
  std::mt19937_64 rng(20260613);
  for (int i = 0; i < 20000; ++i) {
    const auto bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
    // Values near the wire's range and on two-decimal grids.
    values.push_back(static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) / 1000.0);
    values.push_back(static_cast<double>(static_cast<std::int64_t>(rng() % 200001) - 100000) / 8.0);
    // Every decade around the monitor's fixed-point range, and halfway between two six-digit
    // values (the ties and near-ties of its rounding).
    const double decade = std::pow(10.0, static_cast<double>(rng() % 14) - 6.0);
    const double mantissa = 1.0 + static_cast<double>(rng() % 9000000) / 1e6;
    values.push_back((rng() % 2 ? -1.0 : 1.0) * mantissa * decade);
    const double halfway = (static_cast<double>(100000 + rng() % 900000) + 0.5) * decade / 1e5;
    values.push_back(halfway);
    values.push_back(std::nextafter(halfway, 0.0));
    values.push_back(std::nextafter(halfway, 1e300));
    values.push_back(decade);
    values.push_back(std::nextafter(decade, 0.0));
    values.push_back(999999.5 * decade / 1e5);
  }
  return values;
}

TEST(protocol_number_format, Fixed2IsPrintfExactly) {
  for (double v : sample_values()) EXPECT_EQ(fixed2(v), printf_format("%.2f", v)) << v;
  EXPECT_EQ(fixed2(-0.0), "-0.00");
  EXPECT_EQ(fixed2(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(fixed2(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(fixed2(std::numeric_limits<double>::quiet_NaN()), printf_format("%.2f", std::numeric_limits<double>::quiet_NaN()));
}

TEST(protocol_number_format, StreamDefaultIsWhatAnOstreamPrints) {
  for (double v : sample_values()) {
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << v;
    EXPECT_EQ(stream_default(v), os.str()) << v;
  }
  EXPECT_EQ(stream_default(-0.0), "-0");
  EXPECT_EQ(stream_default(1e-05), "1e-05");
  EXPECT_EQ(stream_default(0.0417605), "0.0417605");
}

TEST(protocol_number_format, ShortestReadsBackExactly) {
  for (double v : sample_values()) {
    std::string out;
    append_shortest(out, v);
    double back = 0;
    std::from_chars(out.data(), out.data() + out.size(), back);
    EXPECT_EQ(back, v) << out;
  }
  std::string out;
  append_shortest(out, -3.0);
  out.push_back(' ');
  append_shortest(out, 0.5);
  out.push_back(' ');
  append_int(out, -42);
  EXPECT_EQ(out, "-3 0.5 -42");
}

}  // namespace
}  // namespace gaitforge::protocol
