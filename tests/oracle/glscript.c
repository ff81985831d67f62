/* glscript - render a line-based script of fixed-function GL calls with
 * Mesa llvmpipe through OSMesa and write the framebuffer as an 8-bit RGB PNG.
 *
 *   glscript SCRIPT.gl OUT.png
 *
 * This is the independent oracle for baft: it renders with real OpenGL and
 * never shares code with the renderer under test.  See README.md for the
 * script format and the list of commands and enums.
 */
#define _GNU_SOURCE 1
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ================================================================== */
/* diagnostics                                                         */
/* ================================================================== */
static const char *g_script = "?";
static int g_lineno;

static void fatal(const char *fmt, ...)
{
    va_list ap;
    if (g_lineno > 0)
        fprintf(stderr, "glscript: %s:%d: ", g_script, g_lineno);
    else
        fprintf(stderr, "glscript: ");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(1);
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) fatal("out of memory");
    return p;
}

/* ================================================================== */
/* enum table (values taken from the GL headers themselves)            */
/* ================================================================== */
#define E(x) {#x, (GLenum)(x)},
static const struct {
    const char *name;
    GLenum value;
} g_enums[] = {
    /* booleans, special values */
    E(GL_FALSE) E(GL_TRUE) E(GL_NONE)
    /* glClear bits */
    E(GL_COLOR_BUFFER_BIT) E(GL_DEPTH_BUFFER_BIT) E(GL_STENCIL_BUFFER_BIT) E(GL_ACCUM_BUFFER_BIT)
    /* primitives */
    E(GL_POINTS) E(GL_LINES) E(GL_LINE_LOOP) E(GL_LINE_STRIP) E(GL_TRIANGLES) E(GL_TRIANGLE_STRIP)
    E(GL_TRIANGLE_FAN) E(GL_QUADS) E(GL_QUAD_STRIP) E(GL_POLYGON)
    /* capabilities */
    E(GL_TEXTURE_1D) E(GL_TEXTURE_2D) E(GL_TEXTURE_CUBE_MAP) E(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    E(GL_DEPTH_TEST) E(GL_BLEND) E(GL_ALPHA_TEST) E(GL_CULL_FACE) E(GL_LIGHTING)
    E(GL_LIGHT0) E(GL_LIGHT1) E(GL_LIGHT2) E(GL_LIGHT3) E(GL_LIGHT4) E(GL_LIGHT5) E(GL_LIGHT6) E(GL_LIGHT7)
    E(GL_NORMALIZE) E(GL_RESCALE_NORMAL) E(GL_COLOR_MATERIAL) E(GL_COLOR_SUM)
    E(GL_TEXTURE_GEN_S) E(GL_TEXTURE_GEN_T) E(GL_TEXTURE_GEN_R) E(GL_TEXTURE_GEN_Q)
    E(GL_POLYGON_OFFSET_FILL) E(GL_POLYGON_OFFSET_LINE) E(GL_POLYGON_OFFSET_POINT)
    E(GL_FOG) E(GL_DITHER) E(GL_MULTISAMPLE) E(GL_SCISSOR_TEST) E(GL_STENCIL_TEST)
    E(GL_POINT_SMOOTH) E(GL_LINE_SMOOTH) E(GL_POLYGON_SMOOTH)
    /* stencil operations (GL_ZERO, GL_REPLACE: elsewhere) */
    E(GL_KEEP) E(GL_INCR) E(GL_DECR) E(GL_INVERT) E(GL_INCR_WRAP) E(GL_DECR_WRAP)
    /* matrix modes */
    E(GL_MODELVIEW) E(GL_PROJECTION) E(GL_TEXTURE)
    /* texture targets */
    E(GL_TEXTURE_CUBE_MAP_POSITIVE_X) E(GL_TEXTURE_CUBE_MAP_NEGATIVE_X)
    E(GL_TEXTURE_CUBE_MAP_POSITIVE_Y) E(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y)
    E(GL_TEXTURE_CUBE_MAP_POSITIVE_Z) E(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
    /* texture units */
    E(GL_TEXTURE0) E(GL_TEXTURE1) E(GL_TEXTURE2) E(GL_TEXTURE3)
    E(GL_TEXTURE4) E(GL_TEXTURE5) E(GL_TEXTURE6) E(GL_TEXTURE7)
    /* texture parameters */
    E(GL_TEXTURE_MIN_FILTER) E(GL_TEXTURE_MAG_FILTER) E(GL_TEXTURE_WRAP_S) E(GL_TEXTURE_WRAP_T)
    E(GL_TEXTURE_WRAP_R) E(GL_TEXTURE_BORDER_COLOR) E(GL_TEXTURE_MIN_LOD) E(GL_TEXTURE_MAX_LOD)
    E(GL_TEXTURE_BASE_LEVEL) E(GL_TEXTURE_MAX_LEVEL) E(GL_TEXTURE_LOD_BIAS) E(GL_GENERATE_MIPMAP)
    E(GL_TEXTURE_PRIORITY) E(GL_TEXTURE_MAX_ANISOTROPY_EXT)
    E(GL_TEXTURE_COMPARE_MODE) E(GL_TEXTURE_COMPARE_FUNC) E(GL_DEPTH_TEXTURE_MODE) E(GL_COMPARE_R_TO_TEXTURE)
    /* filters, wrap modes */
    E(GL_NEAREST) E(GL_LINEAR) E(GL_NEAREST_MIPMAP_NEAREST) E(GL_LINEAR_MIPMAP_NEAREST)
    E(GL_NEAREST_MIPMAP_LINEAR) E(GL_LINEAR_MIPMAP_LINEAR)
    E(GL_REPEAT) E(GL_CLAMP) E(GL_CLAMP_TO_EDGE) E(GL_CLAMP_TO_BORDER) E(GL_MIRRORED_REPEAT)
    /* texture environment */
    E(GL_TEXTURE_ENV) E(GL_TEXTURE_ENV_MODE) E(GL_TEXTURE_ENV_COLOR) E(GL_TEXTURE_FILTER_CONTROL)
    E(GL_MODULATE) E(GL_DECAL) E(GL_REPLACE) E(GL_ADD) /* GL_BLEND: see capabilities */
    E(GL_COMBINE) E(GL_COMBINE_RGB) E(GL_COMBINE_ALPHA) E(GL_RGB_SCALE) E(GL_ALPHA_SCALE)
    E(GL_SOURCE0_RGB) E(GL_SOURCE1_RGB) E(GL_SOURCE2_RGB)
    E(GL_SOURCE0_ALPHA) E(GL_SOURCE1_ALPHA) E(GL_SOURCE2_ALPHA)
    E(GL_SRC0_RGB) E(GL_SRC1_RGB) E(GL_SRC2_RGB) E(GL_SRC0_ALPHA) E(GL_SRC1_ALPHA) E(GL_SRC2_ALPHA)
    E(GL_OPERAND0_RGB) E(GL_OPERAND1_RGB) E(GL_OPERAND2_RGB)
    E(GL_OPERAND0_ALPHA) E(GL_OPERAND1_ALPHA) E(GL_OPERAND2_ALPHA)
    E(GL_INTERPOLATE) E(GL_ADD_SIGNED) E(GL_SUBTRACT) E(GL_DOT3_RGB) E(GL_DOT3_RGBA)
    E(GL_CONSTANT) E(GL_PRIMARY_COLOR) E(GL_PREVIOUS)
    /* blending (source/operand factors shared with combine) */
    E(GL_ZERO) E(GL_ONE) E(GL_SRC_COLOR) E(GL_ONE_MINUS_SRC_COLOR) E(GL_SRC_ALPHA) E(GL_ONE_MINUS_SRC_ALPHA)
    E(GL_DST_COLOR) E(GL_ONE_MINUS_DST_COLOR) E(GL_DST_ALPHA) E(GL_ONE_MINUS_DST_ALPHA)
    E(GL_SRC_ALPHA_SATURATE) E(GL_CONSTANT_COLOR) E(GL_ONE_MINUS_CONSTANT_COLOR)
    E(GL_CONSTANT_ALPHA) E(GL_ONE_MINUS_CONSTANT_ALPHA)
    E(GL_FUNC_ADD) E(GL_FUNC_SUBTRACT) E(GL_FUNC_REVERSE_SUBTRACT) E(GL_MIN) E(GL_MAX)
    /* comparison functions */
    E(GL_NEVER) E(GL_LESS) E(GL_EQUAL) E(GL_LEQUAL) E(GL_GREATER) E(GL_NOTEQUAL) E(GL_GEQUAL) E(GL_ALWAYS)
    /* shading, faces, polygon modes */
    E(GL_FLAT) E(GL_SMOOTH) E(GL_FRONT) E(GL_BACK) E(GL_FRONT_AND_BACK) E(GL_CW) E(GL_CCW)
    E(GL_POINT) E(GL_LINE) E(GL_FILL)
    /* lighting and materials */
    E(GL_AMBIENT) E(GL_DIFFUSE) E(GL_SPECULAR) E(GL_POSITION) E(GL_SPOT_DIRECTION) E(GL_SPOT_EXPONENT)
    E(GL_SPOT_CUTOFF) E(GL_CONSTANT_ATTENUATION) E(GL_LINEAR_ATTENUATION) E(GL_QUADRATIC_ATTENUATION)
    E(GL_EMISSION) E(GL_SHININESS) E(GL_AMBIENT_AND_DIFFUSE)
    E(GL_LIGHT_MODEL_AMBIENT) E(GL_LIGHT_MODEL_LOCAL_VIEWER) E(GL_LIGHT_MODEL_TWO_SIDE)
    E(GL_LIGHT_MODEL_COLOR_CONTROL) E(GL_SEPARATE_SPECULAR_COLOR) E(GL_SINGLE_COLOR)
    /* hints */
    E(GL_PERSPECTIVE_CORRECTION_HINT) E(GL_POINT_SMOOTH_HINT) E(GL_LINE_SMOOTH_HINT)
    E(GL_POLYGON_SMOOTH_HINT) E(GL_FOG_HINT) E(GL_GENERATE_MIPMAP_HINT)
    E(GL_FASTEST) E(GL_NICEST) E(GL_DONT_CARE)
    /* texgen */
    E(GL_S) E(GL_T) E(GL_R) E(GL_Q) E(GL_TEXTURE_GEN_MODE) E(GL_OBJECT_LINEAR) E(GL_EYE_LINEAR)
    E(GL_SPHERE_MAP) E(GL_NORMAL_MAP) E(GL_REFLECTION_MAP) E(GL_OBJECT_PLANE) E(GL_EYE_PLANE)
    /* fog */
    E(GL_FOG_MODE) E(GL_FOG_DENSITY) E(GL_FOG_START) E(GL_FOG_END) E(GL_FOG_COLOR) E(GL_EXP) E(GL_EXP2)
    /* internal formats (glCopyTexImage2D) */
    E(GL_RGB) E(GL_RGBA) E(GL_RGB8) E(GL_RGBA8) E(GL_LUMINANCE) E(GL_ALPHA) E(GL_LUMINANCE_ALPHA)
    E(GL_INTENSITY) E(GL_DEPTH_COMPONENT) E(GL_DEPTH_COMPONENT16) E(GL_DEPTH_COMPONENT24)
};
#undef E

static int enum_lookup(const char *name, GLenum *out)
{
    for (size_t k = 0; k < sizeof g_enums / sizeof g_enums[0]; k++)
        if (strcmp(g_enums[k].name, name) == 0) {
            *out = g_enums[k].value;
            return 1;
        }
    return 0;
}

static GLenum parse_enum(const char *tok)
{
    GLenum v;
    if (!enum_lookup(tok, &v)) fatal("unknown enum '%s'", tok);
    return v;
}

/* "GL_A|GL_B|..." */
static GLbitfield parse_bits(const char *tok)
{
    GLbitfield b = 0;
    char buf[256];
    if (strlen(tok) >= sizeof buf) fatal("token too long: '%s'", tok);
    strcpy(buf, tok);
    for (char *save = NULL, *p = strtok_r(buf, "|", &save); p; p = strtok_r(NULL, "|", &save))
        b |= parse_enum(p);
    return b;
}

/* ================================================================== */
/* numbers                                                             */
/* ================================================================== */
static int is_enum_token(const char *t) { return strncmp(t, "GL_", 3) == 0; }

static double strict_strtod(const char *t)
{
    char *end;
    errno = 0;
    double v = strtod(t, &end);
    if (end == t || *end || errno == ERANGE) fatal("bad number '%s'", t);
    return v;
}

/* double, or "a/b" (both in double, then divided) */
static double parse_double(const char *t)
{
    const char *slash = strchr(t + 1, '/');
    if (t[0] && slash) {
        char a[128];
        size_t n = (size_t)(slash - t);
        if (n >= sizeof a) fatal("bad number '%s'", t);
        memcpy(a, t, n);
        a[n] = 0;
        return strict_strtod(a) / strict_strtod(slash + 1);
    }
    return strict_strtod(t);
}

/* float: a plain literal is rounded once (strtof); "a/b" is divided in
 * double and then rounded to float, like C's (float)(a / b). */
static float parse_float(const char *t)
{
    if (t[0] && strchr(t + 1, '/')) return (float)parse_double(t);
    char *end;
    errno = 0;
    float v = strtof(t, &end);
    if (end == t || *end || errno == ERANGE) fatal("bad number '%s'", t);
    return v;
}

static long parse_int(const char *t)
{
    char *end;
    errno = 0;
    int base = (t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) ? 16 : 10;
    long v = strtol(t, &end, base);
    if (end == t || *end || errno == ERANGE) fatal("bad integer '%s'", t);
    return v;
}

static long parse_enum_or_int(const char *t) { return is_enum_token(t) ? (long)parse_enum(t) : parse_int(t); }
static float parse_enum_or_float(const char *t) { return is_enum_token(t) ? (float)parse_enum(t) : parse_float(t); }

static GLboolean parse_bool(const char *t)
{
    if (is_enum_token(t)) {
        GLenum v = parse_enum(t);
        if (v != GL_TRUE && v != GL_FALSE) fatal("expected GL_TRUE or GL_FALSE, got '%s'", t);
        return (GLboolean)v;
    }
    long v = parse_int(t);
    if (v != 0 && v != 1) fatal("expected a boolean (0/1/GL_TRUE/GL_FALSE), got '%s'", t);
    return (GLboolean)v;
}

/* ================================================================== */
/* context and output                                                  */
/* ================================================================== */
static OSMesaContext g_ctx;
static unsigned char *g_fb;
static int g_w, g_h;

static void bind_framebuffer(int w, int h)
{
    free(g_fb);
    g_fb = calloc((size_t)w * h, 4);
    if (!g_fb) fatal("out of memory");
    if (!OSMesaMakeCurrent(g_ctx, g_fb, GL_UNSIGNED_BYTE, w, h)) fatal("OSMesaMakeCurrent failed");
    g_w = w;
    g_h = h;
    glViewport(0, 0, w, h);
}

static void create_context(int w, int h)
{
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,           OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,          0};
    g_ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!g_ctx) fatal("OSMesaCreateContextAttribs failed");
    bind_framebuffer(w, h);
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    if (!renderer || !strstr(renderer, "llvmpipe"))
        fatal("GL_RENDERER is '%s', not llvmpipe", renderer ? renderer : "(null)");
    GLint samples = -1;
    glGetIntegerv(GL_SAMPLES, &samples);
    if (samples != 0) fatal("framebuffer has GL_SAMPLES=%d, expected 0", samples);
    glDisable(GL_DITHER);
    glDisable(GL_MULTISAMPLE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    if (getenv("GLSCRIPT_VERBOSE"))
        fprintf(stderr, "glscript: GL_RENDERER=%s GL_VERSION=%s\n", renderer, (const char *)glGetString(GL_VERSION));
}

static void save_png(const char *path)
{
    glFinish();
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) fatal("GL error 0x%04x before glReadPixels", err);
    size_t rowbytes = (size_t)g_w * 3;
    unsigned char *pix = xmalloc(rowbytes * g_h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, g_w, g_h, GL_RGB, GL_UNSIGNED_BYTE, pix); /* bottom row first */
    err = glGetError();
    if (err != GL_NO_ERROR) fatal("GL error 0x%04x in glReadPixels", err);

    FILE *f = fopen(path, "wb");
    if (!f) fatal("cannot create %s: %s", path, strerror(errno));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) fatal("libpng init failed");
    png_bytep *rows = xmalloc(sizeof(png_bytep) * g_h);
    for (int y = 0; y < g_h; y++) rows[y] = pix + rowbytes * (size_t)(g_h - 1 - y); /* flip: top first */
    if (setjmp(png_jmpbuf(png))) fatal("libpng error writing %s", path);
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)g_w, (png_uint_32)g_h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    if (fclose(f) != 0) fatal("error writing %s", path);
    free(rows);
    free(pix);
}

