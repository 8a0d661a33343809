/* threads.c: see threads.h. */
#define _POSIX_C_SOURCE 200809L
#include "core/threads.h"

#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

static struct {
    pthread_once_t once;
    int count;                   /* threads a job runs on, the caller included */
    double parallel_pixels;
    pthread_mutex_t busy;        /* held by the thread that runs a job */
    pthread_mutex_t lock;        /* guards what follows */
    pthread_cond_t start, done;
    unsigned long generation;    /* one more per job */
    int running;                 /* workers still on the current job */
    int async;                   /* the job runs on the workers alone (threads_start) */
    int started;                 /* a threads_start job awaits its threads_finish, */
    pthread_t starter;           /* from this thread */
    void (*fn)(void *, int, int);
    void *arg;
} pool = { .once = PTHREAD_ONCE_INIT, .busy = PTHREAD_MUTEX_INITIALIZER, .lock = PTHREAD_MUTEX_INITIALIZER,
           .start = PTHREAD_COND_INITIALIZER, .done = PTHREAD_COND_INITIALIZER };

/* A thread about to wait for a job, or for the others to finish one,
 * first spins for a while (about a millisecond): draws follow each other
 * closely, and on a virtual machine waking a sleeping thread costs
 * hundreds of microseconds (its virtual processor is halted). generation
 * and running are written under the lock and read atomically. */
#define SPINS 8000

static void relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    __asm__ __volatile__("yield");
#endif
}

static void spin_while_generation(unsigned long seen)
{
    for (int i = 0; i < SPINS && __atomic_load_n(&pool.generation, __ATOMIC_ACQUIRE) == seen; i++)
        relax();
}

static void spin_while_running(void)
{
    for (int i = 0; i < SPINS && __atomic_load_n(&pool.running, __ATOMIC_ACQUIRE) > 0; i++)
        relax();
}

static void *worker(void *p)
{
    int index = (int)(long)p;
    unsigned long seen = 0;
    pthread_mutex_lock(&pool.lock);
    for (;;) {
        if (__atomic_load_n(&pool.generation, __ATOMIC_ACQUIRE) == seen) {
            pthread_mutex_unlock(&pool.lock);
            spin_while_generation(seen);
            pthread_mutex_lock(&pool.lock);
        }
        while (__atomic_load_n(&pool.generation, __ATOMIC_ACQUIRE) == seen)
            pthread_cond_wait(&pool.start, &pool.lock);
        seen = pool.generation;
        void (*fn)(void *, int, int) = pool.fn;
        void *arg = pool.arg;
        int async = pool.async;
        pthread_mutex_unlock(&pool.lock);
        if (async)
            fn(arg, index - 1, pool.count - 1);
        else
            fn(arg, index, pool.count);
        pthread_mutex_lock(&pool.lock);
        if (__atomic_sub_fetch(&pool.running, 1, __ATOMIC_RELEASE) == 0)
            pthread_cond_broadcast(&pool.done); /* the job's owner, and a fork, may wait */
    }
    return NULL;
}

/* A child of fork() has only the thread that forked: it works alone (a
 * job waiting for the parent's workers would wait forever). */
static void child_after_fork(void)
{
    pthread_mutex_t fresh = PTHREAD_MUTEX_INITIALIZER;
    pthread_cond_t fresh_cond = PTHREAD_COND_INITIALIZER;
    pool.busy = fresh;
    pool.lock = fresh;
    pool.start = fresh_cond;
    pool.done = fresh_cond;
    pool.running = 0;
    pool.count = 1;
    /* the job the forking thread started was drawn (before_fork): its
     * threads_finish, still to come, unlocks busy */
    if (pool.started && pthread_equal(pool.starter, pthread_self()))
        pthread_mutex_lock(&pool.busy);
}

/* The parent lets a job started by threads_start finish before it forks,
 * so that the child's copy of memory has all of it. */
static void before_fork(void)
{
    pthread_mutex_lock(&pool.lock);
    while (__atomic_load_n(&pool.running, __ATOMIC_ACQUIRE) > 0)
        pthread_cond_wait(&pool.done, &pool.lock);
    pthread_mutex_unlock(&pool.lock);
}

static void pool_init(void)
{
    pthread_atfork(before_fork, NULL, child_after_fork);
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    const char *env = getenv("ILUMINA_THREADS");
    if (env && *env) {
        char *end;
        long v = strtol(env, &end, 10);
        if (*end == '\0' && v >= 1)
            n = v;
    }
    if (n < 1) n = 1;
    if (n > IL_MAX_THREADS) n = IL_MAX_THREADS;
    pool.parallel_pixels = 32768.0;
    const char *pp = getenv("ILUMINA_PARALLEL_PIXELS");
    if (pp && *pp) {
        char *end;
        double v = strtod(pp, &end);
        if (*end == '\0' && v >= 0.0)
            pool.parallel_pixels = v;
    }
    pool.count = 1;
    for (long i = 1; i < n; i++) {
        pthread_t t;
        pthread_attr_t attr;
        pthread_attr_init(&attr);
        pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
        int ok = pthread_create(&t, &attr, worker, (void *)i) == 0;
        pthread_attr_destroy(&attr);
        if (!ok)
            break; /* fewer threads: the split still covers all work */
        pool.count++;
    }
}

int threads_count(void)
{
    pthread_once(&pool.once, pool_init);
    return pool.count;
}

double threads_parallel_pixels(void)
{
    pthread_once(&pool.once, pool_init);
    return pool.parallel_pixels;
}

/* Hand fn to the workers (the pool is busy, held by the caller). */
static void launch(void (*fn)(void *, int, int), void *arg, int async)
{
    pthread_mutex_lock(&pool.lock);
    pool.fn = fn;
    pool.arg = arg;
    pool.async = async;
    __atomic_store_n(&pool.running, pool.count - 1, __ATOMIC_RELAXED);
    __atomic_add_fetch(&pool.generation, 1, __ATOMIC_RELEASE);
    pthread_cond_broadcast(&pool.start);
    pthread_mutex_unlock(&pool.lock);
}

int threads_run(void (*fn)(void *arg, int index, int count), void *arg)
{
    if (threads_count() == 1) {
        fn(arg, 0, 1);
        return 1;
    }
    if (pthread_mutex_trylock(&pool.busy) != 0)
        return 0;
    launch(fn, arg, 0);
    fn(arg, 0, pool.count);
    threads_finish();
    return 1;
}

int threads_start(void (*fn)(void *arg, int index, int count), void *arg)
{
    if (threads_count() == 1 || pthread_mutex_trylock(&pool.busy) != 0)
        return 0;
    pool.started = 1;
    pool.starter = pthread_self();
    launch(fn, arg, 1);
    return 1;
}

void threads_finish(void)
{
    pool.started = 0;
    spin_while_running();
    pthread_mutex_lock(&pool.lock);
    while (__atomic_load_n(&pool.running, __ATOMIC_ACQUIRE) > 0)
        pthread_cond_wait(&pool.done, &pool.lock);
    pthread_mutex_unlock(&pool.lock);
    pthread_mutex_unlock(&pool.busy);
}

size_t memory_budget(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || size <= 0)
        return (size_t)1 << 34;
    return (size_t)pages / 4 * (size_t)size;
}
