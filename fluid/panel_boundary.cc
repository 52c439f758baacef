// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file panel_boundary.cc
 * @brief Panel kinematics, ghost particles (eqs. (16)-(17)) and the wall
 * crossing check.
 */
#include "fluid/panel_boundary.h"

#include "fluid/cell_list.h"
#include "fluid/equation_of_state.h"
#include "fluid/errors.h"
#include "fluid/exact_sum.h"
#include "fluid/panel_sweep.h"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <sstream>

namespace fsi::sph
{
  void
  GhostSet::resize(const std::size_t n)
  {
    position.resize(n);
    velocity.resize(n);
    pressure.resize(n);
    density.resize(n);
    volume.resize(n);
    radius.resize(n);
    mother.resize(n);
    panel_a.resize(n);
    panel_b.resize(n);
    mirror.resize(n);
    wall_a.resize(n);
    wall_b.resize(n);
  }



  void
  GhostSet::clear()
  {
    position.clear();
    velocity.clear();
    pressure.clear();
    density.clear();
    volume.clear();
    radius.clear();
    mother.clear();
    panel_a.clear();
    panel_b.clear();
    mirror.clear();
    wall_a.clear();
    wall_b.clear();
  }



  unsigned int
  PanelBoundary::add_group(const std::vector<PanelKinematics> &panels)
  {
    if (panels.empty())
      throw InputError("Panel group", "a panel group needs at least one panel.");
    for (std::size_t k = 0; k < panels.size(); ++k)
      if (!(norm(panels[k].x_end - panels[k].x_begin) > 0.))
        throw InputError("Panel group", "panel " + std::to_string(k + 1) +
                                          " has zero length (its end points coincide).");
    const auto group = static_cast<std::uint32_t>(group_begin.size());
    group_begin.push_back(kinematics.size());
    kinematics.insert(kinematics.end(), panels.begin(), panels.end());
    panel_group.insert(panel_group.end(), panels.size(), group);
    group_end.push_back(kinematics.size());
    return group;
  }



  void
  PanelBoundary::set_kinematics(const unsigned int                  group,
                                const std::vector<PanelKinematics> &panels)
  {
    if (group >= n_groups())
      throw RuntimeError("set_panel_kinematics: there is no panel group " + std::to_string(group));
    if (panels.size() != n_panels(group))
      throw RuntimeError("set_panel_kinematics: group " + std::to_string(group) + " has " +
                         std::to_string(n_panels(group)) + " panels, but " +
                         std::to_string(panels.size()) + " were given");
    for (std::size_t k = 0; k < panels.size(); ++k)
      {
        if (!(norm(panels[k].x_end - panels[k].x_begin) > 0.))
          throw RuntimeError("set_panel_kinematics: panel " + std::to_string(k) + " of group " +
                             std::to_string(group) + " has zero length");
        kinematics[group_begin[group] + k] = panels[k];
      }
  }



  std::vector<PanelKinematics>
  PanelBoundary::group_kinematics(const unsigned int group) const
  {
    return {kinematics.begin() + group_begin[group], kinematics.begin() + group_end[group]};
  }



  void
  PanelBoundary::advance(const Real dt)
  {
    for (auto &k : kinematics)
      {
        k.x_begin += dt * k.v_begin;
        k.x_end += dt * k.v_end;
      }
  }