/* ================================================================== */
/* images                                                              */
/* ================================================================== */
/* Host-side image: c channels per texel, row 0 = first row given to GL (t = 0). */
typedef struct {
    int w, h, c;
    unsigned char *px;
} Img;

static Img img_new(int w, int h, int c)
{
    Img im = {w, h, c, NULL};
    size_t n = (size_t)w * h * c;
    im.px = calloc(n > 0 ? n : 1, 1);
    if (!im.px) fatal("out of memory");
    return im;
}

static void img_flip(Img *im)
{
    size_t rb = (size_t)im->w * im->c;
    unsigned char *tmp = xmalloc(rb);
    for (int y = 0; y < im->h / 2; y++) {
        unsigned char *a = im->px + rb * y, *b = im->px + rb * (im->h - 1 - y);
        memcpy(tmp, a, rb);
        memcpy(a, b, rb);
        memcpy(b, tmp, rb);
    }
    free(tmp);
}

static unsigned le16(const unsigned char *p) { return p[0] | (unsigned)p[1] << 8; }
static uint32_t le32(const unsigned char *p)
{
    return p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* BMP (uncompressed 8-bit paletted / 24-bit / 32-bit) -> RGBA, row 0 = bottom
 * of the picture (BMP's own storage order for positive heights). */
static Img read_bmp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) fatal("cannot open %s: %s", path, strerror(errno));
    if (fseek(f, 0, SEEK_END) != 0) fatal("cannot seek %s", path);
    long size = ftell(f);
    rewind(f);
    if (size < 54) fatal("%s: too small for a BMP", path);
    unsigned char *d = xmalloc((size_t)size);
    if (fread(d, 1, (size_t)size, f) != (size_t)size) fatal("%s: short read", path);
    fclose(f);
    if (d[0] != 'B' || d[1] != 'M') fatal("%s: not a BMP file", path);
    uint32_t data_off = le32(d + 10), hdr = le32(d + 14);
    int32_t w = (int32_t)le32(d + 18), hs = (int32_t)le32(d + 22);
    unsigned bpp = le16(d + 28);
    uint32_t comp = hdr >= 40 ? le32(d + 30) : 0;
    if (hdr < 40) fatal("%s: unsupported BMP header size %u", path, hdr);
    if (!((bpp == 8 || bpp == 24 || bpp == 32) && (comp == 0 || (comp == 3 && bpp == 32))))
        fatal("%s: unsupported BMP (bpp %u, compression %u)", path, bpp, comp);
    int h = hs < 0 ? -hs : hs;
    if (w <= 0 || h <= 0) fatal("%s: bad BMP size", path);
    size_t stride = (((size_t)w * bpp + 31) / 32) * 4;
    if ((size_t)data_off + stride * (size_t)h > (size_t)size) fatal("%s: truncated BMP", path);
    const unsigned char *palette = d + 14 + hdr;
    Img im = img_new(w, h, 4);
    for (int y = 0; y < h; y++) {
        const unsigned char *src = d + data_off + stride * y;
        int row = hs < 0 ? h - 1 - y : y; /* row 0 = bottom */
        unsigned char *dst = im.px + (size_t)row * w * 4;
        for (int x = 0; x < w; x++) {
            const unsigned char *s = bpp == 8 ? palette + 4 * src[x] : src + (size_t)x * (bpp / 8);
            dst[4 * x + 0] = s[2];
            dst[4 * x + 1] = s[1];
            dst[4 * x + 2] = s[0];
            dst[4 * x + 3] = 255; /* BMP alpha is ignored */
        }
    }
    free(d);
    return im;
}

