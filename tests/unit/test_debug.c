/* test_debug.c: GL_KHR_debug (GL 4.6 compatibility profile, chapter 20):
 * the defaults of every state value and limit, GL errors as messages to
 * the callback and to the log, GetDebugMessageLog's count and bufSize
 * rules, the log's overflow, DebugMessageControl by severity and by id,
 * DebugMessageInsert, debug groups, labels on textures and display lists,
 * every bad argument's error with the state unchanged, display lists and
 * the attribute stack. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <GL/glext.h>
#include <stdint.h>
#include <string.h>

/* What the callback received. */
#define MAX_GOT 80
static struct got {
    GLenum source, type, severity;
    GLuint id;
    GLsizei length;
    char message[4200];
    const void *user;
} got[MAX_GOT];
static int ngot;

static void GLAPIENTRY callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                const GLchar *message, const void *user)
{
    if (ngot < MAX_GOT) {
        struct got *g = &got[ngot];
        g->source = source; g->type = type; g->id = id; g->severity = severity; g->length = length;
        g->user = user;
        snprintf(g->message, sizeof g->message, "%s", message);
        CHECK_EQ_INT(strlen(message), length); /* 20.2: length without the NUL */
    }
    ngot++;
}

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static void *getp(GLenum pname)
{
    void *p = (void *)&ngot;
    glGetPointerv(pname, &p);
    return p;
}

/* Empty the log and the error flag. */
static void drain(void)
{
    while (glGetDebugMessageLog(16, 0, NULL, NULL, NULL, NULL, NULL, NULL))
        ;
    while (glGetError())
        ;
}

static void test_defaults(void)
{
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT) == GL_FALSE, "DEBUG_OUTPUT is off in a non-debug context");
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS) == GL_FALSE, "DEBUG_OUTPUT_SYNCHRONOUS starts off");
    GLboolean b = GL_TRUE;
    glGetBooleanv(GL_DEBUG_OUTPUT, &b);
    CHECK(b == GL_FALSE, "glGetBooleanv(DEBUG_OUTPUT)");
    CHECK(getp(GL_DEBUG_CALLBACK_FUNCTION) == NULL, "no callback");
    CHECK(getp(GL_DEBUG_CALLBACK_USER_PARAM) == NULL, "no user param");
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 0);
    CHECK_EQ_INT(geti(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH), 0);
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    CHECK_EQ_INT(geti(GL_MAX_DEBUG_MESSAGE_LENGTH), 4096);
    CHECK_EQ_INT(geti(GL_MAX_DEBUG_LOGGED_MESSAGES), 16);
    CHECK_EQ_INT(geti(GL_MAX_DEBUG_GROUP_STACK_DEPTH), 64);
    CHECK_EQ_INT(geti(GL_MAX_LABEL_LENGTH), 256);
    GLfloat f = 0;
    glGetFloatv(GL_MAX_LABEL_LENGTH, &f);
    CHECK(f == 256.0f, "glGetFloatv(MAX_LABEL_LENGTH) %g", f);
    CHECK_ERROR(GL_NO_ERROR);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_KHR_debug "), "GL_KHR_debug advertised");
    /* an error with DEBUG_OUTPUT off: no message anywhere */
    glEnable(0x1234);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 0);
}

