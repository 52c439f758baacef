// SPDX-License-Identifier: LGPL-2.1-or-later
// Parameters::validate(): malformed inputs are rejected naming the entry.
#include "fluid/errors.h"
#include "fluid/parameters.h"
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace fsi::sph;

namespace
{
  struct BadCase
  {
    const char                       *what;
    const char                       *entry;
    std::function<void(Parameters &)> spoil;
  };
} // namespace

TEST(Parameters, DefaultCaseIsValid)
{
  EXPECT_NO_THROW(test::dam_break("Riemann").validate());
  EXPECT_NO_THROW(test::dam_break("delta-SPH").validate());
  EXPECT_NO_THROW(test::hydrostatic_column("Riemann", 0.005).validate());
}

TEST(Parameters, RejectsMalformedInputNamingTheEntry)
{
  const std::vector<BadCase> cases = {
    {"negative C0", "Speed of sound", [](Parameters &p) { p.speed_of_sound = -30.; }},
    {"zero density", "Reference density", [](Parameters &p) { p.reference_density = 0.; }},
    {"R/dx < 2", "Kernel radius ratio", [](Parameters &p) { p.kernel_radius_ratio = 1.5; }},
    {"CFL > 1", "CFL number", [](Parameters &p) { p.cfl = 1.2; }},
    {"zero spacing", "Particle spacing", [](Parameters &p) { p.particle_spacing = 0.; }},
    {"unknown scheme", "Scheme", [](Parameters &p) { p.scheme = "SPH-ALE"; }},
    {"unknown reconstruction", "Reconstruction", [](Parameters &p) { p.reconstruction = "WENO"; }},
    {"unknown limiter", "Limiter", [](Parameters &p) { p.limiter = "superbee"; }},
    {"negative alpha", "Artificial viscosity alpha", [](Parameters &p) { p.alpha_delta = -0.1; }},
    {"negative delta", "Density diffusion delta", [](Parameters &p) { p.delta_delta = -1.; }},
    {"non-finite wall alpha", "Wall viscosity alpha",
     [](Parameters &p) { p.wall_alpha = std::nan(""); }},
    {"fixed dt above acoustic limit", "Fixed time step",
     [](Parameters &p) { p.fixed_time_step = 1.; }},
    {"negative fixed dt", "Fixed time step", [](Parameters &p) { p.fixed_time_step = -1e-4; }},
    {"block outside every wall", "Fluid blocks",
     [](Parameters &p) {
       p.fluid_blocks[0].region = {{-0.5, 0.}, {-0.1, 0.2}};
     }},
    {"block below the tank", "Fluid blocks",
     [](Parameters &p) {
       p.fluid_blocks[0].region = {{0.1, -0.3}, {0.2, -0.1}};
     }},
    {"block cut by a wall", "Fluid blocks",
     [](Parameters &p) {
       p.fluid_blocks[0].region = {{-0.05, 0.}, {0.1, 0.2}};
     }},
    {"empty block", "Fluid blocks",
     [](Parameters &p) {
       p.fluid_blocks[0].region = {{0.1, 0.}, {0.05, 0.2}};
     }},
    {"no block", "Fluid blocks", [](Parameters &p) { p.fluid_blocks.clear(); }},
    {"overlapping zones", "Resolution zones",
     [](Parameters &p) {
       p.resolution_zones = {{{{0., 0.}, {0.1, 0.1}}, 0.005}, {{{0.05, 0.05}, {0.2, 0.2}}, 0.005}};
     }},
    {"zone spacing jump > 2", "Resolution zones",
     [](Parameters &p) {
       p.resolution_zones = {{{{0., 0.}, {0.1, 0.1}}, 0.001}};
     }},
    {"zone with zero spacing", "Resolution zones",
     [](Parameters &p) {
       p.resolution_zones = {{{{0., 0.}, {0.1, 0.1}}, 0.}};
     }},
    {"wall with one point", "Walls",
     [](Parameters &p) {
       p.walls.push_back({{{0., 0.}}});
     }},
    {"wall with repeated point", "Walls",
     [](Parameters &p) {
       p.walls.push_back({{{1., 0.}, {1., 0.}}});
     }},
    {"duplicate probe", "Probes",
     [](Parameters &p) {
       p.probes = {{"a", {0.1, 0.1}}, {"a", {0.2, 0.1}}};
     }},
    {"probe name with comma", "Probes",
     [](Parameters &p) {
       p.probes = {{"a,b", {0.1, 0.1}}};
     }},
    {"zero reorder interval", "Reorder interval", [](Parameters &p) { p.reorder_interval = 0; }},
    {"body force CFL 0", "Body force CFL number", [](Parameters &p) { p.body_force_cfl = 0.; }},
  };
  for (const auto &c : cases)
    {
      Parameters p = test::dam_break("Riemann");
      c.spoil(p);
      try
        {
          p.validate();
          ADD_FAILURE() << c.what << ": accepted";
        }
      catch (const InputError &e)
        {
          EXPECT_EQ(e.entry(), c.entry) << c.what << ": " << e.what();
          EXPECT_FALSE(e.message().empty()) << c.what;
          EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << c.what;
        }
      // The solver validates too.
      EXPECT_THROW(Solver s(p), InputError) << c.what;
    }
}

TEST(Parameters, AcceptsNestedGradedZones)
{
  Parameters p       = test::dam_break("Riemann");
  const Real dx      = p.particle_spacing;
  p.resolution_zones = {{{{0., 0.}, {16. * dx, 16. * dx}}, 0.5 * dx},
                        {{{0., 0.}, {8. * dx, 8. * dx}}, 0.25 * dx}};
  EXPECT_NO_THROW(p.validate());
}
