/* pngcmp.c: pngcmp A.png B.png: exit 0 if the two images have the same
 * size and the same pixels (the file bytes may differ with the zlib). */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char *load(const char *path, png_uint_32 *w, png_uint_32 *h)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path))
        return NULL;
    img.format = PNG_FORMAT_RGB;
    unsigned char *px = malloc(PNG_IMAGE_SIZE(img));
    if (!px || !png_image_finish_read(&img, NULL, px, 0, NULL)) {
        free(px);
        return NULL;
    }
    *w = img.width;
    *h = img.height;
    return px;
}

int main(int argc, char **argv)
{
    if (argc != 3) { fprintf(stderr, "usage: pngcmp a.png b.png\n"); return 2; }
    png_uint_32 wa, ha, wb, hb;
    unsigned char *a = load(argv[1], &wa, &ha), *b = load(argv[2], &wb, &hb);
    if (!a || !b) { printf("FAIL: cannot read %s\n", a ? argv[2] : argv[1]); return 1; }
    if (wa != wb || ha != hb) { printf("FAIL: %ux%u vs %ux%u\n", wa, ha, wb, hb); return 1; }
    size_t n = (size_t)wa * ha * 3, diff = 0;
    for (size_t i = 0; i < n; i++) diff += a[i] != b[i];
    printf("pngcmp: %ux%u, %zu differing bytes: %d passed, %d failed\n", wa, ha, diff, diff == 0, diff != 0);
    free(a);
    free(b);
    return diff ? 1 : 0;
}