/* PNG -> RGBA (no gamma handling), rows in file order (top first). */
static Img read_png(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) fatal("cannot open %s: %s", path, strerror(errno));
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) fatal("libpng init failed");
    Img im = {0, 0, 4, NULL};
    png_bytep *rows = NULL;
    if (setjmp(png_jmpbuf(png))) fatal("%s: libpng read error", path);
    png_init_io(png, f);
    png_read_info(png, info);
    int ct = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
    if (depth == 16) png_set_strip_16(png);
    if (ct == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (ct == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (ct == PNG_COLOR_TYPE_GRAY || ct == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    png_set_filler(png, 0xff, PNG_FILLER_AFTER); /* adds opaque alpha if none */
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    im.w = (int)png_get_image_width(png, info);
    im.h = (int)png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != (size_t)im.w * 4) fatal("%s: unexpected PNG row layout", path);
    im = img_new(im.w, im.h, 4);
    rows = xmalloc(sizeof(png_bytep) * im.h);
    for (int y = 0; y < im.h; y++) rows[y] = im.px + (size_t)y * im.w * 4;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    fclose(f);
    return im;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

/* bottom_up: row 0 = bottom row of the picture as displayed. */
static Img load_image_rgba(const char *path, int bottom_up)
{
    Img im;
    if (ends_with(path, ".bmp")) {
        im = read_bmp(path); /* bottom-up */
        if (!bottom_up) img_flip(&im);
    } else if (ends_with(path, ".png")) {
        im = read_png(path); /* top-down */
        if (bottom_up) img_flip(&im);
    } else {
        fatal("unsupported image type (need .bmp or .png): %s", path);
    }
    return im;
}

/* Texture formats accepted by the upload helpers. */
typedef struct {
    const char *name;
    GLint internal;   /* internalformat of glTexImage2D */
    GLenum format;    /* client pixel format */
    int channels;     /* bytes per texel in the client data */
    GLenum size_pname; /* level parameter that must read 8 */
} TexFormat;

static const TexFormat g_formats[] = {
    {"rgb", GL_RGB, GL_RGB, 3, GL_TEXTURE_RED_SIZE},
    {"rgba", GL_RGBA, GL_RGBA, 4, GL_TEXTURE_ALPHA_SIZE},
    {"luminance", GL_LUMINANCE, GL_LUMINANCE, 1, GL_TEXTURE_LUMINANCE_SIZE},
    {"alpha", GL_ALPHA, GL_ALPHA, 1, GL_TEXTURE_ALPHA_SIZE},
    {"luminance_alpha", GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 2, GL_TEXTURE_LUMINANCE_SIZE},
    {"intensity", GL_INTENSITY, GL_LUMINANCE, 1, GL_TEXTURE_INTENSITY_SIZE},
};

static const TexFormat *find_format(const char *name)
{
    for (size_t k = 0; k < sizeof g_formats / sizeof g_formats[0]; k++)
        if (strcmp(g_formats[k].name, name) == 0) return &g_formats[k];
    return NULL;
}

/* RGBA source -> client data of the format: rgb = RGB, rgba = RGBA,
 * luminance/intensity = R, alpha = A, luminance_alpha = (R, A). */
static Img rgba_to_format(const Img *src, const TexFormat *fmt)
{
    Img out = img_new(src->w, src->h, fmt->channels);
    size_t n = (size_t)src->w * src->h;
    for (size_t k = 0; k < n; k++) {
        const unsigned char *s = src->px + 4 * k;
        unsigned char *d = out.px + (size_t)fmt->channels * k;
        switch (fmt->internal) {
        case GL_RGB: d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; break;
        case GL_RGBA: memcpy(d, s, 4); break;
        case GL_ALPHA: d[0] = s[3]; break;
        case GL_LUMINANCE_ALPHA: d[0] = s[0]; d[1] = s[3]; break;
        default: d[0] = s[0]; break; /* luminance, intensity */
        }
    }
    return out;
}

/* One box-filter mip step (see README); per channel, integer arithmetic. */
/* One box-filter step to max(1, w/2) x max(1, h/2) (the GL 2.0 size rule for non-power-of-two
 * levels). Along an axis of n source texels reduced to m, output texel k covers the source interval
 * [k*n/m, (k+1)*n/m); each source texel is weighted by the length it overlaps, and the result is the
 * weighted mean rounded half up, all in exact integer arithmetic (lengths in units of 1/m). For
 * power-of-two sizes this is (a+b+c+d+2)>>2 over each 2x2 block, and (a+b+1)>>1 once a side is 1. */
typedef struct { int first, count; long w[4]; } Footprint;

static Footprint *footprints(int n, int m)
{
    Footprint *fp = xmalloc(sizeof(Footprint) * m);
    for (int k = 0; k < m; k++) {
        long lo = (long)k * n, hi = (long)(k + 1) * n; /* in units of 1/m source texels */
        fp[k].first = (int)(lo / m);
        fp[k].count = 0;
        for (int i = fp[k].first; (long)i * m < hi && i < n; i++) {
            long a = (long)i * m > lo ? (long)i * m : lo, b = (long)(i + 1) * m < hi ? (long)(i + 1) * m : hi;
            if (b <= a) continue;
            if (fp[k].count == 4) fatal("internal: mipmap footprint wider than 3 texels");
            fp[k].w[fp[k].count++] = b - a;
        }
    }
    return fp;
}

static Img box_half(const Img *s)
{
    int w = s->w > 1 ? s->w / 2 : 1, h = s->h > 1 ? s->h / 2 : 1, c = s->c;
    Img d = img_new(w, h, c);
    Footprint *fr = footprints(s->h, h), *fc = footprints(s->w, w);
    long long total = (long long)s->w * s->h; /* the sum of the weights of one output texel */
    for (int i = 0; i < h; i++)
        for (int j = 0; j < w; j++)
            for (int ch = 0; ch < c; ch++) {
                long long sum = 0;
                for (int a = 0; a < fr[i].count; a++)
                    for (int b = 0; b < fc[j].count; b++)
                        sum += (long long)fr[i].w[a] * fc[j].w[b] *
                               s->px[((size_t)(fr[i].first + a) * s->w + fc[j].first + b) * c + ch];
                d.px[((size_t)i * w + j) * c + ch] = (unsigned char)((2 * sum + total) / (2 * total));
            }
    free(fr);
    free(fc);
    return d;
}

/* Level-0 uploads remembered for mipmaps_box, keyed by (unit, target, texture). */
typedef struct {
    GLenum unit, target;
    GLint texture;
    const TexFormat *fmt;
    Img img;
} Level0;
static Level0 *g_level0;
static int g_nlevel0;

static GLint current_binding(GLenum target)
{
    GLenum q;
    switch (target) {
    case GL_TEXTURE_2D: q = GL_TEXTURE_BINDING_2D; break;
    case GL_TEXTURE_CUBE_MAP_POSITIVE_X: case GL_TEXTURE_CUBE_MAP_NEGATIVE_X:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Y: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Y:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Z: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Z:
        q = GL_TEXTURE_BINDING_CUBE_MAP; break;
    default: fatal("texture upload target must be GL_TEXTURE_2D or a cube-map face"); return 0;
    }
    GLint b = 0;
    glGetIntegerv(q, &b);
    return b;
}

static GLenum current_unit(void)
{
    GLint u = GL_TEXTURE0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &u);
    return (GLenum)u;
}

static Level0 *find_level0(GLenum target, int create)
{
    GLenum unit = current_unit();
    GLint tex = current_binding(target);
    for (int k = 0; k < g_nlevel0; k++)
        if (g_level0[k].unit == unit && g_level0[k].target == target && g_level0[k].texture == tex)
            return &g_level0[k];
    if (!create) return NULL;
    g_level0 = realloc(g_level0, sizeof(Level0) * (g_nlevel0 + 1));
    if (!g_level0) fatal("out of memory");
    Level0 *r = &g_level0[g_nlevel0++];
    memset(r, 0, sizeof *r);
    r->unit = unit;
    r->target = target;
    r->texture = tex;
    return r;
}

static void upload(GLenum target, int level, const TexFormat *fmt, const Img *im)
{
    if (im->c != fmt->channels) fatal("internal: channel mismatch");
    glTexImage2D(target, level, fmt->internal, im->w, im->h, 0, fmt->format, GL_UNSIGNED_BYTE, im->px);
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) fatal("GL error 0x%04x in glTexImage2D (level %d, %dx%d)", err, level, im->w, im->h);
    GLint bits = 0;
    glGetTexLevelParameteriv(target, level, fmt->size_pname, &bits);
    if (bits != 8) fatal("texture stored with %d bits per channel, expected 8", bits);
}

