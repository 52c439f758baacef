// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file newton_solver.cc
 * @brief NewtonSolver: the iteration shared by the solid's steps.
 */
#include "structure/newton_solver.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fsi::structure
{
  NewtonSolver::NewtonSolver(const NonlinearSolverParameters &prm)
    : prm(prm)
  {
  }



  bool
  NewtonSolver::tangent_is_stale(const TangentCache &cache, const double dt, const unsigned int it,
                                 const double rnorm, const double r_last)
  {
    return cache.factorized_dt != dt || (it > 0 && rnorm > contraction * r_last);
  }



  NewtonSolver::Result
  NewtonSolver::solve(const Problem &problem, dealii::Vector<double> &u, dealii::Vector<double> &du,
                      const bool linear, const std::string &step) const
  {
    dealii::Vector<double> r(u.size());
    double                 r0 = 0., rnorm = 0., r_last = 0.;
    for (unsigned int it = 0;; ++it)
      {
        const double forces = problem.residual(it, r);
        rnorm               = r.l2_norm();
        if (!std::isfinite(rnorm))
          {
            // Non-finite loads, or a matrix that gave a non-finite increment.
            unsigned int dof = 0;
            while (dof + 1 < r.size() && std::isfinite(r[dof]))
              ++dof;
            std::ostringstream msg;
            msg << "non-finite residual at dof " << dof << " (iteration " << it << ") in " << step;
            problem.restore();
            throw NewtonFailure(msg.str());
          }
        r0 = std::max({r0, rnorm, forces});
        if ((linear && it == 1) || rnorm <= prm.absolute_tolerance ||
            rnorm <= prm.relative_tolerance * r0 ||
            (it > 1 && du.linfty_norm() <= prm.displacement_tolerance))
          return {it, rnorm};
        if (it >= prm.max_iterations)
          {
            std::ostringstream msg;
            msg << "Newton-Raphson did not converge in " << it << " iterations in " << step
                << ": residual " << rnorm << " N/m, reference " << r0 << " N/m, tolerances "
                << prm.relative_tolerance << " (relative) and " << prm.absolute_tolerance
                << " N/m (absolute)";
            problem.restore();
            throw NewtonFailure(msg.str());
          }
        if (problem.jacobian_is_stale(it, rnorm, r_last))
          problem.setup_jacobian();
        r_last = rnorm;
        du     = r;
        du *= -1.;
        problem.solve_with_jacobian(du);
        u += du;
      }
  }
} // namespace fsi::structure
