# Strip-theory hydrodynamic coefficients of the ship at one wave frequency.
#
# Axes (REP 103 body axes): x forward, y to port, z up; origin at the centre of gravity G.
# DOF order of every 6x6 array (row-major, index 6*j + k) and 6-vector:
#   0 surge [m], 1 sway [m], 2 heave [m], 3 roll [rad] (about +x, starboard down),
#   4 pitch [rad] (about +y, bow down), 5 yaw [rad] (about +z, bow to port).
# Row 0 and column 0 (surge) are zero unless the model has the surge mode (~model formulation.surge:
# slender_body, docs/theory/SURGE.md); 5-DOF strip theory does not model surge.
# Complex amplitudes follow x(t) = Re{x_hat exp(+i |omega_e| t)} (for omega_e < 0 the force is the
# conjugate of the signed-frequency one, so a positive phase always leads); the hydrodynamic force on
# the ship is -(A x'' + B x'); exciting-force phases are relative to the incident wave crest above G.
float64 wave_frequency          # omega [rad/s], absolute (earth-fixed) wave frequency
float64 encounter_frequency     # omega_e [rad/s] of the method, signed (< 0: overtaking waves)
bool near_zero_encounter        # true when |omega_e| is below the reliable limit (speed terms ~ U/omega_e blow up)
float64[36] added_mass          # A_jk [kg | kg m | kg m^2]
float64[36] damping             # B_jk [kg/s | kg m/s | kg m^2/s], wave radiation (potential) damping only;
                                # the viscous roll damping ComputeMotions adds is not included
float64[6] exciting_force_real  # Re F_j per metre of wave amplitude [N/m | N m/m]
float64[6] exciting_force_imag  # Im F_j per metre of wave amplitude [N/m | N m/m]
bool outside_validity           # the method is outside its documented validity at this frequency
                                # (each method's limits: docs/theory/DRIFT_METHODS.md, "Which method to use")
string validity_reason          # its reason code (the method's, named in the same table) or empty
