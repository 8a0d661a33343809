/* compare.c: compare two probe outputs (ilumina's and Mesa's).
 *
 * Usage: compare ILUMINA.txt MESA.txt KNOWN-DIFFERENCES.txt
 *
 * Lines are "key v1 v2 ...". Values must agree within 1e-5 (floats are
 * printed with 9 significant digits; ilumina keeps matrices in double and
 * Mesa in float). A key whose values differ passes only if it matches a
 * documented difference: a line "PATTERN  reason" in the known-differences
 * file, PATTERN a shell glob matched against the whole key. A documented difference that no
 * longer occurs fails too, so the list stays true. */
#include <fnmatch.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXLINES 4096
#define MAXKNOWN 64

struct line { char key[96]; int n; double v[16]; };
struct known { char pattern[96]; char reason[400]; int seen; };

static int load(const char *path, struct line *out)
{
    FILE *f = fopen(path, "r");
    if (!f) { perror(path); exit(2); }
    int n = 0;
    char buf[1024];
    while (n < MAXLINES && fgets(buf, sizeof buf, f)) {
        struct line *l = &out[n];
        char *p = buf;
        int used = 0;
        if (sscanf(p, "%95s%n", l->key, &used) != 1) continue;
        p += used;
        l->n = 0;
        while (l->n < 16 && sscanf(p, "%lf%n", &l->v[l->n], &used) == 1) { l->n++; p += used; }
        n++;
    }
    fclose(f);
    return n;
}

static int load_known(const char *path, struct known *k)
{
    FILE *f = fopen(path, "r");
    if (!f) { perror(path); exit(2); }
    int n = 0;
    char buf[1024];
    while (n < MAXKNOWN && fgets(buf, sizeof buf, f)) {
        if (buf[0] == '#' || buf[0] == '\n' || strncmp(buf, "scene:", 6) == 0)
            continue; /* image scenes are scenecmp's */
        int used = 0;
        if (sscanf(buf, "%95s %n", k[n].pattern, &used) != 1) continue;
        snprintf(k[n].reason, sizeof k[n].reason, "%s", buf + used);
        k[n].reason[strcspn(k[n].reason, "\n")] = 0;
        k[n].seen = 0;
        n++;
    }
    fclose(f);
    return n;
}

int main(int argc, char **argv)
{
    if (argc != 4) { fprintf(stderr, "usage: compare ilumina.txt mesa.txt known.txt\n"); return 2; }
    static struct line a[MAXLINES], b[MAXLINES];
    static struct known known[MAXKNOWN];
    int na = load(argv[1], a), nb = load(argv[2], b), nk = load_known(argv[3], known);
    int agree = 0, documented = 0, failed = 0;
    if (na != nb || na == 0) {
        printf("FAIL: %d lines from ilumina, %d from Mesa\n", na, nb);
        return 1;
    }
    for (int i = 0; i < na; i++) {
        if (strcmp(a[i].key, b[i].key) != 0 || a[i].n != b[i].n) {
            printf("FAIL: line %d: keys %s / %s\n", i + 1, a[i].key, b[i].key);
            return 1;
        }
        double worst = 0;
        for (int k = 0; k < a[i].n; k++) {
            double d = fabs(a[i].v[k] - b[i].v[k]);
            if (!(d <= worst)) worst = d; /* NaN counts as a difference */
        }
        if (worst <= 1e-5) { agree++; continue; }
        int doc = -1;
        for (int k = 0; k < nk && doc < 0; k++)
            if (fnmatch(known[k].pattern, a[i].key, 0) == 0) doc = k;
        if (doc >= 0) {
            documented++;
            known[doc].seen++;
            continue;
        }
        failed++;
        printf("DIFF %s: ilumina", a[i].key);
        for (int k = 0; k < a[i].n; k++) printf(" %.9g", a[i].v[k]);
        printf(" | mesa");
        for (int k = 0; k < b[i].n; k++) printf(" %.9g", b[i].v[k]);
        printf("\n");
    }
    printf("documented differences (the spec decides; see docs/mesa-differences.md):\n");
    for (int k = 0; k < nk; k++) {
        printf("  %-44s %3d keys  %s\n", known[k].pattern, known[k].seen, known[k].reason);
        if (!known[k].seen) {
            printf("FAIL: documented difference %s no longer occurs\n", known[k].pattern);
            failed++;
        }
    }
    printf("compare: %d keys agree, %d differ as documented, %d undocumented\n", agree, documented, failed);
    printf("%d passed, %d failed\n", agree + documented, failed);
    return failed ? 1 : 0;
}
