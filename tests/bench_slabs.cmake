# overcast-bench --slabs against the committed tracer values (bench/results/slabs.csv): the
# real-time light on the uniform slabs of tests/test_truth_slab.c, tau 2-50, isotropic and HG
# 0.85, three views. Guards the multiple-scattering model (README "Multiple scattering").
# BENCH, REFERENCE, OUT.
#   tau >= 10 (18 cases): balanced within 10 % of the tracer, the issue's bound; the committed
#     tracer values carry 0.6-1.9 % error of their own (slabs.csv's reference_se, 4096
#     paths per pixel), and the model reads 0.96-1.09 there.
#   tau 2 (6 cases): within 0.5..2. These include the model's known misses (HG 0.85 seen 15
#     and 75 deg from the sun: 0.65 and 1.72; README): the band only catches a broken model.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BENCH} --slabs --reference ${REFERENCE} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "overcast-bench --slabs exited ${rc}")
endif()
file(STRINGS ${OUT}/slabs.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 25) # header + 4 taus x 2 phases x 3 views
  message(FATAL_ERROR "slabs.csv has ${n} lines, expected 25")
endif()
list(REMOVE_AT rows 0)
set(thick 0)
foreach(row ${rows})
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 0 tau)
  list(GET cells 7 balanced)
  if(NOT balanced MATCHES "^[0-9]+\\.[0-9]+$")
    message(FATAL_ERROR "balanced \"${balanced}\" is no number: ${row}")
  endif()
  # CMake compares integers only: in thousandths.
  string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" milli "${balanced}")
  math(EXPR milli "${milli}")
  if(tau GREATER_EQUAL 10)
    math(EXPR thick "${thick} + 1")
    if(milli LESS 900 OR milli GREATER 1100)
      message(FATAL_ERROR "balanced ${balanced} of the tracer, outside 0.9..1.1: ${row}")
    endif()
  elseif(milli LESS 500 OR milli GREATER 2000)
    message(FATAL_ERROR "balanced ${balanced} of the tracer, outside 0.5..2: ${row}")
  endif()
endforeach()
if(NOT thick EQUAL 18)
  message(FATAL_ERROR "${thick} cases from tau 10 up, expected 18")
endif()
message("bench_slabs: 18 thick cases within 10 %, 6 thin ones within 0.5..2")