static void test_callback(void)
{
    drain();
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT) && glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS), "both enabled");
    static int user;
    glDebugMessageCallback(callback, &user);
    CHECK(getp(GL_DEBUG_CALLBACK_FUNCTION) == (void *)(uintptr_t)callback, "DEBUG_CALLBACK_FUNCTION");
    CHECK(getp(GL_DEBUG_CALLBACK_USER_PARAM) == &user, "DEBUG_CALLBACK_USER_PARAM");
    ngot = 0;
    glEnable(0x1234);
    CHECK_EQ_INT(ngot, 1); /* during the call: synchronous */
    CHECK_EQ_INT(got[0].source, GL_DEBUG_SOURCE_API);
    CHECK_EQ_INT(got[0].type, GL_DEBUG_TYPE_ERROR);
    CHECK_EQ_INT(got[0].id, GL_INVALID_ENUM);
    CHECK_EQ_INT(got[0].severity, GL_DEBUG_SEVERITY_HIGH);
    CHECK(strcmp(got[0].message, "GL_INVALID_ENUM: enum argument out of range") == 0, "message '%s'", got[0].message);
    CHECK(got[0].user == &user, "user param passed");
    /* the flag is the error flag still: the first sticks, and each error
     * is a message */
    glLineWidth(-1.0f);
    CHECK_EQ_INT(ngot, 2);
    CHECK_EQ_INT(got[1].id, GL_INVALID_VALUE);
    CHECK(strcmp(got[1].message, "GL_INVALID_VALUE: numeric argument out of range") == 0, "'%s'", got[1].message);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_ERROR(GL_NO_ERROR);
    glBegin(GL_POINTS);
    glGetError(); /* INVALID_OPERATION between glBegin and glEnd, itself a message */
    glEnd();
    CHECK_EQ_INT(ngot, 3);
    CHECK_EQ_INT(got[2].id, GL_INVALID_OPERATION);
    CHECK_EQ_INT(got[2].length, strlen("GL_INVALID_OPERATION: operation illegal in current state"));
    CHECK_ERROR(GL_INVALID_OPERATION);
    glPopMatrix(); /* STACK_UNDERFLOW */
    CHECK_EQ_INT(ngot, 4);
    CHECK_EQ_INT(got[3].id, GL_STACK_UNDERFLOW);
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 0); /* to the callback, not the log */
    /* SYNCHRONOUS off changes nothing here: still called at once */
    glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    ngot = 0;
    glEnable(0x1234);
    CHECK_EQ_INT(ngot, 1);
    glGetError();
    /* DEBUG_OUTPUT off: not called, the error still recorded */
    glDisable(GL_DEBUG_OUTPUT);
    ngot = 0;
    glEnable(0x1234);
    CHECK_EQ_INT(ngot, 0);
    CHECK_ERROR(GL_INVALID_ENUM);
    glDebugMessageCallback(NULL, NULL);
    CHECK(getp(GL_DEBUG_CALLBACK_FUNCTION) == NULL, "callback cleared");
}

static void test_log(void)
{
    drain();
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(0x1234);
    glLineWidth(-1.0f);
    glGetError();
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 2);
    const char *m0 = "GL_INVALID_ENUM: enum argument out of range";
    const char *m1 = "GL_INVALID_VALUE: numeric argument out of range";
    CHECK_EQ_INT(geti(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH), strlen(m0) + 1);
    /* bufSize too small for the oldest: nothing fetched, nothing removed */
    GLenum src[4] = { 0 }, type[4] = { 0 }, sev[4] = { 0 };
    GLuint id[4] = { 0 };
    GLsizei len[4] = { 0 };
    char buf[200];
    memset(buf, 'x', sizeof buf);
    CHECK_EQ_INT(glGetDebugMessageLog(4, (GLsizei)strlen(m0), src, type, id, sev, len, buf), 0);
    CHECK(buf[0] == 'x', "nothing written");
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 2);
    /* room for the first and not the second: the second stays */
    CHECK_EQ_INT(glGetDebugMessageLog(4, (GLsizei)strlen(m0) + 1 + 5, src, type, id, sev, len, buf), 1);
    CHECK(strcmp(buf, m0) == 0, "first message '%s'", buf);
    CHECK_EQ_INT(src[0], GL_DEBUG_SOURCE_API);
    CHECK_EQ_INT(type[0], GL_DEBUG_TYPE_ERROR);
    CHECK_EQ_INT(id[0], GL_INVALID_ENUM);
    CHECK_EQ_INT(sev[0], GL_DEBUG_SEVERITY_HIGH);
    CHECK_EQ_INT(len[0], strlen(m0) + 1); /* lengths include the NUL */
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 1);
    CHECK_EQ_INT(geti(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH), strlen(m1) + 1);
    /* count limits too; two messages concatenated with their NULs */
    glEnable(0x1234);
    glGetError();
    CHECK_EQ_INT(glGetDebugMessageLog(0, sizeof buf, src, type, id, sev, len, buf), 0);
    CHECK_EQ_INT(glGetDebugMessageLog(2, sizeof buf, src, type, id, sev, len, buf), 2);
    CHECK(strcmp(buf, m1) == 0 && strcmp(buf + strlen(m1) + 1, m0) == 0, "concatenated");
    CHECK_EQ_INT(id[0], GL_INVALID_VALUE);
    CHECK_EQ_INT(id[1], GL_INVALID_ENUM);
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 0);
    CHECK_EQ_INT(geti(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH), 0);
    /* overflow: the 16 first stay, the newer ones are dropped */
    for (int i = 0; i < 20; i++)
        glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, (GLuint)i, GL_DEBUG_SEVERITY_HIGH, -1, "m");
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 16);
    GLuint ids[20];
    CHECK_EQ_INT(glGetDebugMessageLog(20, 0, NULL, NULL, ids, NULL, NULL, NULL), 16); /* NULL log: bufSize ignored */
    CHECK(ids[0] == 0 && ids[15] == 15, "the oldest kept: %u .. %u", ids[0], ids[15]);
    CHECK_ERROR(GL_NO_ERROR);
    /* errors: bufSize < 0 with a log */
    glEnable(0x1234); /* one message, so the bad call below has something it must not remove */
    glGetError();
    CHECK_EQ_INT(glGetDebugMessageLog(1, -1, NULL, NULL, NULL, NULL, NULL, buf), 0);
    CHECK_ERROR(GL_INVALID_VALUE);
    /* the INVALID_VALUE is itself logged after the first */
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 2);
    CHECK_EQ_INT(glGetDebugMessageLog(1, -1, NULL, NULL, ids, NULL, NULL, NULL), 1); /* no log: no error */
    CHECK_EQ_INT(ids[0], GL_INVALID_ENUM);
    CHECK_ERROR(GL_NO_ERROR);
    drain();
    /* DEBUG_OUTPUT off: nothing logged, the log kept and readable */
    glEnable(0x1234);
    glDisable(GL_DEBUG_OUTPUT);
    glEnable(0x1234);
    glGetError();
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 1);
    CHECK_EQ_INT(glGetDebugMessageLog(5, 0, NULL, NULL, NULL, NULL, NULL, NULL), 1);
}