  void
  PanelBoundary::geometry_at(const Real tau, std::vector<PanelGeometry> &out) const
  {
    out.resize(kinematics.size());
    for (std::size_t k = 0; k < kinematics.size(); ++k)
      {
        const auto &kin = kinematics[k];
        auto       &g   = out[k];
        g.a             = kin.x_begin + tau * kin.v_begin;
        g.b             = kin.x_end + tau * kin.v_end;
        g.va            = kin.v_begin;
        g.vb            = kin.v_end;
        g.length        = norm(g.b - g.a);
        g.tangent       = (g.b - g.a) / g.length;
        g.normal        = left_normal(g.tangent);
        g.group         = panel_group[k];
        g.prev = g.next = -1;
      }
    // Joints: the b of one panel at the a of another. The a points sorted
    // by x, each b looked up among those within the tolerance in x.
    std::vector<std::int32_t> by_x(out.size());
    for (std::size_t k = 0; k < out.size(); ++k)
      by_x[k] = static_cast<std::int32_t>(k);
    std::sort(by_x.begin(), by_x.end(), [&out](const std::int32_t p, const std::int32_t q) {
      return out[p].a.x < out[q].a.x || (out[p].a.x == out[q].a.x && p < q);
    });
    Real longest = 0.;
    for (const auto &g : out)
      longest = std::max(longest, g.length);
    for (std::size_t k = 0; k < out.size(); ++k)
      {
        const Vec2 b = out[k].b;
        auto       it =
          std::lower_bound(by_x.begin(), by_x.end(), b.x - 1e-6 * longest,
                           [&out](const std::int32_t p, const Real x) { return out[p].a.x < x; });
        for (; it != by_x.end() && out[*it].a.x <= b.x + 1e-6 * longest; ++it)
          {
            const std::int32_t q   = *it;
            const Real         tol = 1e-6 * std::min(out[k].length, out[q].length);
            if (q != static_cast<std::int32_t>(k) && out[q].prev < 0 &&
                norm_square(out[q].a - b) <= tol * tol)
              {
                out[k].next = q;
                out[q].prev = static_cast<std::int32_t>(k);
                break;
              }
          }
      }
  }



  namespace
  {
    constexpr Real cos_45 = 0.70710678118654752;
  } // namespace



  bool
  PanelBoundary::sees_ghost(const std::vector<PanelGeometry> &geometry, const std::int32_t p0,
                            const Vec2 &x, const Real behind, const bool open_ends)
  {
    const auto along = [&](const std::int32_t q) {
      return dot(x - geometry[q].a, geometry[q].tangent) / geometry[q].length;
    };
    const auto in_front = [&](const std::int32_t q) {
      return dot(x - geometry[q].a, geometry[q].normal) >= -behind;
    };
    // The chain turns left (towards the fluid) at a concave joint; a turn to
    // the right of 45 degrees or more is a corner of a body.
    const auto concave = [&](const std::int32_t a, const std::int32_t b) {
      return cross(geometry[a].tangent, geometry[b].tangent) > 0.;
    };
    const auto convex_corner = [&](const std::int32_t a, const std::int32_t b) {
      return !concave(a, b) && dot(geometry[a].tangent, geometry[b].tangent) < cos_45;
    };
    // Along the chain to the panel x projects on (the ghosts' own rule: 0 <=
    // w < 1), never back. Beyond the end of one panel and before the start
    // of the next, x is in the wedge of their joint: inside the fluid at a
    // concave joint, where it is on the chain; outside at a convex one, where
    // it is not. Past a corner of a body, x is beside another face: the
    // ghosts of this face fill the body's corner that that face's own
    // ghosts fill, and x does not see them (else the corner of the body
    // holds two images of the water, and a particle beside one face meets
    // the images of the water over the other face at any distance, down to
    // zero). With closed ends the line stays that of p0 (a kernel-wide wall
    // around a free end and in the wedge of a convex joint).
    std::int32_t p    = p0;
    Real         w    = along(p);
    const auto   ends = [&]() { return open_ends ? false : in_front(p0); };
    for (std::size_t steps = 0; w < 0. && steps < geometry.size(); ++steps)
      {
        const std::int32_t q = geometry[p].prev;
        if (q < 0)
          return ends();
        w = along(q);
        if (w >= 1.)
          return open_ends ? concave(q, p) : in_front(p0);
        if (convex_corner(q, p))
          return false;
        p = q;
      }
    for (std::size_t steps = 0; w >= 1. && steps < geometry.size(); ++steps)
      {
        const std::int32_t q = geometry[p].next;
        if (q < 0)
          return ends();
        w = along(q);
        if (w < 0.)
          return open_ends ? concave(p, q) : in_front(p0);
        if (convex_corner(p, q))
          return false;
        p = q;
      }
    return in_front(open_ends ? p : p0);
  }



  namespace
  {
    /** A panel a particle is mirrored across. */
    struct Candidate
    {
      std::int32_t panel;
      Real         d;    ///< distance to the panel line [m]
      Vec2         wall; ///< velocity of the wall at the projection [m/s]
    };

    constexpr Real cos_120 = -0.5;

