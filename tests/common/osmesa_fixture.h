/* osmesa_fixture.h: a small current OSMesa context for tests. */
#ifndef IL_TEST_OSMESA_FIXTURE_H
#define IL_TEST_OSMESA_FIXTURE_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

static unsigned char fixture_buffer[64 * 64 * 4];

static OSMesaContext fixture_begin(int depth_bits, int stencil_bits)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, stencil_bits, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, fixture_buffer, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "cannot create an OSMesa context\n");
        exit(2);
    }
    return c;
}

static void fixture_end(OSMesaContext c)
{
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

#endif