/* Upload a level-0 image given as RGBA, converted to fmt, and remember it. */
static void upload_level0_rgba(GLenum target, int level, const TexFormat *fmt, Img *rgba)
{
    Img data = rgba_to_format(rgba, fmt);
    free(rgba->px);
    upload(target, level, fmt, &data);
    if (level == 0) {
        Level0 *r = find_level0(target, 1);
        free(r->img.px);
        r->img = data;
        r->fmt = fmt;
    } else {
        free(data.px);
    }
}

static void mipmaps_box(GLenum target)
{
    Level0 *r = find_level0(target, 0);
    if (!r) fatal("mipmaps_box: no level-0 image was uploaded by this script to the bound texture");
    Img cur = r->img;
    int level = 0;
    while (cur.w > 1 || cur.h > 1) {
        Img next = box_half(&cur);
        if (cur.px != r->img.px) free(cur.px);
        cur = next;
        upload(target, ++level, r->fmt, &cur);
    }
    if (cur.px != r->img.px) free(cur.px);
}

/* procedural textures, all returned as RGBA, row i = t index, column j = s index */
static Img tex_checkerboard(void)
{
    Img im = img_new(64, 64, 4);
    for (int i = 0; i < 64; i++)
        for (int j = 0; j < 64; j++) {
            unsigned char c = (unsigned char)((((i / 8) + (j / 8)) % 2) * 255);
            unsigned char *p = im.px + 4 * (i * 64 + j);
            p[0] = c; p[1] = c; p[2] = 0; p[3] = 255;
        }
    return im;
}

static Img tex_fakesphere(void)
{
    Img im = img_new(64, 64, 4);
    for (int i = 0; i < 64; i++)
        for (int j = 0; j < 64; j++) {
            double s = (j + 0.5) / 64.0, t = (i + 0.5) / 64.0;
            double r = sqrt((s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5));
            double v = r < 0.3 ? 1.0 - r / 0.3 : 0.2;
            unsigned char g = (unsigned char)(int)floor(255.0 * v + 0.5);
            unsigned char *p = im.px + 4 * (i * 64 + j);
            p[0] = g; p[1] = g; p[2] = g; p[3] = 255;
        }
    return im;
}

static Img tex_rgba_test(int w, int h)
{
    if (w < 2 || h < 2) fatal("teximage_rgba_test needs W, H >= 2");
    Img im = img_new(w, h, 4);
    for (int i = 0; i < h; i++)
        for (int j = 0; j < w; j++) {
            unsigned char *p = im.px + 4 * ((size_t)i * w + j);
            p[0] = (unsigned char)(j * 255 / (w - 1));
            p[1] = (unsigned char)(i * 255 / (h - 1));
            p[2] = (unsigned char)(((i / 4 + j / 4) % 2) * 255);
            p[3] = (unsigned char)(((i + j) * 255) / (w + h - 2));
        }
    return im;
}

