// The "overlay" option of the bode study: thesis A figure 2-5 (the two-mass plant of §2-6 for
// eleven masses m) from assets/examples/two_mass.json, checked against the closed form of
// eq. (2-11) with k(m) of eq. (2-14), and the errors for bad overlay settings.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kTwoMass = ew_test::SourcePath("/assets/examples/two_mass.json");

// Thesis A eq. (2-14): k = f0 + f1 (m − a) + f2/2 (m − a)², f0 = 900, f1 = 700, f2 = −2000, a = 1.
double Stiffness(double m) { return 900 + 700 * (m - 1) - 1000 * (m - 1) * (m - 1); }

// Thesis A eq. (2-11), G = (1/2m)(c/k s + 1) / (s² ((s/ω1)² + 2ζ s/ω1 + 1)), ω1 = √(2k/m)
// (eq. (2-12)); the modal damping ζ of the example corresponds to c/k = 2ζ/ω1.
std::complex<double> ClosedForm(double m, double zeta, double w) {
  const double w1 = std::sqrt(2 * Stiffness(m) / m);
  const std::complex<double> s(0, w);
  return 1.0 / (2 * m) * (2 * zeta / w1 * s + 1.0) / (s * s * ((s / w1) * (s / w1) + 2 * zeta * s / w1 + 1.0));
}

// Peak of |ClosedForm| near ω1: a fine scan (spacing 1e-5 ω1) then golden section.
std::pair<double, double> ClosedFormResonance(double m, double zeta) {
  const double w1 = std::sqrt(2 * Stiffness(m) / m);
  double best = 0, wb = 0;
  for (int i = -20000; i <= 20000; ++i) {
    const double w = w1 * (1 + 1e-5 * i);
    if (std::abs(ClosedForm(m, zeta, w)) > best) best = std::abs(ClosedForm(m, zeta, w)), wb = w;
  }
  double a = wb * (1 - 1e-5), b = wb * (1 + 1e-5);
  for (int it = 0; it < 200; ++it) {
    const double c = b - 0.618 * (b - a), d = a + 0.618 * (b - a);
    if (std::abs(ClosedForm(m, zeta, c)) > std::abs(ClosedForm(m, zeta, d))) b = d; else a = c;
  }
  return {std::abs(ClosedForm(m, zeta, 0.5 * (a + b))), 0.5 * (a + b)};
}

double AsNumber(const io::Json& j) { return j.get<double>(); }

TEST(BodeOverlay, TwoMassFigure2_5ElevenMasses) {
  const io::Project p = ew::LoadProjectFile(kTwoMass);
  const StudySpec* spec = p.FindStudy("bode_masses");
  ASSERT_NE(spec, nullptr);
  const StudyResult r = RunStudy(p, *spec, {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const double zeta = 0.02;  // model.modal.damping of the flexible mode

  const Table* t = nullptr;
  for (const auto& [name, table] : r.tables)
    if (name == "overlay") t = &table;
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->rows.size(), 11u);
  const Figure* f = r.FindFigure("bode");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->panels.size(), 2u);
  ASSERT_EQ(f->panels[0].series.size(), 11u);
  ASSERT_EQ(f->panels[1].series.size(), 11u);
  EXPECT_TRUE(f->panels[0].legend);

  for (size_t i = 0; i < 11; ++i) {
    const double m = 0.35 + 0.105 * i;  // eleven equal steps over eq. (2-16)'s [0.35, 1.4]
    const auto& row = t->rows[i];
    EXPECT_NEAR(AsNumber(row[0]), m, 1e-12);
    // The flexible mode of figure 2-4/2-5 moves with m: ω1 = √(2k(m)/m), eq. (2-12).
    EXPECT_NEAR(AsNumber(row[5]) / std::sqrt(2 * Stiffness(m) / m), 1.0, 1e-10) << "m = " << m;
    // The resonance peak of the plotted response is that of the closed form (2-11).
    const auto [g_res, w_res] = ClosedFormResonance(m, zeta);
    EXPECT_NEAR(AsNumber(row[4]) / w_res, 1.0, 1e-7) << "m = " << m;
    EXPECT_NEAR(AsNumber(row[3]), 20 * std::log10(g_res), 1e-6) << "m = " << m;
    // The largest gain on [1, 1000] rad/s is the double integrator's at 1 rad/s: ≈ 1/(2m).
    EXPECT_NEAR(AsNumber(row[2]), 1.0, 1e-12);
    EXPECT_NEAR(AsNumber(row[1]), 20 * std::log10(std::abs(ClosedForm(m, zeta, 1.0))), 1e-9);

    const Series& mag = f->panels[0].series[i];
    const Series& ph = f->panels[1].series[i];
    char label[32];
    std::snprintf(label, sizeof label, "m = %.4g", m);
    EXPECT_EQ(mag.label, label);
    ASSERT_EQ(mag.x.size(), ph.x.size());
    ASSERT_GE(mag.x.size(), 400u);
    EXPECT_DOUBLE_EQ(mag.x.front(), 1.0);
    EXPECT_DOUBLE_EQ(mag.x.back(), 1000.0);
    for (size_t k = 0; k < mag.x.size(); ++k) {
      const std::complex<double> g = ClosedForm(m, zeta, mag.x[k]);
      ASSERT_NEAR(mag.y[k], 20 * std::log10(std::abs(g)), 1e-8) << "m = " << m << " w = " << mag.x[k];
      // Unwrapped phase: −180° (double integrator) at low frequency, equal to arg G mod 360°.
      const double d = std::remainder(ph.y[k] - std::arg(g) * 180 / M_PI, 360.0);
      ASSERT_NEAR(d, 0.0, 1e-7) << "m = " << m << " w = " << mag.x[k];
    }
    // −180° (double integrator, on MATLAB's branch) at 1 rad/s; the resonance takes 180° off and
    // the zero at k/c = ω1/(2ζ) gives back between 0° and 90° up to 1000 rad/s (unwrapped).
    EXPECT_NEAR(ph.y.front(), -180.0, 0.1);
    EXPECT_GT(ph.y.front() - ph.y.back(), 90.0);
    EXPECT_LT(ph.y.front() - ph.y.back(), 180.0);
  }
  // Eq. (2-15): the flexible mode is highest (42.7 rad/s) at m_opt = 0.894 kg; of the eleven
  // masses 0.875 kg is nearest (42.678 rad/s).
  ASSERT_NE(r.Find("overlay_max_flexible_mode_at"), nullptr);
  EXPECT_NEAR(*r.Find("overlay_max_flexible_mode_at"), 0.875, 1e-12);
  EXPECT_NEAR(*r.Find("overlay_max_flexible_mode_rad_s"), 42.678, 1e-3);
  EXPECT_EQ(*r.Find("overlay_count"), 11.0);
}