static void test_insert(void)
{
    drain();
    glEnable(GL_DEBUG_OUTPUT);
    glDebugMessageCallback(callback, NULL);
    ngot = 0;
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 77, GL_DEBUG_SEVERITY_NOTIFICATION, -1, "frame 1");
    glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_PERFORMANCE, 78, GL_DEBUG_SEVERITY_MEDIUM, 4, "slowXYZ");
    CHECK_EQ_INT(ngot, 2);
    CHECK(got[0].source == GL_DEBUG_SOURCE_APPLICATION && got[0].type == GL_DEBUG_TYPE_MARKER && got[0].id == 77 &&
          got[0].severity == GL_DEBUG_SEVERITY_NOTIFICATION && got[0].length == 7 &&
          strcmp(got[0].message, "frame 1") == 0, "insert 1");
    CHECK(got[1].source == GL_DEBUG_SOURCE_THIRD_PARTY && got[1].id == 78 && got[1].length == 4 &&
          strcmp(got[1].message, "slow") == 0, "insert 2: '%s' %d", got[1].message, got[1].length);
    CHECK_ERROR(GL_NO_ERROR);
    /* LOW is disabled by default */
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_LOW, -1, "low");
    CHECK_EQ_INT(ngot, 2);
    /* errors, each with no message but its own error's */
    static const struct { GLenum source, type, severity; GLenum error; } bad[] = {
        { GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_OTHER, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH, GL_INVALID_ENUM },
        { GL_DONT_CARE, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_PUSH_GROUP, GL_DEBUG_SEVERITY_HIGH, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_POP_GROUP, GL_DEBUG_SEVERITY_HIGH, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, GL_DEBUG_SEVERITY_HIGH, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_TEXTURE_2D, GL_INVALID_ENUM },
    };
    for (unsigned i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ngot = 0;
        glDebugMessageInsert(bad[i].source, bad[i].type, 5, bad[i].severity, -1, "bad");
        CHECK(ngot == 1 && got[0].type == GL_DEBUG_TYPE_ERROR && got[0].id == bad[i].error, "bad insert %u: %d", i, ngot);
        CHECK_ERROR(bad[i].error);
    }
    /* MAX_DEBUG_MESSAGE_LENGTH counts the NUL: 4095 characters fit */
    static char big[4200];
    memset(big, 'a', sizeof big - 1);
    big[4095] = '\0';
    ngot = 0;
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 9, GL_DEBUG_SEVERITY_HIGH, -1, big);
    CHECK(ngot == 1 && got[0].length == 4095, "4095 characters: %d", got[0].length);
    CHECK_ERROR(GL_NO_ERROR);
    big[4095] = 'a';
    ngot = 0;
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 9, GL_DEBUG_SEVERITY_HIGH, -1, big);
    CHECK(ngot == 1 && got[0].id == GL_INVALID_VALUE, "4096 characters, NUL-terminated: INVALID_VALUE");
    CHECK_ERROR(GL_INVALID_VALUE);
    ngot = 0;
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 9, GL_DEBUG_SEVERITY_HIGH, 4096, big);
    CHECK(ngot == 1 && got[0].id == GL_INVALID_VALUE, "length 4096: INVALID_VALUE");
    CHECK_ERROR(GL_INVALID_VALUE);
    /* DEBUG_OUTPUT off: discarded, no error */
    glDisable(GL_DEBUG_OUTPUT);
    ngot = 0;
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 9, GL_DEBUG_SEVERITY_HIGH, -1, "off");
    CHECK_EQ_INT(ngot, 0);
    CHECK_ERROR(GL_NO_ERROR);
    glEnable(GL_DEBUG_OUTPUT);
}

