// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_material.cc
 * @brief Plane-strain laws: zero stress at rest, tangent against finite
 *        differences, objectivity, and analytic Cauchy stress in a stretch.
 */
#include "structure/material.h"
#include "structure/material_fit.h"

#include <deal.II/base/symmetric_tensor.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <vector>

using namespace fsi::structure;

namespace
{
  const double E = 12e6, nu = 0.45;

  std::vector<std::pair<std::string, std::shared_ptr<Material>>>
  all_laws()
  {
    const double mu = E / (2 * (1 + nu)), kappa = 2 * mu * (1 + nu) / (3 * (1 - 2 * nu));
    return {{"linear", std::make_shared<LinearElastic>(E, nu)},
            {"StVK", std::make_shared<StVenantKirchhoff>(E, nu)},
            {"neo-Hookean", std::make_shared<MooneyRivlin>(mu / 2, 0., kappa)},
            {"Mooney-Rivlin", std::make_shared<MooneyRivlin>(0.3 * mu, 0.2 * mu, kappa)}};
  }

  Tensor2
  some_gradient()
  {
    Tensor2 F;
    F[0][0] = 1.21;
    F[0][1] = 0.17;
    F[1][0] = -0.09;
    F[1][1] = 0.87;
    return F;
  }

  Tensor2
  rotation(const double angle)
  {
    Tensor2 R;
    R[0][0] = std::cos(angle);
    R[0][1] = -std::sin(angle);
    R[1][0] = std::sin(angle);
    R[1][1] = std::cos(angle);
    return R;
  }

  /** Full stress of a law: isochoric part plus, for mixed laws, U'(J) J F^-T. */
  MaterialResponse
  full_response(const Material &m, const Tensor2 &F)
  {
    MaterialResponse r;
    m.evaluate(F, r, true);
    if (m.is_mixed())
      {
        double       U, dU, d2U;
        const double J = determinant(F);
        m.volumetric(J, U, dU, d2U);
        r.energy += U;
        r.P += dU * J * transpose(invert(F));
        r.P33 += dU * J;
      }
    return r;
  }
} // namespace



TEST(Material, ZeroStressInTheReferenceState)
{
  const Tensor2 I = dealii::unit_symmetric_tensor<2>();
  for (const auto &[name, law] : all_laws())
    {
      const auto r = full_response(*law, I);
      // exact zero up to round-off of E-sized terms
      EXPECT_LT(r.P.norm(), 1e-9 * E) << name;
      EXPECT_LT(std::abs(r.P33), 1e-9 * E) << name;
      EXPECT_LT(std::abs(r.energy), 1e-9 * E) << name;
    }
}



TEST(Material, TangentEqualsCentralFiniteDifferenceOfStress)
{
  const Tensor2 F = some_gradient();
  const double  h = 1e-6;
  for (const auto &[name, law] : all_laws())
    {
      MaterialResponse r;
      law->evaluate(F, r, true);
      double max_err = 0., scale = 0.;
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int l = 0; l < 2; ++l)
          {
            Tensor2 Fp = F, Fm = F;
            Fp[k][l] += h;
            Fm[k][l] -= h;
            MaterialResponse rp, rm;
            law->evaluate(Fp, rp, false);
            law->evaluate(Fm, rm, false);
            for (unsigned int i = 0; i < 2; ++i)
              for (unsigned int j = 0; j < 2; ++j)
                {
                  const double fd = (rp.P[i][j] - rm.P[i][j]) / (2 * h);
                  max_err         = std::max(max_err, std::abs(fd - r.A[i][j][k][l]));
                  scale           = std::max(scale, std::abs(r.A[i][j][k][l]));
                }
          }
      // Central differences with h = 1e-6: truncation ~h^2, round-off ~1e-16/h.
      EXPECT_LT(max_err, 1e-6 * scale) << name;
    }
}



TEST(Material, StressIsTheDerivativeOfTheEnergy)
{
  const Tensor2 F = some_gradient();
  const double  h = 1e-6;
  for (const auto &[name, law] : all_laws())
    {
      MaterialResponse r;
      law->evaluate(F, r, false);
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int l = 0; l < 2; ++l)
          {
            Tensor2 Fp = F, Fm = F;
            Fp[k][l] += h;
            Fm[k][l] -= h;
            MaterialResponse rp, rm;
            law->evaluate(Fp, rp, false);
            law->evaluate(Fm, rm, false);
            EXPECT_NEAR((rp.energy - rm.energy) / (2 * h), r.P[k][l], 1e-6 * r.P.norm()) << name;
          }
    }
}



