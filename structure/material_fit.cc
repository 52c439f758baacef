// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file material_fit.cc
 * @brief Linear least squares for the uniaxial Mooney-Rivlin response.
 */
#include "structure/material_fit.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fsi::structure
{
  UniaxialCurve
  read_uniaxial_curve(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot open the curve file '" + file + "'");
    UniaxialCurve curve;
    std::string   line;
    while (std::getline(in, line))
      {
        if (line.empty() || line[0] == '#')
          continue;
        for (char &c : line)
          if (c == ',' || c == ';' || c == '\t')
            c = ' ';
        std::istringstream ss(line);
        double             l, p;
        if (ss >> l >> p)
          {
            // A uniaxial tension curve: stretch up, nominal stress not down.
            std::ostringstream what;
            if (!(l > 0.) || (!curve.empty() && !(l > curve.back().first)))
              what << "the stretches must increase from line to line (" << l << " after "
                   << (curve.empty() ? 0. : curve.back().first) << ")";
            else if (!curve.empty() && p < curve.back().second)
              what << "the stress falls from " << curve.back().second << " to " << p
                   << " Pa at the stretch " << l << ": the curve is not monotone";
            if (!what.str().empty())
              throw std::runtime_error(what.str());
            curve.emplace_back(l, p);
          }
        else if (!curve.empty())
          throw std::runtime_error("curve file '" + file + "': cannot read the line '" + line +
                                   "'");
      }
    return curve;
  }



  CurveFit
  fit_uniaxial_curve(const UniaxialCurve &curve, const bool mooney_rivlin)
  {
    const unsigned int n = mooney_rivlin ? 2 : 1;
    if (curve.size() < n)
      throw std::runtime_error("the uniaxial curve has fewer points than constants to fit");
    // Normal equations of P_k = a_k C10 + b_k C01 with a = 2 (l - l^-2), b = a / l.
    double aa = 0., ab = 0., bb = 0., ap = 0., bp = 0., pmax = 0.;
    for (const auto &[l, p] : curve)
      {
        const double a = 2. * (l - 1. / (l * l));
        const double b = a / l;
        aa += a * a;
        ab += a * b;
        bb += b * b;
        ap += a * p;
        bp += b * p;
        pmax = std::max(pmax, std::abs(p));
      }
    CurveFit fit{0., 0., 0., 0.};
    if (mooney_rivlin)
      {
        const double det = aa * bb - ab * ab;
        if (!(std::abs(det) > 0.))
          throw std::runtime_error("the uniaxial curve cannot determine both C10 and C01");
        fit.c10 = (ap * bb - bp * ab) / det;
        fit.c01 = (aa * bp - ab * ap) / det;
      }
    else
      fit.c10 = ap / aa;
    double sq = 0.;
    for (const auto &[l, p] : curve)
      {
        const double a = 2. * (l - 1. / (l * l));
        const double r = a * fit.c10 + a / l * fit.c01 - p;
        sq += r * r;
      }
    fit.rms_error      = std::sqrt(sq / curve.size());
    fit.relative_error = pmax > 0. ? fit.rms_error / pmax : 0.;
    return fit;
  }
} // namespace fsi::structure
