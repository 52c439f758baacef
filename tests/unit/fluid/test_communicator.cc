// SPDX-License-Identifier: LGPL-2.1-or-later
// The fluid's collectives: one rank (SerialCommunicator) returns its input;
// K virtual ranks (ThreadCommunicator) give every rank the same results, and
// exact sums the same bits as one rank summing every term; a solver on one
// virtual rank takes the steps of a serial one.
#include "fluid/communicator.h"
#include "fluid/solver.h"

#include "cases.h"
#include "thread_communicator.h"

#include <gtest/gtest.h>

#include <cstring>
#include <mutex>
#include <random>
#include <tuple>
#include <vector>

using namespace fsi::sph;
using fsi::sph::test::ThreadCommunicator;

namespace
{
  /** Terms over many binades, both signs: term k of the whole set. */
  double
  term(const std::size_t k)
  {
    std::mt19937_64                        rng(1000 + k);
    std::uniform_real_distribution<double> m(-1., 1.);
    return std::ldexp(m(rng), static_cast<int>(rng() % 120) - 60);
  }

  bool
  same_bits(const double a, const double b)
  {
    return std::memcmp(&a, &b, sizeof a) == 0;
  }
} // namespace

TEST(Communicator, OneRankReturnsItsInput)
{
  SerialCommunicator comm;
  EXPECT_EQ(comm.rank(), 0u);
  EXPECT_EQ(comm.size(), 1u);
  EXPECT_EQ(comm.max(2.5), 2.5);
  EXPECT_EQ(comm.min(-3.), -3.);
  ExactSum s;
  s.add(0.1);
  s.add(0.2);
  EXPECT_EQ(comm.sum(s), s.value());
  std::uint64_t c = 7;
  comm.sum(&c, 1);
  EXPECT_EQ(c, 7u);
  std::vector<double> data{1., 2.};
  comm.broadcast(data, 0);
  EXPECT_EQ(data, (std::vector<double>{1., 2.}));
  std::vector<std::vector<std::uint8_t>> received;
  comm.exchange({{1, 2, 3}}, received);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0], (std::vector<std::uint8_t>{1, 2, 3}));
}

TEST(Communicator, VirtualRanksAgreeOnMaximaAndCounts)
{
  for (unsigned int K = 1; K <= 4; ++K)
    {
      std::mutex                 m;
      std::vector<double>        maxima, minima;
      std::vector<std::uint64_t> counts;
      ThreadCommunicator::run(K, [&](Communicator &comm) {
        const double  mine = 10. * ((comm.rank() * 7) % K) - 3.;
        double        pair[2]{mine, -mine};
        std::uint64_t c[2]{comm.rank() + 1u, 1u};
        comm.max(pair, 2);
        const double lo = comm.min(mine);
        comm.sum(c, 2);
        std::lock_guard<std::mutex> lock(m);
        maxima.push_back(pair[0]);
        minima.push_back(lo);
        counts.push_back(c[0] * 1000 + c[1]);
        EXPECT_EQ(pair[1], 3.); // max of -mine: -(min of mine)
      });
      ASSERT_EQ(maxima.size(), K);
      for (unsigned int k = 0; k < K; ++k)
        {
          EXPECT_EQ(maxima[k], 10. * (K - 1) - 3.) << "K = " << K;
          EXPECT_EQ(minima[k], -3.) << "K = " << K;
          EXPECT_EQ(counts[k], (K * (K + 1) / 2) * 1000u + K) << "K = " << K;
        }
    }
}

TEST(Communicator, ExactSumsOverVirtualRanksHaveTheBitsOfOneRank)
{
  // 3000 terms in two sums, dealt to the ranks round robin: the result on
  // every rank is the sum over one rank of all terms, bit for bit.
  constexpr std::size_t n_terms = 3000;
  ExactSum              one[2];
  for (std::size_t k = 0; k < n_terms; ++k)
    {
      one[0].add(term(k));
      one[1].add(-0.5 * term(k) * term(k + 1));
    }
  for (unsigned int K = 1; K <= 4; ++K)
    ThreadCommunicator::run(K, [&](Communicator &comm) {
      ExactSum mine[2];
      for (std::size_t k = comm.rank(); k < n_terms; k += comm.size())
        {
          mine[0].add(term(k));
          mine[1].add(-0.5 * term(k) * term(k + 1));
        }
      comm.sum(mine, 2);
      EXPECT_TRUE(same_bits(mine[0].value(), one[0].value())) << "K = " << K;
      EXPECT_TRUE(same_bits(mine[1].value(), one[1].value())) << "K = " << K;
    });
}