/* L replicated into all four channels, so any format picks up L. */
static Img tex_luminance_test(int w, int h)
{
    if (w < 1 || h < 1) fatal("teximage_luminance_test needs W, H >= 1");
    Img im = img_new(w, h, 4);
    for (int i = 0; i < h; i++)
        for (int j = 0; j < w; j++) {
            unsigned char l = (unsigned char)((((long)i * w + j) * 37) % 256);
            memset(im.px + 4 * ((size_t)i * w + j), l, 4);
        }
    return im;
}

/* ================================================================== */
/* OBJ meshes                                                          */
/* ================================================================== */
typedef struct {
    float *v, *vt, *vn;
    int nv, nvt, nvn, cv, cvt, cvn;
} ObjData;

static void push3(float **arr, int *n, int *cap, int k, const float *x)
{
    if (*n == *cap) {
        *cap = *cap ? *cap * 2 : 256;
        *arr = realloc(*arr, sizeof(float) * k * (*cap));
        if (!*arr) fatal("out of memory");
    }
    memcpy(*arr + (size_t)k * (*n), x, sizeof(float) * k);
    (*n)++;
}

static int obj_index(const char *tok, int count, const char *path, int line)
{
    long i = strtol(tok, NULL, 10);
    if (i < 0) i = count + 1 + i; /* negative = relative */
    if (i < 1 || i > count) fatal("%s:%d: OBJ index %s out of range", path, line, tok);
    return (int)(i - 1);
}

static void draw_mesh(const char *path, int normals, int texcoords)
{
    FILE *f = fopen(path, "r");
    if (!f) fatal("cannot open %s: %s", path, strerror(errno));
    ObjData o;
    memset(&o, 0, sizeof o);
    char line[4096];
    int ln = 0, ntri = 0;
    glBegin(GL_TRIANGLES);
    while (fgets(line, sizeof line, f)) {
        ln++;
        char *save = NULL, *kw = strtok_r(line, " \t\r\n", &save);
        if (!kw || kw[0] == '#') continue;
        if (!strcmp(kw, "v") || !strcmp(kw, "vn") || !strcmp(kw, "vt")) {
            int k = !strcmp(kw, "vt") ? 2 : 3;
            float x[3] = {0, 0, 0};
            for (int c = 0; c < k; c++) {
                char *t = strtok_r(NULL, " \t\r\n", &save), *end;
                if (!t) fatal("%s:%d: missing coordinate", path, ln);
                x[c] = strtof(t, &end);
                if (*end) fatal("%s:%d: bad number '%s'", path, ln, t);
            }
            if (k == 2) push3(&o.vt, &o.nvt, &o.cvt, 2, x);
            else if (kw[1] == 'n') push3(&o.vn, &o.nvn, &o.cvn, 3, x);
            else push3(&o.v, &o.nv, &o.cv, 3, x);
        } else if (!strcmp(kw, "f")) {
            /* a polygon of n >= 3 corners, drawn as the fan (0, k, k+1) */
            enum { MAXC = 256 };
            int iv[MAXC], it[MAXC], in[MAXC], n = 0;
            char *p;
            while ((p = strtok_r(NULL, " \t\r\n", &save))) {
                if (n == MAXC) fatal("%s:%d: face with more than %d corners", path, ln, MAXC);
                /* a, a/b, a//c, a/b/c; indices are counted when the face is read (negative = relative) */
                char *s1 = strchr(p, '/'), *s2 = s1 ? strchr(s1 + 1, '/') : NULL;
                iv[n] = obj_index(p, o.nv, path, ln);
                if (texcoords && (!s1 || s1[1] == '/' || !s1[1]))
                    fatal("%s:%d: face corner without texcoord", path, ln);
                if (normals && (!s2 || !s2[1])) fatal("%s:%d: face corner without normal", path, ln);
                it[n] = texcoords ? obj_index(s1 + 1, o.nvt, path, ln) : 0;
                in[n] = normals ? obj_index(s2 + 1, o.nvn, path, ln) : 0;
                n++;
            }
            if (n < 3) fatal("%s:%d: a face needs at least 3 corners", path, ln);
            for (int k = 1; k + 1 < n; k++) {
                const int tri[3] = {0, k, k + 1};
                for (int c = 0; c < 3; c++) {
                    int q = tri[c];
                    /* GL order: normal, texcoord, then the vertex that emits them */
                    if (normals) glNormal3f(o.vn[3 * in[q]], o.vn[3 * in[q] + 1], o.vn[3 * in[q] + 2]);
                    if (texcoords) glTexCoord2f(o.vt[2 * it[q]], o.vt[2 * it[q] + 1]);
                    glVertex3f(o.v[3 * iv[q]], o.v[3 * iv[q] + 1], o.v[3 * iv[q] + 2]);
                }
                ntri++;
            }
        }
        /* other OBJ statements (o, g, s, usemtl, mtllib) are ignored */
    }
    glEnd();
    fclose(f);
    free(o.v);
    free(o.vt);
    free(o.vn);
    if (ntri == 0) fatal("%s: no faces", path);
}

/* ================================================================== */
/* commands                                                            */
/* ================================================================== */
/* Argument signature characters:
 *   e enum name   b enums joined by '|'   v enum name or integer
 *   F enum name or float   i integer   z boolean   f float   d double
 *   s string   * zero or more floats (count checked by the command)
 *   o zero or more option words (checked by the command)
 */
enum {
    C_SIZE, C_CLEARCOLOR, C_CLEAR, C_CLEARDEPTH, C_ENABLE, C_DISABLE, C_MATRIXMODE, C_LOADIDENTITY,
    C_PUSHMATRIX, C_POPMATRIX, C_TRANSLATED, C_ROTATED, C_SCALED, C_TRANSLATEF, C_ROTATEF, C_SCALEF,
    C_MULTMATRIXF, C_LOADMATRIXF, C_PERSPECTIVE, C_LOOKAT, C_ORTHO, C_FRUSTUM, C_VIEWPORT, C_DEPTHRANGE,
    C_SCISSOR, C_BEGIN, C_END, C_VERTEX2F, C_VERTEX3F, C_VERTEX4F, C_TEXCOORD1F, C_TEXCOORD2F,
    C_TEXCOORD3F, C_TEXCOORD4F, C_MULTITEXCOORD2F, C_MULTITEXCOORD3F, C_MULTITEXCOORD4F, C_NORMAL3F,
    C_COLOR3F, C_COLOR4F, C_SECONDARYCOLOR3F, C_TEXPARAMETERI, C_TEXPARAMETERF, C_TEXPARAMETERFV,
    C_TEXENVI, C_TEXENVF, C_TEXENVFV, C_BINDTEXTURE, C_ACTIVETEXTURE, C_SHADEMODEL, C_DEPTHFUNC,
    C_DEPTHMASK, C_CULLFACE, C_FRONTFACE, C_POLYGONOFFSET, C_BLENDFUNC, C_BLENDCOLOR, C_BLENDEQUATION,
    C_ALPHAFUNC, C_LIGHTFV, C_LIGHTF, C_LIGHTMODELFV, C_LIGHTMODELF, C_LIGHTMODELI, C_MATERIALFV,
    C_MATERIALF, C_COLORMATERIAL, C_HINT, C_POLYGONMODE, C_TEXGENI, C_TEXGENFV, C_LINEWIDTH,
    C_POINTSIZE, C_COLORMASK, C_FOGI, C_FOGF, C_FOGFV, C_COPYTEXIMAGE2D, C_FINISH, C_FLUSH,
    C_STENCILFUNC, C_STENCILOP, C_STENCILMASK, C_CLEARSTENCIL,
    C_TEXIMAGE, C_TEX_CHECKER, C_TEX_FAKESPHERE, C_TEX_RGBA_TEST, C_TEX_LUM_TEST, C_MIPMAPS_BOX, C_MESH,
};

