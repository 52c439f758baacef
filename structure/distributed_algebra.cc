// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file distributed_algebra.cc
 * @brief DistributedAlgebra: Trilinos matrices of the distributed solid and
 *        its Amesos or CG-AMG solver.
 */
#include "structure/distributed_algebra.h"
#include "structure/newton_solver.h"

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <Epetra_CrsMatrix.h>

#include <string>

namespace fsi::structure
{
  using namespace dealii;

  void
  sum_over_ranks(MPI_Comm comm, double *values, const std::size_t n)
  {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    // MPI counts are int: large vectors go in chunks.
    constexpr std::size_t chunk = 1u << 26;
    for (std::size_t at = 0; at < n; at += chunk)
      {
        const int count = static_cast<int>(std::min(chunk, n - at));
        if (rank == 0)
          MPI_Reduce(MPI_IN_PLACE, values + at, count, MPI_DOUBLE, MPI_SUM, 0, comm);
        else
          MPI_Reduce(values + at, nullptr, count, MPI_DOUBLE, MPI_SUM, 0, comm);
        MPI_Bcast(values + at, count, MPI_DOUBLE, 0, comm);
      }
  }



  double
  max_over_ranks(MPI_Comm comm, const double value)
  {
    double out = value;
    MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm); // a max is exact
    return out;
  }



  DistributedAlgebra::DistributedAlgebra(const LinearSolverParameters &parameters,
                                         const DoFHandler<2> &dofs, MPI_Comm comm)
    : prm(parameters)
    , comm(comm)
    , owned(dofs.locally_owned_dofs())
    , fe_degree(dofs.get_fe().degree)
  {
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    // Rows of the cells this rank owns that another rank owns are written
    // here and sent at compress().
    TrilinosWrappers::SparsityPattern pattern(owned, owned, relevant, comm);
    DoFTools::make_sparsity_pattern(dofs, pattern, AffineConstraints<double>(), true,
                                    Utilities::MPI::this_mpi_process(comm));
    pattern.compress();
    mass.reinit(pattern);
    stiffness.reinit(pattern);
    system.reinit(pattern);
    if (prm.type == LinearSolverParameters::Type::cg_amg)
      DoFTools::extract_constant_modes(dofs, ComponentMask(), constant_modes);
  }



  void
  DistributedAlgebra::scatter(const Vector<double> &in, TrilinosWrappers::MPI::Vector &out) const
  {
    out.reinit(owned, comm);
    for (const auto i : owned)
      out(i) = in(i);
    out.compress(VectorOperation::insert);
  }



  void
  DistributedAlgebra::gather(const TrilinosWrappers::MPI::Vector &in, Vector<double> &out) const
  {
    // Each entry has one writer, its owner: the sum is exact.
    out = 0.;
    for (const auto i : owned)
      out(i) = in(i);
    sum_over_ranks(comm, out.data(), out.size());
  }



  void
  DistributedAlgebra::vmult(const TrilinosWrappers::SparseMatrix &matrix, Vector<double> &out,
                            const Vector<double> &in) const
  {
    TrilinosWrappers::MPI::Vector src, dst;
    scatter(in, src);
    dst.reinit(owned, comm);
    matrix.vmult(dst, src);
    out.reinit(in.size());
    gather(dst, out);
  }



  void
  DistributedAlgebra::factorize(const double mass_weight, const double stiffness_weight,
                                const std::vector<bool> &is_constrained)
  {
    if (stiffness_weight == 0.)
      {
        system.copy_from(mass);
        if (mass_weight != 1.)
          system *= mass_weight;
      }
    else
      {
        system.copy_from(stiffness);
        if (stiffness_weight != 1.)
          system *= stiffness_weight;
        if (mass_weight != 0.)
          system.add(mass_weight, mass);
      }
    // Dirichlet rows and columns: zero but for the diagonal, so that the
    // matrix stays symmetric (CG) and the corrections are 0 there.
    const Epetra_CrsMatrix &A = system.trilinos_matrix();
    for (int row = 0; row < A.NumMyRows(); ++row)
      {
        const auto row_gid     = static_cast<std::size_t>(A.GRID64(row));
        const bool row_is_held = is_constrained[row_gid];
        int        n           = 0;
        double    *values      = nullptr;
        int       *columns     = nullptr;
        A.ExtractMyRowView(row, n, values, columns);
        for (int k = 0; k < n; ++k)
          {
            const auto col_gid = static_cast<std::size_t>(A.ColMap().GID64(columns[k]));
            if ((row_is_held || is_constrained[col_gid]) && col_gid != row_gid)
              values[k] = 0.;
          }
      }

    if (prm.type == LinearSolverParameters::Type::amesos)
      {
        direct = std::make_unique<TrilinosWrappers::SolverDirect>(
          direct_control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
        direct->initialize(system);
      }
    else
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = fe_degree > 1;
        data.constant_modes        = constant_modes;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        amg.initialize(system, data);
      }
  }



  void
  DistributedAlgebra::solve(Vector<double> &x)
  {
    TrilinosWrappers::MPI::Vector b, y;
    scatter(x, b);
    y.reinit(owned, comm);
    iterations = 0;
    if (direct)
      direct->solve(y, b);
    else
      {
        const double  b_norm = b.l2_norm();
        SolverControl control(prm.max_iterations, prm.relative_tolerance * b_norm, false, false);
        TrilinosWrappers::SolverCG cg(control);
        if (b_norm > 0.)
          try
            {
              cg.solve(system, y, b, amg);
            }
          catch (const SolverControl::NoConvergence &e)
            {
              throw NewtonFailure("CG-AMG (Structure/Linear solver) did not converge in " +
                                  std::to_string(e.last_step) + " iterations: residual " +
                                  Utilities::to_string(e.last_residual) + " against " +
                                  Utilities::to_string(prm.relative_tolerance * b_norm));
            }
        iterations = control.last_step();
      }
    gather(y, x);
  }
} // namespace fsi::structure
