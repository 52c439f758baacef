// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file particle_generator.cc
 * @brief ParticleGenerator: lattices per zone, hydrostatic initial state.
 */
#include "fluid/particle_generator.h"

#include "fluid/equation_of_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsi::sph
{
  namespace
  {
    bool
    inside(const Rectangle &r, const Vec2 &x)
    {
      return r.lower.x <= x.x && x.x <= r.upper.x && r.lower.y <= x.y && x.y <= r.upper.y;
    }

    bool
    contains(const Rectangle &outer, const Rectangle &inner)
    {
      return outer.lower.x <= inner.lower.x && outer.lower.y <= inner.lower.y &&
             inner.upper.x <= outer.upper.x && inner.upper.y <= outer.upper.y;
    }

    bool
    interiors_intersect(const Rectangle &a, const Rectangle &b)
    {
      // A tolerance of 1e-9 cell keeps touching cells from counting.
      const Real eps = 1e-9 * std::max(a.upper.x - a.lower.x, a.upper.y - a.lower.y);
      return a.lower.x < b.upper.x - eps && b.lower.x < a.upper.x - eps &&
             a.lower.y < b.upper.y - eps && b.lower.y < a.upper.y - eps;
    }

    Real
    area(const Rectangle &r)
    {
      return (r.upper.x - r.lower.x) * (r.upper.y - r.lower.y);
    }
  } // namespace



  ParticleGenerator::ParticleGenerator(const Parameters &parameters)
    : prm(parameters)
  {
  }



  Real
  ParticleGenerator::spacing_at(const Vec2 &x) const
  {
    Real spacing = prm.particle_spacing;
    Real best    = std::numeric_limits<Real>::max();
    for (const auto &zone : prm.resolution_zones)
      if (inside(zone.region, x) && area(zone.region) < best)
        {
          best    = area(zone.region);
          spacing = zone.spacing;
        }
    return spacing;
  }



  Real
  ParticleGenerator::estimated_count() const
  {
    constexpr int n     = 256;
    Real          count = 0.;
    for (const auto &block : prm.fluid_blocks)
      {
        const Vec2 size = block.region.upper - block.region.lower;
        const Real cell = (size.x / n) * (size.y / n);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i)
            {
              const Vec2 x =
                block.region.lower + Vec2((i + 0.5) * size.x / n, (j + 0.5) * size.y / n);
              const Real dx = spacing_at(x);
              count += cell / (dx * dx);
            }
      }
    return count;
  }



  ParticleSet
  ParticleGenerator::generate() const
  {
    const TaitEquationOfState eos(prm.reference_density, prm.speed_of_sound);
    ParticleSet               particles;
    for (const auto &block : prm.fluid_blocks)
      {
        const Rectangle &br = block.region;
        // The highest corner of the block along -g: the free surface.
        Vec2 top = br.lower;
        for (const Vec2 &c :
             {br.lower, br.upper, Vec2(br.lower.x, br.upper.y), Vec2(br.upper.x, br.lower.y)})
          if (dot(prm.gravity, c) < dot(prm.gravity, top))
            top = c;

        // Regions: the block itself (index -1), then every zone cut by it.
        const int n_zones = static_cast<int>(prm.resolution_zones.size());
        for (int z = -1; z < n_zones; ++z)
          {
            Rectangle region = br;
            Real      dx     = prm.particle_spacing;
            if (z >= 0)
              {
                const auto &zone = prm.resolution_zones[z];
                region.lower.x   = std::max(br.lower.x, zone.region.lower.x);
                region.lower.y   = std::max(br.lower.y, zone.region.lower.y);
                region.upper.x   = std::min(br.upper.x, zone.region.upper.x);
                region.upper.y   = std::min(br.upper.y, zone.region.upper.y);
                if (!(region.lower.x < region.upper.x && region.lower.y < region.upper.y))
                  continue;
                dx = zone.spacing;
              }
            // Finer regions nested in this one cut out its particles.
            std::vector<Rectangle> holes;
            for (int c = 0; c < n_zones; ++c)
              {
                if (c == z)
                  continue;
                const Rectangle &cr = prm.resolution_zones[c].region;
                if (z < 0 || (contains(prm.resolution_zones[z].region, cr) &&
                              !contains(cr, prm.resolution_zones[z].region)))
                  holes.push_back(cr);
              }
            const long nx = std::max(1L, std::lround((region.upper.x - region.lower.x) / dx));
            const long ny = std::max(1L, std::lround((region.upper.y - region.lower.y) / dx));
            for (long j = 0; j < ny; ++j)
              for (long i = 0; i < nx; ++i)
                {
                  const Vec2      x = region.lower + Vec2((i + 0.5) * dx, (j + 0.5) * dx);
                  const Rectangle cell{x - Vec2(0.5 * dx, 0.5 * dx), x + Vec2(0.5 * dx, 0.5 * dx)};
                  bool            keep = true;
                  for (const Rectangle &h : holes)
                    if (interiors_intersect(cell, h))
                      {
                        keep = false;
                        break;
                      }
                  if (!keep)
                    continue;
                  const Real p   = prm.reference_density * dot(prm.gravity, x - top);
                  const Real rho = eos.density(p);
                  particles.add_owned(x, block.velocity, rho, p, rho * dx * dx,
                                      prm.kernel_radius_ratio * dx);
                }
          }
      }
    return particles;
  }
} // namespace fsi::sph