static void insert(GLenum source, GLenum type, GLuint id, GLenum severity)
{
    glDebugMessageInsert(source, type, id, severity, -1, "x");
}

static void test_control(void)
{
    drain();
    glDebugMessageCallback(callback, NULL);
    /* by severity: HIGH off for every source and type */
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_HIGH, 0, NULL, GL_FALSE);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH);
    glEnable(0x1234); /* GL errors are HIGH too */
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_MEDIUM);
    CHECK(ngot == 1 && got[0].severity == GL_DEBUG_SEVERITY_MEDIUM, "only MEDIUM: %d", ngot);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* LOW on for one source only */
    glDebugMessageControl(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_TRUE);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_LOW);
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_LOW);
    CHECK(ngot == 1 && got[0].source == GL_DEBUG_SOURCE_THIRD_PARTY, "LOW of THIRD_PARTY: %d", ngot);
    /* everything on */
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_LOW);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH);
    CHECK_EQ_INT(ngot, 2);
    /* by id, within one (source, type): ids 5 and 7 off */
    GLuint off[2] = { 7, 5 };
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 2, off, GL_FALSE);
    CHECK_ERROR(GL_NO_ERROR);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_HIGH);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 7, GL_DEBUG_SEVERITY_LOW);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 6, GL_DEBUG_SEVERITY_HIGH);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 5, GL_DEBUG_SEVERITY_HIGH); /* other namespace */
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_HIGH);
    CHECK(ngot == 3 && got[0].id == 6 && got[1].type == GL_DEBUG_TYPE_MARKER && got[2].source == GL_DEBUG_SOURCE_THIRD_PARTY,
          "ids 5, 7 off in one namespace: %d", ngot);
    /* a severity switched on over the id: 5 becomes enabled at MEDIUM only */
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, GL_DEBUG_SEVERITY_MEDIUM, 0, NULL, GL_TRUE);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_HIGH);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_MEDIUM);
    CHECK(ngot == 1 && got[0].severity == GL_DEBUG_SEVERITY_MEDIUM, "id 5 at MEDIUM: %d", ngot);
    /* an id switched back on */
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1, &off[0], GL_TRUE);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 7, GL_DEBUG_SEVERITY_LOW);
    CHECK_EQ_INT(ngot, 1);
    /* the whole namespace by DONT_CARE severity forgets the ids */
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 0, NULL, GL_TRUE);
    ngot = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_HIGH);
    CHECK_EQ_INT(ngot, 1);
    /* errors: each leaves the control as it was (id 9 stays enabled) */
    static const struct { GLenum s, t, v; GLsizei count; GLenum error; } bad[] = {
        { 0x1234, GL_DONT_CARE, GL_DONT_CARE, 0, GL_INVALID_ENUM },
        { GL_DONT_CARE, 0x1234, GL_DONT_CARE, 0, GL_INVALID_ENUM },
        { GL_DONT_CARE, GL_DONT_CARE, 0x1234, 0, GL_INVALID_ENUM },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, -1, GL_INVALID_VALUE },
        { GL_DONT_CARE, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1, GL_INVALID_OPERATION },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, GL_DONT_CARE, 1, GL_INVALID_OPERATION },
        { GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH, 1, GL_INVALID_OPERATION },
    };
    GLuint nine = 9;
    for (unsigned i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        glDebugMessageControl(bad[i].s, bad[i].t, bad[i].v, bad[i].count, &nine, GL_FALSE);
        CHECK_ERROR(bad[i].error);
        ngot = 0;
        insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 9, GL_DEBUG_SEVERITY_HIGH);
        CHECK(ngot == 1, "bad control %u changed nothing", i);
    }
    /* back to the defaults */
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_FALSE);
}

