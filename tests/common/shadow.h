/* shadow.h: a shadow model of part of the GL 1.4 state, written from the
 * specification apart from the library, that the random tests
 * (test_stress, fuzz_replay, fuzz_gl) check the library against after
 * every call they make.
 *
 * It checks two invariants and aborts (a crash, for libFuzzer) when one
 * breaks:
 *   - after every call, glGetError returns one of the GL errors;
 *   - the queries return what the last valid setter set: after a
 *     modelled setter that raised no error the getter returns the
 *     model's value, after one that raised an error the value is
 *     unchanged, and the error raised is one the specification allows
 *     for the arguments (a bad enum, a value out of its range, a call
 *     between glBegin and glEnd, a stack at its limit).
 *
 * The modelled setters are seen by linking the test with
 * -Wl,--wrap=NAME for each (tests/CMakeLists.txt, shadow_wraps): the
 * wrapper notes the arguments, makes the real call and checks it, so the
 * harness calls GL as before. The model follows glBegin/glEnd,
 * glNewList/glEndList (GL_COMPILE records without executing),
 * glPushAttrib/glPopAttrib (a stack of its own) and the OSMesa contexts
 * (one model each). What it cannot follow exactly (a list's replay,
 * colour material, a NaN) it learns from the library's getters at the
 * next check, after checking the value is in its valid range.
 *
 * With SHADOW_TRACE set, each modelled setter's error and the attribute
 * stack's pushes and pops go to stderr. */
#ifndef IL_TEST_SHADOW_H
#define IL_TEST_SHADOW_H

/* After each call the harness makes (name: the call, for the message):
 * the error flag, and a share of the model compared. Does nothing
 * unless the current context was created through a wrapped call. */
void shadow_after_call(const char *name);

/* how many calls were checked */
long shadow_checked(void);

#endif
