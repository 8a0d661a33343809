/* names.c: object names and share groups (5.4, 3.8.12). See names.h.
 *
 * A namespace is a hash table of names (open addressing, linear probing)
 * and a sorted array of reserved ranges. */
#include "state/names.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

struct il_name_range { uint64_t first, end; }; /* [first, end) */

struct il_names {
    pthread_mutex_t lock;       /* everything below */
    const struct il_names_kind *kind;
    GLuint *names;              /* 0 = empty */
    struct il_named **objs;
    size_t cap, count;
    struct il_name_range *reserved; /* sorted, disjoint */
    size_t nreserved, capreserved;
    GLuint next;                /* where generation starts looking */
};

struct il_names *names_create(const struct il_names_kind *kind)
{
    struct il_names *ns = calloc(1, sizeof *ns);
    if (ns && pthread_mutex_init(&ns->lock, NULL) != 0) {
        free(ns);
        return NULL;
    }
    if (ns) {
        ns->kind = kind;
        ns->next = 1;
    }
    return ns;
}

void names_destroy(struct il_names *ns)
{
    if (!ns)
        return;
    for (size_t i = 0; i < ns->cap; i++)
        if (ns->names[i])
            named_release(ns->kind, ns->objs[i]);
    free(ns->names);
    free(ns->objs);
    free(ns->reserved);
    pthread_mutex_destroy(&ns->lock);
    free(ns);
}

void names_lock(struct il_names *ns) { pthread_mutex_lock(&ns->lock); }

void names_unlock(struct il_names *ns) { pthread_mutex_unlock(&ns->lock); }

/* ---- the hash table ---- */

static size_t slot(const struct il_names *t, GLuint name)
{
    size_t mask = t->cap - 1, i = (name * 2654435761u) & mask;
    while (t->names[i] && t->names[i] != name)
        i = (i + 1) & mask;
    return i;
}

struct il_named *names_lookup(const struct il_names *t, GLuint name)
{
    if (!t->cap || !name)
        return NULL;
    size_t i = slot(t, name);
    return t->names[i] ? t->objs[i] : NULL;
}

struct il_named *names_obtain(struct il_names *t, GLuint name)
{
    struct il_named *o = names_lookup(t, name);
    if (o || !name || !t->kind->create)
        return o;
    o = t->kind->create(name);
    if (o && !names_insert(t, name, o)) {
        named_release(t->kind, o);
        o = NULL;
    }
    return o;
}

static int grow_table(struct il_names *t)
{
    size_t cap = t->cap ? t->cap * 2 : 64;
    GLuint *names = calloc(cap, sizeof *names);
    struct il_named **objs = calloc(cap, sizeof *objs);
    if (!names || !objs) {
        free(names);
        free(objs);
        return 0;
    }
    struct il_names old = *t;
    t->names = names;
    t->objs = objs;
    t->cap = cap;
    for (size_t i = 0; i < old.cap; i++)
        if (old.names[i]) {
            size_t j = slot(t, old.names[i]);
            t->names[j] = old.names[i];
            t->objs[j] = old.objs[i];
        }
    free(old.names);
    free(old.objs);
    return 1;
}

void names_remove(struct il_names *t, GLuint name)
{
    if (!t->cap)
        return;
    size_t i = slot(t, name), mask = t->cap - 1;
    if (!t->names[i])
        return;
    named_release(t->kind, t->objs[i]);
    t->names[i] = 0;
    t->objs[i] = NULL;
    t->count--;
    /* re-seat the cluster after the hole */
    for (size_t j = (i + 1) & mask; t->names[j]; j = (j + 1) & mask) {
        GLuint n = t->names[j];
        struct il_named *o = t->objs[j];
        t->names[j] = 0;
        t->objs[j] = NULL;
        size_t k = slot(t, n);
        t->names[k] = n;
        t->objs[k] = o;
    }
}

int names_insert(struct il_names *t, GLuint name, struct il_named *o)
{
    if ((t->count + 1) * 2 > t->cap && !grow_table(t))
        return 0;
    size_t i = slot(t, name);
    if (t->names[i]) {
        named_release(t->kind, t->objs[i]);
    } else {
        t->names[i] = name;
        t->count++;
    }
    t->objs[i] = o;
    return 1;
}

/* ---- reserved ranges ---- */

