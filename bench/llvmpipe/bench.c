/* bench: the four benchmark scenes of bench/scenes/ (*.toml) drawn with
 * fixed-function OpenGL 1.x by Mesa's llvmpipe through OSMesa, timed.
 *
 *   bench SCENE [--size WxH] [--frames N] [--out FILE.png] [--root DIR]
 *
 * SCENE is cube, fill, triangles or spot (see bench/README.md for what each
 * draws). The program creates an OSMesa context (RGBA8, 24-bit depth, 8-bit
 * stencil, compat profile), loads and uploads the textures and meshes, renders
 * one warm-up frame (not timed), then renders frames 0 .. N-1 -- each one
 * glClear(colour | depth), the scene's draw calls for pose k, glFinish -- and
 * times that loop with CLOCK_MONOTONIC. Frame k is frame k of baft's
 * animation of the same scene file. The last line printed is
 *
 *   <scene>: <F> frames/s, <M> Mpixels/s        (M = W * H * F / 1e6)
 *
 * --out writes the last frame rendered (frame N-1) as an RGB PNG, top row
 * first, to compare with `baft render bench/scenes/SCENE.toml --frame N-1`.
 * --root is the repository root holding assets/ and bench/scenes/ (default:
 * found from this executable's path, ROOT/bench/llvmpipe/build/bench).
 * llvmpipe's thread count comes from the environment (LP_NUM_THREADS; 0 =
 * rasterize on the calling thread). */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <png.h>

#include <errno.h>
#include <libgen.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* ------------------------------------------------------------------------ */
/* small helpers                                                            */
/* ------------------------------------------------------------------------ */

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("bench: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(1);
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) die("out of memory");
    return p;
}

static void *xrealloc(void *p, size_t n)
{
    p = realloc(p, n ? n : 1);
    if (!p) die("out of memory");
    return p;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static char g_root[PATH_MAX / 2]; /* repository root */
static int g_w = 1920, g_h = 1080;

/* A path below the repository root (valid until the fourth call after). */
static const char *asset(const char *rel)
{
    static char buf[4][PATH_MAX];
    static int next;
    char *b = buf[next++ % 4];
    if (strlen(g_root) + 1 + strlen(rel) >= PATH_MAX) die("path too long: %s/%s", g_root, rel);
    snprintf(b, PATH_MAX, "%.2000s/%.2000s", g_root, rel);
    return b;
}

/* ------------------------------------------------------------------------ */
/* images: 8-bit RGB, row 0 is the bottom row (t = 0), as GL wants them     */
/* ------------------------------------------------------------------------ */

typedef struct {
    int w, h;
    unsigned char *px; /* w * h * 3 bytes */
} Image;

static Image image_new(int w, int h)
{
    Image im = {w, h, xmalloc((size_t)w * h * 3)};
    return im;
}

/* libpng's warnings (e.g. about the cow texture's colour profile) are not ours to fix. */
static void png_quiet(png_structp png, png_const_charp msg) { (void)png, (void)msg; }

/* Reads a PNG as RGB (grey and palette expanded, alpha dropped, 16 bits
 * reduced to 8), bottom row first: t = 0 is the picture's bottom, as baft
 * stores textures. Every texture of the benchmark is RGB. */
static Image load_png(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) die("cannot open %s: %s", path, strerror(errno));
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, png_quiet);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) die("libpng: cannot initialise");
    if (setjmp(png_jmpbuf(png))) die("%s: not a readable PNG", path);
    png_init_io(png, f);
    png_read_info(png, info);
    int type = png_get_color_type(png, info);
    png_set_strip_16(png);
    png_set_packing(png);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
    png_read_update_info(png, info);
    Image im = image_new((int)png_get_image_width(png, info), (int)png_get_image_height(png, info));
    if (png_get_rowbytes(png, info) != (size_t)im.w * 3) die("%s: unexpected PNG layout", path);
    png_bytep *rows = xmalloc(sizeof *rows * im.h);
    for (int y = 0; y < im.h; y++) rows[y] = im.px + (size_t)(im.h - 1 - y) * im.w * 3; /* flip */
    png_read_image(png, rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    fclose(f);
    return im;
}

