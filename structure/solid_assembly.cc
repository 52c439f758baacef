// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solid_assembly.cc
 * @brief Solid: internal force and tangent (with the condensed three-field
 *        form for nearly incompressible laws), external and interface loads.
 */
#include "structure/distributed_algebra.h"
#include "structure/solid.h"
#include "structure/static_condensation.h"

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <cmath>

namespace fsi::structure
{
  using namespace dealii;

  namespace
  {
    /**
     * Local polynomial space P_{k-1} of the element-wise pressure and
     * dilatation (doc/theory/solid.md, section 2): monomials in the
     * reference coordinates of the cell.
     */
    unsigned int
    n_local_modes(const unsigned int degree)
    {
      return degree == 1 ? 1 : (degree * (degree + 1)) / 2; // dim P_{k-1} in 2D
    }



    void
    local_modes(const unsigned int degree, const Point<2> &xi, std::vector<double> &N)
    {
      const unsigned int order = degree - 1;
      N.clear();
      for (unsigned int total = 0; total <= order; ++total)
        for (unsigned int i = 0; i <= total; ++i)
          N.push_back(std::pow(xi[0] - 0.5, total - i) * std::pow(xi[1] - 0.5, i));
    }
  } // namespace



  void
  Solid::project_dilatation(const unsigned int c, const std::vector<std::vector<double>> &Nl,
                            const std::vector<double> &Jq, const std::vector<double> &JxW,
                            ThreeFieldScratch &s, std::vector<double> &pt, std::vector<double> &d2U,
                            double &energy) const
  {
    // doc/theory/solid.md eqs. (S10)-(S12): J~ = P(J), p~ = P(U'(J~)) with the
    // L2 projection P onto the element's P_{k-1}; adds the cell's
    // volumetric energy to @p energy.
    const unsigned int   nq = Jq.size(), nl = s.Mloc.m();
    FullMatrix<double>  &Mloc = s.Mloc, &Minv = s.Minv;
    Vector<double>      &bJ = s.bJ, &bp = s.bp, &cJ = s.cJ, &cp = s.cp;
    std::vector<double> &Jt = s.Jt;
    Mloc                    = 0.;
    bJ                      = 0.;
    for (unsigned int q = 0; q < nq; ++q)
      for (unsigned int a_ = 0; a_ < nl; ++a_)
        {
          bJ(a_) += Jq[q] * Nl[q][a_] * JxW[q];
          for (unsigned int b = 0; b < nl; ++b)
            Mloc(a_, b) += Nl[q][a_] * Nl[q][b] * JxW[q];
        }
    Minv.invert(Mloc);
    Minv.vmult(cJ, bJ);
    bp = 0.;
    for (unsigned int q = 0; q < nq; ++q)
      {
        Jt[q] = 0.;
        for (unsigned int a_ = 0; a_ < nl; ++a_)
          Jt[q] += cJ(a_) * Nl[q][a_];
        if (!(Jt[q] > 0.))
          throw InvertedElement("non-positive element dilatation in cell " + std::to_string(c));
        double U, dU;
        material->volumetric(Jt[q], U, dU, d2U[q]);
        energy += U * JxW[q];
        for (unsigned int a_ = 0; a_ < nl; ++a_)
          bp(a_) += dU * Nl[q][a_] * JxW[q];
      }
    Minv.vmult(cp, bp);
    for (unsigned int q = 0; q < nq; ++q)
      {
        pt[q] = 0.;
        for (unsigned int a_ = 0; a_ < nl; ++a_)
          pt[q] += cp(a_) * Nl[q][a_];
      }
  }



