/* test_names.c: the names module (src/state/names.c) on its own: an
 * object lives while any reference to it does, generation skips reserved
 * ranges and wraps past 2^32 - 1, deletion splits reservations, and the
 * last release of a share group frees every object. (White-box: linked
 * with the library's objects.) */
#include "state/names.h"

#include "../common/check.h"

struct thing {
    int id;
    struct il_named named;
};

static int freed, created;

static void thing_free(struct il_named *o)
{
    freed++;
    free(IL_CONTAINER_OF(o, struct thing, named));
}

static struct il_named *thing_create(GLuint name)
{
    struct thing *t = malloc(sizeof *t);
    if (!t)
        return NULL;
    t->id = (int)name;
    named_init(&t->named);
    created++;
    return &t->named;
}

static const struct il_names_kind thing_kind = { .free = thing_free, .create = thing_create };
static const struct il_names_kind range_kind = { .free = thing_free, .create = NULL };

static struct il_named *new_thing(int id)
{
    struct il_named *o = thing_create((GLuint)id);
    created--;
    return o;
}

int main(void)
{
    /* references: the namespace's and a user's */
    struct il_names *ns = names_create(&thing_kind);
    CHECK(ns != NULL, "namespace");
    names_lock(ns);
    struct il_named *a = new_thing(5);
    CHECK(names_insert(ns, 5, a), "insert");
    CHECK(names_lookup(ns, 5) == a && names_used(ns, 5), "lookup");
    CHECK(names_lookup(ns, 0) == NULL && names_lookup(ns, 6) == NULL, "unused names");
    named_retain(a);            /* a binding */
    names_remove(ns, 5);
    CHECK(freed == 0 && !names_used(ns, 5), "a removed object another holds lives on");
    named_release(&thing_kind, a);
    CHECK_EQ_INT(freed, 1);
    struct il_named *b = new_thing(7), *c = new_thing(7);
    names_insert(ns, 7, b);
    names_insert(ns, 7, c);     /* glEndList of a name in use */
    CHECK(freed == 2 && names_lookup(ns, 7) == c, "the replaced object is let go");

    /* glGenTextures: each name the first unused one, holding an object */
    GLuint got[4];
    CHECK_EQ_INT(names_generate(ns, 4, got), 4);
    CHECK(got[0] == 1 && got[1] == 2 && got[2] == 3 && got[3] == 4, "names 1..4: %u %u %u %u", got[0], got[1],
          got[2], got[3]);
    CHECK(names_generate(ns, 1, got) == 1 && got[0] == 5, "5 is unused again");
    CHECK(names_generate(ns, 1, got) == 1 && got[0] == 6, "6");
    CHECK(names_generate(ns, 1, got) == 1 && got[0] == 8, "7 is used: %u", got[0]);
    CHECK(created == 7 && IL_CONTAINER_OF(names_lookup(ns, 8), struct thing, named)->id == 8, "created objects");
    names_unlock(ns);
    names_destroy(ns);
    CHECK_EQ_INT(freed, 2 + 8);

    /* glGenLists: contiguous reserved ranges, no objects */
    freed = 0;
    ns = names_create(&range_kind);
    names_lock(ns);
    CHECK_EQ_INT(names_generate_range(ns, 10), 1);
    CHECK(names_used(ns, 1) && names_used(ns, 10) && !names_used(ns, 11) && names_lookup(ns, 3) == NULL,
          "a reserved range");
    names_insert(ns, 15, new_thing(15));
    CHECK_EQ_INT(names_generate_range(ns, 5), 16); /* 11..15 would hold 15 */
    CHECK(names_delete(ns, 3, 5), "delete inside a range");
    CHECK(names_used(ns, 2) && !names_used(ns, 3) && !names_used(ns, 4) && names_used(ns, 5), "split");
    CHECK(names_delete(ns, 15, 16) && freed == 1 && !names_used(ns, 15), "an object deleted");
    /* the whole space: two huge ranges, then wrap-around */
    CHECK(names_delete(ns, 1, 1ull << 32), "everything deleted");
    CHECK_EQ_INT(names_generate_range(ns, 0x7fffffff), 21);
    CHECK_EQ_INT(names_generate_range(ns, 0x7fffffff), 0); /* 5.4: none, from 21 on nor from 1 */
    CHECK(names_used(ns, 0x7fffffff + 20u) && !names_used(ns, 0xfffffffeu), "the ranges");
    names_unlock(ns);
    names_destroy(ns);

    /* glGenTextures steps over reservations, and wraps past 2^32 - 1 */
    ns = names_create(&thing_kind);
    created = freed = 0;
    names_lock(ns);
    CHECK(names_generate_range(ns, 0x7fffffff) == 1 && names_generate_range(ns, 0x7fffffff) == 0x80000000, "ranges");
    GLuint last[3];
    CHECK_EQ_INT(names_generate(ns, 3, last), 1);
    CHECK(last[0] == 0xffffffffu, "the one name left: %u", last[0]);
    CHECK(names_delete(ns, 2, 3), "one name free");
    CHECK(names_generate(ns, 1, last) == 1 && last[0] == 2, "after 2^32 - 1, from 1: %u", last[0]);
    names_unlock(ns);
    names_destroy(ns);
    CHECK(created == 2 && freed == 2, "every object freed");

    /* a share group: freed with its objects when the last context lets go */
    const struct il_names_kind *kinds[IL_NAMES_COUNT];
    for (int k = 0; k < IL_NAMES_COUNT; k++)
        kinds[k] = &thing_kind;
    struct il_share_group *g = share_group_create(kinds);
    CHECK(g != NULL, "group");
    share_group_retain(g);
    freed = 0;
    for (int k = 0; k < IL_NAMES_COUNT; k++) {
        names_lock(g->names[k]);
        names_insert(g->names[k], 3, new_thing(3));
        names_unlock(g->names[k]);
    }
    share_group_release(g);
    CHECK_EQ_INT(freed, 0);
    share_group_release(g);
    CHECK_EQ_INT(freed, IL_NAMES_COUNT);
    share_group_release(NULL);
    return check_finish("test_names");
}
