// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file instability_monitor.cc
 * @brief InstabilityMonitor.
 */
#include "coupling/instability_monitor.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsi::coupling
{
  InstabilityMonitor::InstabilityMonitor(const InstabilityCriteria &criteria)
    : criteria(criteria)
  {
  }



  std::string
  InstabilityMonitor::update(const double t, const double E_interface, const double E_TOT)
  {
    const double e     = std::abs(E_interface);
    const double ratio = E_TOT != 0. ? e / std::abs(E_TOT) : 0.;
    // Keep the steps of the last window, and the one just before it (the
    // value a window ago).
    recent.emplace_back(t, e);
    while (recent.size() > 2 && recent[1].first <= t - criteria.window)
      recent.pop_front();
    if (reported)
      return "";

    std::ostringstream what;
    if (criteria.threshold > 0. && ratio > criteria.threshold)
      what << "|E_interface / E_TOT| = " << ratio
           << " exceeds Coupling/Instability threshold = " << criteria.threshold;
    else if (criteria.growth > 0. && ratio >= criteria.floor && recent.size() > 1 &&
             recent.front().first <= t - criteria.window && recent.front().second > 0. &&
             e > criteria.growth * recent.front().second)
      what << "|E_interface| grew by a factor " << e / recent.front().second << " in "
           << t - recent.front().first << " s (Coupling/Instability growth = " << criteria.growth
           << " within " << criteria.window << " s), to " << ratio << " of E_TOT";
    else
      return "";
    reported = true;
    std::ostringstream line;
    line << "the coupling looks unstable at t = " << t << " s: " << what.str()
         << " (paper, section 5: the interface energy grows until the coupling diverges)";
    return line.str();
  }



  std::map<std::string, std::vector<double>>
  InstabilityMonitor::checkpoint() const
  {
    std::vector<double> window;
    for (const auto &[t, e] : recent)
      window.insert(window.end(), {t, e});
    return {{"window", window}, {"reported", {reported ? 1. : 0.}}};
  }



  void
  InstabilityMonitor::restore_checkpoint(const std::map<std::string, std::vector<double>> &record)
  {
    const auto w = record.find("window"), r = record.find("reported");
    if (w == record.end() || r == record.end() || w->second.size() % 2 != 0 ||
        r->second.size() != 1)
      throw std::runtime_error("the coupling checkpoint has no instability monitor state");
    recent.clear();
    for (std::size_t i = 0; i < w->second.size(); i += 2)
      recent.emplace_back(w->second[i], w->second[i + 1]);
    reported = r->second[0] != 0.;
  }
} // namespace fsi::coupling
