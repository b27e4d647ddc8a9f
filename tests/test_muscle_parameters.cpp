// Muscle–tendon parameters: validation errors name the muscle and the field; the PCSA/volume rule.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "multibody/model_error.hpp"
#include "muscles/muscle_parameters.hpp"

using namespace girdle;

namespace {

// DeltoideusScapula_M of the TSM (reference/muscle-parameters.md §1.2), PCSA and V by the σ rule.
MuscleParameters deltoidMiddle() {
  MuscleParameters p;
  p.name = "DELTm";
  p.max_isometric_force = 2597.8;
  p.optimal_fibre_length = 0.0657;
  p.tendon_slack_length = 0.0562;
  p.pennation_at_optimal = 5.0 * std::numbers::pi / 180.0;
  const PcsaAndVolume pv = pcsaAndVolumeFromSpecificTension(p.max_isometric_force, p.optimal_fibre_length);
  p.pcsa = pv.pcsa;
  p.volume = pv.volume;
  return p;
}

// Expects validate() to throw a ModelError for `field` of muscle DELTm, whose message names both.
void expectRejected(const std::function<void(MuscleParameters&)>& change, const std::string& field) {
  MuscleParameters p = deltoidMiddle();
  change(p);
  try {
    validate(p);
    ADD_FAILURE() << "no error for field " << field;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.element(), "muscle DELTm");
    EXPECT_EQ(e.field(), field);
    const std::string what = e.what();
    EXPECT_NE(what.find("DELTm"), std::string::npos) << what;
    EXPECT_NE(what.find(field), std::string::npos) << what;
  }
}

}  // namespace

TEST(MuscleParameters, DefaultsAndDerivedQuantities) {
  const MuscleParameters p = deltoidMiddle();
  EXPECT_NO_THROW(validate(p));
  EXPECT_EQ(p.max_contraction_velocity, 10.0);
  EXPECT_EQ(p.activation_time_constant, 0.015);
  EXPECT_EQ(p.deactivation_time_constant, 0.050);
  EXPECT_EQ(p.min_activation, 0.0);
  EXPECT_EQ(p.max_activation, 1.0);
  EXPECT_EQ(p.curves.family(), CurveFamily::kDeGroote2016);
  EXPECT_NEAR(p.fibreWidth(), 0.0657 * std::sin(5.0 * std::numbers::pi / 180.0), 1e-16);
  EXPECT_NEAR(p.maxContractionVelocity_m_per_s(), 0.657, 1e-15);
}

TEST(MuscleParameters, PcsaAndVolumeFromSpecificTension) {
  // 330 N at 0.33 MPa → 1e-3 m² = 10 cm²; V = PCSA·L0.
  const PcsaAndVolume pv = pcsaAndVolumeFromSpecificTension(330.0, 0.1);
  EXPECT_NEAR(pv.pcsa, 1e-3, 1e-18);
  EXPECT_NEAR(pv.volume, 1e-4, 1e-18);
  const PcsaAndVolume pv2 = pcsaAndVolumeFromSpecificTension(2597.8, 0.0657, 0.25e6);
  EXPECT_NEAR(pv2.pcsa, 2597.8 / 0.25e6, 1e-15);
}

TEST(MuscleParameters, ZeroTendonSlackLengthIsValid) {
  // The TSM's SerratusAnterior_I has LTs = 0.
  MuscleParameters p = deltoidMiddle();
  p.tendon_slack_length = 0.0;
  EXPECT_NO_THROW(validate(p));
}

