# The command table (docs/design.md): the entry points, the GetProcAddress
# tables, the display lists' ops, recorders and replay, and a stub for
# every registry function ilumina does not implement, generated from
# gl.xml, glx.xml and the tables in entry/ into the build tree.
set(ILUMINA_GENERATED ${CMAKE_BINARY_DIR}/generated)
set(gen ${ILUMINA_GENERATED}/entry)
set(ILUMINA_ENTRIES ${gen}/entries.h PARENT_SCOPE)
set(ILUMINA_UNIMPLEMENTED ${gen}/unimplemented.txt PARENT_SCOPE)
set(tables ${CMAKE_CURRENT_SOURCE_DIR}/entry/commands.txt ${CMAKE_CURRENT_SOURCE_DIR}/entry/platform.txt
           ${CMAKE_CURRENT_SOURCE_DIR}/entry/abi.txt)
set(outputs ${gen}/commands.h ${gen}/commands.c ${gen}/entries.h ${gen}/glx_entries.h
            ${gen}/osmesa_entries.h ${gen}/stubs_gl.c ${gen}/stubs_glx.c ${gen}/unimplemented.txt)
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/gen_commands.py ${ILUMINA_GL_XML}
          ${ILUMINA_GLX_XML} ${tables} ${gen}
  DEPENDS ${CMAKE_SOURCE_DIR}/tools/gen_commands.py ${tables} ${ILUMINA_GL_XML} ${ILUMINA_GLX_XML}
  COMMENT "Generating the GL command table"
  VERBATIM)
add_custom_target(ilumina_commands DEPENDS ${outputs})

# The library is built once as an object library; every shared library and
# the white-box tests take the same objects.
add_library(ilumina_objs OBJECT
  ${gen}/commands.c
  ${gen}/stubs_gl.c
  entry/unimplemented.c
  core/math.c
  state/error.c
  core/threads.c
  core/simd.c
  explain/explain.c
  explain/report.c
  state/defaults.c
  state/derive.c
  state/names.c
  state/debug.c
  vertex/transform.c
  vertex/light.c
  vertex/light_sse2.c
  vertex/light_avx2.c
  vertex/light_neon.c
  vertex/batch.c
  vertex/pipeline.c
  vertex/texgen.c
  vertex/validate.c
  raster/framebuffer.c
  raster/fragment.c
  raster/triangle.c
  raster/span_avx2.c
  raster/line.c
  raster/texture.c
  api/enable.c
  api/current.c
  api/light.c
  api/matrix.c
  api/viewport.c
  api/begin.c
  api/rasterpos.c
  api/get.c
  api/attrib.c
  api/clear.c
  api/drawbuffer.c
  api/fbo.c
  api/blit.c
  api/fragops.c
  api/accum.c
  api/fog.c
  api/vertex.c
  api/rasterstate.c
  api/readpixels.c
  api/feedback.c
  api/arrays.c
  api/buffer.c
  api/lists.c
  api/pixels.c
  api/eval.c
  api/query.c
  api/pixelformat.c
  api/texture_object.c
  api/texture_image.c
  api/texture_param.c
  api/texenv.c
  api/debug.c
  entry/procs.c
  platform/glcontext.c
  platform/osmesa.c
)
# The AVX2 kernels' files alone are compiled for AVX2 (and not for FMA, whose
# contraction would change results); it runs only where the processor has it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(vertex/light_avx2.c raster/span_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
endif()
add_dependencies(ilumina_objs ilumina_commands)
target_include_directories(ilumina_objs PUBLIC
  ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src ${ILUMINA_GENERATED} ${ILUMINA_OSMESA_INCLUDE})
target_compile_definitions(ilumina_objs PUBLIC GL_GLEXT_PROTOTYPES)
# Only the GL and OSMesa entry points (declared GLAPI, i.e. default
# visibility, by the system headers) and ilumina_* leave the library.
set_target_properties(ilumina_objs PROPERTIES C_VISIBILITY_PRESET hidden)
find_package(Threads REQUIRED)

# One library, under every name a program or loader opens: libOSMesa.so.8
# and, with Xlib, libGL.so.1, libGLX.so.0 and libOpenGL.so.0 (the names
# glvnd-linked programs, freeglut, GLU and PyOpenGL load), each also
# unversioned. They are all symlinks to one file, which glibc's loader
# maps once, however many of the names a process opens: one set of
# contexts and one current context per thread.
if(X11_FOUND AND X11_Xext_FOUND)
  set(ILUMINA_HAVE_GLX ON)
  set(ILUMINA_HAVE_GLX ON PARENT_SCOPE)
  set(names libOSMesa.so.8 libOSMesa.so libGL.so.1 libGL.so libGLX.so.0 libGLX.so libOpenGL.so.0 libOpenGL.so)