/* The first reserved range that ends after name: its index, or nreserved. */
static size_t reserved_after(const struct il_names *t, uint64_t name)
{
    size_t lo = 0, hi = t->nreserved;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (t->reserved[mid].end <= name) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

static int reserved_has(const struct il_names *t, uint64_t name)
{
    size_t lo = reserved_after(t, name);
    return lo < t->nreserved && t->reserved[lo].first <= name;
}

int names_used(const struct il_names *t, GLuint name)
{
    return names_lookup(t, name) != NULL || reserved_has(t, name);
}

static int reserve_room(struct il_names *t, size_t more)
{
    if (t->nreserved + more <= t->capreserved)
        return 1;
    size_t cap = t->capreserved ? 2 * t->capreserved : 8;
    while (cap < t->nreserved + more)
        cap *= 2;
    struct il_name_range *r = realloc(t->reserved, cap * sizeof *r);
    if (!r)
        return 0;
    t->reserved = r;
    t->capreserved = cap;
    return 1;
}

/* [first, end) leaves the reserved ranges. A range holding it inside is
 * split in two (0 if there is no memory for the second); any other range
 * it meets loses its part in it. */
static int unreserve(struct il_names *t, uint64_t first, uint64_t end)
{
    struct il_name_range *r = t->reserved;
    for (size_t i = 0; i < t->nreserved; i++)
        if (r[i].first < first && r[i].end > end) {
            if (!reserve_room(t, 1))
                return 0;
            r = t->reserved;
            memmove(r + i + 2, r + i + 1, (t->nreserved - i - 1) * sizeof *r);
            r[i + 1] = (struct il_name_range){ end, r[i].end };
            r[i].end = first;
            t->nreserved++;
            return 1;
        }
    size_t out = 0;
    for (size_t i = 0; i < t->nreserved; i++) {
        struct il_name_range a = r[i];
        if (a.first < first && a.end > first) a.end = first;      /* its tail is cut */
        else if (a.first >= first && a.first < end) a.first = end; /* its head, or all of it */
        if (a.first < a.end)
            r[out++] = a;
    }
    t->nreserved = out;
    return 1;
}

/* [first, end), unused, becomes reserved */
static int reserve(struct il_names *t, uint64_t first, uint64_t end)
{
    if (!reserve_room(t, 1))
        return 0;
    size_t i = 0;
    while (i < t->nreserved && t->reserved[i].first < first)
        i++;
    memmove(t->reserved + i + 1, t->reserved + i, (t->nreserved - i) * sizeof *t->reserved);
    t->reserved[i] = (struct il_name_range){ first, end };
    t->nreserved++;
    return 1;
}

/* ---- generation and deletion ---- */

static int range_order(const void *a, const void *b)
{
    const struct il_name_range *x = a, *y = b;
    return x->first < y->first ? -1 : x->first > y->first;
}

/* The first name n >= from with [n, n + range) unused and below 2^32, or
 * 0; -1 when memory for the search is lacking. */
static int64_t find_unused(const struct il_names *t, uint64_t from, uint64_t range)
{
    size_t n = t->nreserved + t->count;
    struct il_name_range *used = malloc((n ? n : 1) * sizeof *used);
    if (!used)
        return -1;
    if (t->nreserved)
        memcpy(used, t->reserved, t->nreserved * sizeof *used);
    size_t k = t->nreserved;
    for (size_t i = 0; i < t->cap; i++)
        if (t->names[i])
            used[k++] = (struct il_name_range){ t->names[i], (uint64_t)t->names[i] + 1 };
    qsort(used, k, sizeof *used, range_order);
    uint64_t start = from;
    for (size_t i = 0; i < k && used[i].first < start + range; i++)
        if (used[i].end > start)
            start = used[i].end;
    free(used);
    return start + range - 1 <= 0xffffffffull ? (int64_t)start : 0;
}

int64_t names_generate_range(struct il_names *t, uint64_t range)
{
    int64_t start = find_unused(t, t->next, range);
    if (start == 0 && t->next > 1)
        start = find_unused(t, 1, range);
    if (start < 0 || (start > 0 && !reserve(t, (uint64_t)start, (uint64_t)start + range)))
        return -1;
    if (start > 0)
        t->next = (GLuint)(((uint64_t)start + range) & 0xffffffffu);
    if (t->next == 0)
        t->next = 1;
    return start;
}

/* The first unused name from `from` on, past 2^32 - 1 from 1 again; 0 if
 * every name is used. A reserved range is stepped over at once. */
static GLuint first_unused(const struct il_names *t, GLuint from)
{
    uint64_t name = from, passed = 0;
    while (passed <= 0xffffffffull) {
        if (name > 0xffffffffull)
            name = 0;
        uint64_t next = name + 1;
        if (name != 0) {
            size_t r = reserved_after(t, name);
            if (r < t->nreserved && t->reserved[r].first <= name)
                next = t->reserved[r].end;
            else if (!names_lookup(t, (GLuint)name))
                return (GLuint)name;
        }
        passed += next - name;
        name = next;
    }
    return 0;
}

GLsizei names_generate(struct il_names *t, GLsizei n, GLuint *names)
{
    GLsizei made = 0;
    for (; made < n; made++) {
        GLuint name = first_unused(t, t->next);
        struct il_named *o = name ? t->kind->create(name) : NULL;
        if (!o)
            break;
        if (!names_insert(t, name, o)) {
            t->kind->free(o);
            break;
        }
        t->next = name + 1;
        names[made] = name;
    }
    return made;
}

int names_delete(struct il_names *t, uint64_t first, uint64_t end)
{
    if (!unreserve(t, first, end))
        return 0;
    if (end - first <= t->cap) {
        for (uint64_t n = first; n < end && t->count > 0; n++)
            names_remove(t, (GLuint)n);
        return 1;
    }
    /* more names than the table has slots: through the table instead (a
     * removal only moves entries into the slot it emptied or later ones,
     * so the emptied slot is looked at again) */
    for (size_t i = 0; i < t->cap && t->count > 0;) {
        if (t->names[i] && t->names[i] >= first && t->names[i] < end)
            names_remove(t, t->names[i]);
        else
            i++;
    }
    return 1;
}

/* ---- share groups ---- */

struct il_share_group *share_group_create(const struct il_names_kind *const kinds[IL_NAMES_COUNT])
{
    struct il_share_group *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    atomic_init(&g->refs, 1);
    for (int k = 0; k < IL_NAMES_COUNT; k++)
        if (!(g->names[k] = names_create(kinds[k]))) {
            share_group_release(g);
            return NULL;
        }
    return g;
}

void share_group_retain(struct il_share_group *g) { atomic_fetch_add(&g->refs, 1); }

void share_group_release(struct il_share_group *g)
{
    if (!g || atomic_fetch_sub(&g->refs, 1) > 1)
        return;
    for (int k = IL_NAMES_COUNT - 1; k >= 0; k--)
        names_destroy(g->names[k]);
    free(g);
}