TEST(Material, FiniteStrainLawsAreObjective)
{
  const Tensor2 F = some_gradient();
  for (const auto &[name, law] : all_laws())
    {
      if (law->is_linear())
        continue;
      for (const double angle : {0.3, 1.7, -2.5})
        {
          const Tensor2 R  = rotation(angle);
          const auto    r0 = full_response(*law, F);
          const auto    r1 = full_response(*law, R * F);
          // P(RF) = R P(F), same energy: to round-off of E-sized numbers
          EXPECT_LT((r1.P - R * r0.P).norm(), 1e-9 * E) << name;
          EXPECT_NEAR(r1.energy, r0.energy, 1e-9 * E) << name;
          EXPECT_NEAR(r1.P33, r0.P33, 1e-9 * E) << name;
          // a rigid rotation gives zero stress
          const auto rr = full_response(*law, R);
          EXPECT_LT(rr.P.norm(), 1e-9 * E) << name;
          EXPECT_LT(std::abs(rr.P33), 1e-9 * E) << name;
        }
    }
}



TEST(Material, StretchGivesTheAnalyticCauchyStress)
{
  // Homogeneous plane-strain stretch F = diag(l1, l2, 1). Independent formulas:
  // StVK: S = lambda tr(E) I + 2 mu E, sigma = F S F^T / J;
  // Mooney-Rivlin: sigma = (2/J) dev[(C10 + C01 I1b) Bb - C01 Bb^2] + U'(J) I.
  const double l1 = 1.35, l2 = 0.83, J = l1 * l2;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double kappa = 2 * mu * (1 + nu) / (3 * (1 - 2 * nu));
  Tensor2      F;
  F[0][0]           = l1;
  F[1][1]           = l2;
  const auto cauchy = [&](const Material &m, double &s11, double &s22, double &s33) {
    const auto r = full_response(m, F);
    s11          = r.P[0][0] * l1 / J;
    s22          = r.P[1][1] * l2 / J;
    s33          = r.P33 / J;
    EXPECT_LT(std::abs(r.P[0][1]) + std::abs(r.P[1][0]), 1e-9 * E);
  };
  {
    const double E11 = 0.5 * (l1 * l1 - 1), E22 = 0.5 * (l2 * l2 - 1), tr = E11 + E22;
    const double S11 = lambda * tr + 2 * mu * E11, S22 = lambda * tr + 2 * mu * E22,
                 S33 = lambda * tr;
    double s11, s22, s33;
    cauchy(StVenantKirchhoff(E, nu), s11, s22, s33);
    EXPECT_NEAR(s11, l1 * l1 * S11 / J, 1e-8 * std::abs(S11));
    EXPECT_NEAR(s22, l2 * l2 * S22 / J, 1e-8 * std::abs(S11));
    EXPECT_NEAR(s33, S33 / J, 1e-8 * std::abs(S11));
  }
  for (const double c01_share : {0., 0.4})
    {
      const double c10 = (1 - c01_share) * mu / 2, c01 = c01_share * mu / 2;
      const double Jm23 = std::pow(J, -2. / 3.);
      const double b[3] = {Jm23 * l1 * l1, Jm23 * l2 * l2, Jm23};
      const double I1b  = b[0] + b[1] + b[2];
      double       t[3];
      for (int i = 0; i < 3; ++i)
        t[i] = (2 / J) * ((c10 + c01 * I1b) * b[i] - c01 * b[i] * b[i]);
      const double mean = (t[0] + t[1] + t[2]) / 3;
      const double p    = 0.5 * kappa * (J - 1 / J);
      double       s11, s22, s33;
      cauchy(MooneyRivlin(c10, c01, kappa), s11, s22, s33);
      const double scale = std::abs(t[0] - mean) + std::abs(p);
      EXPECT_NEAR(s11, t[0] - mean + p, 1e-8 * scale);
      EXPECT_NEAR(s22, t[1] - mean + p, 1e-8 * scale);
      EXPECT_NEAR(s33, t[2] - mean + p, 1e-8 * scale);
    }
}



TEST(Material, LinearLawMatchesSmallStrainLimitOfFiniteLaws)
{
  // At strain 1e-6 all laws agree with Hooke's law to O(strain).
  Tensor2 F = dealii::unit_symmetric_tensor<2>();
  F[0][0] += 1e-6;
  F[0][1] += 0.5e-6;
  const auto ref = full_response(LinearElastic(E, nu), F);
  for (const auto &[name, law] : all_laws())
    {
      const auto r = full_response(*law, F);
      EXPECT_LT((r.P - ref.P).norm(), 1e-5 * ref.P.norm()) << name;
    }
}



TEST(MaterialFit, RecoversMooneyRivlinConstantsFromTheirOwnCurve)
{
  UniaxialCurve curve;
  const double  c10 = 0.8e6, c01 = 0.25e6;
  for (double l = 1.0; l <= 2.0 + 1e-12; l += 0.05)
    curve.emplace_back(l, 2 * (l - 1 / (l * l)) * (c10 + c01 / l));
  const auto mr = fit_uniaxial_curve(curve, true);
  EXPECT_NEAR(mr.c10, c10, 1e-8 * c10);
  EXPECT_NEAR(mr.c01, c01, 1e-8 * c10);
  EXPECT_LT(mr.relative_error, 1e-10);
  // neo-Hookean cannot fit a Mooney-Rivlin curve exactly: the error is reported
  const auto nh = fit_uniaxial_curve(curve, false);
  EXPECT_GT(nh.relative_error, 1e-3);
  EXPECT_EQ(nh.c01, 0.);
}
