# The command table (docs/design.md): the entry points, the GetProcAddress
# table and the display lists' ops, recorders and replay, generated from
# gl.xml and commands.txt into the build tree.
set(ILUMINA_GENERATED ${CMAKE_BINARY_DIR}/generated)
set(ILUMINA_ENTRIES ${ILUMINA_GENERATED}/entry/entries.h PARENT_SCOPE)
add_custom_command(
  OUTPUT ${ILUMINA_GENERATED}/entry/commands.h ${ILUMINA_GENERATED}/entry/commands.c
         ${ILUMINA_GENERATED}/entry/entries.h
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/gen_commands.py ${ILUMINA_GL_XML}
          ${CMAKE_CURRENT_SOURCE_DIR}/entry/commands.txt ${ILUMINA_GENERATED}/entry
  DEPENDS ${CMAKE_SOURCE_DIR}/tools/gen_commands.py ${CMAKE_CURRENT_SOURCE_DIR}/entry/commands.txt
          ${ILUMINA_GL_XML}
  COMMENT "Generating the GL command table"
  VERBATIM)
add_custom_target(ilumina_commands DEPENDS ${ILUMINA_GENERATED}/entry/commands.h
                  ${ILUMINA_GENERATED}/entry/commands.c ${ILUMINA_GENERATED}/entry/entries.h)

# The library is built once as an object library; every shared library and
# the white-box tests take the same objects.
add_library(ilumina_objs OBJECT
  ${ILUMINA_GENERATED}/entry/commands.c
  core/math.c
  state/error.c
  core/threads.c
  core/simd.c
  explain/explain.c
  explain/report.c
  state/defaults.c
  state/derive.c
  state/names.c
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
  api/fragops.c
  api/accum.c
  api/fog.c
  api/vertex.c
  api/rasterstate.c
  api/readpixels.c
  api/feedback.c
  api/arrays.c
  api/lists.c
  api/pixels.c
  api/eval.c
  api/pixelformat.c
  api/texture_object.c
  api/texture_image.c
  api/texture_param.c
  api/texenv.c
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

add_library(ilumina SHARED $<TARGET_OBJECTS:ilumina_objs>)
target_include_directories(ilumina PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${ILUMINA_OSMESA_INCLUDE}>)
target_compile_definitions(ilumina INTERFACE GL_GLEXT_PROTOTYPES)
target_link_libraries(ilumina PRIVATE Threads::Threads)
set_target_properties(ilumina PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# Drop-in names: an unmodified OSMesa program (NEEDED libOSMesa.so.8) or
# PyOpenGL's osmesa platform finds ilumina through LD_LIBRARY_PATH=<build>/lib.
add_custom_command(TARGET ilumina POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink libilumina.so.0 ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libOSMesa.so.8
  COMMAND ${CMAKE_COMMAND} -E create_symlink libOSMesa.so.8 ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libOSMesa.so
  VERBATIM)

# libGL.so.1: the same objects plus GLX over Xlib (platform/glx.c). It is
# also every name a glvnd-linked program or library may load (libGLX.so.0,
# libOpenGL.so.0), so that freeglut, GLU and PyOpenGL bind to ilumina too.
if(X11_FOUND AND X11_Xext_FOUND)
  add_library(ilumina_gl SHARED $<TARGET_OBJECTS:ilumina_objs> platform/glx.c)
  target_include_directories(ilumina_gl PRIVATE
    ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src ${ILUMINA_GENERATED} ${ILUMINA_OSMESA_INCLUDE}
    ${X11_INCLUDE_DIR})
  target_compile_definitions(ilumina_gl PRIVATE GL_GLEXT_PROTOTYPES)
  set_target_properties(ilumina_gl PROPERTIES OUTPUT_NAME GL VERSION 1.7.0 SOVERSION 1
                        C_VISIBILITY_PRESET hidden)
  target_link_libraries(ilumina_gl PRIVATE ${X11_LIBRARIES} ${X11_Xext_LIB} Threads::Threads)
  add_custom_command(TARGET ilumina_gl POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink libGL.so.1 ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libGLX.so.0
    COMMAND ${CMAKE_COMMAND} -E create_symlink libGL.so.1 ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libOpenGL.so.0
    VERBATIM)
  install(TARGETS ilumina_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ilumina)
  install(CODE "
    set(dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/ilumina\")
    execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libGL.so.1 \${dir}/libGLX.so.0)
    execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libGL.so.1 \${dir}/libOpenGL.so.0)")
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
  set(ILUMINA_HAVE_GLX ON PARENT_SCOPE)
else()
  message(STATUS "libX11/libXext not found: no libGL.so.1 (apt-get install libx11-dev libxext-dev)")
endif()

# A static archive of the same objects for white-box tests.
add_library(ilumina_static STATIC $<TARGET_OBJECTS:ilumina_objs>)
target_include_directories(ilumina_static PUBLIC
  ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src ${ILUMINA_GENERATED} ${ILUMINA_OSMESA_INCLUDE})
target_compile_definitions(ilumina_static PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(ilumina_static PUBLIC Threads::Threads)

install(TARGETS ilumina LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The drop-in names, made at install time so that --prefix and DESTDIR apply.
install(CODE "
  set(dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}\")
  execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libilumina.so.0 \${dir}/libOSMesa.so.8)
  execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libOSMesa.so.8 \${dir}/libOSMesa.so)")
install(FILES ${CMAKE_SOURCE_DIR}/include/ilumina/ilumina.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ilumina)
install(FILES ${CMAKE_SOURCE_DIR}/compat/GL/osmesa.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ilumina/compat/GL)
# The .pc file finds its prefix from where it is installed, so --prefix works.
file(RELATIVE_PATH ILUMINA_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${CMAKE_SOURCE_DIR}/cmake/ilumina.pc.in ${CMAKE_BINARY_DIR}/ilumina.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/ilumina.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
