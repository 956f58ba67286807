#include "pantopt/core/number_text.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <string>

namespace pantopt {
namespace {

// to_chars' shortest text took "1e+05" over "100000" and "3e-04" over "0.0003" for CSV cells;
// from 1e-4 to below 1e15 they are plain decimals now, as nlohmann::json writes them.
TEST(NumberText, RoundTripTextIsPlainWhereJsonIsAndReadsBack) {
  EXPECT_EQ(format_round_trip(100000.0), "100000");
  EXPECT_EQ(format_round_trip(2e6), "2000000");
  EXPECT_EQ(format_round_trip(-3e14), "-300000000000000");
  EXPECT_EQ(format_round_trip(0.0003), "0.0003");
  EXPECT_EQ(format_round_trip(1e-4), "0.0001");
  EXPECT_EQ(format_round_trip(4.75), "4.75");
  EXPECT_EQ(format_round_trip(0.1), "0.1");
  EXPECT_EQ(format_round_trip(49.15000000000001), "49.15000000000001");
  EXPECT_EQ(format_round_trip(0.0), "0");
  // Outside that range the shortest form, as in JSON.
  EXPECT_EQ(format_round_trip(1e-7), "1e-07");
  EXPECT_EQ(format_round_trip(-1e-5), "-1e-05");
  EXPECT_EQ(format_round_trip(1e15), "1e+15");
  EXPECT_EQ(format_round_trip(1.7976931348623157e308), "1.7976931348623157e+308");
  for (const double value :
       {100000.0, 123456.789, 0.00012345678901234568, 9.999999999999998e14, 1e-4 + 1e-20, 0.1 + 0.2,
        1.0 / 3.0, 350.0, -17.0, std::numeric_limits<double>::min(),
        std::numeric_limits<double>::denorm_min()}) {
    const std::string text = format_round_trip(value);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
    EXPECT_LE(text.size(), 24u) << text;
  }
}

}  // namespace
}  // namespace pantopt
