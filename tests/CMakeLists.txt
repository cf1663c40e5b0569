# Overcast's tests. Labels: "unit" (pure C), "gpu" (renders on an EGL context: Mesa llvmpipe
# here), "install" (builds an out-of-tree host against the installed package), "slow" (more
# than about 15 s on 2 cores) and "fast", the every-commit tier: `ctest -L fast` (under a
# minute here). CI runs everything. Every test program runs by hand as well as under CTest:
# paths and sanitizer settings are compiled in (support/test_paths.h, support/sanitizers.c).

# The GL driver stack's process-lifetime allocations, which LeakSanitizer would report in any
# program that makes a context, as one string for the built-in suppressions.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp OVC_LSAN_LINES REGEX "^leak:")
list(JOIN OVC_LSAN_LINES "\\n" OVC_LSAN_SUPPRESSIONS)
add_library(overcast_test_sanitizers OBJECT support/sanitizers.c)
target_compile_definitions(overcast_test_sanitizers PRIVATE
  "OVC_LSAN_SUPPRESSIONS=\"${OVC_LSAN_SUPPRESSIONS}\"")
target_link_libraries(overcast_test_sanitizers PRIVATE overcast_warnings)

# The programs CTest runs through scripts (the demo, the benchmark) get the same settings from
# the environment.
set(OVC_TEST_ENV
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# The twins (C versions of shader functions, only tests use them), the tests' GLSL kernels
# and a texture read-back: what the library does not ship.
ovc_embed_shaders(OVC_TEST_EMBEDDED ROOT ${CMAKE_CURRENT_SOURCE_DIR}/shaders
                  TABLE ovc_test_shaders PREFIX tests/
                  INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support/kernels.h
                  INTERFACE_NAME tests/interface.glsl
                  INCLUDE_ROOTS =${PROJECT_SOURCE_DIR}/shaders
                                truth/=${PROJECT_SOURCE_DIR}/truth/shaders)
add_library(overcast_twins STATIC twins/optics.c twins/geometry.c twins/frame.c
            twins/noise_read.c ${OVC_TEST_EMBEDDED})
target_include_directories(overcast_twins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(overcast_twins PUBLIC overcast_truth PRIVATE overcast_warnings)

# ovc_add_test(name LABELS l... [LIBS lib...] [ENV k=v...])  from test_<name>.c
function(ovc_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;LIBS;ENV" ${ARGN})
  add_executable(test_${name} test_${name}.c $<TARGET_OBJECTS:overcast_test_sanitizers>)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(test_${name} PRIVATE
    "OVC_TEST_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
    "OVC_TEST_TMP_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/tmp\"")
  target_link_libraries(test_${name} PRIVATE overcast_warnings ${T_LIBS} m)
  add_test(NAME ${name} COMMAND test_${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
  if(T_ENV)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${T_ENV}")
  endif()
endfunction()

set(GPU overcast_twins overcast_support)
ovc_add_test(optics LABELS unit fast LIBS overcast_twins)
ovc_add_test(sun LABELS unit fast LIBS overcast_twins)
ovc_add_test(exr LABELS unit fast LIBS overcast_twins)
ovc_add_test(geo LABELS unit fast LIBS overcast_geo)
ovc_add_test(frame LABELS unit fast LIBS overcast_twins)
ovc_add_test(clouds LABELS unit fast LIBS overcast_twins)
ovc_add_test(metar LABELS unit fast LIBS overcast_twins)
ovc_add_test(weather LABELS gpu fast LIBS ${GPU})
ovc_add_test(weather_files LABELS gpu slow LIBS ${GPU})
ovc_add_test(weather_ramp LABELS gpu slow LIBS ${GPU})
ovc_add_test(weather_stream LABELS gpu slow LIBS ${GPU})
ovc_add_test(sampling LABELS unit fast LIBS overcast_twins)
ovc_add_test(grib LABELS unit fast LIBS overcast_twins)
ovc_add_test(create LABELS gpu fast LIBS ${GPU})
ovc_add_test(glstate LABELS gpu fast LIBS ${GPU})
ovc_add_test(interface LABELS gpu fast LIBS ${GPU})
ovc_add_test(frame_contract LABELS gpu fast LIBS ${GPU})
ovc_add_test(density LABELS gpu fast LIBS ${GPU})
ovc_add_test(render LABELS gpu fast LIBS ${GPU})
ovc_add_test(temporal LABELS gpu slow LIBS ${GPU})
ovc_add_test(reference LABELS gpu slow LIBS ${GPU})
ovc_add_test(truth_slab LABELS gpu slow LIBS ${GPU})
ovc_add_test(sky_fraction LABELS gpu slow LIBS ${GPU})
ovc_add_test(frame_gpu LABELS gpu fast LIBS ${GPU})
ovc_add_test(sky_state LABELS gpu fast LIBS ${GPU})
ovc_add_test(shaders LABELS gpu fast LIBS ${GPU})
ovc_add_test(math_gpu LABELS gpu fast LIBS ${GPU})
ovc_add_test(noise LABELS gpu slow LIBS ${GPU})
ovc_add_test(ray_sphere LABELS gpu fast LIBS ${GPU} overcast_geo)
# Mesa's version overrides make llvmpipe offer only old contexts, so creation must refuse
# them; the test sets them itself before it makes a context.
ovc_add_test(old_context LABELS gpu fast LIBS ${GPU})

# The include graph of module/src (tools/include_graph.c): fails on a cycle between units or
# subsystems, an unresolved include, or an include of a file outside the library.
add_executable(include_graph tools/include_graph.c)
target_compile_definitions(include_graph PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(include_graph PRIVATE overcast_warnings)
add_test(NAME include_graph COMMAND include_graph ${PROJECT_SOURCE_DIR})
set_tests_properties(include_graph PROPERTIES LABELS "unit;fast" TIMEOUT 60)

# Every number of gl/interface.h written once (tests/interface_once.cmake).
add_test(NAME interface_once COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/interface_once.cmake)
set_tests_properties(interface_once PROPERTIES LABELS "unit;fast" TIMEOUT 60)

if(OVERCAST_BUILD_DEMO)
  add_test(NAME demo_headless
    COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:overcast-demo>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tmp/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_headless.cmake)
  set_tests_properties(demo_headless PROPERTIES LABELS "gpu;slow" ENVIRONMENT "${OVC_TEST_ENV}")
endif()

# Installs into a scratch prefix, then builds tests/host against it with CMake and with
# pkg-config, and runs both builds (they create a sky on an EGL context and count memory); and
# checks that the installed library holds no tool or test code (nm).
set(OVC_HOST_FLAGS "")
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(OVC_HOST_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install_host
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_host -DCONFIG=$<CONFIG>
          -DC_COMPILER=${CMAKE_C_COMPILER} -DHOST_FLAGS=${OVC_HOST_FLAGS}
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DNM=${CMAKE_NM}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_host.cmake)
set_tests_properties(install_host PROPERTIES LABELS "install;fast" ENVIRONMENT "${OVC_TEST_ENV}")

# The benchmark's quick run: CSV, chart and the stability suite (README "Ground truth").
add_test(NAME bench_quick COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:overcast-bench>
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-quick -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick.cmake)
set_tests_properties(bench_quick PROPERTIES LABELS "gpu;slow" ENVIRONMENT "${OVC_TEST_ENV}")
add_test(NAME bench_slabs COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:overcast-bench>
         -DREFERENCE=${PROJECT_SOURCE_DIR}/bench/results/slabs.csv
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-slabs -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_slabs.cmake)
set_tests_properties(bench_slabs PROPERTIES LABELS "gpu" ENVIRONMENT "${OVC_TEST_ENV}")
