/* threads.h: the worker pool that rasterizes in parallel.
 *
 * One pool per process, made on first use: as many threads as cores
 * (ILUMINA_THREADS overrides, 1 to 16), the calling thread being one of
 * them. threads_run hands a job to all of them at once and returns when
 * every one has finished it. Jobs split their work by a fixed rule (the
 * rasterizer: rows), never by who is faster, so the result does not
 * depend on the number of threads. A pool busy with another context's job
 * makes threads_run return 0: the caller then does the work alone. After
 * fork() the child does every job alone. */
#ifndef IL_CORE_THREADS_H
#define IL_CORE_THREADS_H

#include <stddef.h>

/* The most threads the pool has (ILUMINA_THREADS above it is this). */
#define IL_MAX_THREADS 16

/* The number of threads a job runs on (>= 1). */
/* A quarter of the machine's memory (2^34 bytes where it cannot be
 * told): the most one allocation made from a caller's sizes may take, so
 * that a huge request is GL_OUT_OF_MEMORY rather than pages the system
 * promised and cannot give (a vertex batch, a glCopyPixels image). */
size_t memory_budget(void);
int threads_count(void);

/* Below how much work (pixels of bounding boxes) the rasterizer does not
 * wake the pool: 32768, or ILUMINA_PARALLEL_PIXELS (0: always; the tests
 * use it to run the parallel path on small images). */
double threads_parallel_pixels(void);

/* Run fn(arg, index, count) for index 0 .. count-1 at once, index 0 on the
 * calling thread; 1 when done, 0 (nothing run) if the pool is busy. */
int threads_run(void (*fn)(void *arg, int index, int count), void *arg);

/* Start fn(arg, index, count) on the pool's other threads alone, index 0
 * .. count-1 over them, and return at once: the caller goes on with other
 * work, then calls threads_finish (it must, before any other job). 1 if
 * started; 0 (nothing started) if the pool has no other thread or is
 * busy. A fork waits for the job first. */
int threads_start(void (*fn)(void *arg, int index, int count), void *arg);
void threads_finish(void);

#endif
