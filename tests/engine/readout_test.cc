// Read-out formatting: labels with units, significant digits, tables as tab-separated text.
#include <gtest/gtest.h>

#include <limits>

#include "study/readout.h"

namespace ew {
namespace {

TEST(Readout, LabelsCarryTheirUnits) {
  EXPECT_EQ(QuantityLabel("omega_rad_s"), "frequency [rad/s]");
  EXPECT_EQ(QuantityLabel("rise_time_s"), "rise time [s]");
  EXPECT_EQ(QuantityLabel("resonance_gain_db"), "resonance gain [dB]");
  EXPECT_EQ(QuantityLabel("hy_percent"), "hy [%]");
  EXPECT_EQ(QuantityLabel("damping"), "damping");
  EXPECT_EQ(QuantityLabel("pm_deg"), "PM [deg] (first crossover, in (0, 360]: thesis A Table 5-1)");
  EXPECT_EQ(QuantityLabel("phase_margin_deg"), "PM [deg] (allmargin, in (-180, 180])");
  EXPECT_EQ(QuantityUnit("first_flexible_mode_rad_s"), "rad/s");
  EXPECT_EQ(QuantityUnit("mass_kg"), "kg");
  EXPECT_EQ(QuantityUnit("states"), "");
}

TEST(Readout, SignificantDigits) {
  EXPECT_EQ(FormatSignificant(42.77529941451803), "42.775");
  EXPECT_EQ(FormatSignificant(-40.97335626, 4), "-40.97");
  EXPECT_EQ(FormatSignificant(0.0001234567, 5), "0.00012346");
  EXPECT_EQ(FormatSignificant(12345678.0, 5), "1.2346e+07");
  EXPECT_EQ(FormatSignificant(-0.0), "0");
  EXPECT_EQ(FormatSignificant(std::numeric_limits<double>::quiet_NaN()), "-");
  EXPECT_EQ(FormatSignificant(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(Readout, TableAsTabSeparatedText) {
  Table t;
  t.columns = {"crossover", "omega_rad_s", "phase_margin_deg"};
  t.rows.push_back({"gain", 41.2388867933444, -40.9733562623});
  t.rows.push_back({"phase", 30.70328224452801, "-"});
  EXPECT_EQ(TableAsText(t, 6),
            "crossover\tfrequency [rad/s]\tPM [deg] (allmargin, in (-180, 180])\n"
            "gain\t41.2389\t-40.9734\n"
            "phase\t30.7033\t-\n");
  EXPECT_EQ(QuantitiesAsText({{"gm_db", 10.769746290648051}, {"states", 4}}, 4),
            "quantity\tvalue\nGM [dB] (first phase crossover)\t10.77\nstates\t4\n");
}

}  // namespace
}  // namespace ew
