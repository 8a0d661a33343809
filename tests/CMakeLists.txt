# A sanitized library inside an unsanitized program (python, glxgears)
# needs the sanitizer runtimes loaded first.
if(ILUMINA_SANITIZE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(ILUMINA_SANITIZER_PRELOAD "${asan}:${ubsan}")
endif()

add_executable(test_oracle oracle/test_oracle.c oracle/oracle.c)
target_link_libraries(test_oracle PRIVATE ilumina_static m)
add_test(NAME oracle COMMAND test_oracle 20000)
add_executable(test_compiler_rounding unit/test_compiler_rounding.c)
add_test(NAME compiler_rounding COMMAND test_compiler_rounding)
foreach(t defaults errors attrib osmesa lighting raster feedback lists paths pixels eval queries drawbuffer fragops texture stress fork threads limits departures explain debug buffers)
  add_executable(test_${t} unit/test_${t}.c)
  target_link_libraries(test_${t} PRIVATE ilumina m)
  add_test(NAME ${t} COMMAND test_${t})
endforeach()
# OSMesa's GL_UNSIGNED_SHORT and GL_FLOAT buffers (MuJoCo's); built against
# Mesa too below (osmesa_types_mesa), each checking the same exact values
add_executable(test_osmesa_types diff/osmesa_types.c)
target_link_libraries(test_osmesa_types PRIVATE ilumina m)
add_test(NAME osmesa_types COMMAND test_osmesa_types)
add_test(NAME osmesa_types_threads COMMAND sh -c "p=$<TARGET_FILE:test_osmesa_types> && a=$(ILUMINA_THREADS=1 ILUMINA_SIMD=scalar $p --hash) && b=$(ILUMINA_THREADS=3 ILUMINA_PARALLEL_PIXELS=0 $p --hash) && c=$(ILUMINA_THREADS=5 ILUMINA_PARALLEL_PIXELS=0 ILUMINA_SIMD=avx2 $p --hash) && echo $a $b $c && [ $a = $b ] && [ $a = $c ]")
# The shadow model (tests/common/shadow.h) sees the setters it models
# through the linker: each is wrapped in the random tests' programs.
set(shadow_wrapped glClearColor glDepthFunc glDepthMask glCullFace glFrontFace glShadeModel glLineWidth glPointSize
    glMatrixMode glAlphaFunc glStencilFunc glEnable glDisable glLightf glLighti glLightfv glLightiv glMaterialf
    glMateriali glMaterialfv glMaterialiv glPushAttrib glPopAttrib glBegin glEnd glNewList glEndList glCallList
    glCallLists OSMesaCreateContext OSMesaCreateContextExt OSMesaCreateContextAttribs OSMesaDestroyContext)
list(TRANSFORM shadow_wrapped PREPEND "LINKER:--wrap=" OUTPUT_VARIABLE shadow_wraps)
# test_buffers asks for a store no allocator gives (GL_OUT_OF_MEMORY)
set_tests_properties(buffers PROPERTIES ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1")
target_sources(test_stress PRIVATE common/shadow.c)
target_link_options(test_stress PRIVATE ${shadow_wraps})
# The fuzz interpreter (tests/fuzz/fuzz.h): bytes to calls of every entry
# point, its table generated from the command table's entries.h (generated from
# src/entry/commands.txt) and the GL headers.
# fuzz_corpus replays the regression corpus and fuzz_random a fixed set of
# random sessions in every tree; the libFuzzer target is built in the
# clang tree (-DILUMINA_FUZZ=ON, tools/test.sh), whose fuzz test fuzzes
# for ILUMINA_FUZZ_SECONDS.
# Mesa's libOSMesa, for the differential tests (and the fuzz table's
# knowledge of what it exports)
if(ILUMINA_MESA_TESTS)
  find_library(ILUMINA_MESA_OSMESA NAMES libOSMesa.so.8 OSMesa
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib64 /usr/lib NO_DEFAULT_PATH)
endif()
find_package(Python3 COMPONENTS Interpreter)
find_file(ILUMINA_GLEXT_H GL/glext.h PATHS ${ILUMINA_SYSTEM_GL_INCLUDE} NO_DEFAULT_PATH)
if(Python3_FOUND AND ILUMINA_GLEXT_H)
  set(fuzz_gen ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/gen_calls.py)
  set(gl_h ${ILUMINA_SYSTEM_GL_INCLUDE}/GL/gl.h)
  set(fuzz_mesa)
  if(ILUMINA_MESA_OSMESA)
    set(fuzz_mesa --mesa ${ILUMINA_MESA_OSMESA})
  endif()
  add_custom_command(OUTPUT calls_gen.inc
                     COMMAND ${Python3_EXECUTABLE} ${fuzz_gen} ${fuzz_mesa} ${ILUMINA_ENTRIES} ${gl_h}
                             ${ILUMINA_GLEXT_H} > calls_gen.inc
                     DEPENDS ${fuzz_gen} ${ILUMINA_ENTRIES})
  add_custom_command(OUTPUT enums_gen.inc
                     COMMAND ${Python3_EXECUTABLE} ${fuzz_gen} --enums ${gl_h} ${ILUMINA_GLEXT_H} > enums_gen.inc
                     DEPENDS ${fuzz_gen})
  add_library(fuzz_calls STATIC fuzz/calls.c ${CMAKE_CURRENT_BINARY_DIR}/calls_gen.inc
                                ${CMAKE_CURRENT_BINARY_DIR}/enums_gen.inc)
  target_include_directories(fuzz_calls PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${ILUMINA_OSMESA_INCLUDE})
  target_link_libraries(fuzz_calls PUBLIC ilumina m)
  add_dependencies(fuzz_calls ilumina_commands) # calls_gen.inc reads entries.h
  add_executable(fuzz_replay fuzz/replay.c common/shadow.c)
  target_link_libraries(fuzz_replay PRIVATE fuzz_calls)
  target_link_options(fuzz_replay PRIVATE ${shadow_wraps})
  add_test(NAME fuzz_corpus COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  add_test(NAME fuzz_random COMMAND fuzz_replay --random 2000 1)
  if(ILUMINA_FUZZ)
    add_executable(fuzz_gl fuzz/fuzz_gl.c common/shadow.c)
    target_link_libraries(fuzz_gl PRIVATE fuzz_calls)
    target_link_options(fuzz_gl PRIVATE -fsanitize=fuzzer ${shadow_wraps})
    set(ILUMINA_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz test fuzzes")
    add_test(NAME fuzz COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.sh $<TARGET_FILE:fuzz_gl>
                               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus ${ILUMINA_FUZZ_SECONDS})
  endif()
endif()
# Occlusion queries: exact counts at every thread count and SIMD level
add_executable(test_occlusion unit/test_occlusion.c)
target_link_libraries(test_occlusion PRIVATE ilumina m)
add_executable(simd_level unit/simd_level.c)
target_link_libraries(simd_level PRIVATE ilumina)
add_test(NAME occlusion COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_occlusion.sh
         $<TARGET_FILE:test_occlusion> $<TARGET_FILE:simd_level>)
add_executable(test_math unit/test_math.c)
target_link_libraries(test_math PRIVATE ilumina_static m)
add_test(NAME math COMMAND test_math)
add_executable(test_simd unit/test_simd.c)
target_link_libraries(test_simd PRIVATE ilumina_static m)
add_test(NAME simd COMMAND test_simd)
add_executable(test_sampler unit/test_sampler.c)
target_link_libraries(test_sampler PRIVATE ilumina_static m)
add_test(NAME sampler COMMAND test_sampler)
add_executable(test_names unit/test_names.c)
target_link_libraries(test_names PRIVATE ilumina_static m)
add_test(NAME names COMMAND test_names)
# The NEON kernel, cross-compiled and run under qemu where both are present
# (tools/test.sh installs them); once, in the unsanitized tree.
find_program(ILUMINA_AARCH64_CC aarch64-linux-gnu-gcc)
find_program(ILUMINA_QEMU_AARCH64 qemu-aarch64)
if(ILUMINA_AARCH64_CC AND ILUMINA_QEMU_AARCH64 AND NOT ILUMINA_SANITIZE
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME simd_neon COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_neon.sh ${CMAKE_SOURCE_DIR}
           ${ILUMINA_AARCH64_CC} ${ILUMINA_QEMU_AARCH64})
endif()
# The layers point down (docs/design.md): no include under src/, and no
# reference between the library's objects, reaches up.
add_test(NAME layers COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_layers.sh ${CMAKE_SOURCE_DIR}/src
         "$<TARGET_OBJECTS:ilumina_objs>")
set(gen ${CMAKE_BINARY_DIR}/generated/entry)
# every name of the library is one instance (src/CMakeLists.txt)
add_executable(test_one_library unit/test_one_library.c)
target_link_libraries(test_one_library PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME one_library COMMAND test_one_library ${CMAKE_BINARY_DIR}/lib ${ILUMINA_LIBRARY_NAMES})
add_test(NAME exports COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_exports.sh
         $<TARGET_FILE:ilumina> ${gen} $<$<BOOL:${ILUMINA_HAVE_GLX}>:glx>)
# GetProcAddress returns the library's own functions even where another
# object (a tracer) defines the same names
add_executable(test_own_procs unit/test_own_procs.c)
target_include_directories(test_own_procs PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(test_own_procs PRIVATE $<$<BOOL:${ILUMINA_HAVE_GLX}>:HAVE_GLX>)
set_target_properties(test_own_procs PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(test_own_procs ilumina)
target_link_libraries(test_own_procs PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME own_procs COMMAND test_own_procs $<TARGET_FILE:ilumina>)
# No GL entry point is called through the PLT from inside the library (a
# list's replay calls the commands' hidden functions).
add_test(NAME no_plt COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_no_plt.sh
         $<TARGET_FILE:ilumina> ${ILUMINA_ENTRIES})

# Differential tests against Mesa's libOSMesa: the same probe source built
# twice, outputs compared by compare.c with the documented differences.
if(ILUMINA_MESA_TESTS)
  if(NOT ILUMINA_MESA_OSMESA OR NOT ILUMINA_SYSTEM_OSMESA_INCLUDE)
    if(ILUMINA_REQUIRE_MESA)
      message(FATAL_ERROR "Mesa's libOSMesa not found: apt-get install libosmesa6-dev")
    endif()
    message(WARNING "Mesa's libOSMesa not found: the differential tests are not built")
  else()
    add_executable(probe_ilumina diff/probe.c)
    target_link_libraries(probe_ilumina PRIVATE ilumina m)
    add_executable(probe_mesa diff/probe.c)
    target_include_directories(probe_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
    target_link_libraries(probe_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
    add_executable(diff_compare diff/compare.c)
    target_link_libraries(diff_compare PRIVATE m)
    add_test(NAME mesa_differential
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diff/run.sh
                     $<TARGET_FILE:probe_ilumina> $<TARGET_FILE:probe_mesa>
                     $<TARGET_FILE:diff_compare> ${CMAKE_CURRENT_SOURCE_DIR}/diff/known-differences.txt)
    # llvmpipe's own allocations are not ilumina's to answer for
    set_tests_properties(mesa_differential PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  endif()
endif()

# Drop-in use: an unmodified program linked against Mesa's libOSMesa runs on
# ilumina through LD_LIBRARY_PATH, and prints exactly what the ilumina-linked
# build of the same source prints.
if(TARGET probe_mesa)
  add_test(NAME dropin_osmesa
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diff/dropin.sh ${CMAKE_BINARY_DIR}/lib
                   $<TARGET_FILE:probe_ilumina> $<TARGET_FILE:probe_mesa>)
endif()

# PyOpenGL with PYOPENGL_PLATFORM=osmesa, in two versions: Debian's
# python3-opengl with the system's python3, and PyPI's, pinned in
# python/requirements-pyopengl4.txt, from .venv-pyopengl4, a virtual
# environment that does not see Debian's (tools/test.sh makes it). Each test
# is told the version it must import. A flavour is NAME|PYTHON|VERSION. They
# run through ilumina-run, which PyOpenGL 4 needs (src/ilumina-run.in says
# why); the lesson_page test runs Debian's with LD_LIBRARY_PATH alone.
find_program(ILUMINA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(ILUMINA_DEBIAN_PYOPENGL_VERSION 3.1.6 CACHE STRING "The PyOpenGL version of Debian's python3-opengl")
set(pyopengl4_requirements ${CMAKE_CURRENT_SOURCE_DIR}/python/requirements-pyopengl4.txt)
file(STRINGS ${pyopengl4_requirements} pyopengl4_pin REGEX "^PyOpenGL==")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${pyopengl4_requirements})
string(REPLACE "PyOpenGL==" "" ILUMINA_PYOPENGL4_VERSION "${pyopengl4_pin}")
set(pyopengl_flavours
    "pyopengl|${ILUMINA_SYSTEM_PYTHON}|${ILUMINA_DEBIAN_PYOPENGL_VERSION}"
    "pyopengl4|${CMAKE_SOURCE_DIR}/.venv-pyopengl4/bin/python|${ILUMINA_PYOPENGL4_VERSION}")
if(ILUMINA_SYSTEM_PYTHON)
  set(pyenv "PYOPENGL_PLATFORM=osmesa")
  if(ILUMINA_HAVE_GLX)
    set(pylaunch ${CMAKE_BINARY_DIR}/bin/ilumina-run)
  else() # built without GLX there is no ilumina-run: what it would set
    set(pylaunch env LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib)
  endif()
  if(ILUMINA_SANITIZE)
    # python's own allocations are not ours to leak-check
    list(APPEND pyenv "LD_PRELOAD=${ILUMINA_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  foreach(flavour ${pyopengl_flavours})
    string(REPLACE "|" ";" flavour "${flavour}")
    list(GET flavour 0 name)
    list(GET flavour 1 python)
    list(GET flavour 2 version)
    add_test(NAME ${name}_osmesa
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python/need.sh ${python}
                     ${pylaunch} ${python} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pyopengl_osmesa.py
                     --pyopengl ${version} --libdir ${CMAKE_BINARY_DIR}/lib)
    set_tests_properties(${name}_osmesa PROPERTIES ENVIRONMENT "${pyenv}")
    if(NOT ILUMINA_REQUIRE_MESA)
      set_tests_properties(${name}_osmesa PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
endif()

# The interactive lesson, end to end: Playwright drives Debian's chromium
# (tools/test.sh installs both). Strict builds must run it.
if(ILUMINA_SYSTEM_PYTHON)
  add_test(NAME lesson_page COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lesson/run.sh ${CMAKE_BINARY_DIR}/lib)
  if(NOT ILUMINA_REQUIRE_MESA)
    set_tests_properties(lesson_page PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  if(ILUMINA_SANITIZE) # the server (python) loads the sanitized library; the browser must not
    set_tests_properties(lesson_page PROPERTIES ENVIRONMENT
      "LESSON_SERVER_PRELOAD=${ILUMINA_SANITIZER_PRELOAD};ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()

# The main example checks every colour against its hand formula.
add_test(NAME lesson COMMAND lesson)

# cmake --install, then build the example against the installed tree.
find_program(ILUMINA_PKG_CONFIG pkg-config)
if(ILUMINA_PKG_CONFIG)
  add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_install.sh
           ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${ILUMINA_LIBRARY_NAMES})
  set(extra "")
  if(ILUMINA_SANITIZE)
    set(extra "-fsanitize=address,undefined")
  endif()
  set_tests_properties(install PROPERTIES ENVIRONMENT "EXTRA_LDFLAGS=${extra}")
endif()

# Images against Mesa llvmpipe: the same scenes built twice, compared with
# the bounds of issue 3 (coverage identical on >= 99.75% of pixels, colours
# within +-1 on >= 99%).
if(TARGET probe_mesa)
  add_executable(scenes_ilumina diff/scenes.c)
  target_link_libraries(scenes_ilumina PRIVATE ilumina m)
  add_executable(scenes_mesa diff/scenes.c)
  target_include_directories(scenes_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(scenes_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_executable(scenecmp diff/scenecmp.c)
  add_test(NAME mesa_images
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diff/images.sh $<TARGET_FILE:scenes_ilumina>
                   $<TARGET_FILE:scenes_mesa> $<TARGET_FILE:scenecmp>
                   ${CMAKE_CURRENT_SOURCE_DIR}/diff/known-differences.txt)
  set_tests_properties(mesa_images PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # linear fog on a floor the near plane clips (docs/mesa-differences.md):
  # each build checks its own side, the spec's for ilumina, the measured
  # departure for Mesa
  add_executable(fog_clip_ilumina diff/fog_clip.c)
  target_link_libraries(fog_clip_ilumina PRIVATE ilumina m)
  add_executable(fog_clip_mesa diff/fog_clip.c)
  target_compile_definitions(fog_clip_mesa PRIVATE FOG_CLIP_MESA)
  target_include_directories(fog_clip_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(fog_clip_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_executable(osmesa_types_mesa diff/osmesa_types.c)
  target_compile_definitions(osmesa_types_mesa PRIVATE TYPES_MESA)
  target_include_directories(osmesa_types_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(osmesa_types_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_test(NAME osmesa_types_mesa COMMAND osmesa_types_mesa)
  set_tests_properties(osmesa_types_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  add_test(NAME fog_clip COMMAND fog_clip_ilumina)
  add_test(NAME fog_clip_mesa COMMAND fog_clip_mesa)
  set_tests_properties(fog_clip_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # sRGB textures: the same checks on Mesa, within its float table's 1/255
  add_executable(srgb_mesa unit/test_srgb.c)
  target_include_directories(srgb_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(srgb_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_test(NAME srgb_mesa COMMAND srgb_mesa 1)
  set_tests_properties(srgb_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # glClipControl: the same checks on Mesa (which runs it at once in a list)
  add_executable(clip_control_mesa unit/test_clip_control.c)
  target_include_directories(clip_control_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(clip_control_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_test(NAME clip_control_mesa COMMAND clip_control_mesa mesa)
  set_tests_properties(clip_control_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # textures of any size: the same checks on Mesa, within llvmpipe's 8-bit filter weights
  add_executable(npot_mesa unit/test_npot.c)
  target_include_directories(npot_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(npot_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_test(NAME npot_mesa COMMAND npot_mesa mesa)
  set_tests_properties(npot_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  add_executable(packed_ds_mesa unit/test_packed_ds.c)
  target_include_directories(packed_ds_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(packed_ds_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  target_compile_definitions(packed_ds_mesa PRIVATE PDS_MESA)
  add_test(NAME packed_ds_mesa COMMAND packed_ds_mesa)
  set_tests_properties(packed_ds_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  add_executable(fbo_mesa unit/test_fbo.c)
  target_include_directories(fbo_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(fbo_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  target_compile_definitions(fbo_mesa PRIVATE FBO_MESA)
  add_test(NAME fbo_mesa COMMAND fbo_mesa mesa)
  set_tests_properties(fbo_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  add_executable(arbfbo_mesa unit/test_arbfbo.c)
  target_include_directories(arbfbo_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(arbfbo_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_test(NAME arbfbo_mesa COMMAND arbfbo_mesa mesa)
  set_tests_properties(arbfbo_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  add_executable(multisample_mesa unit/test_multisample.c)
  target_include_directories(multisample_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(multisample_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  target_compile_definitions(multisample_mesa PRIVATE MS_MESA)
  add_test(NAME multisample_mesa COMMAND multisample_mesa)
  set_tests_properties(multisample_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # glBlitFramebuffer: the same blits on llvmpipe, held to the same oracle
  add_executable(blit_mesa unit/test_blit.c)
  target_include_directories(blit_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(blit_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  target_compile_definitions(blit_mesa PRIVATE BLIT_MESA)
  add_test(NAME blit_mesa COMMAND blit_mesa mesa)
  set_tests_properties(blit_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # lit scenes drawn 4x multisampled and resolved, on both, held to the scenes' bounds
  add_executable(ms_scenes_ilumina diff/ms_scenes.c)
  target_link_libraries(ms_scenes_ilumina PRIVATE ilumina m)
  add_executable(ms_scenes_mesa diff/ms_scenes.c)
  target_include_directories(ms_scenes_mesa PRIVATE ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(ms_scenes_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  add_test(NAME multisample_images
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diff/images.sh $<TARGET_FILE:ms_scenes_ilumina>
                   $<TARGET_FILE:ms_scenes_mesa> $<TARGET_FILE:scenecmp>
                   ${CMAKE_CURRENT_SOURCE_DIR}/diff/known-differences.txt)
  set_tests_properties(multisample_images PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
  # the same scenes, byte for byte, at every thread count and SIMD level
  add_test(NAME determinism COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diff/determinism.sh
           $<TARGET_FILE:scenes_ilumina> $<TARGET_FILE:simd_level>)
endif()

# The gallery renders, and its contact sheet is the one in docs/, pixel for
# pixel: the output is deterministic (and docs/ is current).
if(TARGET gallery)
  add_executable(pngcmp unit/pngcmp.c)
  target_link_libraries(pngcmp PRIVATE PNG::PNG)
  add_test(NAME gallery COMMAND sh -c "d=$(mktemp -d) && $<TARGET_FILE:gallery> $d > /dev/null && $<TARGET_FILE:pngcmp> $d/contact-sheet.png ${CMAKE_SOURCE_DIR}/docs/gallery.png && cmp $d/captions.md ${CMAKE_SOURCE_DIR}/docs/gallery-captions.md; r=$?; rm -rf $d; exit $r")
endif()

# GLX (libGL.so.1) under a private Xvfb: tests/glx/xvfb.sh starts one.
if(ILUMINA_HAVE_GLX)
  add_executable(test_procs glx/test_procs.c)
  target_link_libraries(test_procs PRIVATE ${CMAKE_DL_LIBS})
  add_test(NAME exports_gl COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/test_exports_gl.sh
           $<TARGET_FILE:ilumina> ${gen} $<TARGET_FILE:test_procs>)
  # every symbol of the libraries ilumina stands in for (issue 19)
  add_test(NAME abi COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_abi.sh
           $<TARGET_FILE:ilumina> $<$<BOOL:${ILUMINA_REQUIRE_MESA}>:require>)
  find_program(ILUMINA_XVFB Xvfb)
  if(NOT ILUMINA_XVFB AND ILUMINA_REQUIRE_MESA)
    message(FATAL_ERROR "Xvfb not found: apt-get install xvfb")
  endif()
  if(ILUMINA_XVFB)
    add_executable(test_glx glx/test_glx.c)
    target_link_libraries(test_glx PRIVATE ilumina ${X11_LIBRARIES} m)
    target_include_directories(test_glx PRIVATE ${CMAKE_SOURCE_DIR}/include)
    add_test(NAME glx COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh $<TARGET_FILE:test_glx>)
    # the same without MIT-SHM: XPutImage, as over a network
    add_test(NAME glx_xputimage COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh $<TARGET_FILE:test_glx>)
    add_executable(test_glx_threads glx/test_glx_threads.c)
    target_link_libraries(test_glx_threads PRIVATE ilumina ${X11_LIBRARIES} m)
    add_test(NAME glx_threads COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh $<TARGET_FILE:test_glx_threads>)
    set_tests_properties(glx_xputimage PROPERTIES ENVIRONMENT "ILUMINA_NO_SHM=1")
    # a server without GLX: glXCreateContextAttribsARB's X errors then carry
    # ilumina's own codes (src/platform/glx.c, glx_error)
    add_test(NAME glx_no_server_glx COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh $<TARGET_FILE:test_glx>)
    set_tests_properties(glx_no_server_glx PROPERTIES ENVIRONMENT "XVFB_ARGS=-extension GLX")
    # GL_VERSION, GL_EXTENSIONS and GLX's extension strings promise only
    # implemented commands, read from the registry itself
    add_test(NAME advertised COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh ${Python3_EXECUTABLE}
             ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_advertised.py $<TARGET_FILE:ilumina> ${ILUMINA_GL_XML}
             ${ILUMINA_GLX_XML})
    if(ILUMINA_SANITIZE)
      set_tests_properties(advertised PROPERTIES ENVIRONMENT
        "LD_PRELOAD=${ILUMINA_SANITIZER_PRELOAD};ASAN_OPTIONS=detect_leaks=0")
    endif()

    # Unmodified programs linked against Debian's libGL, run with ilumina-run.
    find_program(ILUMINA_GLXGEARS glxgears PATHS /usr/bin NO_DEFAULT_PATH)
    if(ILUMINA_GLXGEARS)
      add_executable(grab_gears glx/grab_gears.c)
      target_link_libraries(grab_gears PRIVATE ${X11_LIBRARIES})
      add_test(NAME glxgears COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh
               sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/glxgears.sh ${CMAKE_BINARY_DIR}/bin/ilumina-run
               $<TARGET_FILE:grab_gears>)
      set_tests_properties(glxgears PROPERTIES
        ENVIRONMENT "ILUMINA_PRELOAD=${ILUMINA_SANITIZER_PRELOAD};ASAN_OPTIONS=detect_leaks=0")
    elseif(ILUMINA_REQUIRE_MESA)
      message(FATAL_ERROR "glxgears not found: apt-get install mesa-utils")
    endif()
    # piglit's GL 1.x tests of issue 5, ilumina and Mesa side by side
    set(ILUMINA_PIGLIT_BIN /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/piglit/bin)
    if(EXISTS ${ILUMINA_PIGLIT_BIN}/two-sided-lighting)
      add_test(NAME piglit COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh
               sh ${CMAKE_CURRENT_SOURCE_DIR}/piglit/run.sh ${CMAKE_BINARY_DIR}/bin/ilumina-run)
      # a test's time on ilumina: the unoptimized sanitizer tree is ten
      # times slower (gl-1.0-blend-func: 22 s here, 220 s there)
      if(ILUMINA_SANITIZE)
        set(piglit_timeout 600)
      else()
        set(piglit_timeout 120)
      endif()
      set_tests_properties(piglit PROPERTIES ENVIRONMENT
        "PIGLIT_BIN=${ILUMINA_PIGLIT_BIN};PIGLIT_TIMEOUT=${piglit_timeout};ILUMINA_PRELOAD=${ILUMINA_SANITIZER_PRELOAD};ASAN_OPTIONS=detect_leaks=0")
    elseif(ILUMINA_REQUIRE_MESA)
      message(FATAL_ERROR "piglit not found: apt-get install piglit")
    endif()

    # PyOpenGL's default (GLX) platform, with a freeglut window, through
    # ilumina-run, in both versions
    if(ILUMINA_SYSTEM_PYTHON)
      foreach(flavour ${pyopengl_flavours})
        string(REPLACE "|" ";" flavour "${flavour}")
        list(GET flavour 0 name)
        list(GET flavour 1 python)
        list(GET flavour 2 version)
        add_test(NAME ${name}_glx COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python/need.sh ${python}
                 sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh
                 env LD_PRELOAD=${ILUMINA_SANITIZER_PRELOAD} ${CMAKE_BINARY_DIR}/bin/ilumina-run
                 ${python} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pyopengl_glx.py
                 --pyopengl ${version} --libdir ${CMAKE_BINARY_DIR}/lib)
        set_tests_properties(${name}_glx PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
        if(NOT ILUMINA_REQUIRE_MESA)
          set_tests_properties(${name}_glx PROPERTIES SKIP_RETURN_CODE 77)
        endif()
      endforeach()
      # ilumina-explain's JSON, on the gallery, the lesson and glxgears
      if(TARGET gallery)
        add_test(NAME explain_cli COMMAND ${ILUMINA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_explain_cli.py
                 ${CMAKE_BINARY_DIR}/bin/ilumina-explain $<TARGET_FILE:gallery> $<TARGET_FILE:lesson>
                 ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh)
        set(explain_env "ASAN_OPTIONS=detect_leaks=0")
        if(ILUMINA_SANITIZE) # glxgears is not built with the sanitizers ilumina's libGL needs
          list(APPEND explain_env "LD_PRELOAD=${ILUMINA_SANITIZER_PRELOAD}")
        endif()
        set_tests_properties(explain_cli PROPERTIES ENVIRONMENT "${explain_env}")
      endif()
    endif()
    find_library(ILUMINA_SYSTEM_GLUT glut PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} NO_DEFAULT_PATH)
    find_library(ILUMINA_SYSTEM_LIBGL GL PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} NO_DEFAULT_PATH)
    find_path(ILUMINA_GLUT_INCLUDE GL/freeglut.h)
    if(ILUMINA_SYSTEM_GLUT AND ILUMINA_SYSTEM_LIBGL AND ILUMINA_GLUT_INCLUDE AND TARGET scenecmp)
      # built against Debian's libGL, not ilumina: ilumina-run swaps it in
      add_executable(glut_scenes glx/glut_scenes.c)
      target_link_libraries(glut_scenes PRIVATE ${ILUMINA_SYSTEM_GLUT} ${ILUMINA_SYSTEM_LIBGL} ${X11_LIBRARIES})
      add_test(NAME glut_vs_mesa COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb.sh
               sh ${CMAKE_CURRENT_SOURCE_DIR}/glx/glut.sh ${CMAKE_BINARY_DIR}/bin/ilumina-run
               $<TARGET_FILE:glut_scenes> $<TARGET_FILE:scenecmp> ${CMAKE_CURRENT_SOURCE_DIR}/diff/known-differences.txt)
      set_tests_properties(glut_vs_mesa PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    elseif(ILUMINA_REQUIRE_MESA)
      message(FATAL_ERROR "freeglut not found: apt-get install freeglut3-dev")
    endif()
  endif()
endif()

# The differential run (issue 8): the same careful random sessions on
# ilumina and on Mesa's libOSMesa, compared call by call.
if(TARGET fuzz_calls AND ILUMINA_MESA_OSMESA)
  add_executable(diff_calls_ilumina fuzz/diff_calls.c)
  target_link_libraries(diff_calls_ilumina PRIVATE fuzz_calls)
  add_executable(diff_calls_mesa fuzz/diff_calls.c fuzz/calls.c ${CMAKE_CURRENT_BINARY_DIR}/calls_gen.inc
                                 ${CMAKE_CURRENT_BINARY_DIR}/enums_gen.inc)
  target_compile_definitions(diff_calls_mesa PRIVATE FZ_MESA)
  add_dependencies(diff_calls_mesa ilumina_commands)
  target_include_directories(diff_calls_mesa PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${ILUMINA_SYSTEM_OSMESA_INCLUDE})
  target_link_libraries(diff_calls_mesa PRIVATE ${ILUMINA_MESA_OSMESA} m)
  # 1000 sessions; 300 in the sanitizer trees, where it is there for the
  # memory checks (three times slower, beside piglit)
  if(ILUMINA_SANITIZE)
    set(diff_sessions 300)
  else()
    set(diff_sessions 1000)
  endif()
  add_test(NAME mesa_calls
           COMMAND sh -c "d=$(mktemp -d) && $<TARGET_FILE:diff_calls_ilumina> ${diff_sessions} 1 > $d/il && $<TARGET_FILE:diff_calls_mesa> ${diff_sessions} 1 > $d/mesa && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/diff_compare.py $d/il $d/mesa ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/known-differences.txt; r=$?; rm -rf $d; exit $r")
  # llvmpipe's own allocations are not ilumina's to answer for
  set_tests_properties(mesa_calls PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;LP_NUM_THREADS=1")
endif()

# What the programs of tests/programs found, asserted on ilumina alone
# Framebuffer objects (issue 20): the window's bytes, at several thread counts
# EXT_packed_depth_stencil (built against Mesa too: packed_ds_mesa)
add_executable(test_packed_ds unit/test_packed_ds.c)
target_link_libraries(test_packed_ds PRIVATE ilumina m)
foreach(n 1 3 5)
  add_test(NAME packed_ds_threads${n} COMMAND test_packed_ds)
  set_tests_properties(packed_ds_threads${n} PROPERTIES ENVIRONMENT "ILUMINA_THREADS=${n}")
endforeach()
add_executable(test_fbo unit/test_fbo.c)
target_link_libraries(test_fbo PRIVATE ilumina m)
foreach(n 1 2 3 5)
  add_test(NAME fbo_threads${n} COMMAND test_fbo)
  set_tests_properties(fbo_threads${n} PROPERTIES ENVIRONMENT "ILUMINA_THREADS=${n}")
endforeach()
# ARB_framebuffer_object's own rules beyond EXT's
add_executable(test_arbfbo unit/test_arbfbo.c)
target_link_libraries(test_arbfbo PRIVATE ilumina m)
add_test(NAME arbfbo COMMAND test_arbfbo)
# Multisampling (issue 20): state, errors, coverage, resolves, at several thread counts
add_executable(test_multisample unit/test_multisample.c)
target_link_libraries(test_multisample PRIVATE ilumina m)
foreach(n 1 2 3 5)
  add_test(NAME multisample_threads${n} COMMAND test_multisample)
  set_tests_properties(multisample_threads${n} PROPERTIES ENVIRONMENT "ILUMINA_THREADS=${n}")
endforeach()
# glBlitFramebuffer against the test's own oracle, at two thread counts
add_executable(test_blit unit/test_blit.c)
target_link_libraries(test_blit PRIVATE ilumina m)
foreach(n 1 3)
  add_test(NAME blit_threads${n} COMMAND test_blit)
  set_tests_properties(blit_threads${n} PROPERTIES ENVIRONMENT "ILUMINA_THREADS=${n}")
endforeach()
add_executable(test_clip_control unit/test_clip_control.c)
target_link_libraries(test_clip_control PRIVATE ilumina m)
add_test(NAME clip_control COMMAND test_clip_control)
add_executable(test_npot unit/test_npot.c)
target_link_libraries(test_npot PRIVATE ilumina m)
add_test(NAME npot COMMAND test_npot)
add_executable(test_srgb unit/test_srgb.c)
target_link_libraries(test_srgb PRIVATE ilumina m)
add_test(NAME srgb COMMAND test_srgb)
add_executable(test_clear_round unit/test_clear_round.c)
target_link_libraries(test_clear_round PRIVATE ilumina m)
add_test(NAME clear_round COMMAND test_clear_round)

# Unmodified GLX programs from Debian's archive (issue 19), each run on
# ilumina and on Mesa under its own Xvfb by tests/programs/run.py; one test
# a row of tests/programs/programs.txt. A known failure on ilumina exits 77
# and shows as skipped. Not in the sanitizer trees: those programs are not
# built with the runtimes a sanitized libGL needs.
if(ILUMINA_HAVE_GLX AND ILUMINA_XVFB AND NOT ILUMINA_SANITIZE)
  set(programs_list ${CMAKE_CURRENT_SOURCE_DIR}/programs/programs.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${programs_list})
  file(STRINGS ${programs_list} program_rows REGEX "^[A-Za-z0-9]")
  foreach(row IN LISTS program_rows)
    string(REGEX REPLACE " *\\|.*" "" program ${row})
    add_test(NAME program_${program}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/programs/run.py
                     --lib ${CMAKE_BINARY_DIR}/lib --out ${CMAKE_BINARY_DIR}/programs ${program})
    set_tests_properties(program_${program} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  endforeach()
endif()

# MuJoCo and dm_control from PyPI (issue 20, "Acceptance: MuJoCo"), from
# .venv-mujoco (tools/test.sh makes it from python/requirements-mujoco.txt):
# each test renders with MuJoCo's own Python renderers on ilumina and on
# Mesa's llvmpipe, each side in its own process, and compares coverage
# (segmentation), colour and depth with issue 6's bounds
# (tests/mujoco/run.py). A test listed in tests/mujoco/known-failures.txt
# exits 77 while it fails (skipped) and fails once it passes. The
# mujoco_selftest_* tests draw on Mesa alone, one side perturbed, and pass
# when exactly the checks that should fail do.
if(Python3_FOUND)
  set(mujoco_python ${CMAKE_SOURCE_DIR}/.venv-mujoco/bin/python)
  set(mujoco_run sh ${CMAKE_CURRENT_SOURCE_DIR}/python/need.sh ${mujoco_python} ${mujoco_python}
      ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/run.py --python ${mujoco_python} --lib ${CMAKE_BINARY_DIR}/lib
      --out ${CMAKE_BINARY_DIR}/mujoco)
  set(mujoco_env "ASAN_OPTIONS=detect_leaks=0")
  if(ILUMINA_SANITIZE) # python is not built with the runtimes the sanitized library needs
    list(APPEND mujoco_env "LD_PRELOAD=${ILUMINA_SANITIZER_PRELOAD}")
  endif()
  if(ILUMINA_REQUIRE_MESA) # an absent .venv-mujoco fails a strict build
    list(APPEND mujoco_env "NEED_STRICT=1")
  endif()
  set(mujoco_tests)
  # each model at MuJoCo's default 4x offscreen multisampling, and without
  # (_nomsaa: offsamples 0, no multisampled renderbuffers or resolve)
  foreach(model shadows reflect fog mesh skin text npot)
    add_test(NAME mujoco_${model} COMMAND ${mujoco_run} --name mujoco_${model} --samples 4 ${model})
    add_test(NAME mujoco_${model}_nomsaa COMMAND ${mujoco_run} --name mujoco_${model}_nomsaa --samples 0 ${model})
    list(APPEND mujoco_tests mujoco_${model} mujoco_${model}_nomsaa)
  endforeach()
  add_test(NAME dm_control COMMAND ${mujoco_run} --name dm_control --dm-control --size 84x84
           cartpole_swingup walker_walk)
  add_test(NAME dm_control_nomsaa COMMAND ${mujoco_run} --name dm_control_nomsaa --dm-control --size 84x84
           --samples 0 cartpole_swingup walker_walk)
  list(APPEND mujoco_tests dm_control dm_control_nomsaa)
  foreach(t shadow:colour znear:depth camera:colour,depth,segmentation samples0:colour)
    string(REGEX REPLACE ":.*" "" perturb ${t})
    add_test(NAME mujoco_selftest_${perturb} COMMAND ${mujoco_run} --name mujoco_selftest_${perturb} --self-test ${t} shadows)
    list(APPEND mujoco_tests mujoco_selftest_${perturb})
  endforeach()
  if(ILUMINA_HAVE_GLX AND ILUMINA_XVFB)
    add_test(NAME mujoco_glx COMMAND ${mujoco_run} --name mujoco_glx --gl glx shadows reflect)
    add_test(NAME dm_control_glx COMMAND ${mujoco_run} --name dm_control_glx --gl glx --dm-control
             --size 84x84 cartpole_swingup)
    list(APPEND mujoco_tests mujoco_glx dm_control_glx)
  endif()
  set_tests_properties(${mujoco_tests} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${mujoco_env}")
endif()
