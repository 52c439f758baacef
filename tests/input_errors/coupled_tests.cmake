# Inconsistent coupling input: exit 2, one line naming file, line and entry; output untouched.
fsi_add_input_error_test(NAME input_error.coupled.unknown_wet_boundary PRM input_errors/coupled_unknown_wet_boundary.prm
  REGEX "coupled_unknown_wet_boundary\\.prm:33: Coupling/Wet boundaries: the structure mesh has no boundary part 'gate'")
fsi_add_input_error_test(NAME input_error.coupled.wet_face_outside PRM input_errors/coupled_wet_face_outside.prm
  REGEX "coupled_wet_face_outside\\.prm:33: Coupling/Wet boundaries: face 0 of 'bottom' .* outside the fluid domain")
fsi_add_input_error_test(NAME input_error.coupled.no_wet_boundary PRM input_errors/coupled_no_wet_boundary.prm
  REGEX "coupled_no_wet_boundary\\.prm:33: Coupling/Wet boundaries: a coupled run needs at least one")
fsi_add_input_error_test(NAME input_error.coupled.unknown_load_method PRM input_errors/coupled_unknown_load_method.prm
  REGEX "coupled_unknown_load_method\\.prm:34: entry 'Load method': the value 'pressure average' does not match")
fsi_add_input_error_test(NAME input_error.coupled.probe_off_face PRM input_errors/coupled_probe_off_face.prm
  REGEX "coupled_probe_off_face\\.prm:35: Coupling/Probes: probe 'q' at \\(0\\.09, 0\\.05\\) is not on a wet face: the nearest, face 2 of 'bottom', is 0\\.01 m away")
fsi_add_input_error_test(NAME input_error.coupled.clamped_and_wet PRM input_errors/coupled_clamped_and_wet.prm
  REGEX "coupled_clamped_and_wet\\.prm:33: Coupling/Wet boundaries: 'left' is clamped")
fsi_add_input_error_test(NAME input_error.coupled.correction_steps_zero PRM input_errors/coupled_correction_steps_zero.prm
  REGEX "coupled_correction_steps_zero\\.prm:35: entry 'Energy correction steps': the value '0' does not match")
fsi_add_input_error_test(NAME input_error.coupled.step_mean_averaged_pressure PRM input_errors/coupled_step_mean_averaged_pressure.prm
  REGEX "coupled_step_mean_averaged_pressure\\.prm:35: Coupling/Load time level: 'step mean' takes the eq\\. \\(44\\) forces")
