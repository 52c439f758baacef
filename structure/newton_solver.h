// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file newton_solver.h
 * @brief Newton-Raphson for the solid's steps (dynamic and quasi-static):
 *        the convergence tests, the failure, and the modified-Newton policy
 *        with what the solid's matrices hold (TangentCache).
 */
#ifndef FSI_STRUCTURE_NEWTON_SOLVER_H
#define FSI_STRUCTURE_NEWTON_SOLVER_H

#include "structure/parameters.h"

#include <deal.II/lac/vector.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace fsi::structure
{
  /** Thrown when Newton-Raphson does not converge; the state is the last converged one. */
  class NewtonFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };



  /** What the solid's stiffness, force and factorization hold, so that a
   * step can reuse them (modified Newton, the linear law's K). */
  struct TangentCache
  {
    /** dt of the effective matrix in the factorization (K once per dt for
     * the linear law, the kept tangent of modified Newton), -1 when it holds
     * another matrix. */
    double factorized_dt          = -1.;
    bool   linear_stiffness_ready = false; ///< the linear law's K is assembled
    bool   tangent_at_u           = false; ///< the stiffness is the tangent at u
    bool   force_at_u             = false; ///< f_int and the elastic energy are those at u

    /** After a failed evaluation or step: nothing at u is known. */
    void
    forget_iterate()
    {
      tangent_at_u = false;
      force_at_u   = false;
    }
  };



  /**
   * Newton-Raphson: u += du with J du = -r(u) until the residual norm is below
   * the absolute tolerance, or below the relative tolerance times the
   * reference (the largest of the step's residuals and of the size of the
   * forces in balance: the round-off floor of a nearly incompressible law
   * scales with |f_int|, not with a small first residual), or the correction
   * is below the displacement tolerance.
   */
  class NewtonSolver
  {
  public:
    explicit NewtonSolver(const NonlinearSolverParameters &prm);

    /** The problem of one step, as callbacks named as deal.II's
     * NonlinearSolverSelector names them. */
    struct Problem
    {
      /** r(u) at the iterate of iteration @p it into @p r (0 on constrained
       * dofs); returns the size of the forces in balance. */
      std::function<double(unsigned int it, dealii::Vector<double> &r)> residual;
      /** Whether to build and factorize J before the solve of iteration
       * @p it (@p rnorm its residual, @p r_last the previous one). */
      std::function<bool(unsigned int it, double rnorm, double r_last)> jacobian_is_stale;
      std::function<void()>                                             setup_jacobian;
      /** @p x = J^{-1} x, 0 on constrained dofs. */
      std::function<void(dealii::Vector<double> &x)> solve_with_jacobian;
      /** Before NewtonFailure is thrown: back to the start of the step. */
      std::function<void()> restore;
    };

    struct Result
    {
      unsigned int iterations = 0;
      double       residual   = 0.; ///< [N/m]
    };

    /** Iterates on @p u (with @p du the last correction, which residual()
     * may shorten); with @p linear one iteration solves. @p step names the
     * step in the failure message ("the step to t = ... s"). */
    Result
    solve(const Problem &problem, dealii::Vector<double> &u, dealii::Vector<double> &du,
          bool linear, const std::string &step) const;

    /** Modified Newton rebuilds the tangent when an iteration reduces the
     * residual by less than this factor. */
    static constexpr double contraction = 0.1;

    /** The modified-Newton policy: a new tangent unless the factorization
     * holds one of this @p dt and the last iteration contracted enough. */
    static bool
    tangent_is_stale(const TangentCache &cache, double dt, unsigned int it, double rnorm,
                     double r_last);

  private:
    const NonlinearSolverParameters &prm;
  };
} // namespace fsi::structure

#endif