    void
    push_ghost(GhostSet &gs, const Vec2 &x, const Vec2 &v, const Real p, const Real rho,
               const Real omega, const Real R, const ParticleIndex mother, const std::int32_t pa,
               const std::int32_t pb, const Mat2 &M, const Vec2 &wa, const Vec2 &wb)
    {
      gs.position.push_back(x);
      gs.velocity.push_back(v);
      gs.pressure.push_back(p);
      gs.density.push_back(rho);
      gs.volume.push_back(omega);
      gs.radius.push_back(R);
      gs.mother.push_back(mother);
      gs.panel_a.push_back(pa);
      gs.panel_b.push_back(pb);
      gs.mirror.push_back(M);
      gs.wall_a.push_back(wa);
      gs.wall_b.push_back(wb);
    }

    template <typename T>
    void
    copy_to(std::vector<T> &to, const std::vector<T> &from, const std::size_t offset)
    {
      std::copy(from.begin(), from.end(), to.begin() + offset);
    }
  } // namespace



  namespace
  {
    /** The panels that can reach a particle of [i0, i1): those whose box,
     * grown by the range's largest reach, meets the range's box (particles
     * are stored in spatial order, so ranges are compact), taken from
     * @p from (m -> panel index, m < n_from) in its ascending order. */
    template <class From>
    void
    panels_near(const std::vector<PanelGeometry> &geometry, const ParticleView &particles,
                const PanelBoundary::GhostOptions &options, const std::size_t i0,
                const std::size_t i1, const From &from, const std::size_t n_from,
                std::vector<std::uint32_t> &out)
    {
      const Vec2 *const x  = particles.x;
      const Real *const R  = particles.R;
      Vec2              lo = x[i0], hi = x[i0];
      Real              reach = 0.;
      for (std::size_t i = i0; i < i1; ++i)
        {
          lo.x = std::min(lo.x, x[i].x);
          lo.y = std::min(lo.y, x[i].y);
          hi.x = std::max(hi.x, x[i].x);
          hi.y = std::max(hi.y, x[i].y);
          const Real partner =
            options.partner_radius ? (*options.partner_radius)[i] : options.cutoff_extra;
          reach = std::max(reach, std::max(0.5 * (R[i] + partner), R[i]));
        }
      out.clear();
      for (std::size_t m = 0; m < n_from; ++m)
        {
          const std::uint32_t  k  = from(m);
          const PanelGeometry &pg = geometry[k];
          if (std::min(pg.a.x, pg.b.x) - reach <= hi.x &&
              std::max(pg.a.x, pg.b.x) + reach >= lo.x &&
              std::min(pg.a.y, pg.b.y) - reach <= hi.y && std::max(pg.a.y, pg.b.y) + reach >= lo.y)
            out.push_back(k);
        }
    }



    /** The panels of @p near that particle @p i is mirrored across (into
     * @p cand): on their wet side at 0 <= d < cutoff with its projection on
     * the panel; of two less than 45 degrees apart (joints of a polyline)
     * only the closer one (ties: the lower index). With @p psum, also the
     * sums of eq. (1) over the panels within R_i. */
    void
    mirror_panels(const std::vector<PanelGeometry> &geometry, const ParticleView &particles,
                  const std::size_t i, const Real cutoff, const std::vector<std::uint32_t> &near,
                  ExactSum *const psum, std::uint32_t *const pcount, const Real behind,
                  std::vector<Candidate> &cand)
    {
      const Vec2 xi = particles.x[i];
      const Real Ri = particles.R[i];
      cand.clear();
      for (const std::uint32_t k : near)
        {
          const PanelGeometry &pg  = geometry[k];
          const Vec2           rel = xi - pg.a;
          const Real           d   = dot(rel, pg.normal);
          // A particle a sliver behind the line (d >= -behind R_i) is a
          // candidate too (`GhostOptions::behind_ghosts`), losing to any on
          // the wet side below.
          if (d < -behind * Ri || d >= std::max(cutoff, Ri))
            continue;
          const Real s = dot(rel, pg.tangent);
          if (s < 0. || s > pg.length)
            continue;
          if (psum && d >= 0. && d < Ri) // eq. (1): within R on the wet side
            {
              psum[k].add(particles.p[i]);
              ++pcount[k];
            }
          if (d >= cutoff || s >= pg.length)
            continue;
          const Real f = s / pg.length;
          cand.push_back({static_cast<std::int32_t>(k), d, (1. - f) * pg.va + f * pg.vb});
        }
      for (std::size_t a = 0; a < cand.size(); ++a)
        for (std::size_t b = a + 1; b < cand.size(); ++b)
          if (cand[a].panel >= 0 && cand[b].panel >= 0 &&
              dot(geometry[cand[a].panel].normal, geometry[cand[b].panel].normal) > cos_45)
            {
              // The closer one on the wet side; one behind only if neither is
              // on the wet side, then the less deep.
              const Real da = cand[a].d < 0. ? 1e300 - cand[a].d : cand[a].d;
              const Real db = cand[b].d < 0. ? 1e300 - cand[b].d : cand[b].d;
              if (db < da || (db == da && cand[b].d > cand[a].d))
                cand[a].panel = -1;
              else
                cand[b].panel = -1;
            }
      cand.erase(std::remove_if(cand.begin(), cand.end(),
                                [](const Candidate &c) { return c.panel < 0; }),
                 cand.end());
    }



