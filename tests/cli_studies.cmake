# sensitivity, tolerance and scan from the command line: their files, and bad input.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(design "${SOURCE_DIR}/examples/fsae_baseline.json")

execute_process(COMMAND "${SLASIM}" sensitivity "${design}" --json "${WORK_DIR}/s.json" --csv "${WORK_DIR}/s.csv"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "camber.gain = -1.2210 deg/in" OR NOT out MATCHES "deg/in per in")
  message(SEND_ERROR "sensitivity: rc=${rc}\n${out}")
endif()
file(READ "${WORK_DIR}/s.json" j)
string(JSON ncoord LENGTH "${j}" coordinates)
string(JSON nstat LENGTH "${j}" statistics)
string(JSON nrow LENGTH "${j}" jacobian)
string(JSON ncol LENGTH "${j}" jacobian 0)
string(JSON first GET "${j}" coordinates 0)
string(JSON unit GET "${j}" units jacobian camber.gain)
if(NOT ncoord EQUAL 30 OR NOT nstat EQUAL 10 OR NOT nrow EQUAL 10 OR NOT ncol EQUAL 30 OR NOT first STREQUAL "upper_front_inner.x"
   OR NOT unit STREQUAL "deg/in per in")
  message(SEND_ERROR "sensitivity JSON: ${ncoord} coordinates, ${nstat} statistics, ${nrow}x${ncol}, ${first}, ${unit}")
endif()