/* Writes the framebuffer (the last frame) as an RGB PNG, top row first. */
static void save_framebuffer_png(const char *path)
{
    size_t stride = (size_t)g_w * 3;
    unsigned char *px = xmalloc(stride * g_h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, g_w, g_h, GL_RGB, GL_UNSIGNED_BYTE, px); /* bottom row first */
    FILE *f = fopen(path, "wb");
    if (!f) die("cannot create %s: %s", path, strerror(errno));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) die("libpng: cannot initialise");
    if (setjmp(png_jmpbuf(png))) die("libpng: error writing %s", path);
    png_bytep *rows = xmalloc(sizeof *rows * g_h);
    for (int y = 0; y < g_h; y++) rows[y] = px + stride * (size_t)(g_h - 1 - y);
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)g_w, (png_uint_32)g_h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    if (fclose(f) != 0) die("error writing %s", path);
    free(rows);
    free(px);
}

/* The lecture's procedural textures, 64x64, as baft makes them: the 8x8-texel
 * black and yellow checkerboard (black at the origin), and fakeSphere(s, t) =
 * 1 - r/0.3 for r < 0.3, else 0.2, sampled at texel centres. */
static Image checkerboard(void)
{
    Image im = image_new(64, 64);
    for (int i = 0; i < 64; i++)
        for (int j = 0; j < 64; j++) {
            unsigned char c = ((i / 8 + j / 8) % 2) ? 255 : 0, *p = im.px + 3 * (i * 64 + j);
            p[0] = c, p[1] = c, p[2] = 0;
        }
    return im;
}

static Image fake_sphere(void)
{
    Image im = image_new(64, 64);
    for (int i = 0; i < 64; i++)
        for (int j = 0; j < 64; j++) {
            double s = (j + 0.5) / 64.0, t = (i + 0.5) / 64.0;
            double r = sqrt((s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5));
            double v = r < 0.3 ? 1.0 - r / 0.3 : 0.2;
            unsigned char g = (unsigned char)floor(255.0 * v + 0.5), *p = im.px + 3 * (i * 64 + j);
            p[0] = g, p[1] = g, p[2] = g;
        }
    return im;
}

/* One box-filter step for power-of-two sizes: each texel of the next level is
 * the mean of a 2x2 block, rounded half up, (a + b + c + d + 2) >> 2, or of a
 * pair once one side is 1 -- the same levels baft's "box" mipmaps give. */
static Image box_half(const Image *src)
{
    int w = src->w > 1 ? src->w / 2 : 1, h = src->h > 1 ? src->h / 2 : 1;
    int dx = src->w > 1 ? 1 : 0, dy = src->h > 1 ? 1 : 0; /* second tap along x, y */
    int n = (1 + dx) * (1 + dy);
    Image dst = image_new(w, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) {
                int x0 = x * (1 + dx), y0 = y * (1 + dy), sum = 0;
                for (int b = 0; b <= dy; b++)
                    for (int a = 0; a <= dx; a++)
                        sum += src->px[((size_t)(y0 + b) * src->w + x0 + a) * 3 + c];
                dst.px[((size_t)y * w + x) * 3 + c] = (unsigned char)((sum + n / 2) / n);
            }
    return dst;
}

/* Uploads an RGB image as a GL_RGB8 texture with REPEAT wrapping; with a
 * mipmap minification filter the full chain of box-filtered levels. */
static GLuint make_texture(Image img, GLenum min_filter, GLenum mag_filter)
{
    int mipmapped = min_filter != GL_NEAREST && min_filter != GL_LINEAR;
    if (mipmapped && ((img.w & (img.w - 1)) || (img.h & (img.h - 1))))
        die("mipmapped textures must have power-of-two sizes (%dx%d)", img.w, img.h);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag_filter);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int level = 0;; level++) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, img.w, img.h, 0, GL_RGB, GL_UNSIGNED_BYTE, img.px);
        if (!mipmapped || (img.w == 1 && img.h == 1)) break;
        Image next = box_half(&img);
        free(img.px);
        img = next;
    }
    free(img.px);
    if (glGetError() != GL_NO_ERROR) die("texture upload failed");
    return tex;
}

