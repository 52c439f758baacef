// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_time_integration.cc
 * @brief The solid's integrators on a single-mode problem against the
 *        analytic amplification matrix, and their observed orders.
 *
 * One Q1 cell, clamped on its left and bottom edges: the free corner has two
 * dofs whose stiffness has equal diagonal entries, so the velocity (V, V) is a
 * single eigenmode with omega^2 = (K_xx + K_xy) / M_xx.
 */
#include "common/solid_fixtures.h"
#include "structure/solid.h"

#include <deal.II/lac/full_matrix.h>

#include <gtest/gtest.h>

#include <complex>
#include <sstream>

using namespace fsi::structure;
using fsi::structure::testing::make_parameters;

namespace
{
  std::string
  single_cell_case(const std::string &scheme, const double alpha_s, const double rho_inf)
  {
    std::ostringstream s;
    s << "set Finite element degree = 1\n"
         "set Initial velocity = 1; 1\n"
         "subsection Mesh\n set Length = 1\n set Thickness = 1\n"
         " set Subdivisions along length = 1\n set Subdivisions across thickness = 1\nend\n"
         "subsection Material\n set Model = linear elastic\n set Density = 1000\n"
         " set Young's modulus = 1e6\n set Poisson's ratio = 0.3\nend\n"
         "subsection Time integration\n set Scheme = "
      << scheme << "\n set Alpha s = " << alpha_s
      << "\n set Spectral radius at infinity = " << rho_inf
      << "\nend\n"
         "subsection Boundary conditions\n set Clamped = left, bottom\nend\n";
    return s.str();
  }

  struct Mode
  {
    unsigned int dof;   ///< the free x dof
    double       omega; ///< [rad/s]
  };

  Mode
  find_mode(const Solid &solid)
  {
    Mode         m{0, 0.};
    unsigned int other = 0;
    bool         first = true;
    for (unsigned int i = 0; i < solid.n_dofs(); ++i)
      if (solid.velocity()[i] != 0.)
        {
          (first ? m.dof : other) = i;
          first                   = false;
        }
    dealii::Vector<double>       f(solid.n_dofs());
    dealii::SparseMatrix<double> K(solid.sparsity_pattern());
    solid.compute_internal_force(solid.displacement(), f, &K, nullptr);
    EXPECT_NEAR(K(m.dof, m.dof), K(other, other), 1e-12 * K(m.dof, m.dof));
    m.omega = std::sqrt((K(m.dof, m.dof) + K(m.dof, other)) / solid.mass_matrix()(m.dof, m.dof));
    return m;
  }

  /** Amplification matrix of the generalized-alpha family for u'' + w^2 u = 0. */
  dealii::FullMatrix<double>
  amplification(const TimeIntegrationParameters &prm, const double omega, const double dt)
  {
    const GeneralizedAlpha ti(prm);
    const double am = ti.alpha_m, af = ti.alpha_f, b = ti.beta, g = ti.gamma, w2 = omega * omega;
    // Unknowns (u1, v1, a1): L x1 = R x0 from the equation of motion and eqs. (2).
    dealii::FullMatrix<double> L(3, 3), R(3, 3), Li(3, 3), A(3, 3);
    L(0, 0) = 1.;
    L(0, 2) = -b * dt * dt;
    R(0, 0) = 1.;
    R(0, 1) = dt;
    R(0, 2) = (0.5 - b) * dt * dt;
    L(1, 1) = 1.;
    L(1, 2) = -g * dt;
    R(1, 1) = 1.;
    R(1, 2) = (1. - g) * dt;
    L(2, 0) = (1. - af) * w2;
    L(2, 2) = 1. - am;
    R(2, 0) = -af * w2;
    R(2, 2) = -am;
    Li.invert(L);
    Li.mmult(A, R);
    return A;
  }

  /** Principal (complex) eigenvalue of the 3x3 amplification matrix. */
  std::complex<double>
  principal_eigenvalue(const dealii::FullMatrix<double> &A)
  {
    // characteristic polynomial l^3 - A1 l^2 + A2 l - A3
    const double A1 = A(0, 0) + A(1, 1) + A(2, 2);
    const double A2 = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) + A(0, 0) * A(2, 2) -
                      A(0, 2) * A(2, 0) + A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    dealii::FullMatrix<double> copy(A);
    const double               A3 = copy.determinant();
    // Durand-Kerner iterations for the three roots
    std::complex<double> r[3] = {{0.4, 0.9}, {0.4, -0.9}, {-0.1, 0.01}};
    for (int it = 0; it < 500; ++it)
      for (int i = 0; i < 3; ++i)
        {
          const auto           p = ((r[i] - A1) * r[i] + A2) * r[i] - A3;
          std::complex<double> d = 1.;
          for (int j = 0; j < 3; ++j)
            if (j != i)
              d *= r[i] - r[j];
          r[i] -= p / d;
        }
    std::complex<double> best = r[0];
    for (int i = 1; i < 3; ++i)
      if (std::abs(r[i].imag()) > std::abs(best.imag()))
        best = r[i];
    return std::abs(best.imag()) > 0 ? std::complex<double>(best.real(), std::abs(best.imag()))
                                     : best;
  }

  struct Scheme
  {
    std::string name;
    double      alpha_s, rho_inf;
  };

  std::vector<Scheme>
  all_schemes()
  {
    std::vector<Scheme> s;
    for (const double a : {0., -0.05, -0.1, -0.3})
      {
        s.push_back({"Newmark", a, 1.});
        s.push_back({"HHT", a, 1.});
      }
    for (const double r : {1., 0.8, 0.5})
      s.push_back({"generalized-alpha", 0., r});
    return s;
  }
} // namespace