TEST(BodeOverlay, ExplicitValuesGiveTheSameResponsesAsTheRange) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kTwoMass));
  doc["studies"][2]["settings"]["overlay"] = io::Json::parse(R"({"parameter": "m", "values": [0.455, 1.19]})");
  const io::Project p = ew::ParseProject(doc.dump(), "two_mass.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("bode_masses"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* f = r.FindFigure("bode");
  ASSERT_EQ(f->panels[0].series.size(), 2u);
  EXPECT_EQ(f->panels[0].series[1].label, "m = 1.19");
  const Series& s = f->panels[0].series[1];
  for (size_t k = 0; k < s.x.size(); k += 37)
    EXPECT_NEAR(s.y[k], 20 * std::log10(std::abs(ClosedForm(1.19, 0.02, s.x[k]))), 1e-8);
}

std::string OverlayError(const std::string& overlay, const std::string& model_type = "lumped") {
  io::Json doc = io::Json::parse(io::ReadTextFile(kTwoMass));
  if (model_type == "statespace")
    doc = io::Json::parse(io::ReadTextFile(ew_test::SourcePath("/assets/examples/statespace_bode.json")));
  for (auto& s : doc["studies"])
    if (s["type"] == "bode") s["settings"]["overlay"] = io::Json::parse(overlay);
  try {
    ew::ParseProject(doc.dump(), "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BodeOverlay, BadSettingsAreReportedNamingTheField) {
  const std::string at = "studies[1].settings.overlay";
  EXPECT_EQ(OverlayError(R"({"parameter": "k", "values": [1]})"),
            at + ".parameter: expected a plain parameter (\"k\" is derived from \"m\"; vary that one), got the string \"k\"");
  EXPECT_EQ(OverlayError(R"({"parameter": "mass", "values": [1]})"),
            at + ".parameter: expected the name of a plain parameter of model.network (\"m\"), got the string \"mass\"");
  EXPECT_EQ(OverlayError(R"({"parameter": 3, "values": [1]})"), at + ".parameter: expected a string, got 3");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "values": []})"),
            at + ".values: expected an array of 1 to 32 numbers, got an array of 0 elements");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "values": [1, "2"]})"),
            at + ".values[1]: expected a number, got the string \"2\"");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "values": [1], "count": 3})"),
            at + ".values: give either values or from, to and count, not both");
  EXPECT_EQ(OverlayError(R"({"parameter": "m"})"),
            at + ": give the parameter's values: \"values\": [...], or \"from\", \"to\" and \"count\"");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "from": 1, "to": 0.5, "count": 3})"),
            at + ".to: expected a number larger than from = 1.000000, got 0.5");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "from": 0.5, "to": 1, "count": 1})"),
            at + ".count: expected an integer in [2, 32], got 1");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "from": 0.5, "to": 1})"),
            at + ".count: expected a value (required field is missing), got nothing");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "values": [0.5, -1]})"),
            at + ".values[1]: m = -1.0 makes the model invalid (model.network.masses[0].mass: expected a positive mass, got -1.000000)");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "values": [1], "step": 2})").substr(0, at.size() + 20),
            at + ".step: unknown field");
  EXPECT_EQ(OverlayError(R"([1, 2])"),
            at + ": expected an object {\"parameter\", \"values\"} or {\"parameter\", \"from\", \"to\", \"count\"}, got an array of 2 elements");
  EXPECT_EQ(OverlayError(R"({"parameter": "m", "values": [1]})", "statespace"),
            "studies[0].settings.overlay: expected an overlay only for a lumped model (it varies a named parameter "
            "of the network), got model type \"statespace\"");
}

}  // namespace
}  // namespace ew
