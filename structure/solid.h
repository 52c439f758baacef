// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solid.h
 * @brief The plane-strain finite-element solid: its narrow public interface.
 *
 * The solid knows faces and forces only (house style C2): the coupling reads
 * interface_faces() and hands back end-point forces with set_interface_loads().
 * One class split by concern over solid_setup.cc, solid_assembly.cc,
 * solid_solve.cc and solid_output.cc.
 */
#ifndef FSI_STRUCTURE_SOLID_H
#define FSI_STRUCTURE_SOLID_H

#include "common/history_column.h"
#include "structure/banded_cholesky.h"
#include "structure/material.h"
#include "structure/newton_solver.h"
#include "structure/parameters.h"
#include "structure/time_integrator.h"

#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <mpi.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsi::structure
{
  using dealii::Point;
  using Vec = dealii::Tensor<1, 2>;

  class DistributedAlgebra;

  /** Thrown by the assembly when a deformation gradient has J <= 0. */
  class InvertedElement : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };



  /** One straight face of a boundary part, in the current configuration. */
  struct InterfaceFace
  {
    std::array<Point<2>, 2> x;      ///< end points [m], ordered so that the body is on the left
    std::array<Vec, 2>      v;      ///< end-point velocities [m/s]
    Vec                     normal; ///< outward unit normal of the straight face
    double                  length; ///< [m]
  };



  /** Energies of the solid, cumulative works since t = 0 [J per unit depth]. */
  struct SolidEnergies
  {
    double kinetic     = 0.; ///< 1/2 v^T M v
    double elastic     = 0.; ///< integral of W over the body
    double w_ext       = 0.; ///< work of gravity, tractions, pressures and interface loads
    double w_interface = 0.; ///< the part of w_ext done by the interface loads
    double w_imposed   = 0.; ///< work of the reactions on imposed-motion dofs (E_outside)
    double
    total() const
    {
      return kinetic + elastic;
    }
    /** Numerical dissipation: what the works put in minus what the solid holds. */
    double
    dissipated(const double total_at_start) const
    {
      return w_ext + w_imposed - (total() - total_at_start);
    }
  };



  /** Counters of the last step, for log.txt. */
  struct StepStatistics
  {
    unsigned int newton_iterations = 0;
    double       residual          = 0.; ///< final residual norm [N/m]
    bool         refactorized      = false;
    unsigned int factorizations    = 0; ///< of the effective matrix, in this step
  };



  class Solid
  {
  public:
    /**
     * Builds the mesh and checks the boundary names; throws InputError.
     * With a distributed Linear solver (Amesos, CG-AMG) the mesh, the dofs
     * and the matrices are split over the ranks of @p comm, and every
     * member function is collective over them; the vectors (u, v, a) and
     * everything the public functions return are whole, and the same, on
     * every rank.
     */
    Solid(const Parameters &parameters, std::ostream &log, MPI_Comm comm = MPI_COMM_SELF);
    ~Solid();

    /** DoFs, matrices, initial velocity and acceleration at t = @p t0. */
    void
    setup(const double t0 = 0.);

    /**
     * Advances from the current time by @p dt (which may change from step to
     * step). Throws NewtonFailure, leaving the state at the start of the step.
     */
    void
    advance(const double dt);

    double
    time() const
    {
      return current_time;
    }
    unsigned int
    n_dofs() const;
    /** Split over the ranks of its communicator (Structure/Linear solver). */
    bool
    is_distributed() const
    {
      return prm.linear_solver.distributed();
    }
    unsigned int
    n_cells() const;

    const dealii::Vector<double> &
    displacement() const
    {
      return u;
    }
    const dealii::Vector<double> &
    velocity() const
    {
      return v;
    }
    const dealii::Vector<double> &
    acceleration() const
    {
      return a;
    }

    /**
     * Energies at the current time. The strain energy is integrated over the
     * body by quadrature (on demand for the linear law: a rigid motion then
     * gives zero to round-off of the strains, not of K u).
     */
    const SolidEnergies &
    energies() const;
    double
    initial_total_energy() const
    {
      return energy_at_start;
    }
    /** Work of the interface loads since t = 0 (SolidEnergies::w_interface), without
     * the on-demand energy integrals. */
    double
    interface_work() const
    {
      return energy.w_interface;
    }
    const StepStatistics &
    last_step() const
    {
      return stats;
    }

    /** Half-bandwidth of the band Cholesky factor, or 0 if the sparse LU fallback was used. */
    unsigned int
    factorization_bandwidth() const
    {
      return solver.is_banded() ? solver.bandwidth() : 0;
    }

    /** Largest von Mises stress over all quadrature points [Pa]. */
    double
    compute_von_mises_max() const;

    /** Displacement at each monitor point (name, u). */
    std::vector<std::pair<std::string, Vec>>
    compute_monitor_displacements() const;

    /** Each `Monitor points/Deflections` item (name, deflection [m]). */
    std::vector<std::pair<std::string, double>>
    compute_monitor_deflections() const;

    /** The solid's history columns now, (name, SI unit, value) together: E_S_kin,
     * E_S_el, E_S, W_ext, W_imposed, E_S_dissipated, von_mises_max, then
     * NAME_ux, NAME_uy per monitor point and NAME_deflection per deflection
     * (doc/output.md, which lists the units). */
    HistoryColumns
    history_columns() const;

    /** The parameters the solid was made with. */
    const Parameters &
    parameters() const
    {
      return prm;
    }

    /** Names of the boundary parts (all that the mesh defines). */
    std::vector<std::string>
    boundary_names() const;

    /** Faces of boundary part @p name, current geometry; same order on every call. */
    std::vector<InterfaceFace>
    interface_faces(const std::string &name) const;

    /** Every boundary face of the mesh (named or not), current geometry,
     * each ordered with the body on its left: the deformed body's outline
     * (closed loops), e.g. to tell whether a point lies inside the body. */
    std::vector<InterfaceFace>
    outline() const;

    /**
     * Loads on the faces of part @p name, as equivalent end-point forces
     * (f_begin, f_end) per face [N per unit depth] of a linear traction; a
     * uniform face force F is {F/2, F/2}. Held constant over the next steps
     * (CPS, paper section 2.3) until set again. They are assembled into
     * consistent nodal forces: sum f_nodes = sum of face forces, and
     * f_nodes . v = sum over faces of f_begin . v_begin + f_end . v_end for any
     * velocity linear on each face.
     */
    void
    set_interface_loads(const std::string &name, const std::vector<std::array<Vec, 2>> &end_forces);

    /** The nodal vector of all interface loads currently set. */
    const dealii::Vector<double> &
    interface_nodal_forces() const
    {
      return f_interface;
    }

    /** A checkpoint: named arrays of doubles (flags and counts exact). */
    using Record = std::map<std::string, std::vector<double>>;

    /** Everything the next step reads, between steps: time, u, v, a, the
     * forces held over the step, the energies and, for a nonlinear law, the
     * tangent that modified Newton keeps, so that a solid restored from it
     * takes the same steps, bit for bit, as this one. */
    Record
    checkpoint() const;

    /** Back to a checkpoint() of a solid of the same parameters, after
     * setup(). Throws std::runtime_error (naming the array) if the record
     * does not fit. */
    void
    restore_checkpoint(const Record &record);

    /** Writes solid_NNNNN.vtu into @p directory and appends to @p pvd_records;
     * distributed, each rank its piece solid_NNNNN.RRRR.vtu and rank 0
     * solid_NNNNN.pvtu. */
    void
    write_output(const std::string &directory, const unsigned int index,
                 std::vector<std::pair<double, std::string>> &pvd_records) const;

    /**
     * Internal force vector, optional tangent and strain energy at the
     * displacement @p u_eval (all dofs, no constraints). Exposed for the
     * finite-difference tangent test. Distributed: f_int and the energy
     * summed over the ranks, the tangent of this rank's cells only.
     */
    void
    compute_internal_force(const dealii::Vector<double> &u_eval, dealii::Vector<double> &f_int,
                           dealii::SparseMatrix<double> *tangent, double *strain_energy) const;

    /** The serial solid's (band Cholesky) sparsity and mass matrix; empty
     * for a distributed solid, whose matrices are Trilinos'. */
    const dealii::SparsityPattern &
    sparsity_pattern() const
    {
      return sparsity;
    }
    const dealii::SparseMatrix<double> &
    mass_matrix() const
    {
      return mass;
    }

  private:
    /** restore_checkpoint()'s part: the record's 14 "scalars" (time,
     * energies, flags, the last step's statistics), in checkpoint()'s order. */
    void
    restore_scalars(const std::vector<double> &scalars);
    /** setup()'s parts: each dof's vector component and (serial, or
     * summed over the ranks) support point; the log's lines on the solid. */
    void
    map_dof_components_and_points();
    void
    describe_setup() const;
    /** What advance_dynamic()'s Newton iteration shares: the step, the
     * state at t^n, the known parts of the residual and the iterate's
     * acceleration, strain energy and tangent. */
    struct DynamicStep
    {
      double                 dt = 0., t1 = 0.;
      bool                   linear = true, modified = false;
      dealii::Vector<double> u_old, v_old, a_old, f_int_old, f_ext_old, f_ext_new, u_hat;
      dealii::Vector<double> r_known, du, acc, Macc;
      double                 strain_energy  = 0.;
      bool                   stiffness_at_u = false; ///< stiffness is the tangent at the iterate u
      unsigned int           factorizations = 0;
    };
    /** The residual, tangent and restore of the step @p s for NewtonSolver
     * (they keep references to @p s). */
    NewtonSolver::Problem
    dynamic_problem(DynamicStep &s);
    /** The cell fields of write_output(): von Mises stress and pressure
     * (-tr sigma / 3, 3D plane strain), averaged over the quadrature points
     * of each locally owned cell. */
    void
    cell_stress_fields(dealii::Vector<double> &von_mises, dealii::Vector<double> &pressure) const;
    /** Work arrays of the three-field projection of one cell (m pressure
     * modes, nq quadrature points). */
    struct ThreeFieldScratch
    {
      ThreeFieldScratch(unsigned int m, unsigned int nq)
        : Mloc(m, m)
        , Minv(m, m)
        , bJ(m)
        , bp(m)
        , cJ(m)
        , cp(m)
        , Jt(nq)
      {
      }
      dealii::FullMatrix<double> Mloc, Minv; ///< the modes' mass matrix and its inverse
      dealii::Vector<double>     bJ, bp, cJ, cp;
      std::vector<double>        Jt;
    };

    /** The three-field projection of cell @p c (doc/theory/solid.md eqs.
     * (S10)-(S12)): with @p Nl the modes at the quadrature points and @p Jq,
     * @p JxW the cell's J and weights, the projected pressure @p pt and
     * U''(J~) @p d2U at the quadrature points, @p s.Minv the inverse of the
     * modes' mass matrix; adds the volumetric energy to @p energy. Throws
     * InvertedElement if J~ <= 0. */
    void
    project_dilatation(unsigned int c, const std::vector<std::vector<double>> &Nl,
                       const std::vector<double> &Jq, const std::vector<double> &JxW,
                       ThreeFieldScratch &s, std::vector<double> &pt, std::vector<double> &d2U,
                       double &energy) const;

    /** Work arrays of compute_internal_force for one cell. */
    struct CellScratch
    {
      CellScratch(const dealii::FiniteElement<2> &fe, const dealii::Quadrature<2> &quadrature,
                  unsigned int degree, bool mixed);
      const bool         mixed;       ///< three-field form (nearly incompressible law)
      const unsigned int dpc, nq, nl; ///< dofs per cell, quadrature points, pressure modes
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<unsigned int>                    comp;  ///< component of each cell dof
      std::vector<std::vector<double>>             Nl;    ///< pressure modes at each point
      dealii::FullMatrix<double>        K, Kup, KJJ, MKM; ///< tangent, its u-J and J-J blocks
      ThreeFieldScratch                 three_field;
      dealii::Vector<double>            r; ///< the cell's internal force
      std::vector<Tensor2>              F; ///< in-plane F at each point
      std::vector<dealii::Tensor<1, 2>> grad;
      std::vector<double>               gx, gy, Kl; ///< Kl: upper triangle of K, by rows
      MaterialResponse                  resp;
      std::vector<double>               Jq, JxW, pt, d2U; ///< J, weight, pressure, U''(J~)
      std::vector<double>               u_local;
    };
    /** The cells' loop of compute_internal_force (the cells this rank owns);
     * @p add_tangent, if set, receives each cell's tangent (s.dofs, s.K). */
    void
    internal_force_of_cells(const dealii::Vector<double> &u_eval, dealii::Vector<double> &f_int,
                            const std::function<void(const CellScratch &)> &add_tangent,
                            double                                         *strain_energy) const;
    /** compute_internal_force with the tangent, if @p with_tangent, into this
     * solid's stiffness (serial or distributed). */
    void
    assemble_internal_force(const dealii::Vector<double> &u_eval, dealii::Vector<double> &f_int,
                            bool with_tangent, double *strain_energy);
    /** @p out = M @p in, @p out = K @p in. */
    void
    mass_vmult(dealii::Vector<double> &out, const dealii::Vector<double> &in) const;
    void
    stiffness_vmult(dealii::Vector<double> &out, const dealii::Vector<double> &in) const;
    /** Factorizes @p mass_weight M + @p stiffness_weight K (a zero weight
     * leaves its matrix out; a weight of 1 multiplies nothing) with the
     * Dirichlet rows. */
    void
    factorize_system(double mass_weight, double stiffness_weight);
    /** Distributed: sums @p values over the ranks (the same bits on every
     * rank); serial: nothing. */
    void
    sum_over_ranks(dealii::Vector<double> &values) const;
    double
    sum_over_ranks(double value) const;
    /** Distributed: the union over the ranks of the owned elements of
     * @p local; serial: @p local. */
    dealii::IndexSet
    on_every_rank(const dealii::IndexSet &local) const;

    /** s.dofs, s.F, s.Jq and s.JxW of cell @p c at @p u_eval; throws
     * InvertedElement if J <= 0 at a point. */
    void
    deformation_at_points(unsigned int c, const dealii::Vector<double> &u_eval,
                          CellScratch &s) const;
    /** Adds quadrature point @p q of cell @p c to s.r (and, if
     * @p need_tangent, to the tangent blocks); its strain energy to @p energy_sum. */
    void
    add_point_to_cell(unsigned int c, unsigned int q, bool need_tangent, CellScratch &s,
                      double &energy_sum) const;

    struct FaceRef
    {
      unsigned int cell; ///< active cell index
      unsigned int face; ///< face number in the cell
    };

    void
    make_mesh();
    /** The faces @p faces in the current geometry (on every rank). */
    std::vector<InterfaceFace>
    current_faces(const std::vector<FaceRef> &faces) const;
    InterfaceFace
    make_interface_face(const unsigned int cell_index, const unsigned int face_no,
                        bool &swapped) const;
    void
    check_boundary_names() const;
    dealii::types::boundary_id
    boundary_id(const std::string &name) const;
    /** Dofs numbered along the principal axis of the vertices (narrowest band). */
    void
    number_dofs_along_long_axis();
    /** cell_dofs, cell_JxW, cell_grads: what compute_internal_force reads per cell. */
    void
    store_cell_geometry();
    void
    setup_constraints();
    /** faces_of: the faces of every named boundary part, in a fixed order. */
    void
    collect_boundary_faces();
    /** monitors: shape-function weights at each monitor point, computed once. */
    void
    locate_monitor_points();
    /** u = 0, v from the prm and the imposed velocities, a from M a = f (eq. of motion at t0). */
    void
    set_initial_state(double t0);
    void
    assemble_mass();
    void
    assemble_dead_loads(const double t, dealii::Vector<double> &f) const;
    void
    external_force(const double t, dealii::Vector<double> &f) const;
    void
    imposed_velocity(const double t, std::vector<double> &values) const;
    void
    factorize(const dealii::SparseMatrix<double> &matrix);
    /** Factorizes the effective matrix (1 - alpha_m) / (beta dt^2) M
     * + (1 - alpha_f) K of the step @p dt, with the Dirichlet rows. */
    void
    factorize_effective_matrix(double dt);
    /** @p x = A^{-1} x with the factorized matrix, 0 on constrained dofs. */
    void
    solve_constrained(dealii::Vector<double> &x);
    /**
     * Internal force (and, if @p with_tangent, the tangent into stiffness)
     * at u; if an element inverts, backtracks
     * u -= du/2 (at most 8 times) and returns the number of halvings. When it
     * gives up it restores u = @p u_old, f_int = @p f_int_old and throws
     * NewtonFailure.
     */
    unsigned int
    evaluate_with_backtracking(dealii::Vector<double> &du, double &strain_energy,
                               const dealii::Vector<double> &u_old,
                               const dealii::Vector<double> &f_int_old, bool with_tangent);
    /** Norm of the larger of the internal and external forces on free dofs. */
    double
    force_scale(const dealii::Vector<double> &f_internal,
                const dealii::Vector<double> &f_external) const;
    void
    solve_initial_acceleration();
    void
    advance_dynamic(const double dt);
    /** The predictor of the Dirichlet dofs of the step to @p t1: u = u_hat
     * + beta dt^2 a with the acceleration that brings clamped dofs to rest
     * and imposed ones to V(t1). */
    void
    predict_dirichlet_dofs(double t1, double dt, const dealii::Vector<double> &v_old,
                           const dealii::Vector<double> &a_old,
                           const dealii::Vector<double> &u_hat);
    /** Linear law: factorizes the effective matrix of @p dt unless it holds
     * it (K assembled once, at any displacement @p u_any); returns the
     * number of factorizations (0 or 1). */
    unsigned int
    factorize_linear_effective_matrix(double dt, const dealii::Vector<double> &u_any);
    void
    advance_quasi_static(const double dt);
    void
    advance_quasi_static_with_cutting(const double dt, const unsigned int depth);
    void
    finish_step(const dealii::Vector<double> &u_old, const dealii::Vector<double> &f_ext_new);

    const Parameters          prm;
    const GeneralizedAlpha    integrator; ///< of prm.time_integration
    const NewtonSolver        newton;     ///< with prm.nonlinear_solver
    std::ostream             &log;
    std::unique_ptr<Material> material;

    MPI_Comm                 comm;
    dealii::Triangulation<2> triangulation; ///< the whole mesh
    /** Distributed: a parallel::distributed::Triangulation of the mesh. */
    std::unique_ptr<dealii::Triangulation<2>> distributed_mesh;
    std::unique_ptr<DistributedAlgebra>       algebra; ///< distributed: the matrices
    std::vector<char> cell_is_owned; ///< by active cell index: assembled on this rank
    std::map<std::string, dealii::types::boundary_id> names;
    std::unique_ptr<dealii::FESystem<2>>              fe;
    dealii::DoFHandler<2>                             dof_handler;
    dealii::QGauss<2>                                 quadrature;
    dealii::QGauss<1>                                 face_quadrature;
    std::vector<Point<2>>                             support_points;
    std::vector<unsigned int> component_of; ///< vector component of each dof
    // Reference-configuration data cached at setup (total Lagrangian: constant).
    std::vector<dealii::types::global_dof_index> cell_dofs;  ///< [cell][i]
    std::vector<double>                          cell_JxW;   ///< [cell][q]
    std::vector<dealii::Tensor<1, 2>>            cell_grads; ///< [cell][q][i]

    dealii::SparsityPattern      sparsity;
    dealii::SparseMatrix<double> mass;
    dealii::SparseMatrix<double> stiffness; ///< linear law: K; else the last tangent
    dealii::SparseMatrix<double> system;    ///< effective matrix with Dirichlet rows
    BandedCholesky               solver;
    /** What stiffness, f_int and the factorization hold (factorize() sets
     * cache.factorized_dt to -1: the caller says when it holds an effective
     * matrix of a dt). */
    TangentCache cache;

    /** The Dirichlet conditions of the Newton increment (homogeneous: the
     * clamped dofs, and the imposed-velocity dofs whose value the predictor
     * sets), applied to the matrices by condense() and to residuals and
     * increments by set_zero(). */
    dealii::AffineConstraints<double>          increment_constraints;
    std::vector<unsigned int>                  constrained; ///< its lines, in increasing order
    std::vector<unsigned int>                  imposed;     ///< subset with an imposed velocity
    std::unique_ptr<dealii::FunctionParser<2>> imposed_velocity_function;
    std::unique_ptr<dealii::FunctionParser<2>> traction_function;
    std::unique_ptr<dealii::FunctionParser<2>> pressure_function;

    std::map<std::string, std::vector<FaceRef>> faces_of; ///< boundary name -> faces
    std::vector<FaceRef> all_boundary_faces;              ///< every boundary face, cell order

    /** A quadrature point of a loaded face with its consistent nodal weights. */
    struct LoadPoint
    {
      struct Weight
      {
        unsigned int dof, component;
        double       weight; ///< N_i JxW
      };
      Point<2>            x;
      Vec                 normal;
      bool                is_pressure;
      std::vector<Weight> weights;
    };
    mutable std::vector<LoadPoint> load_points;

    struct MonitorEvaluation
    {
      std::string                                  name;
      std::vector<std::pair<unsigned int, double>> ux, uy; ///< (dof, weight)
    };
    std::vector<MonitorEvaluation> monitors;

    // State at the current time.
    double                 current_time = 0.;
    dealii::Vector<double> u, v, a;
    dealii::Vector<double> f_int;       ///< internal force at u
    dealii::Vector<double> f_ext;       ///< external force at the current time (incl. interface)
    dealii::Vector<double> reaction;    ///< M a + f_int - f_ext on constrained dofs, 0 elsewhere
    dealii::Vector<double> f_interface; ///< interface loads (held over the step)
    dealii::Vector<double> f_interface_in_f_ext; ///< the interface part of f_ext
    std::map<std::string, dealii::Vector<double>> interface_loads_of; ///< per part
    dealii::Vector<double> f_dead_unit; ///< gravity part of the dead loads (time independent)
    dealii::Vector<double> last_quasi_static_increment; ///< for the secant predictor
    double                 last_quasi_static_dt = -1.;
    mutable SolidEnergies  energy;
    mutable bool           strain_energy_current = false;
    mutable bool           kinetic_current       = false;
    dealii::Vector<double> Ma; ///< M a at the current time
    double                 energy_at_start = 0.;
    StepStatistics         stats;
  };
} // namespace fsi::structure

#endif