/* ------------------------------------------------------------------------ */
/* meshes: OBJ (v, vt, vn, f) read into independent triangles               */
/* ------------------------------------------------------------------------ */

typedef struct { float x, y, z; } Vec3;

static float v3dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static Vec3 v3unit(Vec3 a)
{
    float l = sqrtf(v3dot(a, a));
    return l > 0 ? (Vec3){a.x / l, a.y / l, a.z / l} : (Vec3){0, 0, 0};
}

/* A face corner: indices into the file's positions, texcoords and normals (-1: none). */
typedef struct { int p, t, n; } Corner;

/* Triangles ready for glDrawArrays: 3 * ntri vertices, each with position,
 * normal and texture coordinates. */
typedef struct {
    float *pos, *nrm, *tex;
    int nvert;
} Mesh;

/* Appends `item` (size bytes) to a growing array. */
static void push(void **arr, int *n, int *cap, const void *item, size_t size)
{
    if (*n == *cap) {
        *cap = *cap ? 2 * *cap : 1024;
        *arr = xrealloc(*arr, size * (size_t)*cap);
    }
    memcpy((char *)*arr + size * (size_t)(*n)++, item, size);
}

/* An OBJ index (1-based, or negative: relative to the end) as 0-based. */
static int obj_index(const char *s, int count, const char *path, int line)
{
    long i = strtol(s, NULL, 10);
    if (i < 0) i += count + 1;
    if (i < 1 || i > count) die("%s:%d: index %s out of range", path, line, s);
    return (int)i - 1;
}

/* Reads an OBJ's positions, texture coordinates, normals and faces (other
 * statements are ignored); polygons are fanned from their first corner, as
 * baft does. If the file has no normals, smooth normals are computed the way
 * baft computes them (crease angle 60 degrees): each corner gets the
 * normalised sum of the unit (Newell) normals of the faces around its
 * position that are within 60 degrees of its own face. */
