# The demo's headless mode end to end: images written where asked, a %d writing every frame,
# and bad flags refused with exit code 2 and a message naming the flag. DEMO, OUT.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(passed 0)

function(expect_run rc_want text_want)
  execute_process(COMMAND ${DEMO} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("$ overcast-demo ${ARGN}\n${out}${err}-> exit ${rc}")
  if(NOT rc EQUAL rc_want)
    message(FATAL_ERROR "exit code ${rc}, expected ${rc_want}")
  endif()
  string(FIND "${out}${err}" "${text_want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "output lacks \"${text_want}\"")
  endif()
  math(EXPR n "${passed} + 1")
  set(passed ${n} PARENT_SCOPE)
endfunction()

function(expect_file path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "not written: ${path}")
  endif()
  file(SIZE ${path} size)
  if(size LESS 100)
    message(FATAL_ERROR "${path} is only ${size} bytes")
  endif()
  math(EXPR n "${passed} + 1")
  set(passed ${n} PARENT_SCOPE)
endfunction()

expect_run(0 "wrote ${OUT}/noon.png (160x90)" --headless --size 160x90 --out ${OUT}/noon.png
           --time 2024-06-21T20:00:00Z)
expect_file(${OUT}/noon.png)
expect_run(0 "wrote ${OUT}/noon.exr" --headless --size 160x90 --out ${OUT}/noon.exr)
expect_file(${OUT}/noon.exr)
expect_run(0 "3 frames" --headless --size 64x36 --frames 3 --out ${OUT}/seq-%d.png)
foreach(k 0 1 2)
  expect_file(${OUT}/seq-${k}.png)
endforeach()
# The debug views (tests/golden/ holds the same images, looked at when they were made).
foreach(view coverage type profile)
  expect_run(0 "debug view" --headless --view ${view} --size 256x128 --out ${OUT}/view-${view}.png)
  expect_file(${OUT}/view-${view}.png)
endforeach()
foreach(layer cumulus:0.45:1500:1800:8:250 stratus:0.8:400:400 cumulonimbus:0.3:800:9000)
  string(REGEX REPLACE ":.*" "" type ${layer})
  expect_run(0 "debug view" --headless --view density --size 320x120 --lon -118
             --layers ${layer} --out ${OUT}/slice-${type}.exr)
  expect_file(${OUT}/slice-${type}.exr)
endforeach()
# The default scene (cumulus field, mid-morning sun) in linear HDR and tone-mapped;
# tests/golden/demo-default.png is the same scene at 480x270 after the default frames (128:
# every cloud texel visited 8 times), looked at when it was made.
expect_run(0 "wrote ${OUT}/default.exr (320x180)" --headless --out ${OUT}/default.exr)
expect_file(${OUT}/default.exr)
expect_run(0 "wrote ${OUT}/default.png (320x180)" --headless --out ${OUT}/default.png)
expect_file(${OUT}/default.png)
# A uniform layer (constant extinction 0.02/m, albedo 0.999) from --layers, and the lighting
# knobs as flags.
expect_run(0 "wrote ${OUT}/uniform.png" --headless --size 96x54 --alt 300 --pitch 20
           --layers stratus:1:800:400:0:0:0.02:0.999 --phase hg --g 0.7 --ms octaves --octaves 4
           --octave-a 0.4 --octave-b 0.6 --octave-c 0.8 --steps 64 --light-steps 8
           --light-step 30 --light-growth 1.5 --step-growth 20000 --max-distance 50000
           --ground-albedo 0.3 --ambient 0.1,0.1,0.2 --sun-irradiance 2,2,1.9
           --render-scale 1 --sun-az 120 --sun-el 30 --diameter 10 --out ${OUT}/uniform.png)
expect_file(${OUT}/uniform.png)
expect_run(0 "wrote ${OUT}/two-stream.png" --headless --size 64x36 --ms two-stream
           --out ${OUT}/two-stream.png)
expect_file(${OUT}/two-stream.png)
expect_run(2 "--ms \"diffusion\"" --headless --ms diffusion)
expect_run(1 "layers[0].extinction_per_m = 5" --headless --size 32x18
           --layers stratus:1:800:400:0:0:5 --out ${OUT}/x.png)
expect_run(1 "lighting.octave_contribution = 7" --headless --size 32x18 --octave-b 7
           --out ${OUT}/x.png)
expect_run(2 "--ambient \"blue\"" --headless --ambient blue)
expect_run(0 "4 frames" --headless --size 64x36 --frames 4 --taa sliding --taa-window 3
           --out ${OUT}/taa.png)
expect_run(2 "--taa \"on\"" --headless --taa on)
expect_run(2 "--taa-window \"33\"" --headless --taa-window 33)
expect_run(0 "usage: overcast-demo" --help)
expect_run(2 "--view \"clouds\"" --headless --view clouds)
expect_run(2 "unknown cloud type \"fog\"" --headless --layers fog:0.5:100:200)
expect_run(1 "layers[0].coverage = 2" --headless --layers cumulus:2:1000:1000 --out ${OUT}/x.png)
expect_run(2 "--lat \"91\"" --headless --lat 91)
expect_run(2 "--size \"0x5\"" --headless --size 0x5)
expect_run(2 "--out \"a.bmp\"" --headless --out a.bmp)
expect_run(2 "--time \"noon\"" --headless --time noon)
expect_run(2 "unknown option \"--bogus\"" --headless --bogus 1)
expect_run(1 "utc.month = 13" --headless --time 2024-13-01T00:00:00Z --out ${OUT}/x.png)
message("demo_headless: ${passed} passed, 0 failed")
