// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_panel_map.cc
 * @brief The FE-face <-> SPH-panel map: geometry (N), loads (N^T), and the
 *        interface power being the same on both sides to round-off.
 */
#include "common/solid_fixtures.h"
#include "coupling/panel_map.h"
#include "structure/parameters.h"
#include "structure/solid.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

using namespace fsi;
using coupling::PanelMap;

namespace
{
  const char *const gate = fsi::structure::testing::gate_with_linear_velocity;

  std::vector<sph::Vec2>
  random_forces(const std::size_t n, const unsigned int seed)
  {
    std::mt19937                     rng(seed);
    std::uniform_real_distribution<> u(-5., 5.);
    std::vector<sph::Vec2>           f(n);
    for (auto &x : f)
      x = sph::Vec2(u(rng), u(rng));
    return f;
  }
} // namespace



TEST(PanelMap, SplitsEachFaceIntoPanelsWithTheFluidOnTheOtherSide)
{
  std::ostringstream log;
  structure::Solid   solid(structure::Parameters::from_string(gate), log);
  solid.setup();
  const auto faces = solid.interface_faces("bottom");
  for (const unsigned int k : {1u, 3u})
    {
      const PanelMap map(k);
      const auto     panels = map.panels(faces);
      ASSERT_EQ(panels.size(), k * faces.size());
      for (std::size_t f = 0; f < faces.size(); ++f)
        {
          // The sub-panels tile the face from x1 back to x0, end to end.
          const auto &first = panels[f * k], &last = panels[f * k + k - 1];
          EXPECT_EQ(first.x_end.x, faces[f].x[0][0]);
          EXPECT_EQ(first.x_end.y, faces[f].x[0][1]);
          EXPECT_EQ(last.x_begin.x, faces[f].x[1][0]);
          EXPECT_EQ(last.x_begin.y, faces[f].x[1][1]);
          for (unsigned int j = 0; j < k; ++j)
            {
              const auto     &p = panels[f * k + j];
              const sph::Vec2 t = p.x_end - p.x_begin;
              EXPECT_NEAR(norm(t), faces[f].length / k, 1e-15);
              // The fluid is on the panel's left, i.e. along the body's outward normal.
              const sph::Vec2 left(-t.y, t.x);
              EXPECT_NEAR(dot(left, sph::Vec2(faces[f].normal[0], faces[f].normal[1])),
                          faces[f].length / k, 1e-15);
              if (j > 0)
                {
                  EXPECT_NEAR(p.x_end.x, panels[f * k + j - 1].x_begin.x, 1e-16);
                  EXPECT_NEAR(p.x_end.y, panels[f * k + j - 1].x_begin.y, 1e-16);
                }
            }
        }
    }
}



TEST(PanelMap, LoadsKeepTheTotalForceThePowerAndTheMomentForAnyVelocities)
{
  std::ostringstream log;
  structure::Solid   solid(structure::Parameters::from_string(gate), log);
  solid.setup();
  auto faces = solid.interface_faces("bottom");
  // Arbitrary end velocities: N^T is the transpose of N face by face.
  std::mt19937                     rng(7);
  std::uniform_real_distribution<> u(-1., 1.);
  for (auto &f : faces)
    for (auto &v : f.v)
      v = structure::Vec({u(rng), u(rng)});
  for (const unsigned int k : {1u, 2u, 5u})
    {
      const PanelMap map(k);
      const auto     panels = map.panels(faces);
      const auto     F      = random_forces(panels.size(), k);
      const auto     ends   = map.face_end_forces(F, faces.size());
      sph::Vec2      sum_panels, sum_faces;
      double         p_faces = 0.;
      for (const auto &f : F)
        sum_panels += f;
      for (std::size_t f = 0; f < faces.size(); ++f)
        for (unsigned int e = 0; e < 2; ++e)
          {
            sum_faces += sph::Vec2(ends[f][e][0], ends[f][e][1]);
            p_faces += ends[f][e] * faces[f].v[e];
          }
      EXPECT_NEAR(sum_faces.x, sum_panels.x, 1e-13);
      EXPECT_NEAR(sum_faces.y, sum_panels.y, 1e-13);
      const double p_panels = PanelMap::power(panels, F);
      EXPECT_NEAR(p_faces, p_panels, 1e-14 * (1. + std::abs(p_panels)));
      // The moment the solid receives at the face ends is that of the panels.
      double m_faces = 0.;
      for (std::size_t f = 0; f < faces.size(); ++f)
        for (unsigned int e = 0; e < 2; ++e)
          m_faces += faces[f].x[e][0] * ends[f][e][1] - faces[f].x[e][1] * ends[f][e][0];
      const double m_panels = PanelMap::moment(panels, F);
      EXPECT_NEAR(m_faces, m_panels, 1e-14 * (1. + std::abs(m_panels)));
      // And it is the moment: a force at a known panel alone gives x_mid x F.
      std::vector<sph::Vec2> one(panels.size());
      one[3]              = sph::Vec2(2., -1.);
      const sph::Vec2 mid = 0.5 * (panels[3].x_begin + panels[3].x_end);
      EXPECT_DOUBLE_EQ(PanelMap::moment(panels, one), mid.x * -1. - mid.y * 2.);
    }
}



