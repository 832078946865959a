/* What a user of OpenGL writes instead of texrender for the receding
 * checker plane, as a whole process with nothing of texkit's in it (issue
 * 20's peer): libpng reads the texture (its simplified API), OSMesa's
 * llvmpipe builds its MIP levels (GL_GENERATE_MIPMAP) and draws the plane
 * of bench/texrender_vs_llvmpipe.sh (camera at (0, 1, 3) looking at
 * (0, 0, -5), a vertical field of view of 50 degrees, near 0.1, far 1000;
 * the plane 400 x 400 with the texture repeated 200 times, trilinear,
 * replace) into a WIDTH x HEIGHT RGBA8 buffer, and libpng writes it.
 *   texkit_bench_plain_glplane TEXTURE.png WIDTH HEIGHT OUTPUT.png
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char** argv) {
    if (argc != 5) {
        fprintf(stderr, "usage: texkit_bench_plain_glplane TEXTURE.png WIDTH HEIGHT OUTPUT.png\n");
        return 2;
    }
    const int w = atoi(argv[2]), h = atoi(argv[3]);
    png_image tex;
    memset(&tex, 0, sizeof tex);
    tex.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&tex, argv[1])) {
        fprintf(stderr, "plain_glplane: %s: %s\n", argv[1], tex.message);
        return 1;
    }
    tex.format = PNG_FORMAT_RGBA;
    unsigned char* texels = malloc(PNG_IMAGE_SIZE(tex));
    if (!png_image_finish_read(&tex, NULL, texels, 0, NULL)) {
        fprintf(stderr, "plain_glplane: %s: %s\n", argv[1], tex.message);
        return 1;
    }

    unsigned char* fb = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "plain_glplane: cannot make an OSMesa context\n");
        return 1;
    }
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, (GLsizei)tex.width, (GLsizei)tex.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, w, h);
    glClearColor(0.5f, 0.6f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double n = 0.1, f = 1000, top = n * tan(50 * M_PI / 360);
    glFrustum(-top * w / h, top * w / h, -top, top, n, f);
    /* The view of an eye at (0, 1, 3) looking at (0, 0, -5), y up. */
    const double ez[3] = {0, 1.0 / sqrt(65), 8.0 / sqrt(65)}; /* (eye - at) normalised */
    const double ex[3] = {1, 0, 0}, ey[3] = {0, ez[2], -ez[1]};
    const double eye[3] = {0, 1, 3};
    const GLdouble view[16] = {ex[0], ey[0], ez[0], 0, ex[1], ey[1], ez[1], 0, ex[2], ey[2], ez[2], 0,
                               -(ex[1] * eye[1] + ex[2] * eye[2]), -(ey[1] * eye[1] + ey[2] * eye[2]),
                               -(ez[1] * eye[1] + ez[2] * eye[2]), 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view);
    glBegin(GL_QUADS);
    glTexCoord2d(0, 0), glVertex3d(-200, 0, 200);
    glTexCoord2d(200, 0), glVertex3d(200, 0, 200);
    glTexCoord2d(200, 200), glVertex3d(200, 0, -200);
    glTexCoord2d(0, 200), glVertex3d(-200, 0, -200);
    glEnd();
    glFinish();

    png_image out;
    memset(&out, 0, sizeof out);
    out.version = PNG_IMAGE_VERSION;
    out.width = (png_uint_32)w;
    out.height = (png_uint_32)h;
    out.format = PNG_FORMAT_RGBA;
    /* GL's rows run bottom-up: a negative stride writes them top-down. */
    if (!png_image_write_to_file(&out, argv[4], 0, fb, -(png_int_32)w * 4, NULL)) {
        fprintf(stderr, "plain_glplane: %s: %s\n", argv[4], out.message);
        return 1;
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
