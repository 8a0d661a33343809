/* replay.c: runs the fuzz interpreter (fuzz.h) without libFuzzer, in any
 * build (the ASan+UBSan tree makes it a check):
 *
 *   fuzz_replay PATH...           every input file, or every file in each directory
 *   fuzz_replay --random N SEED   N pseudo-random inputs from SEED
 *   fuzz_replay --entries         the entry points the interpreter calls
 *
 * With FUZZ_TRACE set, each call's name and result go to stderr.
 *
 * After every call the shadow model (tests/common/shadow.h) checks the
 * error flag and the state it models, and aborts on a broken invariant.
 *
 * Prints how many inputs and calls ran; a crash, a broken invariant, a
 * sanitizer report or a leak fails it. */
#include "fuzz.h"
#include "../common/shadow.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static long inputs, calls;
static struct fz_options options;

/* each call, and the resident memory when it has grown by 64 MB */
static void trace(void *data, const char *name, long long result)
{
    static long peak;
    long pages = 0, resident = 0;
    FILE *fp = fopen("/proc/self/statm", "r");
    if (fp) {
        if (fscanf(fp, "%ld %ld", &pages, &resident) != 2)
            resident = 0;
        fclose(fp);
    }
    (void)data;
    shadow_after_call(name);
    fprintf(stderr, "%s -> %lld", name, result);
    if (resident * 4096 > peak + (64 << 20)) {
        peak = resident * 4096;
        fprintf(stderr, "  [resident %ld MB]", peak >> 20);
    }
    fprintf(stderr, "\n");
}

static void check(void *data, const char *name, long long result)
{
    (void)data;
    (void)result;
    shadow_after_call(name);
}

static int run_file(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        perror(path);
        return 1;
    }
    uint8_t *data = NULL;
    size_t n = 0, cap = 0, got;
    do {
        if (n == cap) {
            cap = cap ? 2 * cap : 4096;
            uint8_t *grown = realloc(data, cap);
            if (!grown) { free(data); fclose(fp); return 1; }
            data = grown;
        }
        got = fread(data + n, 1, cap - n, fp);
        n += got;
    } while (got > 0);
    fclose(fp);
    calls += fz_run(data, n, &options);
    inputs++;
    free(data);
    return 0;
}

static int compare(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int run_path(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        perror(path);
        return 1;
    }
    if (!S_ISDIR(st.st_mode))
        return run_file(path);
    DIR *d = opendir(path);
    if (!d)
        return 1;
    char **names = NULL;
    size_t n = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (e->d_name[0] == '.')
            continue;
        char **grown = realloc(names, (n + 1) * sizeof *names);
        if (!grown)
            break;
        names = grown;
        size_t len = strlen(path) + strlen(e->d_name) + 2;
        names[n] = malloc(len);
        snprintf(names[n++], len, "%s/%s", path, e->d_name);
    }
    closedir(d);
    qsort(names, n, sizeof *names, compare); /* the same order everywhere */
    int status = 0;
    for (size_t i = 0; i < n; i++) {
        status |= run_file(names[i]);
        free(names[i]);
    }
    free(names);
    return status;
}

int main(int argc, char **argv)
{
    int status = 0;
    options.after = getenv("FUZZ_TRACE") ? trace : check;
    if (argc == 2 && strcmp(argv[1], "--entries") == 0) {
        for (int i = 0; i < fz_entry_count(); i++) printf("%s\n", fz_entry_name(i));
        return 0;
    }
    if (argc == 4 && strcmp(argv[1], "--random") == 0) {
        long count = atol(argv[2]);
        uint64_t s = strtoull(argv[3], NULL, 10) * 0x9e3779b97f4a7c15ull + 1;
        static uint8_t data[8192];
        for (long i = 0; i < count; i++) {
            size_t n = 64 + (size_t)(s >> 40) % (sizeof data - 64);
            for (size_t j = 0; j < n; j++) {
                s ^= s << 13; s ^= s >> 7; s ^= s << 17;
                data[j] = (uint8_t)(s >> 24);
            }
            calls += fz_run(data, n, &options);
            inputs++;
        }
    } else {
        for (int i = 1; i < argc; i++) status |= run_path(argv[i]);
    }
    printf("fuzz_replay: %ld inputs, %ld calls of %d entry points, %ld checked against the shadow model: %s\n", inputs,
           calls, fz_entry_count(), shadow_checked(), status ? "FAILED" : "1 passed, 0 failed");
    return status;
}
