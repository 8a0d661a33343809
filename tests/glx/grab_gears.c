/* grab_gears.c: read the top-left 300 x 300 of the screen (where glxgears'
 * window opens) and check it shows three lit gears: many red, green and
 * blue pixels, each in more than one shade (lighting, not flat colour). */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy)
        return 2;
    XImage *img = XGetImage(dpy, DefaultRootWindow(dpy), 0, 0, 300, 300, AllPlanes, ZPixmap);
    if (!img)
        return 2;
    long count[3] = { 0 };
    int lo[3] = { 256, 256, 256 }, hi[3] = { -1, -1, -1 };
    for (int y = 0; y < 300; y++)
        for (int x = 0; x < 300; x++) {
            unsigned long p = XGetPixel(img, x, y);
            int c[3] = { (int)(p >> 16) & 255, (int)(p >> 8) & 255, (int)p & 255 };
            for (int k = 0; k < 3; k++)
                if (c[k] > 40 && c[k] > 2 * c[(k + 1) % 3] && c[k] > 2 * c[(k + 2) % 3]) {
                    count[k]++;
                    if (c[k] < lo[k]) lo[k] = c[k];
                    if (c[k] > hi[k]) hi[k] = c[k];
                }
        }
    XDestroyImage(img);
    XCloseDisplay(dpy);
    int ok = 1;
    for (int k = 0; k < 3; k++) {
        printf("%s gear: %ld pixels, shades %d..%d\n", k == 0 ? "red" : k == 1 ? "green" : "blue",
               count[k], lo[k], hi[k]);
        ok &= count[k] > 1500 && hi[k] - lo[k] > 60;
    }
    printf("grab_gears: %d passed, %d failed\n", ok, !ok);
    return ok ? 0 : 1;
}
