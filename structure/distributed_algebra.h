// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file distributed_algebra.h
 * @brief The distributed solid's matrices and linear solver (Trilinos), and
 *        the sums over MPI ranks of the vectors it keeps whole.
 *
 * Rows of the mass matrix, the stiffness and the effective matrix belong to
 * the rank that owns the dof (parallel::distributed::Triangulation's
 * numbering); each rank assembles the cells it owns. The vectors the rest of
 * the solid reads (u, v, a, forces) stay whole on every rank: a product or a
 * solve gathers its result to every rank, so that the Newton iterations,
 * the energies and the wet faces are the same bits on every rank
 * (doc/theory/parallel.md, section 7).
 */
#ifndef FSI_STRUCTURE_DISTRIBUTED_ALGEBRA_H
#define FSI_STRUCTURE_DISTRIBUTED_ALGEBRA_H

#include "structure/parameters.h"

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <vector>

namespace fsi::structure
{
  /**
   * Sums @p n values over the ranks of @p comm, in place, with the same
   * bits on every rank (a reduction to rank 0 and a broadcast: an
   * all-reduce need not give every rank the same rounding).
   */
  void
  sum_over_ranks(MPI_Comm comm, double *values, std::size_t n);
  /** The largest of @p value over the ranks of @p comm. */
  double
  max_over_ranks(MPI_Comm comm, double value);



  class DistributedAlgebra
  {
  public:
    /** The matrices' rows and sparsity from @p dofs (distributed over @p comm). */
    DistributedAlgebra(const LinearSolverParameters &parameters, const dealii::DoFHandler<2> &dofs,
                       MPI_Comm comm);

    dealii::TrilinosWrappers::SparseMatrix mass;
    dealii::TrilinosWrappers::SparseMatrix stiffness;

    /** @p out = @p matrix @p in, whole vectors on every rank. */
    void
    vmult(const dealii::TrilinosWrappers::SparseMatrix &matrix, dealii::Vector<double> &out,
          const dealii::Vector<double> &in) const;

    /**
     * The system matrix @p mass_weight M + @p stiffness_weight K (a zero
     * weight leaves its matrix out), with the rows and columns of the dofs
     * flagged in @p is_constrained cleared but for the diagonal, made ready
     * for solve(): factorized (Amesos) or its AMG hierarchy built (CG-AMG).
     */
    void
    factorize(double mass_weight, double stiffness_weight, const std::vector<bool> &is_constrained);

    /**
     * @p x = A^{-1} @p x with the system of factorize(). Throws
     * NewtonFailure if CG-AMG does not converge.
     */
    void
    solve(dealii::Vector<double> &x);

    /** CG iterations of the last solve (0 for Amesos). */
    unsigned int
    last_iterations() const
    {
      return iterations;
    }

  private:
    /** The owned part of a whole vector. */
    void
    scatter(const dealii::Vector<double> &in, dealii::TrilinosWrappers::MPI::Vector &out) const;
    /** A whole vector on every rank from the owned parts. */
    void
    gather(const dealii::TrilinosWrappers::MPI::Vector &in, dealii::Vector<double> &out) const;

    const LinearSolverParameters                            prm;
    MPI_Comm                                                comm;
    dealii::IndexSet                                        owned;
    unsigned int                                            fe_degree;
    std::vector<std::vector<bool>>                          constant_modes;
    dealii::TrilinosWrappers::SparseMatrix                  system;
    dealii::SolverControl                                   direct_control;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> direct;
    dealii::TrilinosWrappers::PreconditionAMG               amg;
    unsigned int                                            iterations = 0;
  };
} // namespace fsi::structure

#endif