execute_process(COMMAND "${SLASIM}" tolerance "${design}" --tolerance 0.001 --samples 2000 --seed 3 --json "${WORK_DIR}/t.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "2000/2000 samples")
  message(SEND_ERROR "tolerance: rc=${rc} ${err}")
endif()
file(READ "${WORK_DIR}/t.json" j)
string(JSON samples GET "${j}" samples)
string(JSON failed GET "${j}" failed)
string(JSON dist GET "${j}" distribution)
string(JSON lin GET "${j}" statistics camber.gain linear_std)
string(JSON std GET "${j}" statistics camber.gain std)
if(NOT samples EQUAL 2000 OR NOT failed EQUAL 0 OR NOT dist STREQUAL "uniform" OR lin LESS 0.00028 OR lin GREATER 0.0003)
  message(SEND_ERROR "tolerance JSON: ${samples} samples, ${failed} failed, ${dist}, linear std ${lin}, std ${std}")
endif()

# A statistic no coordinate moves (static camber of a wheel given by its angles) is constant: no
# ratio 0.000 of round-off to a zero linear std.
file(READ "${design}" base)
string(REPLACE "\"contact_patch\":     [25.00, 0.00, 0.00]," "" no_patch "${base}")
string(REPLACE "\"analysis\":" "\"wheel\": {\"static_camber\": -1.5},\n  \"analysis\":" by_angles "${no_patch}")
file(WRITE "${WORK_DIR}/by_angles.json" "${by_angles}")
execute_process(COMMAND "${SLASIM}" tolerance "${WORK_DIR}/by_angles.json" --tolerance 0.01 --samples 500 --metrics camber.static,camber.gain
                        --json "${WORK_DIR}/t_angles.json" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORK_DIR}/t_angles.json" j)
string(JSON fixed GET "${j}" statistics camber.static constant)
string(JSON fixed_std GET "${j}" statistics camber.static std)
string(JSON moving GET "${j}" statistics camber.gain constant)
if(NOT rc EQUAL 0 OR NOT out MATCHES "camber\\.static +-1\\.5000 +-1\\.5000 +0\\.00000 +0\\.00000 +constant +-1\\.5000 +-1\\.5000"
   OR NOT out MATCHES "camber\\.gain +-[0-9.]+ +-[0-9.]+ +[0-9.]+ +[0-9.]+ +(0\\.9|1\\.0)[0-9][0-9] "
   OR NOT fixed OR moving OR NOT fixed_std EQUAL 0)
  message(SEND_ERROR "tolerance of a constant statistic: rc=${rc} constant ${fixed}/${moving}, std ${fixed_std}\n${out}${err}")
endif()

execute_process(COMMAND "${SLASIM}" scan "${design}" --point lower_outer --axis x --from 24.07 --to 4.8 --steps 10
                        --csv "${WORK_DIR}/scan.csv" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(STRINGS "${WORK_DIR}/scan.csv" rows)
list(LENGTH rows nrows)
list(GET rows 0 header)
if(NOT rc EQUAL 0 OR NOT err MATCHES "lower_outer.x stops working between 10.581 and 8.654 \\(at 8.654: the linkage cannot assemble" OR NOT nrows EQUAL 9
   OR NOT header MATCHES "^lower_outer.x \\[in\\],camber.static \\[deg\\]")
  message(SEND_ERROR "scan: rc=${rc} ${err} rows ${nrows} header ${header}")
endif()

# scan --json against analyze of the scanned designs: lower_outer.y at 4, 5 (the design) and 6 in,
# each written as a design file and analysed; the statistics agree to the last digit (the same
# double arithmetic), and the report marks the design's value.
execute_process(COMMAND "${SLASIM}" scan "${design}" --point lower_outer --axis y --from 4 --to 6 --steps 2
                        --json "${WORK_DIR}/scan.json" --report "${WORK_DIR}/scan.html" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORK_DIR}/scan.json" s)
string(JSON nscan LENGTH "${s}" rows)
file(READ "${design}" base)
if(NOT rc EQUAL 0 OR NOT nscan EQUAL 3)
  message(SEND_ERROR "scan --json: rc=${rc} ${nscan} rows ${err}")
else()
  foreach(k 0 1 2)
    math(EXPR y "4 + ${k}")
    string(REPLACE "\"lower_outer\":       [24.07, 5.00, 0.00]" "\"lower_outer\": [24.07, ${y}, 0.00]" moved "${base}")
    file(WRITE "${WORK_DIR}/scan_${k}.json" "${moved}")
    execute_process(COMMAND "${SLASIM}" analyze "${WORK_DIR}/scan_${k}.json" --json "${WORK_DIR}/scan_${k}.analysis.json" RESULT_VARIABLE rc)
    file(READ "${WORK_DIR}/scan_${k}.analysis.json" a)
    string(JSON value GET "${s}" rows ${k} value)
    foreach(pair "camber.gain;summary;camber_gain" "toe.gain;summary;toe_gain" "roll_center_height.static;static;roll_center_height"
                 "caster.static;static;caster")
      list(GET pair 0 label)
      list(GET pair 1 block)
      list(GET pair 2 key)
      string(JSON scanned GET "${s}" rows ${k} statistics ${label})
      string(JSON analysed GET "${a}" ${block} ${key})
      if(NOT rc EQUAL 0 OR NOT scanned STREQUAL analysed)
        message(SEND_ERROR "scan at lower_outer.y = ${value}: ${label} ${scanned}, analyze ${analysed} (rc ${rc})")
      endif()
    endforeach()
  endforeach()
  file(READ "${WORK_DIR}/scan.html" html)
  if(NOT html MATCHES "id=\"scan-camber.gain\"" OR NOT html MATCHES "the design's own value, 5.0000 in")
    message(SEND_ERROR "scan --report: no camber plot or design value")
  endif()
endif()
# Rows that cannot be evaluated are in the JSON, null with their reason.
execute_process(COMMAND "${SLASIM}" scan "${design}" --point lower_outer --axis x --from 24.07 --to 4.8 --steps 10
                        --json "${WORK_DIR}/scan_far.json" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(READ "${WORK_DIR}/scan_far.json" s)
string(JSON ok GET "${s}" rows 10 ok)
string(JSON reason GET "${s}" rows 10 reason)
string(JSON gain TYPE "${s}" rows 10 statistics camber.gain)
if(NOT rc EQUAL 0 OR NOT ok STREQUAL "OFF" OR NOT reason MATCHES "cannot assemble" OR NOT gain STREQUAL "NULL")
  message(SEND_ERROR "scan --json of a row that cannot assemble: ok ${ok}, reason ${reason}, camber.gain ${gain}")
endif()

# Where the design works again, the note gives the reason of the value before, which fails.
execute_process(COMMAND "${SLASIM}" scan "${design}" --point lower_outer --axis y --from 0 --to 30 --steps 6
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "note: lower_outer.y works again between 15 and 20 \\(at 15: the linkage cannot assemble over the travel\\)")
  message(SEND_ERROR "scan, works again: rc=${rc} ${err}")
endif()

# Bad input: non-zero exit, one line naming the option or field.
function(expect_failure expected)
  execute_process(COMMAND "${SLASIM}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  string(FIND "${err}" "${expected}" found)
  if(rc EQUAL 0 OR found EQUAL -1 OR NOT newline EQUAL -1)
    message(SEND_ERROR "slasim ${ARGN}: rc=${rc} stderr='${err}', expected '${expected}'")
  endif()
endfunction()
expect_failure("--metrics: unknown statistic \"mean\" in \"camber.mean\"" sensitivity "${design}" --metrics camber.mean)
expect_failure("--metrics: unknown heave metric \"cambre\"" sensitivity "${design}" --metrics cambre.gain)
# A motion and a metric without a statistic: the motion syntax, not an unknown heave metric "roll".
expect_failure("--metrics: \"roll.camber\" names the roll motion but no statistic: write roll.metric.statistic, e.g. roll.camber_ground_left.gain (roll metrics: "
               tolerance "${design}" --tolerance 0.01 --metrics camber.gain,roll.camber)
expect_failure("--metrics: anti_squat does not apply" tolerance "${design}" --tolerance 0.01 --metrics anti_squat.static)
expect_failure("--tolerance" tolerance "${design}" --tolerance 0)
expect_failure("--tolerance" tolerance "${design}" --tolerance -0.01)
expect_failure("--samples" tolerance "${design}" --tolerance 0.01 --samples 0)
expect_failure("--point: unknown hard point \"lower_ball\"" scan "${design}" --point lower_ball --axis y --from 4 --to 6)
expect_failure("--axis" scan "${design}" --point lower_outer --axis w --from 4 --to 6)
expect_failure("lower_outer.x: no value in [4.7, 5] can be evaluated" scan "${design}" --point lower_outer --axis x --from 4.7 --to 5)
# A point the design does not have: every row would be the design's own.
expect_failure("--point: the design has no spindle point to move" scan "${design}" --point spindle --axis y --from 4 --to 6)
expect_failure("--point: the design has no rod.inner point to move" scan "${design}" --point rod.inner --axis y --from 4 --to 6)
file(READ "${design}" base)
string(REPLACE "\"contact_patch\":     [25.00, 0.00, 0.00]," "\"spindle\": [22.00, 9.75, 0.00]," by_spindle "${base}")
file(WRITE "${WORK_DIR}/by_spindle.json" "${by_spindle}")
expect_failure("--point: the design derives its contact patch from the spin axis" scan "${WORK_DIR}/by_spindle.json" --point contact_patch
               --axis x --from 24 --to 26)
expect_failure("--from: must be a finite number, not 'nan'" scan "${design}" --point lower_outer --axis y --from nan --to 6)
expect_failure("--to: must be a finite number, not 'inf'" scan "${design}" --point lower_outer --axis y --from 4 --to inf)
expect_failure("--to: 1e+308 is too far from --from -1e+308: the range overflows" scan "${design}" --point lower_outer --axis y
               --from -1e308 --to 1e308)
file(WRITE "${WORK_DIR}/pp.json" "{ \"upper_outr\": 0.01 }")
expect_failure("pp.json: upper_outr: unknown hard point" tolerance "${design}" --tolerance 0.01 --per-point "${WORK_DIR}/pp.json")

# What fuzzing found: a NaN tolerance, one that overflows every spread, a per-point tolerance
# larger than the wheel.
expect_failure("--tolerance: must be a positive finite number, not 'nan'" tolerance "${design}" --tolerance nan)
expect_failure("--tolerance: 1e+308 in is larger than the wheel itself" tolerance "${design}" --tolerance 1e308)
file(WRITE "${WORK_DIR}/pp_big.json" "{ \"upper_outer\": [0.01, 50, 0.01] }")
expect_failure("pp_big.json: upper_outer: 50 is larger than the wheel itself" tolerance "${design}" --tolerance 0.01 --per-point "${WORK_DIR}/pp_big.json")

# A design whose file name is not UTF-8: its name (the file's stem) still gives valid JSON.
execute_process(COMMAND "${CMAKE_COMMAND}" -E echo_append "" OUTPUT_VARIABLE none)
set(odd "${WORK_DIR}/odd")
file(MAKE_DIRECTORY "${odd}")
file(READ "${SOURCE_DIR}/examples/fsae_baseline.json" base)
string(REGEX REPLACE "\"name\": \"[^\"]*\",\n" "" nameless "${base}")
execute_process(COMMAND bash -c "printf '%s' \"$1\" > \"$2\"/$'caf\\xe9.json'" _ "${nameless}" "${odd}")
execute_process(COMMAND bash -c "\"$1\" analyze \"$2\"/$'caf\\xe9.json' --json - | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d[\"name\"])'"
                        _ "${SLASIM}" "${odd}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "a non-UTF-8 file name: rc=${rc} ${out} ${err}")
endif()

# compare: a design with itself has no differences; the seed's redesign moved 11 coordinates;
# designs in two length units are refused, and nothing is written.
execute_process(COMMAND "${SLASIM}" compare "${design}" "${design}" --json "${WORK_DIR}/same.json" --csv "${WORK_DIR}/same.csv"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORK_DIR}/same.json" j)
string(JSON differing GET "${j}" differing)
if(NOT rc EQUAL 0 OR NOT out MATCHES "No differences: all 69 values are equal" OR NOT differing EQUAL 0)
  message(SEND_ERROR "compare with itself: rc=${rc} differing=${differing}\n${out}${err}")
endif()
execute_process(COMMAND "${SLASIM}" compare "${design}" "${SOURCE_DIR}/examples/fsae_improved.json" --report "${WORK_DIR}/cmp.html"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORK_DIR}/cmp.html" html)
if(NOT rc EQUAL 0 OR NOT out MATCHES "11 of 30 coordinates differ" OR NOT out MATCHES "camber +0.0000 +-1.4688 +-1.4688 deg"
   OR NOT html MATCHES "plot-camber" OR NOT html MATCHES "A: fsae_baseline.json")
  message(SEND_ERROR "compare baseline and improved: rc=${rc}\n${out}${err}")
endif()
file(REMOVE "${WORK_DIR}/mixed.json")
expect_failure("fsae_baseline_iso_mm.json: units: is mm, but ${design} is in in: compare needs both designs in one length unit"
               compare "${design}" "${SOURCE_DIR}/examples/fsae_baseline_iso_mm.json" --json "${WORK_DIR}/mixed.json")
if(EXISTS "${WORK_DIR}/mixed.json")
  message(SEND_ERROR "compare wrote its JSON after refusing the designs")
endif()
