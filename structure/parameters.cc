// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file parameters.cc
 * @brief Declaration, parsing and cross-checks of the "Structure" section.
 */
#include "structure/parameters.h"


#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fsi::structure
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;
  namespace Tools    = dealii::Patterns::Tools;

  // The list entries' types: Patterns::Tools::Convert gives each its grammar
  // from its rank (',' inside a point or a list of names, ';' between points,
  // ':' between a name and its value).
  using Point          = dealii::Point<2>;
  using Points         = std::vector<Point>;
  using Names          = std::vector<std::string>;
  using NamedIds       = std::vector<std::pair<std::string, unsigned int>>;
  using NamedPoints    = std::vector<std::pair<std::string, Point>>;
  using NamedNameLists = std::vector<std::pair<std::string, Names>>;

  namespace
  {
    std::string
    resolve(const std::string &file, const std::string &input_dir)
    {
      if (file.empty() || std::filesystem::path(file).is_absolute() || input_dir.empty())
        return file;
      return (std::filesystem::path(input_dir) / file).string();
    }



    /**
     * True if @p expr ("f1; f2; ..." with @p n components) parses and
     * evaluates. muparser's own report on std::cerr is silenced: the caller
     * reports one line.
     */
    bool
    expression_parses(const std::string &expr, const unsigned int n, const std::string &vars)
    {
      std::ostringstream sink;
      auto *const        old = std::cerr.rdbuf(sink.rdbuf());
      bool               ok  = true;
      try
        {
          dealii::FunctionParser<2> f(n);
          f.initialize(vars, expr, {}, vars.find('t') != std::string::npos);
          for (unsigned int c = 0; c < n; ++c)
            f.value(dealii::Point<2>(0.1, 0.1), c);
        }
      catch (...)
        {
          ok = false;
        }
      std::cerr.rdbuf(old);
      return ok;
    }



    /** Checks that a "f1; f2" vector function of (x, y[, t]) parses. */
    void
    check_vector_function(const std::string &expr, const std::string &vars,
                          const std::string &entry)
    {
      const auto parts = dealii::Utilities::split_string_list(expr, ';');
      if (parts.size() != 2)
        throw InputError(entry,
                         "expected two ';'-separated component expressions, got '" + expr + "'");
      if (!expression_parses(expr, 2, vars))
        throw InputError(entry,
                         "cannot parse the expression '" + expr + "' (variables: " + vars + ")");
    }
  } // namespace



  Parameters
  Parameters::from_string(const std::string &structure_body)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Structure");
    declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Structure\n" + structure_body + "\nend\n");
    Parameters p;
    prm.enter_subsection("Structure");
    p.parse_parameters(prm, "");
    prm.leave_subsection();
    return p;
  }



  void
  MeshParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    {
      prm.declare_entry("Type", "rectangle", Patterns::Selection("rectangle|quadrilateral|gmsh"),
                        "rectangle: Length x Thickness, boundary names left, right, bottom, top "
                        "(before rotation); quadrilateral: four Corners, boundary names as the "
                        "rectangle with left = corner 4 -> corner 1; gmsh: a .msh File with "
                        "named physical lines.");
      prm.declare_entry("Length", "1", Patterns::Double(0.), "Rectangle length along local x [m].");
      prm.declare_entry("Thickness", "0.1", Patterns::Double(0.),
                        "Rectangle thickness along local y [m].");
      prm.declare_entry("Subdivisions along length", "10", Patterns::Integer(0),
                        "Number of cells along the length (at least 1).");
      prm.declare_entry("Subdivisions across thickness", "1", Patterns::Integer(0),
                        "Number of cells across the thickness (at least 1).");
      prm.declare_entry("Origin", "0, 0", *Tools::Convert<Point>::to_pattern(),
                        "Position of the rectangle's local (0,0) corner [m].");
      prm.declare_entry("Rotation angle", "0", Patterns::Double(-360., 360.),
                        "Counter-clockwise rotation of the rectangle about its origin [degree].");
      prm.declare_entry("Corners", "0, 0; 1, 0; 1, 1; 0, 1", *Tools::Convert<Points>::to_pattern(),
                        "Quadrilateral: four corners 'x, y' separated by ';', counter-clockwise "
                        "[m].");
      prm.declare_entry("File", "", Patterns::Anything(),
                        "gmsh: mesh file (.msh), relative to the parameter file.");
      prm.declare_entry("Boundary names", "", *Tools::Convert<NamedIds>::to_pattern(),
                        "gmsh: 'name: physical id' pairs separated by ','.");
    }
    prm.leave_subsection();
  }



  void
  MeshParameters::parse_parameters(ParameterHandler &prm, const std::string &input_dir)
  {
    prm.enter_subsection("Mesh");
    const std::string t      = prm.get("Type");
    type                     = (t == "rectangle")       ? Type::rectangle
                               : (t == "quadrilateral") ? Type::quadrilateral
                                                        : Type::gmsh;
    length                   = prm.get_double("Length");
    thickness                = prm.get_double("Thickness");
    n_along                  = prm.get_integer("Subdivisions along length");
    n_across                 = prm.get_integer("Subdivisions across thickness");
    origin                   = Tools::Convert<Point>::to_value(prm.get("Origin"));
    rotation_deg             = prm.get_double("Rotation angle");
    const auto corner_points = Tools::Convert<Points>::to_value(prm.get("Corners"));
    file                     = resolve(prm.get("File"), input_dir);
    boundary_names           = Tools::Convert<NamedIds>::to_value(prm.get("Boundary names"));
    prm.leave_subsection();

    if (n_along == 0)
      throw InputError("Mesh/Subdivisions along length", "must be at least 1, but is 0");
    if (n_across == 0)
      throw InputError("Mesh/Subdivisions across thickness", "must be at least 1, but is 0");
    if (type == Type::rectangle && !(length > 0.))
      throw InputError("Mesh/Length", "must be positive");
    if (type == Type::rectangle && !(thickness > 0.))
      throw InputError("Mesh/Thickness", "must be positive");

    corners.clear();
    if (type == Type::quadrilateral)
      {
        if (corner_points.size() != 4)
          throw InputError("Mesh/Corners", "expected four corners 'x, y' separated by ';'");
        corners      = corner_points;
        double area2 = 0.;
        for (unsigned int i = 0; i < 4; ++i)
          {
            const auto &a = corners[i], &b = corners[(i + 1) % 4];
            area2 += a[0] * b[1] - a[1] * b[0];
          }
        if (!(area2 > 0.))
          throw InputError("Mesh/Corners", "the corners must be counter-clockwise and enclose "
                                           "a positive area");
      }

    if (type == Type::gmsh)
      {
        if (file.empty())
          throw InputError("Mesh/File", "Type = gmsh needs a mesh file");
        if (!std::ifstream(file))
          throw InputError("Mesh/File", "cannot open the mesh file '" + file + "'");
      }
  }



  void
  MaterialParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    {
      prm.declare_entry("Model", "linear elastic",
                        Patterns::Selection(
                          "linear elastic|St Venant-Kirchhoff|neo-Hookean|Mooney-Rivlin"),
                        "Constitutive law (plane strain). linear elastic: small strain. St "
                        "Venant-Kirchhoff: large rotation, small strain. neo-Hookean and "
                        "Mooney-Rivlin: nearly incompressible finite strain, three-field u-p-J "
                        "with element-wise static condensation (locking-free).");
      prm.declare_entry("Density", "1000", Patterns::Double(0.), "Mass density [kg/m^3].");
      prm.declare_entry("Young's modulus", "1e9", Patterns::Double(),
                        "Small-strain Young's modulus E [Pa].");
      prm.declare_entry("Poisson's ratio", "0.3", Patterns::Double(-1., 0.5),
                        "Poisson's ratio nu in (-1, 0.5); the rubbers take their bulk modulus "
                        "kappa = 2 mu (1 + nu) / (3 (1 - 2 nu)) from it (nearly incompressible: "
                        "0.49 to 0.4999).");
      prm.declare_entry("Constants from", "Young's modulus",
                        Patterns::Selection("Young's modulus|coefficients|curve"),
                        "Rubbers: C10 = mu/2 with mu = E/(2(1+nu)) and C01 = 0; or the "
                        "coefficients C10, C01 as given; or a least-squares fit to the "
                        "uniaxial curve in 'Curve file'.");
      prm.declare_entry("C10", "0", Patterns::Double(), "Mooney-Rivlin C10 [Pa].");
      prm.declare_entry("C01", "0", Patterns::Double(),
                        "Mooney-Rivlin C01 [Pa] (0 for neo-Hookean).");
      prm.declare_entry("Curve file", "", Patterns::Anything(),
                        "CSV file of a uniaxial test: stretch, nominal stress [Pa] ('#' "
                        "comments and one header row allowed); relative to the parameter file.");
    }
    prm.leave_subsection();
  }



  void
  MaterialParameters::parse_parameters(ParameterHandler &prm, const std::string &input_dir)
  {
    prm.enter_subsection("Material");
    const std::string m  = prm.get("Model");
    model                = (m == "linear elastic")        ? Model::linear_elastic
                           : (m == "St Venant-Kirchhoff") ? Model::st_venant_kirchhoff
                           : (m == "neo-Hookean")         ? Model::neo_hookean
                                                          : Model::mooney_rivlin;
    density              = prm.get_double("Density");
    young_modulus        = prm.get_double("Young's modulus");
    poisson_ratio        = prm.get_double("Poisson's ratio");
    const std::string cf = prm.get("Constants from");
    constants_from       = (cf == "Young's modulus") ? ConstantsFrom::young_modulus
                           : (cf == "coefficients")  ? ConstantsFrom::coefficients
                                                     : ConstantsFrom::curve;
    c10                  = prm.get_double("C10");
    c01                  = prm.get_double("C01");
    curve_file           = resolve(prm.get("Curve file"), input_dir);
    prm.leave_subsection();

    if (!(density > 0.))
      throw InputError("Material/Density",
                       "must be positive, but is " + dealii::Utilities::to_string(density));
    if (!(poisson_ratio < 0.5))
      throw InputError("Material/Poisson's ratio",
                       "must be below 0.5 (0.5 is incompressible: use a rubber model with "
                       "0.49 to 0.4999), but is " +
                         dealii::Utilities::to_string(poisson_ratio));
    if (!is_rubber() || constants_from == ConstantsFrom::young_modulus)
      {
        if (!(young_modulus > 0.))
          throw InputError("Material/Young's modulus",
                           "must be positive, but is " +
                             dealii::Utilities::to_string(young_modulus));
      }
    if (is_rubber() && constants_from == ConstantsFrom::curve)
      {
        if (curve_file.empty())
          throw InputError("Material/Curve file", "'Constants from = curve' needs a file");
        if (!std::ifstream(curve_file))
          throw InputError("Material/Curve file", "cannot open '" + curve_file + "'");
      }
  }



  void
  TimeIntegrationParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    {
      prm.declare_entry("Scheme", "Newmark", Patterns::Selection("Newmark|HHT|generalized-alpha"),
                        "Implicit integrator of the solid. Newmark and HHT take their "
                        "dissipation from 'Alpha s'; generalized-alpha (Chung-Hulbert) from "
                        "'Spectral radius at infinity'.");
      prm.declare_entry("Alpha s", "0", Patterns::Double(),
                        "Newmark/HHT dissipation alpha_s in [-0.3, 0]: gamma = 1/2 - alpha_s, "
                        "beta = (1 - alpha_s)^2/4; HHT weights forces (1 + alpha_s) at t^{n+1} "
                        "and -alpha_s at t^n. 0 = average acceleration (no dissipation).");
      prm.declare_entry("Spectral radius at infinity", "0.8", Patterns::Double(),
                        "generalized-alpha only: rho_infinity in [0, 1]; 1 = no dissipation.");
      prm.declare_entry("Quasi-static", "false", Patterns::Bool(),
                        "Drop inertia: each time step solves f_int(u) = f_ext(t) (load "
                        "stepping).");
    }
    prm.leave_subsection();
  }



  void
  TimeIntegrationParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time integration");
    const std::string s = prm.get("Scheme");
    scheme              = (s == "Newmark") ? Scheme::newmark
                          : (s == "HHT")   ? Scheme::hht
                                           : Scheme::generalized_alpha;
    alpha_s             = prm.get_double("Alpha s");
    rho_infinity        = prm.get_double("Spectral radius at infinity");
    quasi_static        = prm.get_bool("Quasi-static");
    prm.leave_subsection();

    if (alpha_s < -0.3 - 1e-14 || alpha_s > 0.)
      throw InputError("Time integration/Alpha s",
                       "must lie in [-0.3, 0] (paper, section 2.3), but is " +
                         dealii::Utilities::to_string(alpha_s));
    if (rho_infinity < 0. || rho_infinity > 1.)
      throw InputError("Time integration/Spectral radius at infinity",
                       "must lie in [0, 1], but is " + dealii::Utilities::to_string(rho_infinity));
  }



  void
  NonlinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Nonlinear solver");
    {
      prm.declare_entry("Maximum iterations", "25", Patterns::Integer(1),
                        "Newton-Raphson iterations per step before the run stops.");
      prm.declare_entry("Relative residual tolerance", "1e-8", Patterns::Double(0.),
                        "Converged when |r| <= this times the largest of |r| at the step's first "
                        "iteration, |f_int| and |f_ext| (free dofs).");
      prm.declare_entry("Absolute residual tolerance", "1e-8", Patterns::Double(0.),
                        "Converged when |r| <= this [N/m].");
      prm.declare_entry("Displacement tolerance", "1e-14", Patterns::Double(0.),
                        "Also converged when the last Newton correction is below this in the "
                        "max norm [m]: the residual of a nearly incompressible law stagnates at "
                        "round-off of kappa-sized terms.");
      prm.declare_entry("Tangent", "every iteration",
                        Patterns::Selection("every iteration|when slow"),
                        "Dynamic steps of the nonlinear laws. every iteration: full "
                        "Newton-Raphson, the tangent assembled and factorized at each iteration. "
                        "when slow: modified Newton, the factorized effective tangent kept across "
                        "iterations and steps of the same dt and rebuilt at the current iterate "
                        "only when an iteration reduces the residual by less than a factor 10; "
                        "the other iterations evaluate the residual alone. Same tolerances.");
    }
    prm.leave_subsection();
  }



  void
  NonlinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Nonlinear solver");
    max_iterations         = prm.get_integer("Maximum iterations");
    relative_tolerance     = prm.get_double("Relative residual tolerance");
    absolute_tolerance     = prm.get_double("Absolute residual tolerance");
    displacement_tolerance = prm.get_double("Displacement tolerance");
    modified_newton        = prm.get("Tangent") == "when slow";
    prm.leave_subsection();
  }



  void
  BoundaryParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    {
      prm.declare_entry("Clamped", "", *Tools::Convert<Names>::to_pattern(),
                        "Boundary names (comma-separated) where u = 0.");
      prm.declare_entry("Imposed velocity boundaries", "", *Tools::Convert<Names>::to_pattern(),
                        "Boundary names where the velocity is imposed.");
      prm.declare_entry("Imposed velocity", "0; 0", Patterns::Anything(),
                        "Imposed velocity 'Vx; Vy' [m/s], functions of x, y (reference "
                        "position) and t.");
      prm.declare_entry("Traction boundaries", "", *Tools::Convert<Names>::to_pattern(),
                        "Boundary names loaded by the traction below.");
      prm.declare_entry("Traction", "0; 0", Patterns::Anything(),
                        "Dead traction 'tx; ty' per unit reference length [Pa], functions of x, "
                        "y, t.");
      prm.declare_entry("Pressure boundaries", "", *Tools::Convert<Names>::to_pattern(),
                        "Boundary names loaded by the pressure below.");
      prm.declare_entry("Pressure", "0", Patterns::Anything(),
                        "Dead pressure p(x, y, t) [Pa] on the reference face, acting along -n.");
      prm.declare_entry("Gravity", "0, 0", *Tools::Convert<Point>::to_pattern(),
                        "Body acceleration 'gx, gy' [m/s^2].");
    }
    prm.leave_subsection();
  }



  void
  BoundaryParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    clamped = Tools::Convert<Names>::to_value(prm.get("Clamped"));
    imposed_velocity_parts =
      Tools::Convert<Names>::to_value(prm.get("Imposed velocity boundaries"));
    imposed_velocity = prm.get("Imposed velocity");
    traction_parts   = Tools::Convert<Names>::to_value(prm.get("Traction boundaries"));
    traction         = prm.get("Traction");
    pressure_parts   = Tools::Convert<Names>::to_value(prm.get("Pressure boundaries"));
    pressure         = prm.get("Pressure");
    gravity          = Tools::Convert<Point>::to_value(prm.get("Gravity"));
    prm.leave_subsection();

    check_vector_function(imposed_velocity, "x,y,t", "Boundary conditions/Imposed velocity");
    check_vector_function(traction, "x,y,t", "Boundary conditions/Traction");
    if (!expression_parses(pressure, 1, "x,y,t"))
      throw InputError("Boundary conditions/Pressure",
                       "cannot parse the expression '" + pressure + "' (variables: x,y,t)");
  }


  void
  LinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    {
      prm.declare_entry(
        "Type", "band Cholesky", Patterns::Selection("band Cholesky|Amesos|CG-AMG"),
        "band Cholesky: the whole solid on each MPI rank (serial deal.II, the dofs numbered "
        "along the body's long axis for a narrow band). Amesos and CG-AMG: the solid "
        "distributed over the ranks (parallel::distributed::Triangulation, Trilinos matrices "
        "assembled cell by cell on the rank that owns the cell), each Newton correction solved "
        "by Trilinos: Amesos' direct KLU, or conjugate gradients preconditioned by ML's "
        "algebraic multigrid (for large meshes). Needed to run a structure-only case under "
        "mpirun.");
      prm.declare_entry("Relative tolerance", "1e-12", Patterns::Double(0.),
                        "CG-AMG: stop when the residual is below this times the right-hand "
                        "side's norm.");
      prm.declare_entry("Maximum iterations", "5000", Patterns::Integer(1),
                        "CG-AMG: iterations of one solve before the step fails.");
    }
    prm.leave_subsection();
  }



  void
  LinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    const std::string t = prm.get("Type");
    type = t == "band Cholesky" ? Type::band_cholesky : t == "Amesos" ? Type::amesos : Type::cg_amg;
    relative_tolerance = prm.get_double("Relative tolerance");
    max_iterations     = prm.get_integer("Maximum iterations");
    prm.leave_subsection();
  }



  void
  Parameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Finite element degree", "2", Patterns::Integer(1, 4),
                      "Polynomial degree p of the FE_Q(p) displacement (1 to 4).");
    prm.declare_entry("Initial velocity", "0; 0", Patterns::Anything(),
                      "Initial velocity 'vx; vy' [m/s], functions of x, y.");
    MeshParameters::declare_parameters(prm);
    MaterialParameters::declare_parameters(prm);
    TimeIntegrationParameters::declare_parameters(prm);
    NonlinearSolverParameters::declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm);
    BoundaryParameters::declare_parameters(prm);
    prm.enter_subsection("Monitor points");
    prm.declare_entry("Points", "", *Tools::Convert<NamedPoints>::to_pattern(),
                      "Points whose displacement goes to the history as NAME_ux, NAME_uy: "
                      "'NAME: x, y' items separated by ';' (reference coordinates [m]).");
    prm.declare_entry("Deflections", "", *Tools::Convert<NamedNameLists>::to_pattern(),
                      "Deflections that go to the history as NAME_deflection: 'NAME: A, M, B' "
                      "items separated by ';', A, M, B names of 'Points': the distance of M "
                      "from the straight line through A and B (current positions), positive "
                      "on the left of the direction from A to B [m].");
    prm.leave_subsection();
  }



  void
  Parameters::parse_parameters(ParameterHandler &prm, const std::string &input_dir)
  {
    fe_degree        = prm.get_integer("Finite element degree");
    initial_velocity = prm.get("Initial velocity");
    check_vector_function(initial_velocity, "x,y", "Initial velocity");
    mesh.parse_parameters(prm, input_dir);
    material.parse_parameters(prm, input_dir);
    time_integration.parse_parameters(prm);
    nonlinear_solver.parse_parameters(prm);
    linear_solver.parse_parameters(prm);
    boundary.parse_parameters(prm);

    prm.enter_subsection("Monitor points");
    const auto points      = Tools::Convert<NamedPoints>::to_value(prm.get("Points"));
    const auto deflections = Tools::Convert<NamedNameLists>::to_value(prm.get("Deflections"));
    prm.leave_subsection();
    monitor_points.clear();
    for (const auto &[name, position] : points)
      {
        if (name.empty() || name.find_first_of(" ,") != std::string::npos)
          throw InputError("Monitor points/Points",
                           "a point name must be one word, got '" + name + "'");
        monitor_points.push_back({name, position});
      }
    monitor_deflections.clear();
    for (const auto &[name, names] : deflections)
      {
        if (names.size() != 3)
          throw InputError("Monitor points/Deflections",
                           "expected 'NAME: A, M, B' (three point names), got " +
                             std::to_string(names.size()) + " names for '" + name + "'");
        MonitorDeflection d{name, names[0], names[1], names[2]};
        if (d.name.empty() || d.name.find_first_of(" ,") != std::string::npos)
          throw InputError("Monitor points/Deflections",
                           "a deflection name must be one word, got '" + name + "'");
        for (const auto &n : names)
          if (std::none_of(monitor_points.begin(), monitor_points.end(),
                           [&](const MonitorPoint &m) { return m.name == n; }))
            throw InputError("Monitor points/Deflections",
                             "'" + n + "' is not a name of Monitor points/Points");
        monitor_deflections.push_back(d);
      }
  }
} // namespace fsi::structure
