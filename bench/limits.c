/* limits.c: this machine's limits, for reading the benchmark's numbers
 * against (docs/performance.md): memory bandwidth on every core, and the
 * double-precision throughput of the operations the lighting kernels use,
 * per core, at the SIMD width of the AVX2 kernel (four doubles) and
 * without FMA, as ilumina is built.
 *
 *   limits            prints one line per measurement
 *
 * Each figure is the best of several runs: the machine's limit, not its
 * typical load. */
#define _POSIX_C_SOURCE 200809L
#include <immintrin.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

enum { BYTES = 256 << 20, REPS = 4 };
static unsigned char *buf;
static int nthreads;
static volatile double sink;

struct part { int index, write; double sum; };

static void *bandwidth(void *p)
{
    struct part *pt = p;
    size_t n = BYTES / (size_t)nthreads, s = n * (size_t)pt->index;
    for (int r = 0; r < REPS; r++) {
        if (pt->write) {
            memset(buf + s, r, n);
        } else {
            const double *d = (const double *)(void *)(buf + s);
            double a = 0, b = 0, c = 0, e = 0;
            for (size_t i = 0; i + 4 <= n / 8; i += 4) { a += d[i]; b += d[i + 1]; c += d[i + 2]; e += d[i + 3]; }
            pt->sum += a + b + c + e;
        }
    }
    return NULL;
}

static double gbs(int write)
{
    double best = 0;
    for (int trial = 0; trial < 3; trial++) {
        pthread_t t[64];
        struct part parts[64];
        double t0 = now();
        for (int i = 0; i < nthreads; i++) {
            parts[i] = (struct part){ i, write, 0 };
            pthread_create(&t[i], NULL, bandwidth, &parts[i]);
        }
        for (int i = 0; i < nthreads; i++) {
            pthread_join(t[i], NULL);
            sink += parts[i].sum;
        }
        double r = (double)BYTES * REPS / (now() - t0) / 1e9;
        best = r > best ? r : best;
    }
    return best;
}

/* operations per second of one kind on one core: eight independent chains
 * of four-lane operations */
__attribute__((target("avx"))) static double ops(int kind)
{
    double best = 0;
    const long iters = 4000000;
    for (int trial = 0; trial < 3; trial++) {
        __m256d x[8], y = _mm256_set1_pd(1.0000001), z = _mm256_set1_pd(0.9999999);
        for (int k = 0; k < 8; k++) x[k] = _mm256_set1_pd(1.0 + k * 0.001);
        double t0 = now();
        for (long i = 0; i < iters; i++)
            for (int k = 0; k < 8; k++) {
                if (kind == 0) x[k] = _mm256_mul_pd(_mm256_add_pd(x[k], z), y);
                else if (kind == 1) x[k] = _mm256_div_pd(x[k], y);
                else x[k] = _mm256_sqrt_pd(x[k]);
            }
        double dt = now() - t0;
        double s = 0, t[4];
        for (int k = 0; k < 8; k++) {
            _mm256_storeu_pd(t, x[k]);
            s += t[0];
        }
        sink += s;
        double per_s = (double)iters * 8 * 4 * (kind == 0 ? 2 : 1) / dt;
        best = per_s > best ? per_s : best;
    }
    return best;
}

int main(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    nthreads = n < 1 ? 1 : n > 64 ? 64 : (int)n;
    buf = malloc(BYTES);
    if (!buf)
        return 1;
    memset(buf, 1, BYTES);
    printf("cores %d\n", nthreads);
    printf("write_GB/s %.1f\n", gbs(1));
    printf("read_GB/s %.1f\n", gbs(0));
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx")) {
        printf("add+mul_GFLOP/s_per_core %.2f\n", ops(0) / 1e9);
        printf("div_G/s_per_core %.2f\n", ops(1) / 1e9);
        printf("sqrt_G/s_per_core %.2f\n", ops(2) / 1e9);
    }
    free(buf);
    return 0;
}
