# Bad input through the command line: non-zero exit, one line on stderr naming the file and
# field, no output file written. Run by ctest with -DSLASIM=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(READ "${SOURCE_DIR}/examples/fsae_baseline.json" baseline)

set(failures 0)
# expect_failure(NAME CONTENT EXPECTED_STDERR_SUBSTRING [extra args...])
function(expect_failure name content expected)
  set(design "${WORK_DIR}/${name}.json")
  file(WRITE "${design}" "${content}")
  set(out_json "${WORK_DIR}/${name}.out.json")
  execute_process(COMMAND "${SLASIM}" analyze "${design}" --json "${out_json}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # Plausibility warnings come first, one line each; the error itself is one line.
  string(REGEX REPLACE "warning: [^\n]*\n" "" err "${err}")
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  string(FIND "${err}" "${expected}" found)
  if(rc EQUAL 0 OR found EQUAL -1 OR NOT newline EQUAL -1 OR EXISTS "${out_json}")
    message(SEND_ERROR "${name}: rc=${rc}, stderr='${err}', expected '${expected}'")
  endif()
  file(READ "${design}" after)
  if(NOT after STREQUAL content)
    message(SEND_ERROR "${name}: the input file was changed")
  endif()
endfunction()

string(REPLACE "\"cg_height\": 12.0" "\"cg_height\": -12.0" negative_cg "${baseline}")
expect_failure(negative_cg "${negative_cg}" "negative_cg.json: vehicle.cg_height: must be positive")
string(REPLACE "[24.07, 5.00, 0.00]" "[24.07, 5.00]" two_coords "${baseline}")
expect_failure(two_coords "${two_coords}" "two_coords.json: hardpoints.lower_outer: must have 3 coordinates")
expect_failure(malformed "{ \"name\": " "malformed.json: malformed JSON: ")
string(REPLACE "\"travel\": 4.0" "\"travel\": 20000.0" far "${baseline}")
expect_failure(unreachable "${far}" "unreachable.json: analysis.travel: cannot reach -10000.000 in of rebound: the linkage binds at -18.398 in of rebound")
expect_failure(unreachable_flag "${baseline}" "unreachable_flag.json: --travel: cannot reach" --travel 40)
expect_failure(steps_zero "${baseline}" "--steps" --steps 0)
expect_failure(travel_negative "${baseline}" "--travel" --travel -1)
expect_failure(travel_nan "${baseline}" "--travel" --travel nan)
expect_failure(travel_word "${baseline}" "--travel" --travel lots)

# Steering (the baseline has a steering block: 2 in of rack, 20 steps, c_factor 3.5).
string(REPLACE "\"rack_travel\": 2.0" "\"rack_travel\": 0.0" rack_zero "${baseline}")
expect_failure(rack_zero "${rack_zero}" "rack_zero.json: steering.rack_travel: must be positive")
string(REPLACE "\"steps\": 20" "\"steps\": 0" steer_steps "${baseline}")
expect_failure(steer_steps "${steer_steps}" "steer_steps.json: steering.steps: must be a whole number from 1")
string(REPLACE "\"c_factor\": 3.5" "\"c_factor\": -3.5" c_negative "${baseline}")
expect_failure(c_negative "${c_negative}" "c_negative.json: steering.c_factor: must be positive")
string(REPLACE "\"c_factor\": 3.5" "\"c_factor\": 3.5, \"ratio\": 4" steer_unknown "${baseline}")
expect_failure(steer_unknown "${steer_unknown}" "steer_unknown.json: steering.ratio: unknown key")
expect_failure(rack_beyond "${baseline}" "--rack: 5 lies beyond the rack travel ±1 in" --rack 5)
expect_failure(rack_nan "${baseline}" "--rack" --rack nan)
string(REPLACE "\"rack_travel\": 2.0" "\"rack_travel\": 40.0" rack_far "${baseline}")
expect_failure(rack_far "${rack_far}" "rack_far.json: steering.rack_travel: cannot reach rack -20.000 in: the left corner binds at rack -")
string(REPLACE "\"axle\": \"front\"" "\"axle\": \"rear\"" rear_steer "${baseline}")
expect_failure(rear_steer "${rear_steer}" "rear_steer.json: steering: only a front axle steers here")

# Roll.
string(REPLACE "\"steps\": 25 }" "\"steps\": 25, \"roll\": 0 }" roll_zero "${baseline}")
expect_failure(roll_zero "${roll_zero}" "roll_zero.json: analysis.roll: must be positive, not 0")
string(REPLACE "\"steps\": 25 }" "\"steps\": 25, \"roll_steps\": 0 }" roll_steps "${baseline}")
expect_failure(roll_steps "${roll_steps}" "roll_steps.json: analysis.roll_steps: must be a whole number from 1")
string(REPLACE "\"steps\": 25 }" "\"steps\": 25, \"rol\": 2 }" roll_unknown "${baseline}")
expect_failure(roll_unknown "${roll_unknown}" "roll_unknown.json: analysis.rol: unknown key")

# The spring linkage (examples/fsae_pushrod.json).
file(READ "${SOURCE_DIR}/examples/fsae_pushrod.json" pushrod)
string(REPLACE "\"steps\": 25 }" "\"steps\": 25, \"roll\": 44, \"roll_steps\": 22 }" roll_far "${pushrod}")
expect_failure(roll_far "${roll_far}" "roll_far.json: actuation.rod.inner: cannot reach -44.000 deg of roll: the left corner binds at -8.1")
string(REPLACE "\"on\": \"lower_arm\", \"outer\": [22.50, 5.60, 0.00], " "\"on\": \"lower_arm\", " no_outer "${pushrod}")
expect_failure(no_outer "${no_outer}" "no_outer.json: actuation.rod.outer: missing")
string(REPLACE "\"on\": \"lower_arm\"" "\"on\": \"wishbone\"" bad_body "${pushrod}")
expect_failure(bad_body "${bad_body}" "bad_body.json: actuation.rod.on: \"wishbone\" is not one of \"lower_arm\", \"upper_arm\", \"upright\"")
string(REPLACE "\"rate\": 200.0" "\"rate\": 0" rate_zero "${pushrod}")
expect_failure(rate_zero "${rate_zero}" "rate_zero.json: actuation.spring.rate: must be positive, not 0")
string(REPLACE "\"preload\": 50.0" "\"preload\": 1e999" preload_inf "${pushrod}")
expect_failure(preload_inf "${preload_inf}" "preload_inf.json: line 24, column 106: number overflow parsing")
string(REPLACE "[[8.50, 15.00, -1.00], [8.50, 15.00, 1.00]]" "[[8.50, 15.00, 1.00], [8.50, 15.00, 1.00]]" same_axis "${pushrod}")
expect_failure(same_axis "${same_axis}" "same_axis.json: actuation.rocker.axis[1]: coincides with rocker.axis[0]")
string(REPLACE "\"chassis\": [1.02, 17.95, 0.00]" "\"chassis\": [9.02, 17.95, 0.00]" spring_zero "${pushrod}")
expect_failure(spring_zero "${spring_zero}" "spring_zero.json: actuation.spring.chassis: coincides with spring.rocker: a spring of zero length")
string(REPLACE "\"rocker\": [9.02, 17.95, 0.00]" "\"rocker\": [5.90, 15.60, 0.00]" over_centre "${pushrod}")
expect_failure(over_centre "${over_centre}" "over_centre.json: actuation.spring.rocker: cannot reach -2.000 in of rebound: the linkage binds at -0.486 in of rebound (the spring goes over centre")
string(REPLACE "\"rod\": { \"on\": \"lower_arm\", \"outer\": [22.50, 5.60, 0.00], \"inner\": [9.63, 16.65, 0.00] },"
               "" direct_bar "${pushrod}")
string(REPLACE "\"rocker\": { \"axis\": [[8.50, 15.00, -1.00], [8.50, 15.00, 1.00]] }," "" direct_bar "${direct_bar}")
string(REPLACE "\"spring\": { \"rocker\": [9.02, 17.95, 0.00]," "\"spring\": { \"on\": \"lower_arm\", \"outer\": [20, 5.5, 0]," direct_bar "${direct_bar}")
expect_failure(direct_bar "${direct_bar}" "direct_bar.json: actuation.anti_roll_bar: an anti-roll bar needs a rocker")

# Plausibility: impossible layouts are errors; suspicious values are warnings (errors with --strict).
string(REPLACE "\"upper_outer\":       [23.40, 14.85, -0.92]" "\"upper_outer\":       [23.40, 4.50, -0.92]" swapped_outer "${baseline}")
expect_failure(swapped_outer "${swapped_outer}" "swapped_outer.json: hardpoints.upper_outer: lies 0.5 in below lower_outer: the upper and lower outer joints look swapped")
string(REPLACE "\"tie_rod_inner\":     [6.30, 4.92, 0.20]" "\"tie_rod_inner\":     [23.68, 6.58, 3.14]" swapped_tie "${baseline}")
string(REPLACE "\"tie_rod_outer\":     [23.68, 6.58, 3.14]" "\"tie_rod_outer\":     [6.30, 4.92, 0.20]" swapped_tie "${swapped_tie}")
expect_failure(swapped_tie "${swapped_tie}" "swapped_tie.json: hardpoints.tie_rod_outer: lies 17.38 in inboard of tie_rod_inner: the tie rod's points look swapped")
# Warnings: exit 0 with the warning on stderr, or exit 2 with --strict, nothing written.
function(expect_warning name content expected)
  set(design "${WORK_DIR}/${name}.json")
  file(WRITE "${design}" "${content}")
  execute_process(COMMAND "${SLASIM}" analyze "${design}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${err}" "warning: ${design}: ${expected}" found)
  if(NOT rc EQUAL 0 OR found EQUAL -1)
    message(SEND_ERROR "${name}: rc=${rc}, stderr='${err}', expected the warning '${expected}'")
  endif()
  expect_failure(${name}_strict "${content}" "${expected}" --strict)
endfunction()
string(REPLACE "\"brake_bias_front\": 60.0" "\"brake_bias_front\": 0.65" fraction "${baseline}")
expect_warning(fraction "${fraction}" "vehicle.brake_bias_front: 0.65 looks like a fraction: it is a percentage (65 for 65 %)")
# The baseline in millimetres in a file that does not say so: a 247.65 in wheel.
file(READ "${SOURCE_DIR}/examples/fsae_baseline_iso_mm.json" mm)
string(REPLACE "\"units\": \"mm\"," "" no_units "${mm}")
expect_warning(no_units "${no_units}" "hardpoints.wheel_center: gives a tyre of 247.65 in loaded radius, outside the 6-20 in of car wheels; it looks like millimetres")

# An option that replaces a design value is checked like it, and the warning names the option.
expect_failure(travel_option "${baseline}" "--travel: 12 in of total travel is more than the tyre's 9.75 in radius" --travel 12 --strict)
execute_process(COMMAND "${SLASIM}" analyze "${SOURCE_DIR}/examples/fsae_baseline.json" --travel 12 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "^warning: --travel: 12 in of total travel")
  message(SEND_ERROR "--travel 12: rc=${rc}, stderr='${err}', expected a warning naming --travel")
endif()

# Values far outside any car's are refused as the file is read, naming the plausible range: a
# 309-digit wheel rate, a steering ratio from a vanishing c_factor, a travel near the smallest
# double (below 2.2e-308 it once read as "not a positive number", just above it passed).
string(REPLACE "\"rate\": 200.0" "\"rate\": 1e308" rate_huge "${pushrod}")
expect_failure(rate_huge "${rate_huge}" "rate_huge.json: actuation.spring.rate: 1e+308 lies outside the plausible 1 to 100000 lbf/in")
string(REPLACE "\"c_factor\": 3.5" "\"c_factor\": 1e-308" c_tiny "${baseline}")
expect_failure(c_tiny "${c_tiny}" "c_tiny.json: steering.c_factor: 1e-308 lies outside the plausible 0.1 to 20 in per pinion revolution")
string(REPLACE "\"travel\": 4.0" "\"travel\": 1e-300" travel_tiny "${baseline}")
expect_failure(travel_tiny "${travel_tiny}"
               "travel_tiny.json: analysis.travel: 1e-300 in of total travel is too small to sweep: the plausible range is 0.01 in up to the tyre's 9.75 in loaded radius")
expect_failure(travel_2e308 "${baseline}" "--travel: 2e-308 in of total travel is too small to sweep: the plausible range is 0.01 in" --travel 2e-308)
expect_failure(travel_3e308 "${baseline}" "--travel: 3e-308 in of total travel is too small to sweep: the plausible range is 0.01 in" --travel 3e-308)
# Enough digits to show why a rack position is beyond the rack.
expect_failure(rack_digits "${baseline}" "--rack: 1.0000001 lies beyond the rack travel ±1 in" --rack 1.0000001)
# A wheel centre a little inboard of the steering axis (a hub motor, a wide kingpin): unusual,
# not impossible, so a warning.
string(REPLACE "\"wheel_center\":      [25.00" "\"wheel_center\":      [23.50" inboard "${baseline}")
string(REPLACE "\"contact_patch\":     [25.00" "\"contact_patch\":     [23.50" inboard "${inboard}")
expect_warning(inboard "${inboard}" "hardpoints.wheel_center: lies 0.246904 in inboard of the steering axis (a negative spindle length)")

# A missing design file.
execute_process(COMMAND "${SLASIM}" analyze "${WORK_DIR}/none.json" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "none.json: cannot open the file")
  message(SEND_ERROR "missing file: rc=${rc} stderr=${err}")
endif()
