# Outputs of `slasim analyze`: JSON as docs/output-files.md describes it that parses, CSV with units in the header,
# inputs never overwritten.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(design "${WORK_DIR}/baseline.json")
file(COPY_FILE "${SOURCE_DIR}/examples/fsae_baseline.json" "${design}")
file(READ "${design}" original)

execute_process(COMMAND "${SLASIM}" analyze "${design}" --json "${WORK_DIR}/r.json" --csv "${WORK_DIR}/r.csv"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze failed: ${err}")
endif()
# The seed's printed static values (its Test Case), and the exact camber gain, with units.
foreach(expected "caster angle +5.336 deg" "mechanical trail +0.467 in" "kingpin inclination +3.891 deg"
                 "scrub radius +0.590 in" "spindle length +1.253 in" "camber gain +-1.221 deg/in"
                 "roll centre height \\(geometric\\) +2.366 in" "roll camber \\(to the ground\\) +-0.467 deg/deg"
                 "Ackermann at full lock +13.0 %")
  if(NOT out MATCHES "${expected}")
    message(SEND_ERROR "summary lacks '${expected}':\n${out}")
  endif()
endforeach()

# A millimetre design's small gains keep three significant digits (-0.04807 deg/mm, 0.000280 deg/mm),
# where fixed decimals printed -0.048 and 0.000.
execute_process(COMMAND "${SLASIM}" analyze "${SOURCE_DIR}/examples/fsae_baseline_iso_mm.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE mm_out ERROR_VARIABLE err)
foreach(expected "camber gain +-0.04807 deg/mm" "caster gain +0.000280 deg/mm" "roll centre height gain +-1.064 mm/mm")
  if(NOT mm_out MATCHES "${expected}")
    message(SEND_ERROR "millimetre summary lacks '${expected}':\n${mm_out}")
  endif()
endforeach()

# Roll stiffness beside its customary unit: 3693.9 lbf·in/deg is 307.8 lbf·ft/deg.
execute_process(COMMAND "${SLASIM}" analyze "${SOURCE_DIR}/examples/fsae_pushrod.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE sprung_out ERROR_VARIABLE err)
if(NOT sprung_out MATCHES "roll stiffness, springs +3693.9 lbf·in/deg \\(307.8 lbf·ft/deg\\)")
  message(SEND_ERROR "the roll stiffness lacks its customary unit:\n${sprung_out}")
endif()

file(READ "${WORK_DIR}/r.json" j)
string(JSON n LENGTH "${j}" sweep)
string(JSON caster GET "${j}" static caster)
string(JSON svic TYPE "${j}" static svic)
string(JSON first_travel GET "${j}" sweep 0 travel)
string(JSON units GET "${j}" units)
string(JSON rc_height GET "${j}" cornering_roll_center 25 height)
if(NOT n EQUAL 51 OR NOT svic STREQUAL "NULL" OR NOT first_travel EQUAL -2 OR NOT units STREQUAL "in")
  message(SEND_ERROR "JSON: ${n} positions, svic ${svic}, first travel ${first_travel}, units ${units}")
endif()
string(SUBSTRING "${caster}" 0 5 caster5)
if(NOT caster5 STREQUAL "5.336")
  message(SEND_ERROR "JSON static caster ${caster}")
endif()
string(FIND "${j}" "NaN" nan)
if(NOT nan EQUAL -1)
  message(SEND_ERROR "NaN in the JSON")
endif()

file(STRINGS "${WORK_DIR}/r.csv" rows)
list(LENGTH rows nrows)
list(GET rows 0 header)
if(NOT nrows EQUAL 52 OR NOT header MATCHES "^travel \\[in\\],camber \\[deg\\],toe \\[deg\\],.*anti_dive \\[%\\]")
  message(SEND_ERROR "CSV: ${nrows} rows, header ${header}")
endif()

# The console's wheel-rate range over the sweep: the lowest and highest of the JSON's sweep, to the
# three decimals printed (a rate can meet its target at ride height and fall away in jounce).
function(thousandths value out)
  if(NOT value MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
    message(SEND_ERROR "not a plain decimal: ${value}")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  string(SUBSTRING "${CMAKE_MATCH_4}0000" 0 4 fraction)
  math(EXPR rounded "(${whole} * 10000 + ${fraction} + 5) / 10")
  set(${out} "${sign}${rounded}" PARENT_SCOPE)
endfunction()
execute_process(COMMAND "${SLASIM}" analyze "${SOURCE_DIR}/examples/fsae_pushrod.json" --json "${WORK_DIR}/pushrod.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORK_DIR}/pushrod.json" j)
string(JSON n LENGTH "${j}" sweep)
math(EXPR last "${n} - 1")
set(lowest "")
set(highest "")
foreach(k RANGE ${last})
  string(JSON rate GET "${j}" sweep ${k} wheel_rate)
  if(lowest STREQUAL "" OR rate LESS lowest)
    set(lowest "${rate}")
  endif()
  if(highest STREQUAL "" OR rate GREATER highest)
    set(highest "${rate}")
  endif()
endforeach()
if(NOT rc EQUAL 0 OR NOT out MATCHES "\n  wheel rate +([0-9.]+) to ([0-9.]+) lbf/in\n")
  message(SEND_ERROR "analyze fsae_pushrod: no wheel-rate range: rc=${rc}\n${out}${err}")
else()
  set(printed_low "${CMAKE_MATCH_1}")
  set(printed_high "${CMAKE_MATCH_2}")
  thousandths("${lowest}" want_low)
  thousandths("${highest}" want_high)
  thousandths("${printed_low}" got_low)
  thousandths("${printed_high}" got_high)
  if(NOT got_low EQUAL want_low OR NOT got_high EQUAL want_high OR NOT lowest LESS highest)
    message(SEND_ERROR "wheel rate printed ${printed_low} to ${printed_high}, the sweep's ${lowest} to ${highest}")
  endif()
endif()

# Never overwrite an input, under its own name or another.
execute_process(COMMAND "${SLASIM}" analyze "${design}" --json "${design}" RESULT_VARIABLE rc ERROR_VARIABLE err)
execute_process(COMMAND "${SLASIM}" analyze "${design}" --csv "${WORK_DIR}/../cli_outputs/baseline.json" RESULT_VARIABLE rc2)
file(READ "${design}" after)
if(rc EQUAL 0 OR rc2 EQUAL 0 OR NOT after STREQUAL original OR NOT err MATCHES "refusing to overwrite")
  message(SEND_ERROR "input overwritten or not refused: rc=${rc} ${rc2} ${err}")
endif()

# The HTML report: written, self-contained, refused over an input.
execute_process(COMMAND "${SLASIM}" analyze "${design}" --report "${WORK_DIR}/r.html" RESULT_VARIABLE rc)
file(READ "${WORK_DIR}/r.html" html)
string(FIND "${html}" "<svg" svg)
string(FIND "${html}" "<script" script)
if(NOT rc EQUAL 0 OR svg EQUAL -1 OR NOT script EQUAL -1)
  message(SEND_ERROR "report: rc=${rc}, svg at ${svg}, script at ${script}")
endif()
execute_process(COMMAND "${SLASIM}" analyze "${design}" --report "${design}" RESULT_VARIABLE rc)
file(READ "${design}" after)
if(rc EQUAL 0 OR NOT after STREQUAL original)
  message(SEND_ERROR "--report over the input: rc=${rc}")
endif()

# Help on every command.
foreach(args "--help" "analyze;--help" "optimize;--help" "sensitivity;--help" "tolerance;--help" "scan;--help")
  execute_process(COMMAND "${SLASIM}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE help)
  if(NOT rc EQUAL 0 OR NOT help MATCHES "Usage")
    message(SEND_ERROR "help for '${args}': rc=${rc}")
  endif()
endforeach()
