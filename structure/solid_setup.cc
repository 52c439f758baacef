// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solid_setup.cc
 * @brief Solid: mesh, boundary names, DoFs, mass matrix, constraints, initial state.
 */
#include "structure/distributed_algebra.h"
#include "structure/solid.h"

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace fsi::structure
{
  using namespace dealii;

  Solid::Solid(const Parameters &parameters, std::ostream &log, MPI_Comm comm)
    : prm(parameters)
    , integrator(prm.time_integration)
    , newton(prm.nonlinear_solver)
    , log(log)
    , material(create_material(parameters.material))
    , comm(comm)
    , quadrature(parameters.fe_degree + 1)
    , face_quadrature(parameters.fe_degree + 1)
  {
    make_mesh();
    check_boundary_names();
    if (is_distributed())
      {
        // The coarse mesh on every rank, its cells owned by one rank each
        // (p4est's space-filling curve); the cells keep their indices.
        auto mesh = std::make_unique<parallel::distributed::Triangulation<2>>(comm);
        mesh->copy_triangulation(triangulation);
        distributed_mesh = std::move(mesh);
      }
  }



  Solid::~Solid()
  {
    dof_handler.clear();
  }



  void
  Solid::make_mesh()
  {
    const auto &m = prm.mesh;
    switch (m.type)
      {
        case MeshParameters::Type::rectangle:
        case MeshParameters::Type::quadrilateral:
          {
            const bool rect = m.type == MeshParameters::Type::rectangle;
            GridGenerator::subdivided_hyper_rectangle(triangulation, {m.n_along, m.n_across},
                                                      Point<2>(0., 0.),
                                                      rect ? Point<2>(m.length, m.thickness)
                                                           : Point<2>(1., 1.),
                                                      /*colorize=*/true);
            if (rect)
              {
                GridTools::rotate(m.rotation_deg * numbers::PI / 180., triangulation);
                GridTools::shift(Tensor<1, 2>(m.origin), triangulation);
              }
            else
              {
                const auto c = m.corners;
                GridTools::transform(
                  [c](const Point<2> &p) {
                    const double s = p[0], t = p[1];
                    return Point<2>((1 - s) * (1 - t) * c[0] + s * (1 - t) * c[1] + s * t * c[2] +
                                    (1 - s) * t * c[3]);
                  },
                  triangulation);
              }
            names = {{"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3}};
            break;
          }
        case MeshParameters::Type::gmsh:
          {
            GridIn<2> grid_in;
            grid_in.attach_triangulation(triangulation);
            std::ifstream in(m.file);
            try
              {
                grid_in.read_msh(in);
              }
            catch (const ExceptionBase &e)
              {
                throw InputError("Mesh/File", "cannot read '" + m.file + "' as a gmsh mesh");
              }
            for (const auto &[name, id] : m.boundary_names)
              names[name] = static_cast<types::boundary_id>(id);
            break;
          }
      }
  }



  void
  Solid::check_boundary_names() const
  {
    std::set<types::boundary_id> present;
    for (const auto &face : triangulation.active_face_iterators())
      if (face->at_boundary())
        present.insert(face->boundary_id());

    std::string known;
    for (const auto &[name, id] : names)
      known += (known.empty() ? "" : ", ") + name;

    const auto check = [&](const std::vector<std::string> &list, const std::string &entry) {
      for (const auto &name : list)
        {
          const auto it = names.find(name);
          if (it == names.end())
            throw InputError(entry, "unknown boundary name '" + name + "'; the mesh has: " +
                                      (known.empty() ? std::string("none") : known));
          if (present.count(it->second) == 0)
            throw InputError(entry, "boundary '" + name + "' has no face in the mesh");
        }
    };
    const auto &b = prm.boundary;
    check(b.clamped, "Boundary conditions/Clamped");
    check(b.imposed_velocity_parts, "Boundary conditions/Imposed velocity boundaries");
    check(b.traction_parts, "Boundary conditions/Traction boundaries");
    check(b.pressure_parts, "Boundary conditions/Pressure boundaries");

    // Monitor points must lie in the body.
    for (const auto &mp : prm.monitor_points)
      {
        bool inside = false;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->point_inside(mp.position))
            {
              inside = true;
              break;
            }
        if (!inside)
          throw InputError("Monitor points/Points",
                           "point '" + mp.name + "' at (" + Utilities::to_string(mp.position[0]) +
                             ", " + Utilities::to_string(mp.position[1]) + ") is outside the mesh");
      }
  }



  types::boundary_id
  Solid::boundary_id(const std::string &name) const
  {
    const auto it = names.find(name);
    AssertThrow(it != names.end(), ExcMessage("unknown boundary name '" + name + "'"));
    return it->second;
  }



  std::vector<std::string>
  Solid::boundary_names() const
  {
    std::vector<std::string> out;
    for (const auto &[name, id] : names)
      out.push_back(name);
    return out;
  }



  unsigned int
  Solid::n_dofs() const
  {
    return dof_handler.n_dofs();
  }



  unsigned int
  Solid::n_cells() const
  {
    return triangulation.n_active_cells();
  }



  void
  Solid::map_dof_components_and_points()
  {
    const unsigned int n = dof_handler.n_dofs();
    component_of.assign(n, 0);
    // Distributed: each rank the dofs it owns, then summed over the ranks
    // (one writer per entry, exact).
    const IndexSet                       owned = dof_handler.locally_owned_dofs();
    std::vector<types::global_dof_index> dofs(fe->n_dofs_per_cell());
    Vector<double>                       points(is_distributed() ? 3 * n : 0);
    FEValues<2> fe_values(*fe, Quadrature<2>(fe->get_unit_support_points()),
                          update_quadrature_points);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          if (!is_distributed())
            {
              for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
                component_of[dofs[i]] = fe->system_to_component_index(i).first;
              continue;
            }
          fe_values.reinit(cell);
          for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
            if (owned.is_element(dofs[i]))
              {
                points[3 * dofs[i]]     = fe_values.quadrature_point(i)[0];
                points[3 * dofs[i] + 1] = fe_values.quadrature_point(i)[1];
                points[3 * dofs[i] + 2] = fe->system_to_component_index(i).first;
              }
        }
    if (is_distributed())
      {
        sum_over_ranks(points);
        support_points.resize(n);
        for (unsigned int i = 0; i < n; ++i)
          {
            support_points[i] = Point<2>(points[3 * i], points[3 * i + 1]);
            component_of[i]   = static_cast<unsigned int>(points[3 * i + 2]);
          }
      }
  }



  void
  Solid::describe_setup() const
  {
    const auto &mp = prm.material;
    log << "Structure: " << triangulation.n_active_cells() << " cells, " << dof_handler.n_dofs()
        << " dofs, FE_Q(" << prm.fe_degree << ")^2, law '"
        << (mp.model == MaterialParameters::Model::linear_elastic        ? "linear elastic"
            : mp.model == MaterialParameters::Model::st_venant_kirchhoff ? "St Venant-Kirchhoff"
            : mp.model == MaterialParameters::Model::neo_hookean         ? "neo-Hookean"
                                                                         : "Mooney-Rivlin")
        << "'";
    if (is_distributed())
      log << ", distributed over " << Utilities::MPI::n_mpi_processes(comm) << " MPI ranks ("
          << (prm.linear_solver.type == LinearSolverParameters::Type::amesos ? "Amesos KLU"
                                                                             : "CG-AMG")
          << ")";
    log << "\n";
    material->describe(log);
  }



  void
  Solid::setup(const double t0)
  {
    fe = std::make_unique<FESystem<2>>(FE_Q<2>(prm.fe_degree), 2);
    dof_handler.reinit(distributed_mesh ? *distributed_mesh : triangulation);
    dof_handler.distribute_dofs(*fe);
    cell_is_owned.assign(triangulation.n_active_cells(), 0);
    for (const auto &cell : dof_handler.active_cell_iterators())
      cell_is_owned[cell->active_cell_index()] = cell->is_locally_owned();
    const unsigned int n = dof_handler.n_dofs();
    if (!is_distributed())
      {
        number_dofs_along_long_axis();
        support_points.resize(n);
        DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_handler, support_points);
      }
    map_dof_components_and_points();

    store_cell_geometry();

    if (is_distributed())
      algebra = std::make_unique<DistributedAlgebra>(prm.linear_solver, dof_handler, comm);
    else
      {
        DynamicSparsityPattern dsp(n);
        DoFTools::make_sparsity_pattern(dof_handler, dsp);
        sparsity.copy_from(dsp);
        mass.reinit(sparsity);
        stiffness.reinit(sparsity);
        system.reinit(sparsity);
      }

    for (auto *vec : {&u, &v, &a, &Ma, &f_int, &f_ext, &reaction, &f_interface,
                      &f_interface_in_f_ext, &f_dead_unit})
      vec->reinit(n);

    describe_setup();

    setup_constraints();
    assemble_mass();
    collect_boundary_faces();
    locate_monitor_points();
    set_initial_state(t0);
  }



  void
  Solid::number_dofs_along_long_axis()
  {
    // Number the dofs along the body's long axis (principal axis of the
    // vertices): slender bodies then get the narrowest band for the band
    // Cholesky solver (Cuthill-McKee gives twice the bandwidth on 4 x 40).
    double      mx = 0., my = 0.;
    const auto &vs = triangulation.get_vertices();
    for (const auto &p : vs)
      {
        mx += p[0] / vs.size();
        my += p[1] / vs.size();
      }
    double cxx = 0., cxy = 0., cyy = 0.;
    for (const auto &p : vs)
      {
        cxx += (p[0] - mx) * (p[0] - mx);
        cxy += (p[0] - mx) * (p[1] - my);
        cyy += (p[1] - my) * (p[1] - my);
      }
    const double       angle = 0.5 * std::atan2(2. * cxy, cxx - cyy);
    const Tensor<1, 2> axis({std::cos(angle), std::sin(angle)});
    DoFRenumbering::downstream(dof_handler, axis, /*dof_wise_renumbering=*/true);
  }



  void
  Solid::store_cell_geometry()
  {
    FEValues<2>        fe_values(*fe, quadrature, update_gradients | update_JxW_values);
    const unsigned int dpc = fe->n_dofs_per_cell(), nq = quadrature.size();
    const unsigned int nc = triangulation.n_active_cells();
    cell_dofs.resize(nc * dpc);
    cell_JxW.resize(nc * nq);
    cell_grads.resize(nc * nq * dpc);
    std::vector<types::global_dof_index> dofs(dpc);
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const unsigned int c = cell->active_cell_index();
        fe_values.reinit(cell);
        cell->get_dof_indices(dofs);
        std::copy(dofs.begin(), dofs.end(), cell_dofs.begin() + c * dpc);
        for (unsigned int q = 0; q < nq; ++q)
          {
            if (!(fe_values.JxW(q) > 0.) || !std::isfinite(fe_values.JxW(q)))
              {
                // deal.II turns a cell of the wrong orientation round; one
                // that folds over itself (a "butterfly") it cannot.
                std::ostringstream what;
                what << "cell " << c << " (vertices";
                for (const unsigned int v : cell->vertex_indices())
                  what << " (" << cell->vertex(v)[0] << ", " << cell->vertex(v)[1] << ")";
                what << ") folds over itself: its Jacobian is " << fe_values.JxW(q)
                     << " at a quadrature point";
                throw InputError(prm.mesh.type == MeshParameters::Type::gmsh ? "Mesh/File" : "Mesh",
                                 what.str());
              }
            cell_JxW[c * nq + q] = fe_values.JxW(q);
            for (unsigned int i = 0; i < dpc; ++i)
              cell_grads[(c * nq + q) * dpc + i] = fe_values.shape_grad(i, q);
          }
      }
  }



  void
  Solid::collect_boundary_faces()
  {
    faces_of.clear();
    all_boundary_faces.clear();
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          all_boundary_faces.push_back({cell->active_cell_index(), f});
    for (const auto &[name, id] : names)
      {
        auto &list = faces_of[name];
        for (const auto &cell : dof_handler.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == id)
              list.push_back({cell->active_cell_index(), f});
      }
  }



  void
  Solid::locate_monitor_points()
  {
    monitors.clear();
    for (const auto &mpnt : prm.monitor_points)
      {
        std::pair<DoFHandler<2>::active_cell_iterator, Point<2>> found;
        MonitorEvaluation                                        me;
        me.name = mpnt.name;
        if (is_distributed())
          {
            // The first cell this rank owns that holds the point; of the
            // ranks that have one, the lowest evaluates it.
            const MappingQ1<2> mapping;
            bool               here = false;
            for (const auto &cell : dof_handler.active_cell_iterators())
              if (cell->is_locally_owned())
                {
                  const Point<2> ref = mapping.transform_real_to_unit_cell(cell, mpnt.position);
                  if (GeometryInfo<2>::is_inside_unit_cell(ref, 1e-10))
                    {
                      found = {cell, ref};
                      here  = true;
                      break;
                    }
                }
            const unsigned int rank = Utilities::MPI::this_mpi_process(comm);
            const unsigned int first =
              Utilities::MPI::min(here ? rank : Utilities::MPI::n_mpi_processes(comm), comm);
            if (first != rank)
              {
                monitors.push_back(me); // evaluated elsewhere
                continue;
              }
          }
        else
          found =
            GridTools::find_active_cell_around_point(MappingQ1<2>(), dof_handler, mpnt.position);
        const auto                          &cell = found.first;
        const auto                          &ref  = found.second;
        std::vector<types::global_dof_index> dofs(fe->n_dofs_per_cell());
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
          {
            const unsigned int c = fe->system_to_component_index(i).first;
            const double       w = fe->shape_value_component(i, ref, c);
            (c == 0 ? me.ux : me.uy).emplace_back(dofs[i], w);
          }
        monitors.push_back(me);
      }
  }



  void
  Solid::set_initial_state(const double t0)
  {
    // u = 0, v from the prm, imposed velocities at t0.
    current_time = t0;
    {
      FunctionParser<2> v0(2);
      v0.initialize("x,y", prm.initial_velocity, {});
      for (unsigned int i = 0; i < dof_handler.n_dofs(); ++i)
        v[i] = v0.value(support_points[i], component_of[i]);
    }
    std::vector<double> vd;
    imposed_velocity(t0, vd);
    increment_constraints.set_zero(v);
    for (unsigned int k = 0; k < imposed.size(); ++k)
      v[imposed[k]] = vd[k];

    compute_internal_force(u, f_int, nullptr, &energy.elastic);
    strain_energy_current = true;
    external_force(t0, f_ext);
    if (prm.time_integration.quasi_static)
      a = 0.;
    else
      solve_initial_acceleration();
    Vector<double> Mv(dof_handler.n_dofs());
    mass_vmult(Mv, v);
    energy.kinetic  = 0.5 * (v * Mv);
    kinetic_current = true;
    energy_at_start = energy.total();
    energy.w_ext = energy.w_imposed = 0.;
  }



  void
  Solid::setup_constraints()
  {
    const auto dofs_on = [&](const std::vector<std::string> &parts) {
      if (parts.empty()) // (an empty id set would mean every boundary)
        return IndexSet(dof_handler.n_dofs());
      std::set<types::boundary_id> ids;
      for (const auto &name : parts)
        ids.insert(boundary_id(name));
      return DoFTools::extract_boundary_dofs(dof_handler, ComponentMask(), ids);
    };
    const IndexSet clamped      = on_every_rank(dofs_on(prm.boundary.clamped));
    IndexSet       dirichlet    = on_every_rank(dofs_on(prm.boundary.imposed_velocity_parts));
    IndexSet       free_imposed = dirichlet; // a dof both clamped and imposed is clamped
    free_imposed.subtract_set(clamped);
    dirichlet.add_indices(clamped);

    increment_constraints.clear();
    increment_constraints.add_lines(dirichlet);
    increment_constraints.close();
    constrained.assign(dirichlet.begin(), dirichlet.end());
    imposed.assign(free_imposed.begin(), free_imposed.end());

    imposed_velocity_function = std::make_unique<FunctionParser<2>>(2);
    imposed_velocity_function->initialize("x,y,t", prm.boundary.imposed_velocity, {}, true);
    traction_function = std::make_unique<FunctionParser<2>>(2);
    traction_function->initialize("x,y,t", prm.boundary.traction, {}, true);
    pressure_function = std::make_unique<FunctionParser<2>>(1);
    pressure_function->initialize("x,y,t", prm.boundary.pressure, {}, true);
  }



  void
  Solid::imposed_velocity(const double t, std::vector<double> &values) const
  {
    values.resize(imposed.size());
    imposed_velocity_function->set_time(t);
    for (unsigned int k = 0; k < imposed.size(); ++k)
      {
        const unsigned int i = imposed[k];
        values[k]            = imposed_velocity_function->value(support_points[i], component_of[i]);
      }
  }



  void
  Solid::assemble_mass()
  {
    FEValues<2>        fe_values(*fe, quadrature, update_values | update_JxW_values);
    const unsigned int dpc = fe->n_dofs_per_cell();
    FullMatrix<double> cell_mass(dpc, dpc);
    Vector<double>     cell_gravity(dpc);
    std::vector<types::global_dof_index> dofs(dpc);
    const double                         rho = prm.material.density;
    if (!is_distributed())
      mass = 0.;
    f_dead_unit = 0.;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        fe_values.reinit(cell);
        cell_mass    = 0.;
        cell_gravity = 0.;
        for (const unsigned int q : fe_values.quadrature_point_indices())
          for (unsigned int i = 0; i < dpc; ++i)
            {
              const unsigned int ci = fe->system_to_component_index(i).first;
              const double       Ni = fe_values.shape_value(i, q) * fe_values.JxW(q);
              cell_gravity(i) += rho * prm.boundary.gravity[ci] * Ni;
              for (unsigned int j = 0; j < dpc; ++j)
                if (fe->system_to_component_index(j).first == ci)
                  cell_mass(i, j) += rho * Ni * fe_values.shape_value(j, q);
            }
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dpc; ++i)
          f_dead_unit(dofs[i]) += cell_gravity(i);
        if (is_distributed())
          algebra->mass.add(dofs, cell_mass);
        else
          for (unsigned int i = 0; i < dpc; ++i)
            for (unsigned int j = 0; j < dpc; ++j)
              mass.add(dofs[i], dofs[j], cell_mass(i, j));
      }
    if (is_distributed())
      {
        algebra->mass.compress(VectorOperation::add);
        sum_over_ranks(f_dead_unit);
      }
  }



  void
  Solid::sum_over_ranks(Vector<double> &values) const
  {
    if (is_distributed())
      structure::sum_over_ranks(comm, values.data(), values.size());
  }



  double
  Solid::sum_over_ranks(double value) const
  {
    if (is_distributed())
      structure::sum_over_ranks(comm, &value, 1);
    return value;
  }



  IndexSet
  Solid::on_every_rank(const IndexSet &local) const
  {
    if (!is_distributed())
      return local;
    const IndexSet owned = dof_handler.locally_owned_dofs();
    Vector<double> flags(dof_handler.n_dofs());
    for (const auto i : local)
      if (owned.is_element(i))
        flags[i] = 1.;
    sum_over_ranks(flags);
    IndexSet all(dof_handler.n_dofs());
    for (unsigned int i = 0; i < flags.size(); ++i)
      if (flags[i] > 0.5)
        all.add_index(i);
    return all;
  }
} // namespace fsi::structure