typedef struct {
    const char *name;
    const char *sig;
    int id;
    int in_begin; /* allowed between glBegin and glEnd */
} CmdDef;

static const CmdDef g_cmds[] = {
    {"size", "ii", C_SIZE, 0},
    {"glClearColor", "ffff", C_CLEARCOLOR, 0},
    {"glClear", "b", C_CLEAR, 0},
    {"glClearDepth", "d", C_CLEARDEPTH, 0},
    {"glEnable", "e", C_ENABLE, 0},
    {"glDisable", "e", C_DISABLE, 0},
    {"glMatrixMode", "e", C_MATRIXMODE, 0},
    {"glLoadIdentity", "", C_LOADIDENTITY, 0},
    {"glPushMatrix", "", C_PUSHMATRIX, 0},
    {"glPopMatrix", "", C_POPMATRIX, 0},
    {"glTranslated", "ddd", C_TRANSLATED, 0},
    {"glRotated", "dddd", C_ROTATED, 0},
    {"glScaled", "ddd", C_SCALED, 0},
    {"glTranslatef", "fff", C_TRANSLATEF, 0},
    {"glRotatef", "ffff", C_ROTATEF, 0},
    {"glScalef", "fff", C_SCALEF, 0},
    {"glMultMatrixf", "ffffffffffffffff", C_MULTMATRIXF, 0},
    {"glLoadMatrixf", "ffffffffffffffff", C_LOADMATRIXF, 0},
    {"gluPerspective", "dddd", C_PERSPECTIVE, 0},
    {"gluLookAt", "ddddddddd", C_LOOKAT, 0},
    {"glOrtho", "dddddd", C_ORTHO, 0},
    {"glFrustum", "dddddd", C_FRUSTUM, 0},
    {"glViewport", "iiii", C_VIEWPORT, 0},
    {"glDepthRange", "dd", C_DEPTHRANGE, 0},
    {"glScissor", "iiii", C_SCISSOR, 0},
    {"glBegin", "e", C_BEGIN, 0},
    {"glEnd", "", C_END, 1},
    {"glVertex2f", "ff", C_VERTEX2F, 1},
    {"glVertex3f", "fff", C_VERTEX3F, 1},
    {"glVertex4f", "ffff", C_VERTEX4F, 1},
    {"glTexCoord1f", "f", C_TEXCOORD1F, 1},
    {"glTexCoord2f", "ff", C_TEXCOORD2F, 1},
    {"glTexCoord3f", "fff", C_TEXCOORD3F, 1},
    {"glTexCoord4f", "ffff", C_TEXCOORD4F, 1},
    {"glMultiTexCoord2f", "eff", C_MULTITEXCOORD2F, 1},
    {"glMultiTexCoord3f", "efff", C_MULTITEXCOORD3F, 1},
    {"glMultiTexCoord4f", "effff", C_MULTITEXCOORD4F, 1},
    {"glNormal3f", "fff", C_NORMAL3F, 1},
    {"glColor3f", "fff", C_COLOR3F, 1},
    {"glColor4f", "ffff", C_COLOR4F, 1},
    {"glSecondaryColor3f", "fff", C_SECONDARYCOLOR3F, 1},
    {"glTexParameteri", "eev", C_TEXPARAMETERI, 0},
    {"glTexParameterf", "eeF", C_TEXPARAMETERF, 0},
    {"glTexParameterfv", "ee*", C_TEXPARAMETERFV, 0},
    {"glTexEnvi", "eev", C_TEXENVI, 0},
    {"glTexEnvf", "eeF", C_TEXENVF, 0},
    {"glTexEnvfv", "ee*", C_TEXENVFV, 0},
    {"glBindTexture", "ei", C_BINDTEXTURE, 0},
    {"glActiveTexture", "e", C_ACTIVETEXTURE, 0},
    {"glShadeModel", "e", C_SHADEMODEL, 0},
    {"glDepthFunc", "e", C_DEPTHFUNC, 0},
    {"glDepthMask", "z", C_DEPTHMASK, 0},
    {"glCullFace", "e", C_CULLFACE, 0},
    {"glFrontFace", "e", C_FRONTFACE, 0},
    {"glPolygonOffset", "ff", C_POLYGONOFFSET, 0},
    {"glBlendFunc", "ee", C_BLENDFUNC, 0},
    {"glBlendColor", "ffff", C_BLENDCOLOR, 0},
    {"glBlendEquation", "e", C_BLENDEQUATION, 0},
    {"glAlphaFunc", "ef", C_ALPHAFUNC, 0},
    {"glLightfv", "ee*", C_LIGHTFV, 0},
    {"glLightf", "eef", C_LIGHTF, 0},
    {"glLightModelfv", "e*", C_LIGHTMODELFV, 0},
    {"glLightModelf", "eF", C_LIGHTMODELF, 0},
    {"glLightModeli", "ev", C_LIGHTMODELI, 0},
    {"glMaterialfv", "ee*", C_MATERIALFV, 1},
    {"glMaterialf", "eef", C_MATERIALF, 1},
    {"glColorMaterial", "ee", C_COLORMATERIAL, 0},
    {"glHint", "ee", C_HINT, 0},
    {"glPolygonMode", "ee", C_POLYGONMODE, 0},
    {"glTexGeni", "eev", C_TEXGENI, 0},
    {"glTexGenfv", "ee*", C_TEXGENFV, 0},
    {"glLineWidth", "f", C_LINEWIDTH, 0},
    {"glPointSize", "f", C_POINTSIZE, 0},
    {"glColorMask", "zzzz", C_COLORMASK, 0},
    {"glFogi", "ev", C_FOGI, 0},
    {"glFogf", "eF", C_FOGF, 0},
    {"glFogfv", "e*", C_FOGFV, 0},
    {"glCopyTexImage2D", "eieiiiii", C_COPYTEXIMAGE2D, 0},
    {"glStencilFunc", "eii", C_STENCILFUNC, 0},
    {"glStencilOp", "eee", C_STENCILOP, 0},
    {"glStencilMask", "i", C_STENCILMASK, 0},
    {"glClearStencil", "i", C_CLEARSTENCIL, 0},
    {"glFinish", "", C_FINISH, 0},
    {"glFlush", "", C_FLUSH, 0},
    {"teximage", "eiso", C_TEXIMAGE, 0},
    {"teximage_checkerboard", "eo", C_TEX_CHECKER, 0},
    {"teximage_fakesphere", "eo", C_TEX_FAKESPHERE, 0},
    {"teximage_rgba_test", "eiio", C_TEX_RGBA_TEST, 0},
    {"teximage_luminance_test", "eiio", C_TEX_LUM_TEST, 0},
    {"mipmaps_box", "e", C_MIPMAPS_BOX, 0},
    {"mesh", "so", C_MESH, 0},
};

#define MAX_TOK 64

typedef struct {
    long i[MAX_TOK];
    float f[MAX_TOK];
    double d[MAX_TOK];
    const char *s[MAX_TOK];
    int n;         /* fixed arguments */
    float rest[MAX_TOK];
    int nrest;     /* '*' floats */
    const char *opt[MAX_TOK];
    int nopt;      /* 'o' words */
} Args;

/* number of floats a *fv call takes for this pname */
static int fv_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: case GL_TEXTURE_BORDER_COLOR:
    case GL_TEXTURE_ENV_COLOR: case GL_OBJECT_PLANE: case GL_EYE_PLANE: case GL_FOG_COLOR:
        return 4;
    case GL_SPOT_DIRECTION:
        return 3;
    default:
        return 1;
    }
}

static void need_fv(const Args *a, GLenum pname, const char *pname_tok)
{
    int k = fv_count(pname);
    if (a->nrest != k) fatal("%s takes %d value%s, got %d", pname_tok, k, k == 1 ? "" : "s", a->nrest);
}

static char g_dir[4096];

static const char *script_path(const char *rel, char *buf, size_t n)
{
    if (rel[0] == '/') snprintf(buf, n, "%s", rel);
    else snprintf(buf, n, "%s/%s", g_dir, rel);
    return buf;
}