  Solid::CellScratch::CellScratch(const FiniteElement<2> &fe, const Quadrature<2> &quadrature,
                                  const unsigned int degree, const bool mixed)
    : mixed(mixed)
    , dpc(fe.n_dofs_per_cell())
    , nq(quadrature.size())
    , nl(mixed ? n_local_modes(degree) : 0)
    , dofs(dpc)
    , comp(dpc)
    , Nl(nq)
    , K(dpc, dpc)
    , Kup(dpc, nl)
    , KJJ(nl, nl)
    , MKM(nl, nl)
    , three_field(nl, nq)
    , r(dpc)
    , F(nq)
    , grad(dpc)
    , gx(dpc)
    , gy(dpc)
    , Kl(dpc * dpc)
    , Jq(nq)
    , JxW(nq)
    , pt(nq)
    , d2U(nq)
    , u_local(dpc)
  {
    AssertThrow(nl <= 6, ExcMessage("element pressure space too large"));
    for (unsigned int i = 0; i < dpc; ++i)
      comp[i] = fe.system_to_component_index(i).first;
    // Local modes at the quadrature points (same on every cell: reference coordinates).
    for (unsigned int q = 0; q < nq; ++q)
      if (mixed)
        local_modes(degree, quadrature.point(q), Nl[q]);
  }



  void
  Solid::compute_internal_force(const Vector<double> &u_eval, Vector<double> &f_out,
                                SparseMatrix<double> *tangent, double *strain_energy) const
  {
    if (tangent)
      *tangent = 0.;
    const auto add = [tangent](const CellScratch &s) { tangent->add(s.dofs, s.K); };
    internal_force_of_cells(u_eval, f_out,
                            tangent ? add : std::function<void(const CellScratch &)>(),
                            strain_energy);
  }



  void
  Solid::assemble_internal_force(const Vector<double> &u_eval, Vector<double> &f_out,
                                 const bool with_tangent, double *strain_energy)
  {
    if (!is_distributed())
      {
        compute_internal_force(u_eval, f_out, with_tangent ? &stiffness : nullptr, strain_energy);
        return;
      }
    auto &K = algebra->stiffness;
    if (with_tangent)
      K = 0.;
    const auto add = [&K](const CellScratch &s) { K.add(s.dofs, s.K); };
    try
      {
        internal_force_of_cells(u_eval, f_out,
                                with_tangent ? add : std::function<void(const CellScratch &)>(),
                                strain_energy);
      }
    catch (const InvertedElement &)
      {
        if (with_tangent)
          K.compress(VectorOperation::add); // (collective: every rank throws here)
        throw;
      }
    if (with_tangent)
      K.compress(VectorOperation::add);
  }



  void
  Solid::internal_force_of_cells(const Vector<double> &u_eval, Vector<double> &f_out,
                                 const std::function<void(const CellScratch &)> &add_tangent,
                                 double *strain_energy) const
  {
    CellScratch s(*fe, quadrature, prm.fe_degree, material->is_mixed());
    f_out.reinit(dof_handler.n_dofs());
    double     energy_sum   = 0.;
    const bool need_tangent = static_cast<bool>(add_tangent);

    // An element that inverts on one rank stops every rank: the ranks agree
    // on it before the sums over the ranks.
    std::string        inverted;
    const unsigned int n_cells = triangulation.n_active_cells();
    for (unsigned int c = 0; c < n_cells; ++c)
      try
        {
          if (!cell_is_owned[c])
            continue;
          deformation_at_points(c, u_eval, s);
          // Three-field form: J and U'(J~) projected onto P_{k-1}.
          if (s.mixed)
            project_dilatation(c, s.Nl, s.Jq, s.JxW, s.three_field, s.pt, s.d2U, energy_sum);

          s.r = 0.;
          if (need_tangent)
            {
              std::fill(s.Kl.begin(), s.Kl.end(), 0.);
              s.K   = 0.;
              s.Kup = 0.;
              s.KJJ = 0.;
            }
          for (unsigned int q = 0; q < s.nq; ++q)
            add_point_to_cell(c, q, need_tangent, s, energy_sum);

          if (need_tangent)
            for (unsigned int i = 0; i < s.dpc; ++i)
              for (unsigned int j = 0; j < s.dpc; ++j)
                s.K(i, j) = j >= i ? s.Kl[i * s.dpc + j] : s.Kl[j * s.dpc + i];
          if (need_tangent && s.mixed) // doc/theory/solid.md eq. (S13)
            condense_pressure(s.Kup, s.three_field.Minv, s.KJJ, s.MKM, s.K);

          for (unsigned int i = 0; i < s.dpc; ++i)
            f_out(s.dofs[i]) += s.r(i);
          if (need_tangent)
            add_tangent(s);
        }
      catch (const InvertedElement &e)
        {
          if (!is_distributed())
            throw;
          inverted = e.what();
          break;
        }
    if (is_distributed())
      {
        if (max_over_ranks(comm, inverted.empty() ? 0. : 1.) > 0.)
          throw InvertedElement(
            inverted.empty() ? std::string("an element inverted on another rank") : inverted);
        sum_over_ranks(f_out);
        energy_sum = sum_over_ranks(energy_sum);
      }
    if (strain_energy)
      *strain_energy = energy_sum;
  }