TEST(MuscleParameters, EachInvalidFieldIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectRejected([](MuscleParameters& p) { p.max_isometric_force = 0.0; }, "max_isometric_force");
  expectRejected([&](MuscleParameters& p) { p.max_isometric_force = nan; }, "max_isometric_force");
  expectRejected([](MuscleParameters& p) { p.optimal_fibre_length = -0.1; }, "optimal_fibre_length");
  expectRejected([&](MuscleParameters& p) { p.optimal_fibre_length = inf; }, "optimal_fibre_length");
  expectRejected([](MuscleParameters& p) { p.tendon_slack_length = -1e-3; }, "tendon_slack_length");
  expectRejected([&](MuscleParameters& p) { p.tendon_slack_length = nan; }, "tendon_slack_length");
  expectRejected([](MuscleParameters& p) { p.pennation_at_optimal = -0.1; }, "pennation_at_optimal");
  expectRejected([](MuscleParameters& p) { p.pennation_at_optimal = 0.5 * std::numbers::pi; }, "pennation_at_optimal");
  expectRejected([](MuscleParameters& p) { p.max_contraction_velocity = 0.0; }, "max_contraction_velocity");
  expectRejected([](MuscleParameters& p) { p.pcsa = 0.0; }, "pcsa");
  expectRejected([&](MuscleParameters& p) { p.volume = nan; }, "volume");
  expectRejected([](MuscleParameters& p) { p.activation_time_constant = -0.01; }, "activation_time_constant");
  expectRejected([](MuscleParameters& p) { p.deactivation_time_constant = 0.0; }, "deactivation_time_constant");
  expectRejected([](MuscleParameters& p) { p.min_activation = -0.01; }, "min_activation");
  expectRejected([](MuscleParameters& p) { p.min_activation = 1.0; }, "min_activation");
  expectRejected([](MuscleParameters& p) { p.max_activation = 1.01; }, "max_activation");
  expectRejected(
      [](MuscleParameters& p) {
        p.min_activation = 0.5;
        p.max_activation = 0.5;
      },
      "max_activation");
}

TEST(MuscleParameters, InvalidCurveConstantsAreNamed) {
  auto thelen = [](auto change) {
    return [change](MuscleParameters& p) {
      Thelen2003Curves c;
      change(c);
      p.curves = MuscleCurves::thelen2003(c);
    };
  };
  expectRejected(thelen([](Thelen2003Curves& c) { c.active_shape = 0.0; }), "curves.active_shape");
  expectRejected(thelen([](Thelen2003Curves& c) { c.passive_strain_at_one = -0.6; }), "curves.passive_strain_at_one");
  expectRejected(thelen([](Thelen2003Curves& c) { c.af = 0.0; }), "curves.af");
  expectRejected(thelen([](Thelen2003Curves& c) { c.flen = 1.0; }), "curves.flen");
  expectRejected(thelen([](Thelen2003Curves& c) { c.fv_linear_extrap_threshold = 0.7; }),  // ≤ 1/1.4
                 "curves.fv_linear_extrap_threshold");
  expectRejected(thelen([](Thelen2003Curves& c) { c.fv_linear_extrap_threshold = 1.0; }),
                 "curves.fv_linear_extrap_threshold");
  expectRejected(thelen([](Thelen2003Curves& c) { c.fv_activation = 0.0; }), "curves.fv_activation");
  MuscleParameters ok = deltoidMiddle();
  ok.curves = MuscleCurves::thelen2003();
  ok.min_activation = kThelenMinimumActivation;
  EXPECT_NO_THROW(validate(ok));

  auto degroote = [](auto change) {
    return [change](MuscleParameters& p) {
      DeGroote2016Curves c;
      change(c);
      p.curves = MuscleCurves::deGroote2016(c);
    };
  };
  expectRejected(degroote([](DeGroote2016Curves& c) { c.passive_strain_at_one = 0.0; }),
                 "curves.passive_strain_at_one");
  expectRejected(degroote([](DeGroote2016Curves& c) { c.force_velocity[0] = 0.3; }), "curves.force_velocity");
  expectRejected(degroote([](DeGroote2016Curves& c) { c.active[1][2] = std::numeric_limits<double>::quiet_NaN(); }),
                 "curves.active[1][2]");
}

TEST(MuscleParameters, UnnamedMuscleIsStillIdentified) {
  MuscleParameters p = deltoidMiddle();
  p.name.clear();
  p.volume = -1.0;
  try {
    validate(p);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.element(), "muscle <unnamed>");
    EXPECT_EQ(e.field(), "volume");
  }
}
