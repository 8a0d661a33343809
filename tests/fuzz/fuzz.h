/* fuzz.h: the interpreter that turns bytes into GL and OSMesa calls
 * (calls.c), shared by the libFuzzer target (fuzz_gl.c), the corpus
 * replayer (replay.c) and the differential run against Mesa
 * (diff_calls.c).
 *
 * Each input is a whole session: a context is created and made current,
 * then every two bytes choose an entry point (any GL entry point ilumina
 * exports, or an OSMesa call) and the bytes after them its arguments,
 * drawn from values that break implementations: bad enums, negative and
 * huge sizes, NaN and infinities, NULL, arrays exactly as short as the
 * call allows. At the end every context is destroyed and everything the
 * harness allocated is freed, so that a leak is the library's.
 *
 * The harness never hands the library memory smaller than what a correct
 * implementation may read or write: pointers are heap blocks of exactly
 * the size the call's other arguments (and the pixel-store state it has
 * set) give, freed as soon as the call returns, so that AddressSanitizer
 * sees any access beyond them, or after them. Arguments that would ask a
 * correct implementation for unbounded work or memory (draw counts,
 * evaluator grids, image sizes below the limits, list calls recorded into
 * lists) are bounded; those past a limit are passed as they are, with
 * a small block, since a correct implementation rejects them unread. */
#ifndef IL_FUZZ_H
#define IL_FUZZ_H

#include <stddef.h>
#include <stdint.h>

struct fz_options {
    /* only what a careful program passes: no NULL where data is read or
     * written, no client-array pointer a draw could not use (the
     * differential run: Mesa would crash) */
    int safe;
    /* called after each call, with its name and result (0 for void) */
    void (*after)(void *data, const char *name, long long result);
    void *data;
    int max_calls;     /* 0: 4000 */
};

/* Runs one input; returns the number of calls made. */
int fz_run(const uint8_t *input, size_t size, const struct fz_options *options);

/* The number of entry points the interpreter can call, and the name of one. */
int fz_entry_count(void);
const char *fz_entry_name(int i);

#endif
