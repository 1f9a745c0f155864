# `slasim optimize` end to end: the seed's goals met, judged by `slasim analyze` of the written
# design; bad targets rejected with nothing written; conflicting targets exit 1 with the best
# compromise written.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(new "${WORK_DIR}/new.json")
execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json"
                        "${SOURCE_DIR}/targets/fsae_improved.json" --out "${new}" --json "${WORK_DIR}/result.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "optimize failed (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND "${SLASIM}" analyze "${new}" --json "${WORK_DIR}/new.analysis.json" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze of the optimized design failed")
endif()
file(READ "${WORK_DIR}/new.analysis.json" j)
string(JSON camber GET "${j}" static camber)
string(JSON gain GET "${j}" summary camber_gain)
string(JSON toe GET "${j}" summary toe_max_abs_change)
string(JSON rch GET "${j}" static roll_center_height)
string(JSON ad GET "${j}" static anti_dive)
# if(LESS/GREATER) compares numbers as doubles.
foreach(check "camber;-1.52;-1.48" "gain;-2.02;-1.98" "rch;4.98;5.02" "ad;29.5;30.5" "toe;0;0.05")
  list(GET check 0 name)
  list(GET check 1 low)
  list(GET check 2 high)
  set(value "${${name}}")
  if(value LESS low OR value GREATER high)
    message(SEND_ERROR "${name} = ${value}, wanted within [${low}, ${high}]")
  endif()
endforeach()
file(READ "${WORK_DIR}/result.json" r)
string(JSON all_met GET "${r}" all_met)
string(JSON moved GET "${r}" movement length)
if(NOT all_met STREQUAL "ON")
  message(SEND_ERROR "result.json: all_met ${all_met}")
endif()
if(NOT moved LESS 5.16)
  message(SEND_ERROR "movement ${moved} in is not smaller than the seed's 5.16 in")
endif()

# Bad targets: exit 2, one line, nothing written.
file(WRITE "${WORK_DIR}/bad.json" "{ \"units\": \"in\", \"frame\": \"slasim\", \"variables\": [ { \"point\": \"upper_outer\", \"axis\": \"q\", \"range\": 1 } ], \"targets\": [] }")
execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json" "${WORK_DIR}/bad.json"
                        --out "${WORK_DIR}/bad.out.json" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad.json: variables\\[0\\].axis: \"q\" is not one of" OR EXISTS "${WORK_DIR}/bad.out.json")
  message(SEND_ERROR "bad targets: rc=${rc} ${err}")
endif()
# --out naming an input is refused.
execute_process(COMMAND "${SLASIM}" optimize "${new}" "${SOURCE_DIR}/targets/fsae_improved.json" --out "${new}"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "refusing to overwrite")
  message(SEND_ERROR "--out over the input: rc=${rc} ${err}")
endif()

# Conflicting targets: exit 1, the unmet target named, the best compromise written.
file(WRITE "${WORK_DIR}/conflict.json" "{ \"units\": \"in\", \"frame\": \"slasim\", \"variables\": [ { \"point\": \"contact_patch\", \"axis\": \"x\", \"range\": 0.5 } ],
  \"targets\": [ { \"metric\": \"camber\", \"statistic\": \"static\", \"value\": -1.0, \"tolerance\": 0.01 },
                 { \"metric\": \"camber\", \"statistic\": \"static\", \"value\": 1.0, \"tolerance\": 0.01 } ] }")
execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json" "${WORK_DIR}/conflict.json"
                        --out "${WORK_DIR}/compromise.json" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "camber.static short by" OR NOT EXISTS "${WORK_DIR}/compromise.json")
  message(SEND_ERROR "conflicting targets: rc=${rc} ${err}")
endif()

# Targets on the axle's other motions, judged by `slasim analyze` of the written design: the
# steering (Ackermann over the outer half of the rack), roll (camber to the ground, roll-centre
# migration), and the spring linkage (motion ratio, progression, stroke).
foreach(case "fsae_baseline;fsae_steering;steer;ackermann_full_lock;40;60"
             "fsae_baseline;fsae_roll;roll;roll_camber;-0.65;-0.55"
             "fsae_pushrod;fsae_motion_ratio;heave;motion_ratio;0.98;1.02")
  list(GET case 0 design)
  list(GET case 1 targets)
  list(GET case 3 key)
  list(GET case 4 low)
  list(GET case 5 high)
  set(out_design "${WORK_DIR}/${targets}.design.json")
  execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/${design}.json" "${SOURCE_DIR}/targets/${targets}.json"
                          --out "${out_design}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(SEND_ERROR "${targets}: optimize exit ${rc}: ${out} ${err}")
    continue()
  endif()
  execute_process(COMMAND "${SLASIM}" analyze "${out_design}" --json "${out_design}.analysis.json" RESULT_VARIABLE rc)
  file(READ "${out_design}.analysis.json" j)
  if(key STREQUAL "motion_ratio")
    string(JSON value GET "${j}" static motion_ratio)
  else()
    string(JSON value GET "${j}" summary ${key})
  endif()
  if(NOT rc EQUAL 0 OR value LESS low OR value GREATER high)
    message(SEND_ERROR "${targets}: re-analysed ${key} = ${value}, wanted within [${low}, ${high}] (analyze exit ${rc})")
  endif()
endforeach()