static const TexFormat *format_option(const Args *a, int first, const char *deflt)
{
    const TexFormat *fmt = find_format(deflt);
    int seen = 0;
    for (int k = first; k < a->nopt; k++) {
        const TexFormat *f = find_format(a->opt[k]);
        if (!f) fatal("unknown option '%s' (formats: rgb rgba luminance alpha luminance_alpha intensity)", a->opt[k]);
        if (seen++) fatal("more than one format given");
        fmt = f;
    }
    return fmt;
}

static int g_have_ctx, g_in_begin;

static void run(const CmdDef *c, const Args *a, char **tok)
{
    if (c->id != C_SIZE && !g_have_ctx) fatal("'size W H' must come first");
    if (g_in_begin && !c->in_begin) fatal("%s is not allowed between glBegin and glEnd", c->name);
    if (!g_in_begin && c->id == C_END) fatal("glEnd without glBegin");
    const long *I = a->i;
    const float *F = a->f;
    const double *D = a->d;
    switch (c->id) {
    case C_SIZE:
        if (I[0] <= 0 || I[1] <= 0 || I[0] > 16384 || I[1] > 16384) fatal("bad size %ld x %ld", I[0], I[1]);
        if (!g_have_ctx) create_context((int)I[0], (int)I[1]);
        else bind_framebuffer((int)I[0], (int)I[1]); /* re-bind to a new buffer, state kept */
        g_have_ctx = 1;
        break;
    case C_CLEARCOLOR: glClearColor(F[0], F[1], F[2], F[3]); break;
    case C_CLEAR: glClear((GLbitfield)I[0]); break;
    case C_CLEARDEPTH: glClearDepth(D[0]); break;
    case C_ENABLE: glEnable((GLenum)I[0]); break;
    case C_DISABLE: glDisable((GLenum)I[0]); break;
    case C_MATRIXMODE: glMatrixMode((GLenum)I[0]); break;
    case C_LOADIDENTITY: glLoadIdentity(); break;
    case C_PUSHMATRIX: glPushMatrix(); break;
    case C_POPMATRIX: glPopMatrix(); break;
    case C_TRANSLATED: glTranslated(D[0], D[1], D[2]); break;
    case C_ROTATED: glRotated(D[0], D[1], D[2], D[3]); break;
    case C_SCALED: glScaled(D[0], D[1], D[2]); break;
    case C_TRANSLATEF: glTranslatef(F[0], F[1], F[2]); break;
    case C_ROTATEF: glRotatef(F[0], F[1], F[2], F[3]); break;
    case C_SCALEF: glScalef(F[0], F[1], F[2]); break;
    case C_MULTMATRIXF: glMultMatrixf(F); break;
    case C_LOADMATRIXF: glLoadMatrixf(F); break;
    case C_PERSPECTIVE: gluPerspective(D[0], D[1], D[2], D[3]); break;
    case C_LOOKAT: gluLookAt(D[0], D[1], D[2], D[3], D[4], D[5], D[6], D[7], D[8]); break;
    case C_ORTHO: glOrtho(D[0], D[1], D[2], D[3], D[4], D[5]); break;
    case C_FRUSTUM: glFrustum(D[0], D[1], D[2], D[3], D[4], D[5]); break;
    case C_VIEWPORT: glViewport((GLint)I[0], (GLint)I[1], (GLsizei)I[2], (GLsizei)I[3]); break;
    case C_DEPTHRANGE: glDepthRange(D[0], D[1]); break;
    case C_SCISSOR: glScissor((GLint)I[0], (GLint)I[1], (GLsizei)I[2], (GLsizei)I[3]); break;
    case C_BEGIN: glBegin((GLenum)I[0]); g_in_begin = 1; break;
    case C_END: glEnd(); g_in_begin = 0; break;
    case C_VERTEX2F: glVertex2f(F[0], F[1]); break;
    case C_VERTEX3F: glVertex3f(F[0], F[1], F[2]); break;
    case C_VERTEX4F: glVertex4f(F[0], F[1], F[2], F[3]); break;
    case C_TEXCOORD1F: glTexCoord1f(F[0]); break;
    case C_TEXCOORD2F: glTexCoord2f(F[0], F[1]); break;
    case C_TEXCOORD3F: glTexCoord3f(F[0], F[1], F[2]); break;
    case C_TEXCOORD4F: glTexCoord4f(F[0], F[1], F[2], F[3]); break;
    case C_MULTITEXCOORD2F: glMultiTexCoord2f((GLenum)I[0], F[1], F[2]); break;
    case C_MULTITEXCOORD3F: glMultiTexCoord3f((GLenum)I[0], F[1], F[2], F[3]); break;
    case C_MULTITEXCOORD4F: glMultiTexCoord4f((GLenum)I[0], F[1], F[2], F[3], F[4]); break;
    case C_NORMAL3F: glNormal3f(F[0], F[1], F[2]); break;
    case C_COLOR3F: glColor3f(F[0], F[1], F[2]); break;
    case C_COLOR4F: glColor4f(F[0], F[1], F[2], F[3]); break;
    case C_SECONDARYCOLOR3F: glSecondaryColor3f(F[0], F[1], F[2]); break;
    case C_TEXPARAMETERI: glTexParameteri((GLenum)I[0], (GLenum)I[1], (GLint)I[2]); break;
    case C_TEXPARAMETERF: glTexParameterf((GLenum)I[0], (GLenum)I[1], F[2]); break;
    case C_TEXPARAMETERFV: need_fv(a, (GLenum)I[1], tok[2]); glTexParameterfv((GLenum)I[0], (GLenum)I[1], a->rest); break;
    case C_TEXENVI: glTexEnvi((GLenum)I[0], (GLenum)I[1], (GLint)I[2]); break;
    case C_TEXENVF: glTexEnvf((GLenum)I[0], (GLenum)I[1], F[2]); break;
    case C_TEXENVFV: need_fv(a, (GLenum)I[1], tok[2]); glTexEnvfv((GLenum)I[0], (GLenum)I[1], a->rest); break;
    case C_BINDTEXTURE:
        if (I[1] < 0) fatal("texture name must be >= 0");
        glBindTexture((GLenum)I[0], (GLuint)I[1]); /* compat profile: binding creates the object */
        break;
    case C_ACTIVETEXTURE: glActiveTexture((GLenum)I[0]); break;
    case C_SHADEMODEL: glShadeModel((GLenum)I[0]); break;
    case C_DEPTHFUNC: glDepthFunc((GLenum)I[0]); break;
    case C_DEPTHMASK: glDepthMask((GLboolean)I[0]); break;
    case C_CULLFACE: glCullFace((GLenum)I[0]); break;
    case C_FRONTFACE: glFrontFace((GLenum)I[0]); break;
    case C_POLYGONOFFSET: glPolygonOffset(F[0], F[1]); break;
    case C_BLENDFUNC: glBlendFunc((GLenum)I[0], (GLenum)I[1]); break;
    case C_BLENDCOLOR: glBlendColor(F[0], F[1], F[2], F[3]); break;
    case C_BLENDEQUATION: glBlendEquation((GLenum)I[0]); break;
    case C_ALPHAFUNC: glAlphaFunc((GLenum)I[0], F[1]); break;
    case C_LIGHTFV: need_fv(a, (GLenum)I[1], tok[2]); glLightfv((GLenum)I[0], (GLenum)I[1], a->rest); break;
    case C_LIGHTF: glLightf((GLenum)I[0], (GLenum)I[1], F[2]); break;
    case C_LIGHTMODELFV: need_fv(a, (GLenum)I[0], tok[1]); glLightModelfv((GLenum)I[0], a->rest); break;
    case C_LIGHTMODELF: glLightModelf((GLenum)I[0], F[1]); break;
    case C_LIGHTMODELI: glLightModeli((GLenum)I[0], (GLint)I[1]); break;
    case C_MATERIALFV: need_fv(a, (GLenum)I[1], tok[2]); glMaterialfv((GLenum)I[0], (GLenum)I[1], a->rest); break;
    case C_MATERIALF: glMaterialf((GLenum)I[0], (GLenum)I[1], F[2]); break;
    case C_COLORMATERIAL: glColorMaterial((GLenum)I[0], (GLenum)I[1]); break;
    case C_HINT: glHint((GLenum)I[0], (GLenum)I[1]); break;
    case C_POLYGONMODE: glPolygonMode((GLenum)I[0], (GLenum)I[1]); break;
    case C_TEXGENI: glTexGeni((GLenum)I[0], (GLenum)I[1], (GLint)I[2]); break;
    case C_TEXGENFV: need_fv(a, (GLenum)I[1], tok[2]); glTexGenfv((GLenum)I[0], (GLenum)I[1], a->rest); break;
    case C_LINEWIDTH: glLineWidth(F[0]); break;
    case C_POINTSIZE: glPointSize(F[0]); break;
    case C_COLORMASK: glColorMask((GLboolean)I[0], (GLboolean)I[1], (GLboolean)I[2], (GLboolean)I[3]); break;
    case C_FOGI: glFogi((GLenum)I[0], (GLint)I[1]); break;
    case C_FOGF: glFogf((GLenum)I[0], F[1]); break;
    case C_FOGFV: need_fv(a, (GLenum)I[0], tok[1]); glFogfv((GLenum)I[0], a->rest); break;
    case C_COPYTEXIMAGE2D:
        glCopyTexImage2D((GLenum)I[0], (GLint)I[1], (GLenum)I[2], (GLint)I[3], (GLint)I[4], (GLsizei)I[5],
                         (GLsizei)I[6], (GLint)I[7]);
        break;
    case C_STENCILFUNC: glStencilFunc((GLenum)I[0], (GLint)I[1], (GLuint)I[2]); break;
    case C_STENCILOP: glStencilOp((GLenum)I[0], (GLenum)I[1], (GLenum)I[2]); break;
    case C_STENCILMASK: glStencilMask((GLuint)I[0]); break;
    case C_CLEARSTENCIL: glClearStencil((GLint)I[0]); break;
    case C_FINISH: glFinish(); break;
    case C_FLUSH: glFlush(); break;
    case C_TEXIMAGE: {
        int bottom_up = 1, order_seen = 0;
        const char *fmtname = "rgb";
        int fmt_seen = 0;
        for (int k = 0; k < a->nopt; k++) {
            const char *o = a->opt[k];
            if (!strcmp(o, "bottomup") || !strcmp(o, "fileorder")) {
                if (order_seen++) fatal("row order given twice");
                bottom_up = !strcmp(o, "bottomup");
            } else if (find_format(o)) {
                if (fmt_seen++) fatal("format given twice");
                fmtname = o;
            } else {
                fatal("unknown teximage option '%s' (bottomup|fileorder, rgb|rgba|luminance|alpha|"
                      "luminance_alpha|intensity)", o);
            }
        }
        if (I[1] < 0) fatal("bad level %ld", I[1]);
        char path[8192];
        Img im = load_image_rgba(script_path(a->s[2], path, sizeof path), bottom_up);
        upload_level0_rgba((GLenum)I[0], (int)I[1], find_format(fmtname), &im);
        break;
    }
    case C_TEX_CHECKER: {
        Img im = tex_checkerboard();
        upload_level0_rgba((GLenum)I[0], 0, format_option(a, 0, "rgb"), &im);
        break;
    }
    case C_TEX_FAKESPHERE: {
        Img im = tex_fakesphere();
        upload_level0_rgba((GLenum)I[0], 0, format_option(a, 0, "rgb"), &im);
        break;
    }
    case C_TEX_RGBA_TEST: {
        Img im = tex_rgba_test((int)I[1], (int)I[2]);
        upload_level0_rgba((GLenum)I[0], 0, format_option(a, 0, "rgba"), &im);
        break;
    }
    case C_TEX_LUM_TEST: {
        Img im = tex_luminance_test((int)I[1], (int)I[2]);
        upload_level0_rgba((GLenum)I[0], 0, format_option(a, 0, "luminance"), &im);
        break;
    }
    case C_MIPMAPS_BOX: mipmaps_box((GLenum)I[0]); break;
    case C_MESH: {
        int normals = 0, texcoords = 0;
        for (int k = 0; k < a->nopt; k++) {
            if (!strcmp(a->opt[k], "normals")) normals = 1;
            else if (!strcmp(a->opt[k], "texcoords")) texcoords = 1;
            else fatal("unknown mesh option '%s' (normals|texcoords)", a->opt[k]);
        }
        char path[8192];
        draw_mesh(script_path(a->s[0], path, sizeof path), normals, texcoords);
        break;
    }
    default: fatal("internal: unhandled command %s", c->name);
    }
    if (!g_in_begin) {
        GLenum err = glGetError();
        if (err != GL_NO_ERROR) fatal("GL error 0x%04x after %s", err, c->name);
    }
}