  void
  Solid::deformation_at_points(const unsigned int c, const Vector<double> &u_eval,
                               CellScratch &s) const
  {
    const unsigned int dpc = s.dpc, nq = s.nq;
    for (unsigned int i = 0; i < dpc; ++i)
      {
        s.dofs[i]    = cell_dofs[c * dpc + i];
        s.u_local[i] = u_eval(s.dofs[i]);
      }
    const Tensor<1, 2> *const cg = &cell_grads[c * nq * dpc];
    for (unsigned int q = 0; q < nq; ++q)
      {
        Tensor2 &F = s.F[q];
        F          = unit_symmetric_tensor<2>();
        for (unsigned int i = 0; i < dpc; ++i)
          {
            const Tensor<1, 2> &g = cg[q * dpc + i];
            F[s.comp[i]][0] += s.u_local[i] * g[0];
            F[s.comp[i]][1] += s.u_local[i] * g[1];
          }
        s.Jq[q]  = determinant(F);
        s.JxW[q] = cell_JxW[c * nq + q];
        if (!(s.Jq[q] > 0.))
          throw InvertedElement("inverted element (J = " + Utilities::to_string(s.Jq[q]) +
                                ") in cell " + std::to_string(c));
      }
  }



  void
  Solid::add_point_to_cell(const unsigned int c, const unsigned int q, const bool need_tangent,
                           CellScratch &s, double &energy_sum) const
  {
    const unsigned int         dpc = s.dpc, nl = s.nl;
    const Tensor<1, 2> *const  cg  = &cell_grads[c * s.nq * dpc];
    const double               JxW = s.JxW[q], J = s.Jq[q];
    const std::vector<double> &Nl   = s.Nl[q];
    MaterialResponse          &resp = s.resp;
    material->evaluate(s.F[q], resp, need_tangent);
    energy_sum += resp.energy * JxW;
    Tensor2 P = resp.P;
    Tensor2 G;
    if (s.mixed)
      {
        G = transpose(invert(s.F[q]));
        P += s.pt[q] * J * G;
        if (need_tangent)
          // d(J G)_ij/dF_kl = J (G_kl G_ij - G_il G_kj)
          for (unsigned int i = 0; i < 2; ++i)
            for (unsigned int j = 0; j < 2; ++j)
              for (unsigned int k = 0; k < 2; ++k)
                for (unsigned int l = 0; l < 2; ++l)
                  resp.A[i][j][k][l] += s.pt[q] * J * (G[k][l] * G[i][j] - G[i][l] * G[k][j]);
      }
    for (unsigned int i = 0; i < dpc; ++i)
      {
        s.grad[i] = cg[q * dpc + i];
        s.gx[i]   = s.grad[i][0];
        s.gy[i]   = s.grad[i][1];
      }
    for (unsigned int i = 0; i < dpc; ++i)
      {
        const unsigned int  ci   = s.comp[i];
        const Tensor<1, 2> &grad = s.grad[i];
        s.r(i) += (P[ci][0] * grad[0] + P[ci][1] * grad[1]) * JxW;
        if (!need_tangent)
          continue;
        // w[k][l] = sum_J dN_i/dX_J A_{ci J k l}
        double w[2][2];
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int l = 0; l < 2; ++l)
            w[k][l] = (grad[0] * resp.A[ci][0][k][l] + grad[1] * resp.A[ci][1][k][l]) * JxW;
        // Upper triangle only: every law here is hyperelastic, so A has
        // major symmetry and the element tangent is symmetric.
        double *const Ki = &s.Kl[i * dpc];
        for (unsigned int j = i; j < dpc; ++j)
          Ki[j] += w[s.comp[j]][0] * s.gx[j] + w[s.comp[j]][1] * s.gy[j];
        if (s.mixed)
          {
            const double JG_grad = J * (G[ci][0] * grad[0] + G[ci][1] * grad[1]);
            for (unsigned int a = 0; a < nl; ++a)
              s.Kup(i, a) += JG_grad * Nl[a] * JxW;
          }
      }
    if (need_tangent && s.mixed)
      for (unsigned int a = 0; a < nl; ++a)
        for (unsigned int b = 0; b < nl; ++b)
          s.KJJ(a, b) += s.d2U[q] * Nl[a] * Nl[b] * JxW;
  }



  void
  Solid::assemble_dead_loads(const double t, Vector<double> &f) const
  {
    // Gravity (time independent) plus tractions and pressures at time t on
    // the reference faces; the face quadrature data are built on first use.
    f             = f_dead_unit;
    const auto &b = prm.boundary;
    if (b.traction_parts.empty() && b.pressure_parts.empty())
      return;
    if (load_points.empty())
      {
        FEFaceValues<2>                      fv(*fe, face_quadrature,
                                                update_values | update_quadrature_points | update_normal_vectors |
                                                  update_JxW_values);
        const unsigned int                   dpc = fe->n_dofs_per_cell();
        std::vector<types::global_dof_index> dofs(dpc);
        const auto add_part = [&](const std::string &name, const bool is_pressure) {
          for (const auto &fr : faces_of.at(name))
            {
              if (!cell_is_owned[fr.cell])
                continue;
              const typename DoFHandler<2>::active_cell_iterator cell(
                &dof_handler.get_triangulation(), 0, fr.cell, &dof_handler);
              fv.reinit(cell, fr.face);
              cell->get_dof_indices(dofs);
              for (const unsigned int q : fv.quadrature_point_indices())
                {
                  LoadPoint lp;
                  lp.x           = fv.quadrature_point(q);
                  lp.normal      = fv.normal_vector(q);
                  lp.is_pressure = is_pressure;
                  for (unsigned int i = 0; i < dpc; ++i)
                    if (fv.shape_value(i, q) != 0.)
                      lp.weights.push_back({static_cast<unsigned int>(dofs[i]),
                                            fe->system_to_component_index(i).first,
                                            fv.shape_value(i, q) * fv.JxW(q)});
                  load_points.push_back(lp);
                }
            }
        };
        for (const auto &name : b.traction_parts)
          add_part(name, false);
        for (const auto &name : b.pressure_parts)
          add_part(name, true);
      }
    traction_function->set_time(t);
    pressure_function->set_time(t);
    // Distributed: this rank's faces, then the sum over the ranks.
    Vector<double>  partial(is_distributed() ? f.size() : 0);
    Vector<double> &to = is_distributed() ? partial : f;
    for (const auto &lp : load_points)
      {
        Tensor<1, 2> tr;
        if (lp.is_pressure)
          tr = -pressure_function->value(lp.x) * lp.normal;
        else
          for (unsigned int d = 0; d < 2; ++d)
            tr[d] = traction_function->value(lp.x, d);
        for (const auto &w : lp.weights)
          to(w.dof) += tr[w.component] * w.weight;
      }
    if (is_distributed())
      {
        sum_over_ranks(partial);
        f += partial;
      }
  }



  void
  Solid::external_force(const double t, Vector<double> &f) const
  {
    assemble_dead_loads(t, f);
    f += f_interface;
  }



  InterfaceFace
  Solid::make_interface_face(const unsigned int cell_index, const unsigned int face_no,
                             bool &swapped) const
  {
    const typename DoFHandler<2>::active_cell_iterator cell(&dof_handler.get_triangulation(), 0,
                                                            cell_index, &dof_handler);
    const auto                                         face = cell->face(face_no);
    InterfaceFace                                      f;
    Point<2>                                           centre;
    for (const unsigned int vtx : cell->vertex_indices())
      {
        Point<2> p = cell->vertex(vtx);
        for (unsigned int d = 0; d < 2; ++d)
          p[d] += u(cell->vertex_dof_index(vtx, d));
        centre += p / 4.;
      }
    for (unsigned int e = 0; e < 2; ++e)
      {
        f.x[e] = face->vertex(e);
        for (unsigned int d = 0; d < 2; ++d)
          {
            f.x[e][d] += u(face->vertex_dof_index(e, d));
            f.v[e][d] = v(face->vertex_dof_index(e, d));
          }
      }
    const Tensor<1, 2> t = f.x[1] - f.x[0];
    f.length             = t.norm();
    f.normal             = Tensor<1, 2>({t[1] / f.length, -t[0] / f.length});
    // Order the end points so that the body lies on the left of x0 -> x1.
    swapped = (0.5 * (f.x[0] + f.x[1]) - centre) * f.normal < 0.;
    if (swapped)
      {
        std::swap(f.x[0], f.x[1]);
        std::swap(f.v[0], f.v[1]);
        f.normal = -f.normal;
      }
    return f;
  }



  std::vector<InterfaceFace>
  Solid::interface_faces(const std::string &name) const
  {
    const auto it = faces_of.find(name);
    AssertThrow(it != faces_of.end(), ExcMessage("unknown boundary name '" + name + "'"));
    return current_faces(it->second);
  }



  std::vector<InterfaceFace>
  Solid::outline() const
  {
    return current_faces(all_boundary_faces);
  }



  std::vector<InterfaceFace>
  Solid::current_faces(const std::vector<FaceRef> &faces) const
  {
    std::vector<InterfaceFace> out;
    out.reserve(faces.size());
    bool swapped;
    if (!is_distributed())
      {
        for (const auto &fr : faces)
          out.push_back(make_interface_face(fr.cell, fr.face, swapped));
        return out;
      }
    // Each face from the rank that owns its cell, summed over the ranks
    // (one writer per entry: the same bits as on one rank).
    constexpr unsigned int per_face = 11;
    Vector<double>         packed(per_face * faces.size());
    for (unsigned int k = 0; k < faces.size(); ++k)
      if (cell_is_owned[faces[k].cell])
        {
          const InterfaceFace f = make_interface_face(faces[k].cell, faces[k].face, swapped);
          double *const       p = &packed[per_face * k];
          for (unsigned int e = 0; e < 2; ++e)
            for (unsigned int d = 0; d < 2; ++d)
              {
                p[2 * e + d]     = f.x[e][d];
                p[4 + 2 * e + d] = f.v[e][d];
              }
          p[8]  = f.normal[0];
          p[9]  = f.normal[1];
          p[10] = f.length;
        }
    sum_over_ranks(packed);
    for (unsigned int k = 0; k < faces.size(); ++k)
      {
        const double *const p = &packed[per_face * k];
        InterfaceFace       f;
        for (unsigned int e = 0; e < 2; ++e)
          {
            f.x[e] = Point<2>(p[2 * e], p[2 * e + 1]);
            f.v[e] = Vec({p[4 + 2 * e], p[4 + 2 * e + 1]});
          }
        f.normal = Vec({p[8], p[9]});
        f.length = p[10];
        out.push_back(f);
      }
    return out;
  }



  void
  Solid::set_interface_loads(const std::string                     &name,
                             const std::vector<std::array<Vec, 2>> &end_forces)
  {
    const auto it = faces_of.find(name);
    AssertThrow(it != faces_of.end(), ExcMessage("unknown boundary name '" + name + "'"));
    AssertThrow(end_forces.size() == it->second.size(),
                ExcMessage("set_interface_loads: " + std::to_string(end_forces.size()) +
                           " face loads for " + std::to_string(it->second.size()) + " faces"));
    const unsigned int                   dpc = fe->n_dofs_per_cell();
    std::vector<types::global_dof_index> dofs(dpc);
    FEFaceValues<2>                      fv(*fe, face_quadrature,
                                            update_values | update_quadrature_points | update_JxW_values);

    // Replace this part's previous loads; other parts keep theirs.
    auto &stored = interface_loads_of[name];
    if (stored.size() == dof_handler.n_dofs())
      f_interface -= stored;
    stored.reinit(dof_handler.n_dofs());

    for (unsigned int k = 0; k < it->second.size(); ++k)
      {
        const auto &fr = it->second[k];
        if (!cell_is_owned[fr.cell])
          continue;
        bool swapped;
        make_interface_face(fr.cell, fr.face, swapped);
        const typename DoFHandler<2>::active_cell_iterator cell(&dof_handler.get_triangulation(), 0,
                                                                fr.cell, &dof_handler);
        const auto                                         face = cell->face(fr.face);
        fv.reinit(cell, fr.face);
        cell->get_dof_indices(dofs);
        // End forces at the face's vertex 0 and 1, and the linear traction
        // (per reference length) whose consistent end forces they are:
        // t0 = (4 F0 - 2 F1)/L, t1 = (4 F1 - 2 F0)/L (doc/theory/solid.md eq. (S15)).
        const Vec         &F0 = end_forces[k][swapped ? 1 : 0];
        const Vec         &F1 = end_forces[k][swapped ? 0 : 1];
        const Point<2>     X0 = face->vertex(0), X1 = face->vertex(1);
        const Tensor<1, 2> e  = X1 - X0;
        const double       L0 = e.norm();
        const Vec          t0 = (4. * F0 - 2. * F1) / L0, t1 = (4. * F1 - 2. * F0) / L0;
        for (const unsigned int q : fv.quadrature_point_indices())
          {
            const double s  = ((fv.quadrature_point(q) - X0) * e) / (L0 * L0);
            const Vec    tr = (1. - s) * t0 + s * t1;
            for (unsigned int i = 0; i < dpc; ++i)
              {
                const unsigned int c = fe->system_to_component_index(i).first;
                stored(dofs[i]) += tr[c] * fv.shape_value(i, q) * fv.JxW(q);
              }
          }
      }
    sum_over_ranks(stored);
    f_interface += stored;
  }



  double
  Solid::compute_von_mises_max() const
  {
    FEValues<2>                          fe_values(*fe, quadrature, update_gradients);
    const unsigned int                   dpc = fe->n_dofs_per_cell();
    std::vector<types::global_dof_index> dofs(dpc);
    MaterialResponse                     resp;
    double                               vm_max = 0.;
    const bool                           mixed  = material->is_mixed();
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        fe_values.reinit(cell);
        cell->get_dof_indices(dofs);
        for (const unsigned int q : fe_values.quadrature_point_indices())
          {
            Tensor2 F = unit_symmetric_tensor<2>();
            for (unsigned int i = 0; i < dpc; ++i)
              {
                const unsigned int c = fe->system_to_component_index(i).first;
                F[c] += u(dofs[i]) * fe_values.shape_grad(i, q);
              }
            material->evaluate(F, resp, false);
            if (mixed)
              {
                // pointwise pressure U'(J) for the stress measure
                double U, dU, d2U;
                material->volumetric(determinant(F), U, dU, d2U);
                resp.P += dU * determinant(F) * transpose(invert(F));
                resp.P33 += dU * determinant(F);
              }
            vm_max = std::max(vm_max, von_mises(F, resp.P, resp.P33, material->is_linear()));
          }
      }
    return is_distributed() ? max_over_ranks(comm, vm_max) : vm_max;
  }
} // namespace fsi::structure