static void test_groups(void)
{
    drain();
    glDebugMessageCallback(callback, NULL);
    ngot = 0;
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 42, -1, "shadow pass");
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 2);
    CHECK(ngot == 1 && got[0].source == GL_DEBUG_SOURCE_APPLICATION && got[0].type == GL_DEBUG_TYPE_PUSH_GROUP &&
          got[0].id == 42 && got[0].severity == GL_DEBUG_SEVERITY_NOTIFICATION &&
          strcmp(got[0].message, "shadow pass") == 0, "push message");
    /* inside: everything off; the group's control only */
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_FALSE);
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_HIGH);
    glEnable(0x1234);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_EQ_INT(ngot, 1);
    glPushDebugGroup(GL_DEBUG_SOURCE_THIRD_PARTY, 43, 5, "innerXX"); /* disabled: no message, pushed all the same */
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 3);
    glDebugMessageControl(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_POP_GROUP, GL_DONT_CARE, 0, NULL, GL_TRUE);
    glPopDebugGroup(); /* its message under the outer group, which has it off */
    CHECK_EQ_INT(ngot, 1);
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 2);
    glPopDebugGroup(); /* the default group's control again: the pop is seen */
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    CHECK(ngot == 2 && got[1].type == GL_DEBUG_TYPE_POP_GROUP && got[1].id == 42 &&
          got[1].source == GL_DEBUG_SOURCE_APPLICATION && strcmp(got[1].message, "shadow pass") == 0, "pop message");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_HIGH);
    CHECK_EQ_INT(ngot, 3);
    /* the pushed length is kept exactly */
    ngot = 0;
    glPushDebugGroup(GL_DEBUG_SOURCE_THIRD_PARTY, 43, 5, "innerXX");
    glPopDebugGroup();
    CHECK(ngot == 2 && strcmp(got[0].message, "inner") == 0 && strcmp(got[1].message, "inner") == 0 &&
          got[1].length == 5, "explicit length");
    CHECK_ERROR(GL_NO_ERROR);
    /* underflow */
    ngot = 0;
    glPopDebugGroup();
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    CHECK(ngot == 1 && got[0].id == GL_STACK_UNDERFLOW, "underflow message");
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    /* overflow: 63 pushes reach the maximum of 64, the 64th fails */
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_PUSH_GROUP, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_POP_GROUP, GL_DONT_CARE, 0, NULL, GL_FALSE);
    for (int i = 0; i < 63; i++)
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, (GLuint)i, -1, "g");
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 64);
    ngot = 0;
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 99, -1, "one too many");
    CHECK_ERROR(GL_STACK_OVERFLOW);
    CHECK(ngot == 1 && got[0].id == GL_STACK_OVERFLOW, "overflow message");
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 64);
    for (int i = 0; i < 63; i++)
        glPopDebugGroup();
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_FALSE);
    /* bad pushes: nothing pushed */
    static char big[4200];
    memset(big, 'b', sizeof big - 1);
    glPushDebugGroup(GL_DEBUG_SOURCE_API, 1, -1, "api");
    CHECK_ERROR(GL_INVALID_ENUM);
    glPushDebugGroup(GL_DONT_CARE, 1, -1, "any");
    CHECK_ERROR(GL_INVALID_ENUM);
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, -1, big);
    CHECK_ERROR(GL_INVALID_VALUE);
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, 4096, big);
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    glDebugMessageCallback(NULL, NULL);
    /* the KHR_debug spec's first usage example, through the log */
    drain();
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 100, GL_DEBUG_SEVERITY_NOTIFICATION, -1, "Message 1");
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, -1, "Message 2");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 100, GL_DEBUG_SEVERITY_NOTIFICATION, -1, "Message 3");
    glPopDebugGroup();
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 100, GL_DEBUG_SEVERITY_NOTIFICATION, -1, "Message 5");
    char log[256];
    GLsizei len[8];
    CHECK_EQ_INT(glGetDebugMessageLog(8, sizeof log, NULL, NULL, NULL, NULL, len, log), 4);
    const char *expect[4] = { "Message 1", "Message 2", "Message 2", "Message 5" };
    size_t at = 0;
    for (int i = 0; i < 4; i++) {
        CHECK(strcmp(log + at, expect[i]) == 0, "example message %d: '%s'", i, log + at);
        at += (size_t)len[i];
    }
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_FALSE);
    CHECK_ERROR(GL_NO_ERROR);
}

