# Malformed inputs: exit 2, one line naming file, line and entry; output untouched.
fsi_add_input_error_test(NAME input_error.structure.unknown_entry PRM input_errors/unknown_entry.prm
  REGEX "unknown_entry\\.prm:19: .*Youngs modulus")
fsi_add_input_error_test(NAME input_error.structure.wrong_type PRM input_errors/wrong_type.prm
  REGEX "wrong_type\\.prm:13: entry 'Subdivisions along length'")
fsi_add_input_error_test(NAME input_error.structure.alpha_s_out_of_range PRM input_errors/alpha_s_out_of_range.prm
  REGEX "alpha_s_out_of_range\\.prm:24: Structure/Time integration/Alpha s: must lie in \\[-0\\.3, 0\\]")
fsi_add_input_error_test(NAME input_error.structure.negative_modulus PRM input_errors/negative_modulus.prm
  REGEX "negative_modulus\\.prm:19: Structure/Material/Young's modulus: must be positive")
fsi_add_input_error_test(NAME input_error.structure.poisson_half_linear PRM input_errors/poisson_half_linear.prm
  REGEX "poisson_half_linear\\.prm:20: Structure/Material/Poisson's ratio: must be below 0\\.5")
fsi_add_input_error_test(NAME input_error.structure.missing_mesh_file PRM input_errors/missing_mesh_file.prm
  REGEX "missing_mesh_file\\.prm:12: Structure/Mesh/File: cannot open the mesh file")
fsi_add_input_error_test(NAME input_error.structure.missing_curve_file PRM input_errors/missing_curve_file.prm
  REGEX "missing_curve_file\\.prm:19: Structure/Material/Curve file: cannot open")
fsi_add_input_error_test(NAME input_error.structure.unknown_boundary PRM input_errors/unknown_boundary.prm
  REGEX "unknown_boundary\\.prm:27: Structure/Boundary conditions/Clamped: unknown boundary name 'lefty'; the mesh has: bottom, left, right, top")
fsi_add_input_error_test(NAME input_error.structure.zero_subdivisions PRM input_errors/zero_subdivisions.prm
  REGEX "zero_subdivisions\\.prm:14: Structure/Mesh/Subdivisions across thickness: must be at least 1")
fsi_add_input_error_test(NAME input_error.structure.unknown_scheme PRM input_errors/unknown_scheme.prm
  REGEX "unknown_scheme\\.prm:23: entry 'Scheme': the value 'Euler' does not match")
fsi_add_input_error_test(NAME input_error.structure.monitor_outside PRM input_errors/monitor_outside.prm
  REGEX "monitor_outside\\.prm:27: Structure/Monitor points/Points: point 'tip' .* outside the mesh")
fsi_add_input_error_test(NAME input_error.structure.bad_expression PRM input_errors/bad_expression.prm
  REGEX "bad_expression\\.prm:29: Structure/Boundary conditions/Imposed velocity: cannot parse")
fsi_add_input_error_test(NAME input_error.structure.unknown_subsection PRM input_errors/unknown_subsection.prm
  REGEX "unknown_subsection\\.prm:16: .*Materials")
fsi_add_input_error_test(NAME input_error.structure.negative_density PRM input_errors/negative_density.prm
  REGEX "negative_density\\.prm:18: entry 'Density': the value '-1000' does not match")
fsi_add_input_error_test(NAME input_error.structure.zero_time_step PRM input_errors/zero_time_step.prm
  REGEX "zero_time_step\\.prm:4: Simulation/Time step: must be positive")
fsi_add_input_error_test(NAME input_error.app.unwritable_output PRM input_errors/unwritable_output.prm
  REGEX "unwritable_output\\\.prm:7: Output/Directory: cannot create" ARGS --own-output)
fsi_add_input_error_test(NAME input_error.app.set_bad_value PRM input_errors/valid_base.prm
  REGEX "--set 'Structure/Material/Density=abc': the value 'abc' does not match" ARGS -- --set Structure/Material/Density=abc)
fsi_add_input_error_test(NAME input_error.app.set_unknown_entry PRM input_errors/valid_base.prm
  REGEX "--set 'Structure/Material/Colour=red': there is no entry" ARGS -- --set Structure/Material/Colour=red)
fsi_add_input_error_test(NAME input_error.structure.unknown_imposed_velocity_boundary PRM input_errors/unknown_imposed_velocity_boundary.prm
  REGEX "unknown_imposed_velocity_boundary\\.prm:27: Structure/Boundary conditions/Imposed velocity boundaries: unknown boundary name 'east'")
fsi_add_input_error_test(NAME input_error.structure.monitor_deflection_unknown_point PRM input_errors/monitor_deflection_unknown_point.prm
  REGEX "monitor_deflection_unknown_point\\.prm:31: Structure/Monitor points/Deflections: 'b' is not a name of Monitor points/Points")
fsi_add_input_error_test(NAME input_error.structure.monitor_deflection_two_points PRM input_errors/monitor_deflection_two_points.prm
  REGEX "monitor_deflection_two_points\\.prm:31: Structure/Monitor points/Deflections: expected 'NAME: A, M, B' \\(three point names\\), got 2 names for 'mid'")
fsi_add_input_error_test(NAME input_error.app.restart_without_checkpoint PRM input_errors/valid_base.prm
  REGEX "--restart: there is no checkpoint in '[^']*/checkpoints'" ARGS -- --restart)