# From a start that cannot be analysed over its travel: a clear error, exit 2, nothing written,
# no solver chatter.
file(READ "${SOURCE_DIR}/examples/fsae_baseline.json" base)
string(REPLACE "\"travel\": 4.0" "\"travel\": 40.0" far "${base}")
file(WRITE "${WORK_DIR}/far.json" "${far}")
execute_process(COMMAND "${SLASIM}" optimize "${WORK_DIR}/far.json" "${SOURCE_DIR}/targets/fsae_improved.json" --out "${WORK_DIR}/far.out.json"
                        --report "${WORK_DIR}/far.html" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "warning: [^\n]*\n" "" err "${err}")  # the plausibility warning about the travel
string(STRIP "${err}" err)
string(FIND "${err}" "\n" newline)
if(NOT rc EQUAL 2 OR NOT err MATCHES "far.json: the start design cannot be analysed" OR NOT newline EQUAL -1
   OR EXISTS "${WORK_DIR}/far.out.json" OR EXISTS "${WORK_DIR}/far.html")
  message(SEND_ERROR "optimize from an unassemblable start: rc=${rc} stderr='${err}'")
endif()

# Packaging constraints: the seed's goals inside the rim, the ball joints apart, the upper joint
# within its articulation: met, and each constraint's margin in the JSON not negative.
execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json" "${SOURCE_DIR}/targets/fsae_packaging.json"
                        --out "${WORK_DIR}/packaged.json" --json "${WORK_DIR}/packaging.json" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "inside_wheel")
  message(SEND_ERROR "fsae_packaging: exit ${rc}: ${out} ${err}")
else()
  file(READ "${WORK_DIR}/packaging.json" r)
  string(JSON n LENGTH "${r}" constraints)
  if(NOT n EQUAL 3)
    message(SEND_ERROR "fsae_packaging: ${n} constraints in the JSON, wanted 3")
  endif()
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON margin GET "${r}" constraints ${i} margin)
    string(JSON met GET "${r}" constraints ${i} met)
    if(margin LESS -1e-6 OR NOT met STREQUAL "ON")
      message(SEND_ERROR "fsae_packaging: constraint ${i} margin ${margin} met ${met}")
    endif()
  endforeach()
endif()

# Constraints that cannot hold with the targets: exit 1, the compromise written, the violated
# constraint and the missed target each named with its shortfall.
file(WRITE "${WORK_DIR}/apart.json" "{ \"units\": \"in\", \"frame\": \"slasim\",
  \"variables\": [ { \"point\": \"upper_outer\", \"axis\": \"y\", \"range\": 1.0 }, { \"point\": \"lower_outer\", \"axis\": \"y\", \"range\": 1.0 } ],
  \"targets\": [ { \"metric\": \"camber\", \"statistic\": \"gain\", \"value\": -2.0, \"tolerance\": 0.02 } ],
  \"constraints\": [ { \"type\": \"min_distance\", \"points\": [\"upper_outer\", \"lower_outer\"], \"value\": 30.0 } ] }")
execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json" "${WORK_DIR}/apart.json"
                        --out "${WORK_DIR}/apart.out.json" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT EXISTS "${WORK_DIR}/apart.out.json" OR NOT err MATCHES "camber.gain short by 0\\.4"
   OR NOT err MATCHES "min_distance upper_outer lower_outer violated by 18\\.1 in")
  message(SEND_ERROR "infeasible constraints: rc=${rc} ${err}")
endif()

# --pareto: bad names are refused before any work, exit 2, nothing written.
foreach(case "camber.gain,camber.gain;names targets\\[1\\] twice"
             "foo,toe.max_abs_change;\"foo\" is not a target of .*fsae_improved.json \\(its targets, by index and label: 0 camber.static, 1 camber.gain, 2 toe.max_abs_change, 3 roll_center_height.static, 4 anti_dive.static\\)\n"
             "0,99;99 is not a target index of .* \\(0 to 4\\)"
             "anti_dive.static;\"anti_dive.static\" is not A,B")
  list(GET case 0 arg)
  list(GET case 1 expected)
  execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json" "${SOURCE_DIR}/targets/fsae_improved.json"
                          --pareto "${arg}" --csv "${WORK_DIR}/bad.front.csv" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^error: --pareto: ${expected}" OR EXISTS "${WORK_DIR}/bad.front.csv")
    message(SEND_ERROR "--pareto ${arg}: rc=${rc} ${err}")
  endif()
endforeach()

# A small front (anti-dive against bump steer), every point's design re-analysable from the CSV's
# coordinates: the JSON lists the points in increasing A, the CSV one row per point.
execute_process(COMMAND "${SLASIM}" optimize "${SOURCE_DIR}/examples/fsae_baseline.json" "${SOURCE_DIR}/targets/fsae_improved.json"
                        --pareto anti_dive.static,toe.max_abs_change --points 3 --json "${WORK_DIR}/front.json"
                        --csv "${WORK_DIR}/front.csv" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "--pareto: exit ${rc}: ${out} ${err}")
else()
  file(READ "${WORK_DIR}/front.json" f)
  string(JSON n LENGTH "${f}" pareto points)
  string(JSON a0 GET "${f}" pareto points 0 a)
  string(JSON a2 GET "${f}" pareto points 2 a)
  file(STRINGS "${WORK_DIR}/front.csv" rows)
  list(LENGTH rows nrows)
  if(NOT n EQUAL 3 OR NOT a0 LESS a2 OR NOT nrows EQUAL 4)
    message(SEND_ERROR "--pareto: ${n} points (A from ${a0} to ${a2}), ${nrows} CSV lines")
  endif()
endif()