    /** The ghosts of particle @p i across the panels @p cand: single mirror
     * images, eqs. (16)-(17), and at a corner (two panels between 45 and
     * 120 degrees apart) the double mirror image across both. */
    void
    push_ghosts_of(const std::vector<PanelGeometry> &geometry, const ParticleView &particles,
                   const std::size_t i, const std::vector<Candidate> &cand, const Vec2 &gravity,
                   const TaitEquationOfState &eos, const bool joined_corners_only, GhostSet &gs)
    {
      const Vec2          xi     = particles.x[i];
      const Vec2          vi     = particles.v[i];
      const Real          pi     = particles.p[i];
      const Real          rhoi   = particles.rho[i];
      const Real          wi     = particles.omega[i];
      const Real          Ri     = particles.R[i];
      const ParticleIndex mother = static_cast<ParticleIndex>(i);
      for (const Candidate &c : cand)
        {
          const Vec2 nrm = geometry[c.panel].normal;
          const Vec2 xg  = xi - 2. * c.d * nrm;
          const Mat2 M   = reflection(nrm);
          const Vec2 wa  = 2. * dot(c.wall, nrm) * nrm;
          const Vec2 vg  = M * vi + wa; // = v_i + 2 (V.n - v_i.n) n
          const Real pg  = pi + rhoi * dot(gravity, xg - xi);
          push_ghost(gs, xg, vg, pg, eos.density(pg), wi, Ri, mother, c.panel, -1, M, wa, Vec2());
        }
      for (std::size_t a = 0; a < cand.size(); ++a)
        for (std::size_t b = a + 1; b < cand.size(); ++b)
          {
            const Vec2 na = geometry[cand[a].panel].normal;
            const Vec2 nb = geometry[cand[b].panel].normal;
            const Real c  = dot(na, nb);
            if (c <= cos_120 || c > cos_45 || cand[a].d < 0. || cand[b].d < 0.)
              continue;
            // Two panels that do not meet (a gap between two bodies) make
            // no corner: with joined_corners_only, no double image.
            const PanelGeometry &ga = geometry[cand[a].panel];
            if (joined_corners_only && ga.next != cand[b].panel && ga.prev != cand[b].panel)
              continue;
            const Vec2 x1 = xi - 2. * cand[a].d * na;
            const Real db = dot(x1 - geometry[cand[b].panel].a, nb);
            const Vec2 xg = x1 - 2. * db * nb;
            const Mat2 Ra = reflection(na), Rb = reflection(nb);
            const Vec2 wa = Rb * (2. * dot(cand[a].wall, na) * na);
            const Vec2 wb = 2. * dot(cand[b].wall, nb) * nb;
            const Vec2 vg = Rb * (Ra * vi) + wa + wb;
            const Real pg = pi + rhoi * dot(gravity, xg - xi);
            push_ghost(gs, xg, vg, pg, eos.density(pg), wi, Ri, mother, cand[a].panel,
                       cand[b].panel, Rb * Ra, wa, wb);
          }
    }



