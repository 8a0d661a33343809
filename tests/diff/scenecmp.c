/* scenecmp.c: compare the scenes ilumina and Mesa rendered.
 *
 * Usage: scenecmp ILUMINA_DIR MESA_DIR KNOWN-DIFFERENCES.txt
 *
 * For every NAME.rgba in ILUMINA_DIR: coverage (a pixel differs from the
 * background) must be identical on >= 99.75% of pixels, and every channel
 * within +-1 on >= 99% of pixels: how closely llvmpipe and softpipe agree
 * with each other. Texturing scenes (tex_*) are held to issue 6's bound
 * instead, every channel within +-8 on >= 99.5% of pixels: llvmpipe and
 * softpipe differ by up to 6 steps where mipmap levels blend. A scene listed in the known-differences file (lines
 * "scene:NAME  reason") is reported but not held to the bounds. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 120

static int load(const char *dir, const char *name, unsigned char *px)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    size_t n = fread(px, 1, W * H * 4, f);
    fclose(f);
    return n == W * H * 4;
}

static int documented(const char *known, const char *scene, char *reason, size_t len)
{
    FILE *f = fopen(known, "r");
    if (!f) return 0;
    char line[1024], key[300];
    snprintf(key, sizeof key, "scene:%s", scene);
    int found = 0;
    while (!found && fgets(line, sizeof line, f)) {
        size_t k = strlen(key);
        if (strncmp(line, key, k) == 0 && (line[k] == ' ' || line[k] == '\t')) {
            snprintf(reason, len, "%s", line + k);
            reason[strcspn(reason, "\n")] = 0;
            found = 1;
        }
    }
    fclose(f);
    return found;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

int main(int argc, char **argv)
{
    if (argc != 4) { fprintf(stderr, "usage: scenecmp ilumina_dir mesa_dir known.txt\n"); return 2; }
    DIR *d = opendir(argv[1]);
    if (!d) { perror(argv[1]); return 2; }
    char *names[256];
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)) && count < 256) {
        size_t l = strlen(e->d_name);
        if (l > 5 && strcmp(e->d_name + l - 5, ".rgba") == 0) names[count++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, (size_t)count, sizeof names[0], by_name);
    static unsigned char a[W * H * 4], b[W * H * 4];
    static const unsigned char bg[4] = { 0, 0, 51, 255 };
    int passed = 0, failed = 0;
    printf("%-34s %9s %9s %7s %8s\n", "scene", "coverage", "colour", "maxdiff", "covered");
    printf("(colour: pixels within +-1, or +-8 for tex_* scenes)\n");
    for (int i = 0; i < count; i++) {
        char scene[256];
        snprintf(scene, sizeof scene, "%.*s", (int)(strlen(names[i]) - 5), names[i]);
        char reason[512];
        int doc = documented(argv[3], scene, reason, sizeof reason);
        if (!load(argv[1], names[i], a) || !load(argv[2], names[i], b)) {
            printf("%-34s missing %s%s\n", scene, doc ? "documented:" : "FAIL", doc ? reason : "");
            if (doc) passed++; else failed++;
            continue;
        }
        int textured = strncmp(scene, "tex_", 4) == 0;
        int tol = textured ? 8 : 1;
        double need = textured ? 99.5 : 99.0;
        int cov_same = 0, col_ok = 0, maxd = 0, covered = 0;
        for (int p = 0; p < W * H; p++) {
            int ca = memcmp(a + 4 * p, bg, 4) != 0, cb = memcmp(b + 4 * p, bg, 4) != 0;
            cov_same += ca == cb;
            covered += ca;
            int m = 0;
            for (int k = 0; k < 4; k++) {
                int dd = abs(a[4 * p + k] - b[4 * p + k]);
                if (dd > m) m = dd;
            }
            col_ok += m <= tol;
            if (m > maxd) maxd = m;
        }
        double cov = 100.0 * cov_same / (W * H), col = 100.0 * col_ok / (W * H);
        int ok = cov >= 99.75 && col >= need;
        printf("%-34s %8.3f%% %8.3f%% %7d %8d %s%s\n", scene, cov, col, maxd, covered,
               ok ? (doc ? "FAIL: documented difference no longer occurs" : "") : doc ? "documented:" : "FAIL",
               ok ? "" : doc ? reason : "");
        if (ok != doc) passed++; else failed++;
        free(names[i]);
    }
    if (count == 0) { printf("no scenes\n"); return 1; }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
