// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file structure_step.cc
 * @brief Benchmark: cost of one dynamic step of the solid on the paper's two meshes.
 *
 * Prints one line per case with key=value fields: dofs, steps, ms_per_step,
 * newton_per_step, ms_per_newton. Linear cases reuse the factorized effective
 * matrix; the rubber (neo-Hookean, three-field) assembles and factorizes the
 * tangent in every Newton iteration, or (_modified: Nonlinear solver/Tangent =
 * when slow) keeps the factorized tangent while it converges.
 *
 *   structure_step [steps [case]]   (default 2000 steps, every case; case: a substring)
 */
#include "common/antoci_gate_case.h"
#include "structure/solid.h"

#include <deal.II/base/parameter_handler.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

using namespace fsi::structure;

namespace
{
  const std::string plate = R"(
set Initial velocity = 0; 0.5*(cosh(3.125173*x) - cos(3.125173*x) - 0.734096*(sinh(3.125173*x) - sin(3.125173*x)))
subsection Mesh
  set Length = 0.6
  set Thickness = 0.04
  set Subdivisions along length = 40
  set Subdivisions across thickness = 4
end
subsection Material
  set Model = linear elastic
  set Density = 2700
  set Young's modulus = 67.5e9
  set Poisson's ratio = 0.34
end
subsection Time integration
  set Scheme = Newmark
  set Alpha s = -0.3
end
subsection Boundary conditions
  set Clamped = left
end
)";

  void
  run(const std::string &name, const std::string &body, const double dt, const unsigned int steps)
  {
    std::ostringstream log;
    Solid              solid(Parameters::from_string(body), log);
    solid.setup();
    solid.advance(dt); // first step: assembly and factorization
    unsigned int newton = 0, factorizations = 0;
    const auto   start = std::chrono::steady_clock::now();
    for (unsigned int k = 0; k < steps; ++k)
      {
        solid.advance(dt);
        newton += solid.last_step().newton_iterations;
        factorizations += solid.last_step().factorizations;
      }
    const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("case=%s dofs=%u cells=%u dt=%g steps=%u ms_per_step=%.4f newton_per_step=%.2f "
                "ms_per_newton=%.4f factorizations_per_step=%.3f bandwidth=%u\n",
                name.c_str(), solid.n_dofs(), solid.n_cells(), dt, steps, 1e3 * s / steps,
                double(newton) / steps, newton > 0 ? 1e3 * s / newton : 0.,
                double(factorizations) / steps, solid.factorization_bandwidth());
    std::fflush(stdout);
  }
} // namespace



int
main(int argc, char **argv)
{
  const unsigned int steps  = argc > 1 ? std::atoi(argv[1]) : 2000;
  const std::string  filter = argc > 2 ? argv[2] : "";
  const auto         wanted = [&](const std::string &name) {
    return name.find(filter) != std::string::npos;
  };
  if (wanted("table1_plate_linear"))
    run("table1_plate_linear", plate, 1e-6, steps);
  if (wanted("antoci_gate_linear"))
    run("antoci_gate_linear", fsi::testing::antoci_gate_case("linear elastic"), 5e-5, steps);
  if (wanted("antoci_gate_neo_hookean"))
    run("antoci_gate_neo_hookean", fsi::testing::antoci_gate_case("neo-Hookean"), 5e-5,
        std::max(1u, steps / 10));
  if (wanted("antoci_gate_neo_hookean_modified"))
    run("antoci_gate_neo_hookean_modified",
        fsi::testing::antoci_gate_case("neo-Hookean", "when slow"), 5e-5, std::max(1u, steps / 10));
  return 0;
}