    /** The point images of particle @p i through the convex joints of the
     * panels @p near whose outside wedge it is in, within @p cutoff of the
     * joint: x_G = 2 c - x_i, v_G = 2 V_c - v_i (M = -I, the double mirror
     * image of a right-angled corner), P_G by eq. (16). */
    void
    push_point_images(const std::vector<PanelGeometry> &geometry, const ParticleView &particles,
                      const std::size_t i, const Real cutoff,
                      const std::vector<std::uint32_t> &near, const Vec2 &gravity,
                      const TaitEquationOfState &eos, GhostSet &gs)
    {
      const Vec2 xi = particles.x[i];
      for (const std::uint32_t k : near)
        {
          const auto pa = static_cast<std::int32_t>(k);
          const auto pb = geometry[k].next;
          if (!PanelBoundary::is_point_image(geometry, pa, pb))
            continue;
          const Vec2 c = geometry[k].b;
          if (!(norm_square(xi - c) < cutoff * cutoff) ||
              !PanelBoundary::in_joint_wedge(geometry, pa, pb, xi))
            continue;
          const Vec2 xg = 2. * c - xi;
          const Vec2 wa = 2. * geometry[k].vb; // the wall part of v_G
          const Vec2 vg = wa - particles.v[i];
          const Real pg = particles.p[i] + particles.rho[i] * dot(gravity, xg - xi);
          push_ghost(gs, xg, vg, pg, eos.density(pg), particles.omega[i], particles.R[i],
                     static_cast<ParticleIndex>(i), pa, pb, Mat2{-1., 0., 0., -1.}, wa, Vec2());
        }
    }



    /** @p ghosts = the blocks' ghosts in block order (the same ghosts for
     * any number of threads), each block copied in parallel to its offset. */
    void
    concatenate(const std::vector<GhostSet> &block_ghosts, const std::size_t n_blocks,
                GhostSet &ghosts)
    {
      std::vector<std::size_t> offset(n_blocks + 1, 0);
      for (std::size_t blk = 0; blk < n_blocks; ++blk)
        offset[blk + 1] = offset[blk] + block_ghosts[blk].size();
      ghosts.resize(offset[n_blocks]);
#pragma omp parallel for schedule(static)
      for (std::size_t blk = 0; blk < n_blocks; ++blk)
        {
          const GhostSet   &gs = block_ghosts[blk];
          const std::size_t o  = offset[blk];
          copy_to(ghosts.position, gs.position, o);
          copy_to(ghosts.velocity, gs.velocity, o);
          copy_to(ghosts.pressure, gs.pressure, o);
          copy_to(ghosts.density, gs.density, o);
          copy_to(ghosts.volume, gs.volume, o);
          copy_to(ghosts.radius, gs.radius, o);
          copy_to(ghosts.mother, gs.mother, o);
          copy_to(ghosts.panel_a, gs.panel_a, o);
          copy_to(ghosts.panel_b, gs.panel_b, o);
          copy_to(ghosts.mirror, gs.mirror, o);
          copy_to(ghosts.wall_a, gs.wall_a, o);
          copy_to(ghosts.wall_b, gs.wall_b, o);
        }
    }
  } // namespace