else()
  message(STATUS "libX11/libXext not found: no GLX, and only the libOSMesa names (apt-get install libx11-dev libxext-dev)")
  set(names libOSMesa.so.8 libOSMesa.so)
endif()
set(ILUMINA_LIBRARY_NAMES ${names} PARENT_SCOPE)

add_library(ilumina SHARED $<TARGET_OBJECTS:ilumina_objs>)
target_include_directories(ilumina PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${ILUMINA_OSMESA_INCLUDE}>)
target_compile_definitions(ilumina INTERFACE GL_GLEXT_PROTOTYPES)
target_link_libraries(ilumina PRIVATE Threads::Threads)
set_target_properties(ilumina PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 C_VISIBILITY_PRESET hidden)
# Every reference inside the library to one of its own functions binds to
# the library's definition, not to whatever definition of the name the
# process's lookup finds first. GetProcAddress's tables take the entry
# points' addresses, and a tracer such as apitrace, preloaded, defines
# every GL and GLX name itself and forwards to what the real library's
# GetProcAddress returns: that must be ilumina's function, or the tracer
# calls itself (tests/unit/test_own_procs.c).
target_link_options(ilumina PRIVATE -Wl,-Bsymbolic-functions)
if(ILUMINA_HAVE_GLX)
  # GLX over Xlib (platform/glx.c) and the GLX functions' stubs
  target_sources(ilumina PRIVATE platform/glx.c ${gen}/stubs_glx.c)
  target_include_directories(ilumina PRIVATE
    ${CMAKE_SOURCE_DIR}/src ${ILUMINA_GENERATED} ${X11_INCLUDE_DIR})
  target_compile_definitions(ilumina PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(ilumina PRIVATE ${X11_LIBRARIES} ${X11_Xext_LIB})
endif()
set(links "")
foreach(name ${names})
  list(APPEND links COMMAND ${CMAKE_COMMAND} -E create_symlink libilumina.so.0
       ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${name})
endforeach()
add_custom_command(TARGET ilumina POST_BUILD ${links} VERBATIM)

# Installed, the library and the libOSMesa names go into LIBDIR (they
# replace no system library); every name, libOSMesa's too, into
# LIBDIR/ilumina, which ilumina-run puts first on the library path, so that
# the system's libGL stays what other programs load.
install(TARGETS ilumina LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(CODE "
  set(dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}\")
  file(MAKE_DIRECTORY \${dir}/ilumina)
  foreach(name ${names})
    execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink ../libilumina.so.0 \${dir}/ilumina/\${name})
  endforeach()
  execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libilumina.so.0 \${dir}/libOSMesa.so.8)
  execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libOSMesa.so.8 \${dir}/libOSMesa.so)")

if(ILUMINA_HAVE_GLX)
  # ilumina-run, relative to where it lies: bin/ -> lib/ in the build tree,
  # bin/ -> lib/ilumina/ when installed
  file(RELATIVE_PATH ILUMINA_RUN_LIBDIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
  # and ilumina-explain (Python), which runs a program the same way
  foreach(script ilumina-run ilumina-explain)
    configure_file(${script}.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${script} @ONLY
                   FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                   WORLD_READ WORLD_EXECUTE)
  endforeach()
  file(RELATIVE_PATH ILUMINA_RUN_LIBDIR /p/${CMAKE_INSTALL_BINDIR} /p/${CMAKE_INSTALL_LIBDIR}/ilumina)
  configure_file(ilumina-run.in ${CMAKE_BINARY_DIR}/install/ilumina-run @ONLY)
  install(PROGRAMS ${CMAKE_BINARY_DIR}/install/ilumina-run DESTINATION ${CMAKE_INSTALL_BINDIR})
  configure_file(ilumina-explain.in ${CMAKE_BINARY_DIR}/install/ilumina-explain @ONLY)
  install(PROGRAMS ${CMAKE_BINARY_DIR}/install/ilumina-explain DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# A static archive of the same objects for white-box tests.
add_library(ilumina_static STATIC $<TARGET_OBJECTS:ilumina_objs>)
target_include_directories(ilumina_static PUBLIC
  ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src ${ILUMINA_GENERATED} ${ILUMINA_OSMESA_INCLUDE})
target_compile_definitions(ilumina_static PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(ilumina_static PUBLIC Threads::Threads)

install(FILES ${CMAKE_SOURCE_DIR}/include/ilumina/ilumina.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ilumina)
install(FILES ${CMAKE_SOURCE_DIR}/compat/GL/osmesa.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ilumina/compat/GL)
# The .pc file finds its prefix from where it is installed, so --prefix works.
file(RELATIVE_PATH ILUMINA_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${CMAKE_SOURCE_DIR}/cmake/ilumina.pc.in ${CMAKE_BINARY_DIR}/ilumina.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/ilumina.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
