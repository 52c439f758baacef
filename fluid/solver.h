// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solver.h
 * @brief sph::Solver: the narrow public interface of the SPH fluid.
 */
#ifndef FSI_FLUID_SOLVER_H
#define FSI_FLUID_SOLVER_H

#include "fluid/block_passes.h"
#include "fluid/cell_list.h"
#include "fluid/communicator.h"
#include "fluid/distribution.h"
#include "fluid/energy_ledger.h"
#include "fluid/equation_of_state.h"
#include "fluid/neighbor_search.h"
#include "fluid/pair_physics.h"
#include "fluid/panel_boundary.h"
#include "fluid/parameters.h"
#include "fluid/particle_set.h"
#include "fluid/stage_sums.h"

#include <array>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fsi::sph
{
  /** Loads of the fluid on one panel, from the last step (per unit depth). */
  struct PanelLoad
  {
    /** Averaged pressure P_k of eq. (1) over the particles within R_i of the
     * panel on its wet side, at the first RK stage of the last step [Pa]
     * (0 if there is none). */
    Real averaged_pressure = 0.;
    /** N_a of eq. (1). */
    unsigned int n_averaged = 0;
    /** Force-conservative force of the fluid on the panel, eq. (44), at the
     * first RK stage of the last step (the state at the start of the step)
     * [N/m]. */
    Vec2 force;
    /** The same force averaged with the RK4 weights over the last step
     * [N/m]; force_rk_mean . v_panel dt is the work of the step. */
    Vec2 force_rk_mean;
    /** The panel's share of dE_body/fluid/dt (eq. (29) / (40)), averaged with
     * the RK4 weights over the last step [W/m]. */
    Real power = 0.;
    /** The panel's share of dE_body/fluid/dt at the first RK stage of the
     * last step (the state at the start of the step) [W/m]. */
    Real power_first_stage = 0.;
    /** The panel's share of E_body/fluid since the start [J/m]. */
    Real work = 0.;
    /** The part of `work` that the wall bounces on the panel gave [J/m]. */
    Real bounce_work = 0.;
  };

  /** Global quantities of the fluid at the current time. */
  struct Diagnostics
  {
    Real time         = 0.;                 ///< [s]
    Real E_P          = 0.;                 ///< potential energy from y = 0, eq. (18) [J/m]
    Real E_K          = 0.;                 ///< kinetic energy, eq. (21) [J/m]
    Real E_C          = 0.;                 ///< compressible energy, eq. (26) [J/m]
    Real E_V          = 0.;                 ///< dissipated energy, eq. (27) / (39) [J/m]
    Real E_TOT        = 0.;                 ///< E_P + E_K + E_C + E_V, eq. (10) [J/m]
    Real E_M          = 0.;                 ///< E_P + E_K [J/m]
    Real E_body_fluid = 0.;                 ///< eq. (29) / (40) integrated [J/m]
    Real closure      = 0.;                 ///< (E_TOT - E_TOT(0)) - E_body_fluid, eq. (28) [J/m]
    Real E_K_state    = 0.;                 ///< sum 1/2 m v^2 from the particles [J/m]
    Real E_P_state    = 0.;                 ///< -sum m g . (x - datum) from the particles [J/m]
    Real mass         = 0.;                 ///< sum m_i [kg/m]
    Vec2 momentum;                          ///< sum m_i v_i [kg/s per m]
    Vec2 boundary_force;                    ///< force of the ghosts on the fluid at the first
                                            ///< RK stage of the last step: sum m_i (a_i - g) [N/m]
    Real               v_max          = 0.; ///< largest particle speed [m/s]
    Real               front_x        = 0.; ///< largest x of a fluid particle [m]
    std::size_t        n_particles    = 0;  ///< fluid particles
    std::size_t        n_ghosts       = 0;  ///< ghosts at the last stage
    unsigned long long n_steps        = 0;  ///< RK4 steps taken
    unsigned long long n_wall_bounces = 0;  ///< particles put back from a sliver beyond a wall
    Real               E_wall_bounces =
      0.; ///< the energy those bounces gave the fluid, part of E_body_fluid [J/m]
    unsigned long long n_pair_interactions = 0; ///< ordered pairs (i, j), r_ij < R_ij,
                                                ///< over all stages since the start
  };

  /** Wall-clock time spent in the phases of step() since initialize() [s]
   * (for the benchmark and profiling; not part of the results). */
  struct PhaseTimes
  {
    double stage_setup  = 0.; ///< stage arrays (EOS, volumes)
    double ghosts       = 0.; ///< ghost particles and panel pressures
    double cells        = 0.; ///< cell lists
    double gradients    = 0.; ///< neighbour lists and renormalized gradients
    double interactions = 0.; ///< right-hand sides, energy rates, panel loads
    double update       = 0.; ///< RK4 updates, panels, crossing check, reorder
    double alongside    = 0.; ///< the caller's team task (finish_step()), not in the
                              ///< phases above
    /** Several ranks: of the phases above, the halo's and the ghosts' messages
     * at every stage (M1, M2 and the ghost records of doc/theory/parallel.md
     * 4.3 and 4.5), waits for the other ranks included. */
    double             halo_messages        = 0.;
    unsigned long long rebalances           = 0; ///< several ranks: new bisections after the first
    unsigned long long neighbor_list_builds = 0; ///< Verlet candidate list rebuilds
  };

  /**
   * The SPH fluid solver (doc/theory/sph.md): delta-SPH (eqs. (11)-(14)) or
   * Riemann-SPH (eqs. (30)-(34)), RK4 in time, free-slip ghost particles
   * (eqs. (16)-(17)) across rigid walls and moving panel groups, and the energy
   * ledger of section 3.
   *
   * Typical use:
   * @code
   *   sph::Solver fluid(parameters);     // validates; walls become groups 0..
   *   fluid.initialize();                // particles
   *   const unsigned g = fluid.add_panel_group(panels);
   *   while (...)
   *     {
   *       fluid.set_panel_kinematics(g, panels_now);
   *       fluid.step(fluid.stable_time_step()); // or begin_step(), finish_step()
   *       const auto &loads = fluid.panel_loads(g);
   *     }
   * @endcode
   */
  class Solver
  {
  public:
    /** Validate @p parameters (throws InputError) and add the walls of the
     * parameters as panel groups 0, ..., walls.size() - 1. The collectives
     * (extrema, sums over particles) go through @p communicator (one rank
     * if null; it must outlive the solver). */
    explicit Solver(const Parameters &parameters, Communicator *communicator = nullptr);

    /** Generate the particles and reset time and energies. */
    void
    initialize();

    /** Add a panel group (e.g. FE faces) at the current time; returns its
     * id. Panels move with their velocities during a step. */
    unsigned int
    add_panel_group(const std::vector<PanelKinematics> &panels);

    /** Set positions and velocities of a group's panels at the current time.
     * The velocities are used during the next step (CPS: data at t^n). */
    void
    set_panel_kinematics(unsigned int group, const std::vector<PanelKinematics> &panels);

    /** Current kinematics of a group (positions advanced by the steps). */
    std::vector<PanelKinematics>
    panel_kinematics(unsigned int group) const;

    /** Number of panel groups, walls included. */
    unsigned int
    n_panel_groups() const;

    /** The time step: `Fixed time step` if set, else
     * min(CFL min_i R_i / C_0 (eq. (9)), C_f sqrt(min_i R_i / |g|)) [s]. */
    Real
    stable_time_step() const;

    /** One RK4 step of size @p dt [s]: begin_step(dt), then finish_step().
     * Throws RuntimeError if a particle crosses a wall (the state is then
     * that of the end of the step). */
    void
    step(Real dt);

    /** The first half of a step of size @p dt [s]: the first RK4 stage
     * (the state at t^n). Once it returns, the first-stage fields of
     * panel_loads() (averaged_pressure, n_averaged, force,
     * power_first_stage) are those of this step, so that a coupled solid can
     * take its step with them (CPS, section 2.3) before or while the fluid
     * finishes its own. */
    void
    begin_step(Real dt);

    /** The rest of the step begun by begin_step(): RK4 stages 2-4, the
     * update, the panels' motion and the wall checks; then time() is
     * t^{n+1} and the other fields of panel_loads() are this step's.
     *
     * If given, @p team_task is run as an OpenMP task of the fluid's team
     * during the second stage, whose pair sweep is then made of tasks of
     * the same team: one thread takes @p team_task while the others take
     * the sweep's blocks, and it joins them when it is done (on one thread
     * it runs first). So a caller's work (a coupled solid's step) can use a
     * core without a thread of its own competing with the fluid's. It must
     * not touch the fluid, whose results do not depend on it. An exception
     * it throws is rethrown once the stages are done, and the step is then
     * not completed (the fluid stays at t^n). */
    void
    finish_step(const std::function<void()> &team_task = {});

    /** The number of threads of the fluid's OpenMP team. */
    unsigned int
    n_threads() const;

    /** Current time [s]. */
    Real
    time() const
    {
      return state.time;
    }

    /** Energies, closure and global quantities at the current time. */
    Diagnostics
    diagnostics() const;

    /** Loads on the panels of @p group, from the last step. */
    const std::vector<PanelLoad> &
    panel_loads(unsigned int group) const;

    /** Shepard-normalized pressure at @p point [Pa]:
     * sum_j P_j W_j omega_j / sum_j W_j omega_j over the fluid particles with
     * |x - x_j| < R_j; 0 if there is none. */
    Real
    probe_pressure(const Vec2 &point) const;

    /**
     * The number of fluid particles (of all ranks) inside a body whose
     * outline is the closed loops of segments @p outline (any order, any
     * orientation): a point is inside when a ray from it crosses the
     * segments an odd number of times, and it is counted when it lies
     * deeper than the slack of the wall bounce (`Wall bounce tolerance` x
     * its spacing): a particle on a wet face that a coupled solid's step
     * leaves a sliver inside is put back when the panels are set at the
     * start of the next step (bounce_from_set_panels()). Collective over the
     * ranks.
     */
    std::uint64_t
    count_inside(const std::vector<std::array<Vec2, 2>> &outline) const;

    /** (name, pressure) of the probes of the parameters. */
    std::vector<std::pair<std::string, Real>>
    probe_values() const;

    /** The fluid's history columns for the diagnostics @p d of the current
     * time, (name, SI unit, value) together: E_P, E_K, E_C, E_V, E_TOT, E_M,
     * E_body_fluid, closure, v_max, front_x, n_particles, n_wall_bounces,
     * E_wall_bounces, NAME_p per probe; with @p wall_loads also Fx, Fy (the
     * RK4 mean force of the last step on the walls that move) and
     * wall_p_max, wall_p_max_x (their largest averaged pressure, eq. (1), and
     * the mid-point x of its panel) (doc/output.md, which lists the units). */
    std::vector<HistoryColumn>
    history_columns(const Diagnostics &d, bool wall_loads) const;

    /** The particles (read access; positions, velocity, pressure, density,
     * volume, mass, radius of the owned range [0, n_owned())). */
    const ParticleSet &
    particles() const
    {
      return state.particles;
    }

    /** The ghosts of the last RK stage (for output and tests). Their mother
     * indices refer to the particle order of that stage, which a periodic
     * reorder (`Reorder interval`) may have changed since. */
    const GhostSet &
    ghosts() const
    {
      return ghost;
    }

    /** Time spent in the phases of step() since initialize(). */
    const PhaseTimes &
    phase_times() const
    {
      return times;
    }

    /** The validated parameters. */
    const Parameters &
    parameters() const
    {
      return prm;
    }

    /** Everything that a step changes and the next one reads: particles,
     * panels, energy ledger, time, counters and loads (for implicit coupling
     * sub-iterations and checkpoints in memory). The solver holds its state
     * as one such member, so that a saved state cannot miss a field. */
    struct State
    {
      ParticleSet        particles;
      PanelBoundary      panels;
      EnergyLedger       ledger;
      Real               time    = 0.; ///< [s]
      unsigned long long n_steps = 0;  ///< RK4 steps taken
      unsigned long long n_pairs = 0;  ///< pair interactions, all stages
      /** Force of the ghosts on the fluid at the first stage of the last step [N/m]. */
      Vec2                                boundary_force;
      std::vector<std::vector<PanelLoad>> loads;               ///< per panel group, per panel
      unsigned long long                  n_wall_bounces = 0;  ///< see Diagnostics
      Real                                E_wall_bounces = 0.; ///< see Diagnostics [J/m]
    };

    /** A copy of the current state. */
    State
    save_state() const;

    /** Return to a state saved by save_state() of this solver (same panel
     * groups). */
    void
    restore_state(const State &state);

    /** A checkpoint of the solver: named arrays of doubles (counts and ids
     * are exact in a double, below 2^53). */
    using Record = std::map<std::string, std::vector<Real>>;

    /** Everything the next step reads, between steps: the State and the
     * positions and skins of the last Verlet build, so that a solver
     * restored from it takes the same steps, bit for bit, as this one.
     * On several ranks a collective: every rank gets the record of every
     * particle in gid order, the record of one rank (so a checkpoint does
     * not depend on the number of ranks). */
    Record
    checkpoint() const;

    /** Back to a checkpoint() of a solver of the same parameters, after
     * initialize() and the same add_panel_group() calls, on any number of
     * ranks (a collective on several: each keeps its box, and the Verlet
     * lists and halo are built again at the positions of their build).
     * Throws RuntimeError (naming the array) if the record does not fit
     * this solver. */
    void
    restore_checkpoint(const Record &record);

  private:
    /** RK4 stage @p s (0-3) of the step being taken: evaluate the rates of
     * the stage state, add them to the step's sums, make the next stage
     * state. @p team_task: see finish_step(). */
    void
    run_stage(int s, const std::function<void()> *team_task);

    /** Evaluate the rates of the state (xs, vs, rhos) at time offset tau. */
    void
    evaluate_stage(Real tau, bool first_stage, const std::function<void()> *team_task);

    /** The wall time of the stage phases so far (PhaseTimes) [s]. */
    double
    phase_seconds() const;

    /** Each particle's own sums of the pair terms (and, for the fluid pairs
     * j > i, j's terms in its block's buffer): force, drho/dt and
     * dissipation. */
    struct PairSums
    {
      Real fx = 0., fy = 0., drho = 0., dissipation = 0.;
    };

    /** The stage arrays and constants the pair functors read. */
    PairFields
    pair_fields() const;

    /** The right-hand sides, energy rates and panel loads of the stage:
     * the symmetric sweep with the pair functor of the scheme. */
    void
    interactions(bool first_stage, const std::function<void()> *team_task);

    /** The symmetric sweep with @p pair (a DeltaSphPair or RiemannPair):
     * pair_pass() then sum_pass() over the blocks, then the ordered
     * reductions. @p team_task: see finish_step(). */
    template <class Pair>
    void
    interaction_sweep(const Pair &pair, bool first_stage, const std::function<void()> *team_task);

    /** Pass 1 over held block @p h: the pairs of its members (owned: all
     * their pairs; halo: only the j-terms of their owned upper neighbours,
     * doc/theory/parallel.md section 4.4). */
    template <class Pair>
    void
    pair_pass(const Pair &pair, std::size_t h);

    /** The fluid pairs (i, j > i) of particle @p i: its sums, and the terms
     * of the owned j into @p buffer (its held block's, which starts at
     * owned particle @p base). */
    template <class Pair>
    PairSums
    fluid_pairs(const Pair &pair, const ParticleI &part_i, std::size_t i, std::size_t base,
                PairSums *buffer, Real alpha) const;

    /** The ghost pairs of particle @p i, added to @p sums, with the fluid's
     * force and power on each panel added to @p panel_sums (summed over
     * the particle's consecutive ghosts of a panel first; corner ghosts
     * split between their two panels). Returns dE_body/fluid/dt / omega_i. */
    template <class Pair>
    Real
    ghost_pairs(const Pair &pair, const ParticleI &part_i, std::size_t i, StageSums &panel_sums,
                Real alpha_w, PairSums &sums) const;

    /** `Ghost mirror = pair plane`: the panel of particle @p i's own single
     * mirror ghost that pairs with a ghost across panel @p b (b itself, or
     * one less than 45 degrees from it), or -1. */
    std::int32_t
    pair_panel(std::size_t i, std::int32_t b) const;

    /** `Ghost mirror = pair plane`: the pair of particle @p i and ghost
     * @p j (a single mirror ghost) mirrored across the plane it shares with
     * its mirror pair, i's own panel being @p a; its sums added to @p sums,
     * its force and power to @p panel_sums. Returns its dE_body/fluid/dt /
     * omega_i. */
    /** The state of a ghost rebuilt across a pair plane (plane_ghost()). */
    struct PlaneGhost
    {
      Vec2 x, v, grad_rho, grad_p;
      Mat2 grad_v;
      Real p, rho;
    };

    /** Ghost @p j (single mirror or point image) for particle @p i of own
     * panel @p a, across the plane it shares with its mirror pair, with the
     * wall velocity @p V (doc/theory/sph.md section 4, "Pair planes"). */
    PlaneGhost
    plane_ghost(const ParticleI &part_i, ParticleIndex j, std::int32_t a, const Vec2 &V) const;

    template <class Pair>
    Real
    plane_ghost_pair(const Pair &pair, const ParticleI &part_i, ParticleIndex j, std::int32_t a,
                     Real alpha_w, StageSums &panel_sums, PairSums &sums) const;

    /** Pass 2 over block @p b of the owned particles: each particle's sums,
     * its derivatives and energy rates. */
    void
    sum_pass(std::size_t b, bool first_stage);

    /** The stage's sums: the threads' merged into stage_sums (and the
     * rounded panel forces and powers, and at the first stage the boundary
     * force). */
    void
    reduce_stage_sums(bool first_stage);

    /** x, v, rho, P, omega, R of the fluid at the stage (EOS eq. (8), omega = m / rho):
     * the first n entries of the stage arrays. */
    void
    fill_fluid_stage_arrays();

    /** The ghosts of the stage (eqs. (16)-(17); with @p first_stage the sums of
     * the averaged pressure, eq. (1)), appended to the stage arrays. */
    void
    add_ghosts(bool first_stage);

    /** The step's energy rates: rates_acc summed exactly into step_rates. */
    void
    sum_step_rates();

    /** The end of the RK4 step: x, v, rho of the weighted stage sums, P, omega. */
    void
    complete_rk_step(Real dt);

    /** Throws RuntimeError (particle id, position) if a particle's position,
     * velocity or density is not finite after the step. */
    void
    check_finite() const;

    /** Runs @p check, which may throw RuntimeError. On several ranks it is
     * a collective: if @p check threw on any rank, every rank throws
     * SharedRuntimeError with the message of the lowest such rank (section
     * 5.4 of doc/theory/parallel.md). On one rank the error passes as it is. */
    template <class Check>
    void
    on_every_rank(Check &&check) const;

    /** The panels' RK-mean force, power and work of the step. */
    void
    book_panel_loads(Real dt);

    /** Moves the panels by their velocity over @p dt, bounces the particles a
     * sliver beyond a wall and checks that none crossed one. */
    void
    move_panels(Real dt);

    /** Puts back (bounce_slivers()) the particles that the panels set
     * between two steps (set_panel_kinematics()) passed over, from
     * panels_set_from to their positions now; books the energy as
     * boundary work. Returns whether one was passed by more than its slack. */
    bool
    bounce_from_set_panels();

    /** Puts back the particles that went from the wet side of a panel at
     * @p before (from @p x_before) to less than their slack beyond it at
     * @p after (their positions now), books the energy; true if one went
     * deeper (collective). */
    bool
    bounce_back(const std::vector<PanelGeometry> &before, const std::vector<PanelGeometry> &after,
                const std::vector<Vec2> &x_before);

    /** The wall-bounce slack of particle @p i: `Wall bounce tolerance` x
     * its spacing R_i / (R/dx) [m]. */
    Real
    bounce_slack_of(const std::size_t i) const
    {
      return prm.wall_bounce_tolerance / prm.kernel_radius_ratio * state.particles.radius[i];
    }

    /** Books a bounce_slivers() result of this rank's particles (collective). */
    bool
    book_bounces(PanelBoundary::BounceResult &b);

    /** Rebuild the Verlet candidates of the fluid particles (and on
     * several ranks the halo) if they are invalid or no longer hold
     * (NeighborSearch::holds(), a collective); several ranks: the halo's
     * fields of the stage (M1). */
    void
    update_candidates();

    /** The stage's points for the neighbour search. */
    StagePoints
    stage_points() const;

    /** The owners of the stage's fluid points (ids, several ranks: gids
     * and the halo's grid). */
    PointOwners
    point_owners() const;

    /** The held blocks and the layout of the symmetric sweep's buffers,
     * which depend on the candidates (solver_sweeps.cc). */
    void
    set_mirror_layout();

    /** The held blocks that reach each block of owned particles (of the
     * mirror layout). */
    void
    set_sum_blocks();

    /** Neighbour lists of the fluid particles (the Verlet candidates within
     * R_ij, then the ghosts within R_ij) and, if @p gradients, their
     * renormalized gradients (one fused pass), then the gradients of the
     * ghosts. */
    template <bool gradients, bool density_gradient, bool uniform>
    void
    neighbor_sweep();

    /** The renormalized gradient of the density (@p density_gradient) or of
     * pressure and velocity of particle @p i over its @p n_list neighbours
     * @p list. */
    template <bool density_gradient, bool uniform>
    void
    renormalized_gradient(std::size_t i, const ParticleIndex *list, std::size_t n_list);

    /** The ghosts' gradients, mirrored from their mothers'. */
    template <bool density_gradient>
    void
    ghost_gradients();

    /** Copy the first-stage panel loads of this step into `loads`. */
    void
    store_first_stage_loads();

    /** Cell-sort the particles. */
    void
    reorder_particles();

    /** Several ranks: keep this rank's box of the particles (fixed boxes of
     * plan step 4, doc/theory/parallel.md; new ones, counted, when they no
     * longer balance @p weights). */
    void
    distribute(const std::vector<Real> &weights);

    /** Several ranks: the halo's fields from their owners (M1), appended
     * to the stage arrays of the owned particles. */
    void
    receive_halo();

    /** The stage's gradient arrays. */
    GradientFields
    gradient_fields();

    /** The Verlet candidates of a restored checkpoint: @p valid, at the
     * positions @p x_build (and zones: the skins @p skins) of their build,
     * by gid; several ranks: each rank's box and halo. */
    void
    restore_candidates(bool valid, std::vector<Vec2> x_build, std::vector<Real> skins);

    Parameters          prm;
    TaitEquationOfState eos;
    Scheme              scheme;
    Reconstruction      reconstruction;
    Limiter             limiter;

    State state;

    std::vector<Real> bounce_slack;
    /** The panels before the first set_panel_kinematics() since the last
     * step (the fluid's own extrapolation of them); panels_set: there was one. */
    std::vector<PanelGeometry> panels_set_from;
    bool                       panels_set = false;
    Real                       radius_min = 0.;
    Real                       radius_max = 0.;

    // Runge-Kutta state: start of step, accumulated slopes, stage state.
    std::vector<Vec2> x0, v0, dx_acc, dv_acc;
    std::vector<Real> rho0, drho_acc;
    /** Per particle, its energy rates summed over the step's stages with
     * the RK4 weights (summed exactly over the particles at the end). */
    std::vector<EnergyRates> rates_acc;
    Real                     stage_weight = 1.; ///< RK4 weight of the stage being evaluated
    std::vector<Vec2>        xs, vs;
    std::vector<Real>        rhos;

    // Stage data of fluid [0, n) and ghosts [n, n + n_ghosts).
    std::vector<Vec2>     all_x, all_v, grad_rho, grad_p;
    std::vector<Mat2>     grad_v;
    std::vector<Real>     all_rho, all_p, all_omega, all_R, all_inv_R;
    std::vector<Vec2>     accel;
    std::vector<Real>     drho;
    GhostSet              ghost;
    std::vector<GhostSet> ghost_scratch; ///< per-block ghost buffers, reused
    /** `Ghost mirror = pair plane`: per owned particle, the panels of its
     * (at most two) single mirror ghosts of the stage, or -1. */
    std::vector<std::int32_t> own_panel_a, own_panel_b;
    /** The Verlet candidates, the ghosts' cells and the exact neighbours
     * of the stage. */
    NeighborSearch             search;
    Real                       step_dt         = 0.;    ///< the time step being taken [s]
    bool                       step_open       = false; ///< between begin_step() and finish_step()
    double                     step_wall_start = 0.;    ///< wall clock at begin_step() [s]
    double                     step_phases_start = 0.;  ///< phase_seconds() at begin_step() [s]
    std::vector<PanelGeometry> geometry;

    /** Several ranks (doc/theory/parallel.md): the boxes, the gids and the
     * halo of the owned particles, the ghosts' exchange. One rank:
     * inactive (the storage index is the gid). */
    Distribution distribution;
    /** The fluid points of the stage: owned [0, n_owned), then the halo
     * [n_owned, n_fluid), in gid order each; one rank: n_fluid = n_owned. */
    std::size_t n_fluid = 0;

    // Symmetric interaction sweep (solver_sweeps.cc). The held blocks: the
    // blocks of particle_block_size gids with a member among the fluid
    // points (one rank: every block), their members in gid order
    // (held_members[held_begin[h], held_begin[h + 1])). Per held block, the
    // owned particles its buffer covers, [mirror_lo, mirror_end), and the
    // buffer's offset in mirror_sums; per block of owned particles, the
    // held blocks whose buffers reach it, ascending
    // (sum_blocks[sum_begin[b], sum_begin[b + 1])); each particle's own sums.
    std::vector<std::size_t>   held_begin;
    std::vector<ParticleIndex> held_members;
    std::vector<std::size_t>   mirror_lo, mirror_end, mirror_offset, sum_begin;
    std::vector<std::uint32_t> sum_blocks;
    std::vector<PairSums>      mirror_sums, own_sums;
    /** Each thread's blocks of the pair pass (held blocks) and of the sum
     * pass, by their times in the earlier stages (fluid/block_passes.h). */
    BlockShares pair_shares, sum_shares;

    // Sums over the particles, exact (fluid/stage_sums.h): each thread's,
    // the stage's (merged) and the step's (RK4-weighted over its stages);
    // the step's energy rates (E_P, E_K, E_C, E_V, E_body/fluid) from
    // rates_acc.
    std::vector<StageSums>     thread_sums;
    StageSums                  stage_sums, step_sums;
    std::array<ExactSum, 5>    step_rates;
    std::vector<Vec2>          stage_force;    ///< per panel, of stage_sums
    std::vector<Real>          stage_power;    ///< per panel, of stage_sums
    std::vector<ExactSum>      pressure_sum;   ///< eq. (1), per panel, over the ranks
    std::vector<std::uint64_t> pressure_count; ///< eq. (1), per panel, over the ranks

    PhaseTimes times;

    /** The ranks' collectives (SerialCommunicator by default). */
    Communicator *comm;
  };
} // namespace fsi::sph

#endif