  void
  PanelBoundary::build_ghosts(const std::vector<PanelGeometry> &geometry,
                              const ParticleView &particles, const GhostOptions &options,
                              GhostSet &ghosts, std::vector<ExactSum> *pressure_sum,
                              std::vector<std::uint64_t> *pressure_count,
                              std::vector<GhostSet>      *scratch) const
  {
    const TaitEquationOfState eos(options.rho0, options.c0);
    const std::size_t         n        = particles.n;
    const std::size_t         n_panels = geometry.size();
    const std::size_t         n_blocks = (n + particle_block_size - 1) / particle_block_size;
    std::vector<GhostSet>     local_blocks;
    std::vector<GhostSet>    &block_ghosts = scratch ? *scratch : local_blocks;
    if (block_ghosts.size() < n_blocks)
      block_ghosts.resize(n_blocks);
    // Eq. (1): each thread's exact sums and counts, merged after the loop.
    const bool                 average   = (pressure_sum != nullptr);
    const std::size_t          n_threads = static_cast<std::size_t>(omp_get_max_threads());
    std::vector<ExactSum>      thread_psum(average ? n_threads * n_panels : 0);
    std::vector<std::uint32_t> thread_pcount(average ? n_threads * n_panels : 0, 0);

#pragma omp parallel for schedule(static)
    for (std::size_t blk = 0; blk < n_blocks; ++blk)
      {
        GhostSet                               &gs = block_ghosts[blk];
        thread_local std::vector<Candidate>     cand;
        thread_local std::vector<std::uint32_t> near, near_block;
        gs.clear();
        const std::size_t i_begin = blk * particle_block_size;
        const std::size_t i_end   = std::min(n, (blk + 1) * particle_block_size);
        // The panels near the block, then near each run of 32 of its
        // particles (a block of cells in row-major order is a long strip:
        // along a plate of 1 mm panels its box meets some 90 of them, a
        // run's a sixth of that). The same panels in the same order as a
        // test of every panel.
        panels_near(
          geometry, particles, options, i_begin, i_end,
          [](const std::size_t m) { return static_cast<std::uint32_t>(m); }, n_panels, near_block);
        constexpr std::size_t run = 32;
        for (std::size_t i = i_begin; i < i_end; ++i)
          {
            if ((i - i_begin) % run == 0)
              panels_near(
                geometry, particles, options, i, std::min(i_end, i + run),
                [](const std::size_t m) { return near_block[m]; }, near_block.size(), near);
            const Real cutoff =
              0.5 * (particles.R[i] + (options.partner_radius ? (*options.partner_radius)[i]
                                                              : options.cutoff_extra));
            const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
            mirror_panels(geometry, particles, i, cutoff, near,
                          average ? thread_psum.data() + t * n_panels : nullptr,
                          average ? thread_pcount.data() + t * n_panels : nullptr,
                          options.behind_ghosts ? behind_ghost_depth : 0., cand);
            push_ghosts_of(geometry, particles, i, cand, options.gravity, eos,
                           options.joined_corners_only, gs);
            if (options.point_images)
              push_point_images(geometry, particles, i, cutoff, near, options.gravity, eos, gs);
          }
      }

    concatenate(block_ghosts, n_blocks, ghosts);
    if (average)
      {
        pressure_sum->assign(n_panels, ExactSum());
        pressure_count->assign(n_panels, 0);
        for (std::size_t k = 0; k < n_panels; ++k)
          for (std::size_t t = 0; t < n_threads; ++t)
            {
              (*pressure_sum)[k].merge(thread_psum[t * n_panels + k]);
              (*pressure_count)[k] += thread_pcount[t * n_panels + k];
            }
      }
  }



  Real
  PanelBoundary::approach_time_step(const std::vector<PanelGeometry> &geometry,
                                    const ParticleView &particles, const Real slack_per_radius,
                                    const Real factor)
  {
    const std::size_t  n        = particles.n;
    const std::size_t  n_blocks = (n + particle_block_size - 1) / particle_block_size;
    const GhostOptions reach; // within R_i of a panel
    Real               dt = std::numeric_limits<Real>::infinity();
#pragma omp parallel for schedule(static) reduction(min : dt)
    for (std::size_t blk = 0; blk < n_blocks; ++blk)
      {
        thread_local std::vector<std::uint32_t> near;
        const std::size_t                       i_begin = blk * particle_block_size;
        const std::size_t i_end = std::min(n, (blk + 1) * particle_block_size);
        panels_near(
          geometry, particles, reach, i_begin, i_end,
          [](const std::size_t m) { return static_cast<std::uint32_t>(m); }, geometry.size(), near);
        for (std::size_t i = i_begin; i < i_end; ++i)
          for (const std::uint32_t k : near)
            {
              const PanelGeometry &pg  = geometry[k];
              const Vec2           rel = particles.x[i] - pg.a;
              const Real           d   = dot(rel, pg.normal);
              if (d < 0. || d >= particles.R[i])
                continue;
              const Real s = dot(rel, pg.tangent);
              if (s < 0. || s > pg.length)
                continue;
              const Real f   = s / pg.length;
              const Vec2 V   = (1. - f) * pg.va + f * pg.vb;
              const Real v_n = -dot(particles.v[i] - V, pg.normal);
              if (v_n > 0.)
                dt = std::min(dt, factor * (d + slack_per_radius * particles.R[i]) / v_n);
            }
      }
    return dt;
  }



