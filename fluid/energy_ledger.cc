// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file energy_ledger.cc
 * @brief EnergyLedger: RK4-weighted integration of the energy rates.
 */
#include "fluid/energy_ledger.h"

namespace fsi::sph
{
  EnergyRates &
  EnergyRates::operator+=(const EnergyRates &r)
  {
    potential += r.potential;
    kinetic += r.kinetic;
    compressible += r.compressible;
    viscous += r.viscous;
    body_fluid += r.body_fluid;
    return *this;
  }



  void
  EnergyLedger::reset(const Real potential, const Real kinetic)
  {
    E_P           = potential;
    E_K           = kinetic;
    E_C           = 0.;
    E_V           = 0.;
    E_bf          = 0.;
    total_initial = total();
    sum           = EnergyRates();
  }



  void
  EnergyLedger::restore(const Real potential, const Real kinetic, const Real compressible,
                        const Real viscous, const Real body_fluid, const Real initial)
  {
    E_P           = potential;
    E_K           = kinetic;
    E_C           = compressible;
    E_V           = viscous;
    E_bf          = body_fluid;
    total_initial = initial;
    sum           = EnergyRates();
  }



  void
  EnergyLedger::begin_step()
  {
    sum = EnergyRates();
  }



  void
  EnergyLedger::add_stage(const Real weight, const EnergyRates &r)
  {
    sum.potential += weight * r.potential;
    sum.kinetic += weight * r.kinetic;
    sum.compressible += weight * r.compressible;
    sum.viscous += weight * r.viscous;
    sum.body_fluid += weight * r.body_fluid;
  }



  void
  EnergyLedger::end_step(const Real dt)
  {
    const Real w = dt / 6.;
    E_P += w * sum.potential;
    E_K += w * sum.kinetic;
    E_C += w * sum.compressible;
    E_V += w * sum.viscous;
    E_bf += w * sum.body_fluid;
  }
} // namespace fsi::sph