TEST(Communicator, BroadcastAndSparseExchangeBetweenVirtualRanks)
{
  for (unsigned int K = 1; K <= 4; ++K)
    ThreadCommunicator::run(K, [&](Communicator &comm) {
      const unsigned int  r    = comm.rank();
      const unsigned int  root = K - 1;
      std::vector<double> data;
      if (r == root)
        data = {1.5, -2., static_cast<double>(K)};
      comm.broadcast(data, root);
      EXPECT_EQ(data, (std::vector<double>{1.5, -2., static_cast<double>(K)}));

      // Rank s sends rank d the bytes (s, d) repeated s + d times; nothing
      // to a rank d with s + d odd.
      std::vector<std::vector<std::uint8_t>> to_send(K);
      for (unsigned int d = 0; d < K; ++d)
        if ((r + d) % 2 == 0)
          for (unsigned int k = 0; k < r + d; ++k)
            {
              to_send[d].push_back(static_cast<std::uint8_t>(r));
              to_send[d].push_back(static_cast<std::uint8_t>(d));
            }
      std::vector<std::vector<std::uint8_t>> received;
      comm.exchange(to_send, received);
      ASSERT_EQ(received.size(), K);
      for (unsigned int s = 0; s < K; ++s)
        {
          std::vector<std::uint8_t> expected;
          if ((s + r) % 2 == 0)
            for (unsigned int k = 0; k < s + r; ++k)
              {
                expected.push_back(static_cast<std::uint8_t>(s));
                expected.push_back(static_cast<std::uint8_t>(r));
              }
          EXPECT_EQ(received[s], expected) << "K = " << K << ", from " << s << " to " << r;
        }
    });
}



TEST(Communicator, ASolverOnOneVirtualRankTakesTheStepsOfASerialOne)
{
  // Every collective of the solver (extrema, the sums over particles of the
  // stages, the step, the diagnostics and the probes) through one virtual
  // rank: the same bits as without a communicator.
  const auto run = [](Communicator *comm) {
    Parameters p = test::dam_break("Riemann");
    p.probes     = {{"corner", {0.05, 0.02}}};
    Solver s(p, comm);
    s.initialize();
    std::vector<Diagnostics> history;
    std::vector<Real>        probe;
    for (int k = 0; k < 30; ++k)
      {
        s.step(s.stable_time_step());
        history.push_back(s.diagnostics());
        probe.push_back(s.probe_pressure({0.05, 0.02}));
      }
    return std::make_tuple(history, probe, s.particles().position, s.panel_loads(0));
  };
  const auto serial = run(nullptr);
  ThreadCommunicator::run(1, [&](Communicator &comm) {
    const auto  one = run(&comm);
    const auto &a = std::get<0>(serial), &b = std::get<0>(one);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      {
        EXPECT_EQ(a[k].E_K, b[k].E_K);
        EXPECT_EQ(a[k].E_TOT, b[k].E_TOT);
        EXPECT_EQ(a[k].closure, b[k].closure);
        EXPECT_EQ(a[k].E_K_state, b[k].E_K_state);
        EXPECT_EQ(a[k].momentum, b[k].momentum);
        EXPECT_EQ(a[k].v_max, b[k].v_max);
        EXPECT_EQ(a[k].boundary_force, b[k].boundary_force);
      }
    EXPECT_EQ(std::get<1>(serial), std::get<1>(one));
    EXPECT_EQ(std::get<2>(serial), std::get<2>(one));
    ASSERT_EQ(std::get<3>(serial).size(), std::get<3>(one).size());
    for (std::size_t k = 0; k < std::get<3>(serial).size(); ++k)
      EXPECT_EQ(std::get<3>(serial)[k].force, std::get<3>(one)[k].force);
    EXPECT_GT(a.back().v_max, 0.1);
  });
}
