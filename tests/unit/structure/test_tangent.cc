// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_tangent.cc
 * @brief The assembled tangent (with element-wise static condensation for the
 *        rubbers) equals a central finite difference of the internal force,
 *        and the internal force is the gradient of the strain energy.
 */
#include "common/solid_fixtures.h"
#include "structure/solid.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

using namespace fsi::structure;
using fsi::structure::testing::make_parameters;

namespace
{
  std::string
  block(const std::string &model, const unsigned int degree, const double nu)
  {
    std::ostringstream s;
    s << "set Finite element degree = " << degree
      << "\nsubsection Mesh\n set Length = 2\n set Thickness = 1\n"
         " set Subdivisions along length = 3\n set Subdivisions across thickness = 2\nend\n"
         "subsection Material\n set Model = "
      << model << "\n set Young's modulus = 10e6\n set Poisson's ratio = " << nu
      << "\nend\nsubsection Boundary conditions\n set Clamped = left\nend\n";
    return s.str();
  }
} // namespace



TEST(SolidTangent, EqualsFiniteDifferenceOfInternalForce)
{
  for (const auto &[model, degree, nu] :
       std::vector<std::tuple<std::string, unsigned int, double>>{{"St Venant-Kirchhoff", 2, 0.3},
                                                                  {"neo-Hookean", 1, 0.49},
                                                                  {"neo-Hookean", 2, 0.4999},
                                                                  {"Mooney-Rivlin", 2, 0.499}})
    {
      std::string text = block(model, degree, nu);
      if (model == "Mooney-Rivlin")
        text.replace(text.find("set Young's modulus"), 0,
                     "set Constants from = coefficients\n set C10 = 1.2e6\n set C01 = 0.4e6\n ");
      std::ostringstream log;
      Solid              solid(make_parameters(text), log);
      solid.setup();
      const unsigned int n = solid.n_dofs();

      // a finite, smooth deformation: u = (0.1 x y, 0.15 x^2 - 0.05 y) sampled at random-ish amplitudes
      std::mt19937                           gen(3);
      std::uniform_real_distribution<double> d(-0.02, 0.02);
      dealii::Vector<double>                 u(n), du(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          u[i]  = d(gen);
          du[i] = d(gen);
        }
      dealii::Vector<double>       f0(n), fp(n), fm(n), Kdu(n);
      dealii::SparseMatrix<double> K(solid.sparsity_pattern());
      double                       W0, Wp, Wm;
      solid.compute_internal_force(u, f0, &K, &W0);
      K.vmult(Kdu, du);
      const double           h = 1e-6;
      dealii::Vector<double> up(u), um(u);
      up.add(h, du);
      um.add(-h, du);
      solid.compute_internal_force(up, fp, nullptr, &Wp);
      solid.compute_internal_force(um, fm, nullptr, &Wm);
      dealii::Vector<double> fd(fp);
      fd -= fm;
      fd /= 2 * h;
      dealii::Vector<double> diff(fd);
      diff -= Kdu;
      // central difference: O(h^2) truncation plus round-off ~1e-16 |f| / h
      EXPECT_LT(diff.l2_norm(), 1e-6 * Kdu.l2_norm()) << model << " Q" << degree;
      // f_int . du is the directional derivative of the strain energy. The
      // energy difference uses a step 10x larger than the force difference:
      // W itself is large (kappa/mu = 5000, ~1e7 J/m here), so its round-off
      // W eps / h dominates (measured: the error grows 10x from h = 1e-6 to 1e-7).
      {
        const double           h2 = 1e-5;
        dealii::Vector<double> up2(u), um2(u), tmp(n);
        up2.add(h2, du);
        um2.add(-h2, du);
        solid.compute_internal_force(up2, tmp, nullptr, &Wp);
        solid.compute_internal_force(um2, tmp, nullptr, &Wm);
        EXPECT_NEAR((Wp - Wm) / (2 * h2), f0 * du, 1e-6 * std::abs(f0 * du)) << model;
      }
      // the condensed tangent of a hyperelastic law is symmetric
      double asym = 0., norm = 0.;
      for (unsigned int i = 0; i < n; ++i)
        for (auto e = K.begin(i); e != K.end(i); ++e)
          {
            asym = std::max(asym, std::abs(e->value() - K(e->column(), i)));
            norm = std::max(norm, std::abs(e->value()));
          }
      EXPECT_LT(asym, 1e-10 * norm) << model;
    }
}