  PanelBoundary::BounceResult
  PanelBoundary::bounce_slivers(const std::vector<PanelGeometry> &before,
                                const std::vector<PanelGeometry> &after,
                                const std::vector<Vec2> &x_before, std::vector<Vec2> &x_after,
                                std::vector<Vec2> &v, const std::vector<Real> &mass,
                                const std::vector<Real> &slack, const Vec2 &gravity,
                                const std::size_t n) const
  {
    BounceResult result;
    result.panel_energy.assign(after.size(), ExactSum());
    // Find (in parallel) the panel each particle slipped through, if any.
    // One pass serves the crossing check too: deeper crossings are flagged.
    // Only the panels whose swept region a path meets can be crossed by it
    // (SweptPanelIndex), tested in ascending order as over all panels.
    // At a convex corner a path can cross both faces in one step: the
    // second panel it slipped through, put back across it as well.
    std::vector<std::int32_t> through(n, -1), through_2(n, -1);
    bool                      deeper = false;
    SweptPanelIndex           index;
    index.build(before, after, x_before, x_after, n);
#pragma omp parallel reduction(|| : deeper)
    {
      std::vector<std::uint32_t> near;
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        {
          index.candidates(i, near);
          for (const std::uint32_t k : near)
            {
              const Real d1 = crossing_depth(before[k], after[k], x_before[i], x_after[i]);
              if (!(d1 < 0.))
                continue;
              if (d1 < -slack[i])
                deeper = true;
              else if (through[i] < 0)
                through[i] = static_cast<std::int32_t>(k);
              else if (through_2[i] < 0)
                through_2[i] = static_cast<std::int32_t>(k);
            }
        }
    }
    result.deeper_crossing = deeper;
    // Apply them; the energies are exact sums (the same in any order).
    const auto bounce = [&](const std::size_t i, const std::int32_t k) {
      const PanelGeometry &g  = after[k];
      const Real           d1 = dot(x_after[i] - g.a, g.normal);
      if (!(d1 < 0.))
        return;
      const Real s     = std::clamp(dot(x_after[i] - g.a, g.tangent) / g.length, Real(0), Real(1));
      const Vec2 vw    = (1. - s) * g.va + s * g.vb;
      const Vec2 x_new = x_after[i] - 2. * d1 * g.normal;
      const Real vn    = std::min(Real(0), dot(v[i] - vw, g.normal));
      const Vec2 v_new = v[i] - 2. * vn * g.normal;
      const Real m     = mass[i];
      const Real dK    = 0.5 * m * (dot(v_new, v_new) - dot(v[i], v[i]));
      const Real dP    = -m * dot(gravity, x_new - x_after[i]);
      result.dE_K.add(dK);
      result.dE_P.add(dP);
      result.panel_energy[k].add(dK);
      result.panel_energy[k].add(dP);
      x_after[i] = x_new;
      v[i]       = v_new;
    };
    for (std::size_t i = 0; i < n; ++i)
      {
        if (through[i] < 0)
          continue;
        bounce(i, through[i]);
        if (through_2[i] >= 0)
          bounce(i, through_2[i]);
        ++result.n_bounced;
      }
    return result;
  }



  void
  PanelBoundary::check_crossing(const std::vector<PanelGeometry> &before,
                                const std::vector<PanelGeometry> &after,
                                const std::vector<Vec2> &x_before, const std::vector<Vec2> &x_after,
                                const std::vector<std::uint32_t> &id, const std::size_t n,
                                const Real time) const
  {
    // Smallest offending particle index: deterministic message.
    std::size_t     bad = n, bad_panel = 0;
    SweptPanelIndex index;
    index.build(before, after, x_before, x_after, n);
#pragma omp parallel reduction(min : bad)
    {
      std::vector<std::uint32_t> near;
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        {
          index.candidates(i, near);
          for (const std::uint32_t k : near)
            if (crossing_depth(before[k], after[k], x_before[i], x_after[i]) < 0.)
              bad = std::min(bad, i);
        }
    }
    if (bad == n)
      return;
    for (std::size_t k = 0; k < after.size(); ++k)
      if (crossing_depth(before[k], after[k], x_before[bad], x_after[bad]) < 0.)
        {
          bad_panel = k;
          break;
        }
    std::ostringstream s;
    s.precision(8);
    s << "particle " << id[bad] << " crossed panel " << bad_panel << " (group "
      << after[bad_panel].group << ") at t = " << time << " s (x = " << x_after[bad].x
      << ", y = " << x_after[bad].y
      << "); reduce the time step or refine the particles near that wall";
    throw RuntimeError(s.str());
  }
} // namespace fsi::sph