TEST(TimeIntegration, OneStepMapEqualsAnalyticAmplificationMatrix)
{
  for (const auto &sc : all_schemes())
    {
      std::ostringstream log;
      const Parameters   p = make_parameters(single_cell_case(sc.name, sc.alpha_s, sc.rho_inf));
      Solid              solid(p, log);
      solid.setup();
      const Mode   mode = find_mode(solid);
      const double T    = 2 * M_PI / mode.omega;
      const double dt   = T / 20.;
      const auto   A    = amplification(p.time_integration, mode.omega, dt);
      for (unsigned int n = 0; n < 40; ++n)
        {
          const dealii::Vector<double> x0{solid.displacement()[mode.dof],
                                          solid.velocity()[mode.dof],
                                          solid.acceleration()[mode.dof]};
          dealii::Vector<double>       x1(3);
          A.vmult(x1, x0);
          solid.advance(dt);
          // The solver reproduces the map to round-off (direct solve of a tiny system).
          EXPECT_NEAR(solid.displacement()[mode.dof], x1[0], 1e-10 * (std::abs(x0[1]) * dt))
            << sc.name << " alpha_s " << sc.alpha_s << " rho " << sc.rho_inf << " step " << n;
          EXPECT_NEAR(solid.velocity()[mode.dof], x1[1], 1e-10 * std::abs(x0[1]) + 1e-12)
            << sc.name;
        }
    }
}



TEST(TimeIntegration, DecayAndPeriodElongationPerPeriodMatchTheory)
{
  // Average acceleration: |lambda| = 1 and the relative period error
  // (T_num - T)/T = Omega^2/12 + O(Omega^4), Omega = omega dt (Hughes 1987).
  // alpha_s < 0 damps: |lambda| < 1, more for larger |alpha_s|.
  double previous_decay = 1.;
  for (const double a : {0., -0.05, -0.1, -0.3})
    {
      const Parameters   p = make_parameters(single_cell_case("Newmark", a, 1.));
      std::ostringstream log;
      Solid              s(p, log);
      s.setup();
      const Mode   mode  = find_mode(s);
      const double Omega = 0.2;
      const auto   lam =
        principal_eigenvalue(amplification(p.time_integration, mode.omega, Omega / mode.omega));
      const double steps_per_period = 2 * M_PI / Omega;
      const double decay            = std::pow(std::abs(lam), steps_per_period); // per period
      const double elongation       = (Omega / std::arg(lam)) - 1.;
      if (a == 0.)
        {
          EXPECT_NEAR(std::abs(lam), 1., 1e-13);
          EXPECT_NEAR(elongation, Omega * Omega / 12., 0.05 * Omega * Omega / 12.);
        }
      else
        EXPECT_LT(decay, previous_decay - 1e-4) << "alpha_s = " << a;
      previous_decay = decay;

      // The simulated free vibration shows that decay: amplitude after 5 periods.
      const double       dt        = Omega / mode.omega;
      double             amp_start = 0., amp_end = 0.;
      const unsigned int n_per = static_cast<unsigned int>(std::round(steps_per_period));
      for (unsigned int n = 0; n < 6 * n_per; ++n)
        {
          s.advance(dt);
          const double u = std::abs(s.displacement()[mode.dof]);
          if (n < n_per)
            amp_start = std::max(amp_start, u);
          if (n >= 5 * n_per)
            amp_end = std::max(amp_end, u);
        }
      // Peak sampling error at 31 steps per period is below 0.6 %.
      EXPECT_NEAR(amp_end / amp_start, std::pow(decay, 5.), 0.01) << "alpha_s = " << a;
    }
}



TEST(TimeIntegration, ObservedOrderOfAccuracy)
{
  // Error at t = T against the exact u = V/omega sin(omega t), for dt, dt/2,
  // dt/4: order 2 for average acceleration, HHT and generalized-alpha
  // (gamma = 1/2 - alpha_m + alpha_f), 1 for damped Newmark (gamma != 1/2).
  for (const auto &sc : all_schemes())
    {
      std::vector<double> errors;
      for (const unsigned int n : {64u, 128u, 256u})
        {
          const Parameters   p = make_parameters(single_cell_case(sc.name, sc.alpha_s, sc.rho_inf));
          std::ostringstream log;
          Solid              s(p, log);
          s.setup();
          const Mode   mode = find_mode(s);
          const double T    = 2 * M_PI / mode.omega;
          for (unsigned int k = 0; k < n; ++k)
            s.advance(T / n);
          errors.push_back(std::abs(s.displacement()[mode.dof] - 0.)); // sin(2 pi) = 0
          errors.back() = std::hypot(errors.back(), (s.velocity()[mode.dof] - 1.) / mode.omega);
        }
      const double order  = std::log2(errors[1] / errors[2]);
      const bool   second = sc.name != "Newmark" || sc.alpha_s == 0.;
      EXPECT_NEAR(order, second ? 2. : 1., 0.15)
        << sc.name << " alpha_s " << sc.alpha_s << " rho_inf " << sc.rho_inf << " errors "
        << errors[0] << " " << errors[1] << " " << errors[2];
    }
}