static void test_labels(void)
{
    drain();
    GLuint tex;
    glGenTextures(1, &tex);
    char buf[300];
    GLsizei len = -7;
    /* a generated name is no texture object until bound (3.8.12) */
    glObjectLabel(GL_TEXTURE, tex, -1, "early");
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK_EQ_INT(len, -7);
    glBindTexture(GL_TEXTURE_2D, tex);
    glBindTexture(GL_TEXTURE_2D, 0);
    /* a new object's label is empty */
    memset(buf, 'x', sizeof buf);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK(len == 0 && buf[0] == '\0', "empty label: %d", len);
    glObjectLabel(GL_TEXTURE, tex, -1, "brick albedo");
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK(len == 12 && strcmp(buf, "brick albedo") == 0, "label '%s' %d", buf, len);
    /* explicit length; truncation to bufSize - 1 */
    glObjectLabel(GL_TEXTURE, tex, 5, "brick albedo");
    glGetObjectLabel(GL_TEXTURE, tex, 4, &len, buf);
    CHECK(len == 3 && strcmp(buf, "bri") == 0, "truncated '%s' %d", buf, len);
    len = -7;
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, NULL); /* no buffer: the whole length */
    CHECK_EQ_INT(len, 5);
    memset(buf, 'x', sizeof buf);
    glGetObjectLabel(GL_TEXTURE, tex, 0, &len, buf); /* nothing written */
    CHECK(len == 0 && buf[0] == 'x', "bufSize 0: %d '%c'", len, buf[0]);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, NULL, buf);
    CHECK(strcmp(buf, "brick") == 0, "NULL length");
    CHECK_ERROR(GL_NO_ERROR);
    /* MAX_LABEL_LENGTH counts the NUL: 255 fit, 256 are INVALID_VALUE and
     * leave the label */
    char big[300];
    memset(big, 'L', sizeof big);
    big[255] = '\0';
    glObjectLabel(GL_TEXTURE, tex, -1, big);
    CHECK_ERROR(GL_NO_ERROR);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK_EQ_INT(len, 255);
    glObjectLabel(GL_TEXTURE, tex, 5, "brick");
    big[255] = 'L';
    big[299] = '\0';
    glObjectLabel(GL_TEXTURE, tex, -1, big);
    CHECK_ERROR(GL_INVALID_VALUE);
    glObjectLabel(GL_TEXTURE, tex, 256, big);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK(len == 5 && strcmp(buf, "brick") == 0, "unchanged after errors: '%s'", buf);
    /* a NULL label, and an empty one, remove it */
    glObjectLabel(GL_TEXTURE, tex, -1, NULL);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK(len == 0 && buf[0] == '\0', "removed");
    glObjectLabel(GL_TEXTURE, tex, -1, "again");
    glObjectLabel(GL_TEXTURE, tex, 0, "again");
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK_EQ_INT(len, 0);
    CHECK_ERROR(GL_NO_ERROR);
    /* names that are no object: 0, never generated, deleted */
    glObjectLabel(GL_TEXTURE, 0, -1, "zero");
    CHECK_ERROR(GL_INVALID_VALUE);
    glObjectLabel(GL_TEXTURE, 4242, -1, "none");
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetObjectLabel(GL_TEXTURE, 4242, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glObjectLabel(GL_TEXTURE, tex, -1, "doomed");
    glDeleteTextures(1, &tex);
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    /* a texture named by glBindTexture alone */
    glBindTexture(GL_TEXTURE_2D, 777);
    glObjectLabel(GL_TEXTURE, 777, -1, "bound");
    glGetObjectLabel(GL_TEXTURE, 777, sizeof buf, &len, buf);
    CHECK(strcmp(buf, "bound") == 0, "bound texture's label");
    glBindTexture(GL_TEXTURE_2D, 0);
    CHECK_ERROR(GL_NO_ERROR);
    /* display lists: reserved by glGenLists (an empty list), defined, redefined */
    GLuint l = glGenLists(2);
    glGetObjectLabel(GL_DISPLAY_LIST, l, sizeof buf, &len, buf);
    CHECK(len == 0 && buf[0] == '\0', "reserved list's empty label");
    glObjectLabel(GL_DISPLAY_LIST, l, -1, "reserved");
    glGetObjectLabel(GL_DISPLAY_LIST, l, sizeof buf, &len, buf);
    CHECK(strcmp(buf, "reserved") == 0, "reserved list labelled: '%s'", buf);
    CHECK(glIsList(l) == GL_TRUE, "still a list");
    glCallList(l); /* an empty list does nothing */
    CHECK_ERROR(GL_NO_ERROR);
    glNewList(l + 1, GL_COMPILE);
    glColor3f(1, 0, 0);
    glEndList();
    glObjectLabel(GL_DISPLAY_LIST, l + 1, -1, "red");
    glGetObjectLabel(GL_DISPLAY_LIST, l + 1, sizeof buf, &len, buf);
    CHECK(strcmp(buf, "red") == 0, "defined list labelled");
    glNewList(l + 1, GL_COMPILE); /* a new list under the name: a new, unlabelled object */
    glEndList();
    glGetObjectLabel(GL_DISPLAY_LIST, l + 1, sizeof buf, &len, buf);
    CHECK_EQ_INT(len, 0);
    glObjectLabel(GL_DISPLAY_LIST, l + 2, -1, "unused");
    CHECK_ERROR(GL_INVALID_VALUE);
    glDeleteLists(l, 2);
    glGetObjectLabel(GL_DISPLAY_LIST, l, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    /* a query: a generated name is no query object until its first
     * glBeginQuery (4.1.7), and a deleted one none again */
    GLuint query;
    glGenQueries(1, &query);
    glObjectLabel(GL_QUERY, query, -1, "early");
    CHECK_ERROR(GL_INVALID_VALUE);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glEndQuery(GL_SAMPLES_PASSED);
    glObjectLabel(GL_QUERY, query, -1, "occluded");
    CHECK_ERROR(GL_NO_ERROR);
    len = -1;
    glGetObjectLabel(GL_QUERY, query, sizeof buf, &len, buf);
    CHECK(strcmp(buf, "occluded") == 0 && len == 8, "query labelled: %s (%d)", buf, (int)len);
    glDeleteQueries(1, &query);
    glGetObjectLabel(GL_QUERY, query, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    /* the identifiers of objects ilumina does not have (and GL_BUFFER,
     * GL_RENDERBUFFER and GL_FRAMEBUFFER, with no object 1 here): no name
     * names one */
    static const GLenum none[] = { GL_BUFFER, GL_SHADER, GL_PROGRAM, GL_VERTEX_ARRAY, GL_TRANSFORM_FEEDBACK,
                                   GL_SAMPLER, GL_RENDERBUFFER, GL_FRAMEBUFFER };
    for (unsigned i = 0; i < sizeof none / sizeof none[0]; i++) {
        glObjectLabel(none[i], 1, -1, "x");
        CHECK_ERROR(GL_INVALID_VALUE);
        glGetObjectLabel(none[i], 1, sizeof buf, &len, buf);
        CHECK_ERROR(GL_INVALID_VALUE);
    }
    /* buffers, renderbuffers and framebuffers: a generated name is no
     * object until first bound (GL 1.5 2.9, ARB_framebuffer_object 4.4.1,
     * 4.4.2.1), a deleted one none again; a label is the object's */
    {
        GLuint b, rb, fb;
        glGenBuffers(1, &b);
        glGenRenderbuffers(1, &rb);
        glGenFramebuffers(1, &fb);
        const GLenum kinds[3] = { GL_BUFFER, GL_RENDERBUFFER, GL_FRAMEBUFFER };
        const GLuint names[3] = { b, rb, fb };
        static const char *const labels[3] = { "vertices", "colour target", "offscreen" };
        for (int k = 0; k < 3; k++) {
            glObjectLabel(kinds[k], names[k], -1, "early");
            CHECK_ERROR(GL_INVALID_VALUE);
            len = -1;
            glGetObjectLabel(kinds[k], names[k], sizeof buf, &len, buf);
            CHECK_ERROR(GL_INVALID_VALUE);
            CHECK_EQ_INT(len, -1);
        }
        glBindBuffer(GL_ARRAY_BUFFER, b);
        glBindRenderbuffer(GL_RENDERBUFFER, rb);
        glBindFramebuffer(GL_FRAMEBUFFER, fb);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        for (int k = 0; k < 3; k++) {
            len = -1;
            glGetObjectLabel(kinds[k], names[k], sizeof buf, &len, buf);
            CHECK(len == 0 && buf[0] == '\0', "kind 0x%x: a new object's label is empty (%d)", kinds[k], (int)len);
            glObjectLabel(kinds[k], names[k], -1, labels[k]);
            CHECK_ERROR(GL_NO_ERROR);
            glGetObjectLabel(kinds[k], names[k], sizeof buf, &len, buf);
            CHECK(strcmp(buf, labels[k]) == 0 && len == (GLsizei)strlen(labels[k]), "kind 0x%x labelled '%s' (%d)",
                  kinds[k], buf, (int)len);
            /* the kinds apart: the buffer's name is no framebuffer's */
            glObjectLabel(kinds[k], names[k] + 1000, -1, "x");
            CHECK_ERROR(GL_INVALID_VALUE);
        }
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glDeleteBuffers(1, &b);
        glDeleteRenderbuffers(1, &rb);
        glDeleteFramebuffers(1, &fb);
        for (int k = 0; k < 3; k++) {
            glGetObjectLabel(kinds[k], names[k], sizeof buf, &len, buf);
            CHECK_ERROR(GL_INVALID_VALUE);
            glObjectLabel(kinds[k], names[k], -1, "late");
            CHECK_ERROR(GL_INVALID_VALUE);
        }
    }
    glObjectLabel(GL_PROGRAM_PIPELINE, 1, -1, "x"); /* removed from the table without pipelines */
    CHECK_ERROR(GL_INVALID_ENUM);
    glObjectLabel(GL_TEXTURE_2D, 1, -1, "x");
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetObjectLabel(0x1234, 1, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_1D, tex);
    len = -7;
    glGetObjectLabel(GL_TEXTURE, tex, -1, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK_EQ_INT(len, -7);
    glDeleteTextures(1, &tex);
    /* no sync objects: no pointer names one */
    int thing;
    glObjectPtrLabel(&thing, -1, "sync");
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetObjectPtrLabel(&thing, sizeof buf, &len, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glObjectPtrLabel(NULL, -1, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
}

/* A second context sharing the first's objects sees their labels; its
 * debug state is its own. */
static void test_sharing(OSMesaContext first)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glObjectLabel(GL_TEXTURE, tex, -1, "shared");
    glEnable(GL_DEBUG_OUTPUT);
    static unsigned char buf2[16 * 16 * 4];
    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, first);
    CHECK(second && OSMesaMakeCurrent(second, buf2, GL_UNSIGNED_BYTE, 16, 16), "second context");
    char buf[64];
    GLsizei len = 0;
    glGetObjectLabel(GL_TEXTURE, tex, sizeof buf, &len, buf);
    CHECK(strcmp(buf, "shared") == 0, "label seen from the sharing context: '%s'", buf);
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT) == GL_FALSE, "the second context's own DEBUG_OUTPUT");
    OSMesaMakeCurrent(first, fixture_buffer, GL_UNSIGNED_BYTE, 64, 64);
    OSMesaDestroyContext(second);
    glDeleteTextures(1, &tex);
    glDisable(GL_DEBUG_OUTPUT);
    CHECK_ERROR(GL_NO_ERROR);
}

/* Display lists compile none of these commands; glEnable(DEBUG_OUTPUT) is
 * compiled as every glEnable. No attribute group holds the debug state. */
static void test_lists_and_attribs(void)
{
    drain();
    glEnable(GL_DEBUG_OUTPUT);
    glDebugMessageCallback(NULL, NULL);
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_HIGH, -1, "now");
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 2, -1, "group");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_MEDIUM, 0, NULL, GL_FALSE);
    glPopDebugGroup();
    glDebugMessageCallback(callback, NULL);
    glDisable(GL_DEBUG_OUTPUT); /* compiled, not executed */
    glEndList();
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT) == GL_TRUE, "glDisable compiled only");
    CHECK(getp(GL_DEBUG_CALLBACK_FUNCTION) == (void *)(uintptr_t)callback, "glDebugMessageCallback ran at once");
    glDebugMessageCallback(NULL, NULL);
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 3); /* insert, push, pop: run at once */
    GLenum types[3];
    glGetDebugMessageLog(3, 0, NULL, types, NULL, NULL, NULL, NULL);
    CHECK(types[0] == GL_DEBUG_TYPE_MARKER && types[1] == GL_DEBUG_TYPE_PUSH_GROUP && types[2] == GL_DEBUG_TYPE_POP_GROUP,
          "immediate messages");
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    glCallList(l); /* the list holds only glDisable */
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT) == GL_FALSE, "the list's glDisable ran");
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 0);
    CHECK_ERROR(GL_NO_ERROR);
    glDeleteLists(l, 1);
    /* glPushAttrib(ALL_ATTRIB_BITS) neither saves nor restores it */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glPopAttrib();
    CHECK(glIsEnabled(GL_DEBUG_OUTPUT) && glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS), "not in an attribute group");
    glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    /* between glBegin and glEnd every one is INVALID_OPERATION */
    drain();
    glBegin(GL_POINTS);
    glDebugMessageCallback(callback, NULL);
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 2, -1, "group");
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(getp(GL_DEBUG_CALLBACK_FUNCTION) == NULL, "no callback set inside glBegin");
    CHECK_EQ_INT(geti(GL_DEBUG_GROUP_STACK_DEPTH), 1);
    CHECK_EQ_INT(geti(GL_DEBUG_LOGGED_MESSAGES), 2); /* the two errors */
    glDisable(GL_DEBUG_OUTPUT);
    drain();
}

int main(void)
{
    OSMesaContext c = fixture_begin(0, 0);
    test_defaults();
    test_callback();
    test_log();
    test_insert();
    test_control();
    test_groups();
    test_labels();
    test_sharing(c);
    test_lists_and_attribs();
    fixture_end(c);
    return check_finish("test_debug");
}