static Mesh load_obj(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) die("cannot open %s: %s", path, strerror(errno));
    Vec3 *v = NULL, *vn = NULL;
    float(*vt)[2] = NULL;
    Corner *corners = NULL; /* every face's corners, one after another */
    int *face_start = NULL; /* face i: corners[face_start[i] .. face_start[i + 1]) */
    int nv = 0, cv = 0, nvt = 0, cvt = 0, nvn = 0, cvn = 0, nc = 0, cc = 0, nf = 0, cf = 0;
    char buf[4096];
    for (int line = 1; fgets(buf, sizeof buf, f); line++) {
        char *save = NULL, *tok = strtok_r(buf, " \t\r\n", &save);
        if (!tok) continue;
        if (!strcmp(tok, "v") || !strcmp(tok, "vn") || !strcmp(tok, "vt")) {
            float x[3] = {0, 0, 0};
            for (int k = 0; k < 3; k++) {
                char *a = strtok_r(NULL, " \t\r\n", &save);
                if (a) x[k] = strtof(a, NULL);
            }
            if (tok[1] == 0) push((void **)&v, &nv, &cv, x, sizeof(Vec3));
            else if (tok[1] == 'n') push((void **)&vn, &nvn, &cvn, x, sizeof(Vec3));
            else push((void **)&vt, &nvt, &cvt, x, sizeof(float[2]));
        } else if (!strcmp(tok, "f")) {
            push((void **)&face_start, &nf, &cf, &nc, sizeof(int));
            int count = 0;
            for (char *a; (a = strtok_r(NULL, " \t\r\n", &save)); count++) {
                Corner c = {obj_index(a, nv, path, line), -1, -1};
                char *s1 = strchr(a, '/');
                if (s1 && s1[1] != '/' && s1[1]) c.t = obj_index(s1 + 1, nvt, path, line);
                char *s2 = s1 ? strchr(s1 + 1, '/') : NULL;
                if (s2 && s2[1]) c.n = obj_index(s2 + 1, nvn, path, line);
                push((void **)&corners, &nc, &cc, &c, sizeof c);
            }
            if (count < 3) die("%s:%d: a face needs three corners", path, line);
        }
    }
    fclose(f);
    push((void **)&face_start, &nf, &cf, &nc, sizeof(int)); /* sentinel */
    nf--;

    /* Normals per corner: the file's, or computed. */
    Vec3 *corner_n = xmalloc(sizeof(Vec3) * (size_t)nc);
    int have_normals = 1;
    for (int i = 0; i < nc; i++) have_normals &= corners[i].n >= 0;
    if (have_normals) {
        for (int i = 0; i < nc; i++) corner_n[i] = vn[corners[i].n];
    } else {
        Vec3 *face_n = xmalloc(sizeof(Vec3) * (size_t)nf);
        for (int i = 0; i < nf; i++) { /* Newell's method */
            Vec3 s = {0, 0, 0};
            int n = face_start[i + 1] - face_start[i];
            for (int k = 0; k < n; k++) {
                Vec3 a = v[corners[face_start[i] + k].p], b = v[corners[face_start[i] + (k + 1) % n].p];
                s.x += (a.y - b.y) * (a.z + b.z);
                s.y += (a.z - b.z) * (a.x + b.x);
                s.z += (a.x - b.x) * (a.y + b.y);
            }
            face_n[i] = v3unit(s);
        }
        /* the faces around each position, as offsets into one list */
        int *first = calloc((size_t)nv + 1, sizeof(int)), *fill = calloc((size_t)nv, sizeof(int));
        int *around = xmalloc(sizeof(int) * (size_t)nc);
        if (!first || !fill) die("out of memory");
        for (int i = 0; i < nc; i++) first[corners[i].p + 1]++;
        for (int p = 0; p < nv; p++) first[p + 1] += first[p];
        for (int i = 0; i < nf; i++)
            for (int k = face_start[i]; k < face_start[i + 1]; k++) {
                int p = corners[k].p;
                around[first[p] + fill[p]++] = i;
            }
        const float cos_crease = cosf(60.0f * (float)M_PI / 180.0f);
        for (int i = 0; i < nf; i++)
            for (int k = face_start[i]; k < face_start[i + 1]; k++) {
                int p = corners[k].p;
                Vec3 sum = {0, 0, 0};
                for (int a = first[p]; a < first[p + 1]; a++) {
                    Vec3 o = face_n[around[a]];
                    if (around[a] == i || v3dot(face_n[i], o) >= cos_crease)
                        sum.x += o.x, sum.y += o.y, sum.z += o.z;
                }
                corner_n[k] = sum.x == 0 && sum.y == 0 && sum.z == 0 ? face_n[i] : v3unit(sum);
            }
        free(face_n);
        free(first);
        free(fill);
        free(around);
    }

    /* Fan the faces into triangles. */
    Mesh m = {0};
    for (int i = 0; i < nf; i++) m.nvert += 3 * (face_start[i + 1] - face_start[i] - 2);
    m.pos = xmalloc(sizeof(float) * 3 * (size_t)m.nvert);
    m.nrm = xmalloc(sizeof(float) * 3 * (size_t)m.nvert);
    m.tex = xmalloc(sizeof(float) * 2 * (size_t)m.nvert);
    int out = 0;
    for (int i = 0; i < nf; i++)
        for (int k = face_start[i] + 1; k + 1 < face_start[i + 1]; k++) {
            int tri[3] = {face_start[i], k, k + 1};
            for (int c = 0; c < 3; c++, out++) {
                const Corner *cr = &corners[tri[c]];
                memcpy(m.pos + 3 * out, &v[cr->p], sizeof(Vec3));
                memcpy(m.nrm + 3 * out, &corner_n[tri[c]], sizeof(Vec3));
                m.tex[2 * out] = cr->t >= 0 ? vt[cr->t][0] : 0.0f;
                m.tex[2 * out + 1] = cr->t >= 0 ? vt[cr->t][1] : 0.0f;
            }
        }
    free(v), free(vt), free(vn), free(corners), free(face_start), free(corner_n);
    return m;
}