TEST(PanelMap, FluidAndSolidSeeTheSameInterfacePowerToRoundOff)
{
  // Panel forces -> N^T -> the solid's consistent nodal forces; their power
  // with the FE nodal velocities equals the power of the panel forces with
  // the panel velocities that N gives the fluid.
  std::ostringstream log;
  structure::Solid   solid(structure::Parameters::from_string(gate), log);
  solid.setup();
  const auto faces = solid.interface_faces("bottom");
  for (const unsigned int k : {1u, 4u})
    {
      const PanelMap map(k);
      const auto     panels = map.panels(faces);
      const auto     F      = random_forces(panels.size(), 11 + k);
      solid.set_interface_loads("bottom", map.face_end_forces(F, faces.size()));
      const double p_solid = solid.interface_nodal_forces() * solid.velocity();
      const double p_fluid = PanelMap::power(panels, F);
      EXPECT_GT(std::abs(p_fluid), 1.);
      EXPECT_NEAR(p_solid, p_fluid, 1e-13 * std::abs(p_fluid));
    }
}



TEST(PanelMap, RejectsAForceCountThatDoesNotMatchTheFaces)
{
  const PanelMap map(2);
  EXPECT_THROW(map.face_end_forces(std::vector<sph::Vec2>(5), 3), std::logic_error);
}

// A wet surface folding through itself: two panels crossing are found, not
// two panels that share an end point (neighbours, the corner of two faces) or
// touch end to side.
TEST(PanelMap, FirstCrossingFindsPanelsThatCrossOnly)
{
  using fsi::sph::PanelKinematics;
  using fsi::sph::Vec2;
  const auto panel = [](const double xa, const double ya, const double xb, const double yb) {
    return PanelKinematics{Vec2(xa, ya), Vec2(xb, yb), Vec2(), Vec2()};
  };
  // An open square: consecutive panels share their end points.
  std::vector<PanelKinematics> square = {panel(0, 0, 1, 0), panel(1, 0, 1, 1), panel(1, 1, 0, 1),
                                         panel(0, 1, 0, 0.5)};
  auto                         none   = fsi::coupling::PanelMap::first_crossing(square);
  EXPECT_EQ(none.first, square.size());
  // A panel whose end touches another's side does not cross it.
  square.push_back(panel(0.5, 1, 0.5, 2));
  none = fsi::coupling::PanelMap::first_crossing(square);
  EXPECT_EQ(none.first, square.size());
  // One that goes through the bottom does.
  square.push_back(panel(0.25, 0.5, 0.25, -0.5));
  const auto hit = fsi::coupling::PanelMap::first_crossing(square);
  EXPECT_EQ(hit.first, 0u);
  EXPECT_EQ(hit.second, 5u);
}