static void parse_and_run(int ntok, char **tok)
{
    const CmdDef *c = NULL;
    for (size_t k = 0; k < sizeof g_cmds / sizeof g_cmds[0]; k++)
        if (!strcmp(g_cmds[k].name, tok[0])) {
            c = &g_cmds[k];
            break;
        }
    if (!c) fatal("unknown command '%s'", tok[0]);
    Args a;
    memset(&a, 0, sizeof a);
    int t = 1;
    for (const char *s = c->sig; *s; s++) {
        if (*s == '*') {
            for (; t < ntok; t++) a.rest[a.nrest++] = parse_float(tok[t]);
            break;
        }
        if (*s == 'o') {
            for (; t < ntok; t++) a.opt[a.nopt++] = tok[t];
            break;
        }
        if (t >= ntok) fatal("%s: too few arguments (expected %d)", c->name, (int)strlen(c->sig));
        const char *x = tok[t++];
        int k = a.n++;
        a.s[k] = x;
        switch (*s) {
        case 'e': a.i[k] = (long)parse_enum(x); break;
        case 'b': a.i[k] = (long)parse_bits(x); break;
        case 'v': a.i[k] = parse_enum_or_int(x); break;
        case 'F': a.f[k] = parse_enum_or_float(x); break;
        case 'i': a.i[k] = parse_int(x); break;
        case 'z': a.i[k] = parse_bool(x); break;
        case 'f': a.f[k] = parse_float(x); break;
        case 'd': a.d[k] = parse_double(x); break;
        case 's': break;
        default: fatal("internal: bad signature");
        }
    }
    if (t < ntok) fatal("%s: too many arguments", c->name);
    run(c, &a, tok);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: glscript SCRIPT.gl OUT.png\n");
        return 2;
    }
    g_script = argv[1];
    snprintf(g_dir, sizeof g_dir, "%s", argv[1]);
    char *slash = strrchr(g_dir, '/');
    if (slash) *slash = 0;
    else strcpy(g_dir, ".");

    FILE *f = fopen(argv[1], "r");
    if (!f) fatal("cannot open %s: %s", argv[1], strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    while (getline(&line, &cap, f) != -1) {
        g_lineno++;
        char *hash = strchr(line, '#');
        if (hash) *hash = 0;
        char *tok[MAX_TOK + 2];
        int ntok = 0;
        for (char *save = NULL, *p = strtok_r(line, " \t\r\n", &save); p; p = strtok_r(NULL, " \t\r\n", &save)) {
            if (ntok == MAX_TOK) fatal("too many tokens on one line");
            tok[ntok++] = p;
        }
        if (ntok == 0) continue;
        parse_and_run(ntok, tok);
    }
    free(line);
    fclose(f);
    g_lineno = 0;
    if (!g_have_ctx) fatal("%s: no 'size' command", argv[1]);
    if (g_in_begin) fatal("%s: missing glEnd at end of script", argv[1]);
    save_png(argv[2]);
    OSMesaDestroyContext(g_ctx);
    free(g_fb);
    return 0;
}