/* Draws a mesh's triangles from client-side vertex arrays (GL 1.1). */
static void draw_mesh(const Mesh *m)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->pos);
    glNormalPointer(GL_FLOAT, 0, m->nrm);
    glTexCoordPointer(2, GL_FLOAT, 0, m->tex);
    glDrawArrays(GL_TRIANGLES, 0, m->nvert);
}

/* ------------------------------------------------------------------------ */
/* lighting state shared by the lit scenes                                  */
/* ------------------------------------------------------------------------ */

static void set_material(const GLfloat ambient[4], const GLfloat diffuse[4], const GLfloat specular[4],
                         GLfloat shininess)
{
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

/* Light 0, directional; its direction (towards the light, world space) is
 * given per frame with the view matrix current, like baft's world lights. */
static void set_light0(const GLfloat ambient[4], const GLfloat diffuse[4], const GLfloat specular[4])
{
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE); /* baft's `normalize = true` */
}

static double aspect(void) { return (double)g_w / g_h; }

/* ------------------------------------------------------------------------ */
/* cube: the lecture's textured cube (bench/scenes/cube.toml)               */
/* ------------------------------------------------------------------------ */

static GLuint cube_tex[6];

static void cube_setup(void)
{
    /* one texture per face, in the order top, right, front, back, left, bottom */
    cube_tex[0] = make_texture(checkerboard(), GL_NEAREST, GL_NEAREST);
    cube_tex[1] = make_texture(load_png(asset("assets/textures/mandrill.png")), GL_NEAREST, GL_NEAREST);
    cube_tex[2] = make_texture(fake_sphere(), GL_NEAREST, GL_NEAREST);
    /* Pillow's decodes of the scene's JPEGs (assets/reference/MANIFEST.txt) */
    cube_tex[3] = make_texture(load_png(asset("assets/reference/earth.png")), GL_NEAREST, GL_NEAREST);
    cube_tex[4] = make_texture(load_png(asset("assets/reference/cube_posz.png")), GL_NEAREST, GL_NEAREST);
    cube_tex[5] = make_texture(load_png(asset("assets/reference/spheremap.png")), GL_NEAREST, GL_NEAREST);
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, aspect(), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

static void cube_frame(int k)
{
    /* the textbook's faces: four corners (x, y, z) and their (s, t) each */
    static const float face[6][4][5] = {
        {{-1, 1, -1, -1, -1}, {-1, 1, 1, -1, 2}, {1, 1, 1, 2, 2}, {1, 1, -1, 2, -1}},   /* top: 3x3 */
        {{1, -1, 1, 0, 0}, {1, -1, -1, 0, 2}, {1, 1, -1, 2, 2}, {1, 1, 1, 2, 0}},       /* right: 2x2 */
        {{-1, -1, 1, 0, 0}, {1, -1, 1, 1, 0}, {1, 1, 1, 1, 1}, {-1, 1, 1, 0, 1}},       /* front */
        {{1, -1, -1, 0, 0}, {-1, -1, -1, 1, 0}, {-1, 1, -1, 1, 1}, {1, 1, -1, 0, 1}},   /* back */
        {{-1, -1, -1, 0, 0}, {-1, -1, 1, 1, 0}, {-1, 1, 1, 1, 1}, {-1, 1, -1, 0, 1}},   /* left */
        {{-1, -1, 1, 0, 0}, {-1, -1, -1, 0, 1}, {1, -1, -1, 1, 1}, {1, -1, 1, 1, 0}},   /* bottom */
    };
    glLoadIdentity();
    glTranslated(0, 0, -4);
    glRotated(30.0 + 1.0 * k, 1, 0, 0);  /* xAngle += xSpeed */
    glRotated(-30.0 + 2.0 * k, 0, 1, 0); /* yAngle += ySpeed */
    for (int q = 0; q < 6; q++) {
        glBindTexture(GL_TEXTURE_2D, cube_tex[q]);
        glBegin(GL_QUADS);
        for (int c = 0; c < 4; c++) {
            glTexCoord2f(face[q][c][3], face[q][c][4]);
            glVertex3f(face[q][c][0], face[q][c][1], face[q][c][2]);
        }
        glEnd();
    }
}

/* ------------------------------------------------------------------------ */
/* fill: a full-screen trilinear quad drawn 8 times (bench/scenes/fill.toml) */
/* ------------------------------------------------------------------------ */

#define FILL_LAYERS 8
/* texture repeats across the width of layer i: lambda = log2(S * 512 / 1920) */
static const float fill_repeats[FILL_LAYERS] = {18.25f, 15.0f, 12.25f, 10.0f, 8.25f, 6.75f, 5.5f, 4.5f};

static void fill_setup(void)
{
    glBindTexture(GL_TEXTURE_2D, make_texture(load_png(asset("assets/textures/mandrill.png")),
                                              GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR));
    glClearColor(0, 0, 0, 1);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void fill_frame(int k)
{
    for (int i = 0; i < FILL_LAYERS; i++) {
        float hs = fill_repeats[i] / 2, ht = fill_repeats[i] * 9 / 32; /* square texels at 16:9 */
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glRotated(15.0 * i + (i % 2 ? -0.5 : 0.5) * k, 0, 0, 1);
        glMatrixMode(GL_MODELVIEW);
        glBegin(GL_QUADS);
        glTexCoord2f(-hs, -ht), glVertex2f(-1, -1);
        glTexCoord2f(hs, -ht), glVertex2f(1, -1);
        glTexCoord2f(hs, ht), glVertex2f(1, 1);
        glTexCoord2f(-hs, ht), glVertex2f(-1, 1);
        glEnd();
    }
}

/* ------------------------------------------------------------------------ */
/* triangles: 20,000 small lit, textured triangles (triangles.toml)         */
/* ------------------------------------------------------------------------ */

static Mesh grid;

static void triangles_setup(void)
{
    static const GLfloat global_ambient[4] = {0.2f, 0.2f, 0.2f, 1};
    static const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1}, grey[4] = {0.9f, 0.9f, 0.9f, 1};
    grid = load_obj(asset("bench/scenes/grid_20000.obj"));
    glBindTexture(GL_TEXTURE_2D, make_texture(load_png(asset("assets/textures/mandrill.png")),
                                              GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR));
    glClearColor(0.12f, 0.12f, 0.16f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    set_light0(black, white, black);
    set_material(white, grey, black, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, aspect(), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void triangles_frame(int k)
{
    static const GLfloat towards_light[4] = {0.3f, 0.6f, 1.0f, 0};
    glLoadIdentity();
    gluLookAt(0, 0, 6, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, towards_light);
    glRotated(-35.0, 1, 0, 0);
    glRotated(0.0 + 1.0 * k, 0, 0, 1);
    draw_mesh(&grid);
}

/* ------------------------------------------------------------------------ */
/* spot: the cow, lit and mipmapped (bench/scenes/spot.toml)                */
/* ------------------------------------------------------------------------ */

static Mesh cow;

static void spot_setup(void)
{
    static const GLfloat global_ambient[4] = {0.25f, 0.25f, 0.28f, 1};
    static const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    static const GLfloat diffuse[4] = {0.85f, 0.85f, 0.8f, 1}, specular[4] = {0.3f, 0.3f, 0.3f, 1};
    cow = load_obj(asset("assets/models/spot/spot_triangulated.obj"));
    glBindTexture(GL_TEXTURE_2D, make_texture(load_png(asset("assets/models/spot/spot_texture.png")),
                                              GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR));
    glClearColor(0.55f, 0.7f, 0.85f, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    set_light0(black, diffuse, specular);
    set_material(white, white, black, 1); /* spot.mtl: Ka = Kd = 1, Ks = 0, Ns = 1 */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, aspect(), 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void spot_frame(int k)
{
    static const GLfloat towards_light[4] = {0.6f, 1.0f, 0.8f, 0};
    glLoadIdentity();
    gluLookAt(2.3, 1.1, 2.8, 0.0, 0.1, 0.15, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, towards_light);
    glRotated(250.0 + 2.0 * k, 0, 1, 0);
    draw_mesh(&cow);
}

/* ------------------------------------------------------------------------ */
/* main                                                                     */
/* ------------------------------------------------------------------------ */

typedef struct {
    const char *name;
    void (*setup)(void);
    void (*frame)(int k);
} Scene;

static const Scene scenes[] = {
    {"cube", cube_setup, cube_frame},
    {"fill", fill_setup, fill_frame},
    {"triangles", triangles_setup, triangles_frame},
    {"spot", spot_setup, spot_frame},
};

static void usage(void)
{
    die("usage: bench cube|fill|triangles|spot [--size WxH] [--frames N] [--out FILE.png] [--root DIR]");
}

/* The default root: ROOT of the executable's path ROOT/bench/llvmpipe/build/bench. */
static void default_root(void)
{
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) die("cannot find the executable's path; give --root");
    exe[n] = 0;
    char *dir = exe;
    for (int up = 0; up < 4; up++) dir = dirname(dir);
    snprintf(g_root, sizeof g_root, "%s", dir);
}

int main(int argc, char **argv)
{
    const Scene *scene = NULL;
    const char *out = NULL;
    int frames = 30;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--size") && i + 1 < argc) {
            if (sscanf(argv[++i], "%dx%d", &g_w, &g_h) != 2 || g_w < 1 || g_h < 1 || g_w > 16384 || g_h > 16384)
                die("--size wants WxH, e.g. 1920x1080");
        } else if (!strcmp(a, "--frames") && i + 1 < argc) {
            frames = atoi(argv[++i]);
            if (frames < 1) die("--frames wants a positive number");
        } else if (!strcmp(a, "--out") && i + 1 < argc) {
            out = argv[++i];
        } else if (!strcmp(a, "--root") && i + 1 < argc) {
            snprintf(g_root, sizeof g_root, "%s", argv[++i]);
        } else if (a[0] != '-' && !scene) {
            for (size_t s = 0; s < sizeof scenes / sizeof scenes[0]; s++)
                if (!strcmp(a, scenes[s].name)) scene = &scenes[s];
            if (!scene) usage();
        } else {
            usage();
        }
    }
    if (!scene) usage();
    if (!g_root[0]) default_root();
    if (access(asset("assets"), R_OK) != 0) die("no assets/ under %s; give --root", g_root);

    /* The context: llvmpipe, RGBA8 colour, 24-bit depth, 8-bit stencil. */
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!ctx) die("OSMesaCreateContextAttribs failed");
    void *framebuffer = xmalloc((size_t)g_w * g_h * 4);
    if (!OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, g_w, g_h)) die("OSMesaMakeCurrent failed");
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    if (!renderer || !strstr(renderer, "llvmpipe")) die("GL_RENDERER is '%s', not llvmpipe", renderer);
    glViewport(0, 0, g_w, g_h);
    glDisable(GL_DITHER);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);

    scene->setup();
    if (glGetError() != GL_NO_ERROR) die("GL error in the setup of %s", scene->name);

    /* One warm-up frame (shaders compiled, textures resident), then N timed frames. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene->frame(0);
    glFinish();
    double t0 = now_seconds();
    for (int k = 0; k < frames; k++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene->frame(k);
        glFinish();
    }
    double seconds = now_seconds() - t0;
    if (glGetError() != GL_NO_ERROR) die("GL error while rendering %s", scene->name);
    if (out) save_framebuffer_png(out);

    const char *threads = getenv("LP_NUM_THREADS");
    double fps = frames / seconds;
    printf("# %s, %dx%d, LP_NUM_THREADS=%s: %d frames in %.3f s\n", renderer, g_w, g_h,
           threads ? threads : "(unset)", frames, seconds);
    printf("%s: %.2f frames/s, %.1f Mpixels/s\n", scene->name, fps, (double)g_w * g_h * fps / 1e6);
    OSMesaDestroyContext(ctx);
    free(framebuffer);
    return 0;
}
