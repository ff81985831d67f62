#!/usr/bin/env python3
"""Writes the oracle scene pairs: tests/oracle/scripts/<name>.gl (for glscript, i.e. real
OpenGL) and tests/scenes/<name>.toml (the same scene in baft's format), from one
description per scene, so both files carry the same numbers in the same order.

    python3 tests/oracle/make_scenes.py            # rewrite every pair
    python3 tests/oracle/make_scenes.py NAME ...   # only these

Then render the oracle images with tests/oracle/render_all.sh. The generated files are
ordinary, self-contained files: they can be read (and checked) without this script.

Conventions shared by both outputs (see tests/oracle/README.md, "Oracle scene pairs"):
* Every state that matters is written on both sides, also where baft's scene defaults
  differ from GL's (depth test, GL_NORMALIZE, light colours, global ambient).
* Lights are specified after the view transform (glLightfv after gluLookAt), before the
  object's own transform, which is baft's `space = "world"`.
* Before each glBegin the GL side sets the current colour (block colour or the object's),
  normal (block normal or (0,0,1)) and texture coordinate (block texcoord or (0,0,0,1)),
  which are baft's per-block defaults; in addition every vertex of these scenes gives
  every attribute its block uses, so no value is carried over between blocks.
* Texture files: paths relative to the repository root; 2-D images put the picture's
  bottom row at t = 0 (glscript `bottomup`).
* Cube maps: six face files uploaded top row first (glscript `fileorder`), as baft's `cube`.
  Texgen is written with `space = "eye"` (GL's eye-space vectors and eye planes).
* Objects with `shape = ("sphere" | "torus", params)` are baft's built-in shapes in the toml;
  the GL side draws tests/oracle/models/baft_<kind>_<slices>x<stacks>.obj, which this script
  writes with the vertices of crates/baft/src/mesh/shapes.rs.
"""
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
GL_DIR = ROOT / "tests/oracle/scripts"
TOML_DIR = ROOT / "tests/scenes"

W, H = 320, 240
ASPECT = (W, H)  # written as 320/240 (glscript) and 1.3333333333333333 (toml)

# --------------------------------------------------------------------------- numbers


def num(x):
    """One number, written identically on both sides (always with a decimal point)."""
    x = float(x)
    if x == 0:
        x = 0.0  # no "-0.0"
    r = round(x, 6)
    if r == int(r) and abs(r) < 1e15:
        return f"{int(r)}.0"
    s = repr(r)
    return s


def tarr(v):
    return "[" + ", ".join(num(x) for x in v) + "]"


def garr(v):
    return " ".join(num(x) for x in v)


def rgba(c):
    c = list(c)
    return c + [1.0] if len(c) == 3 else c


# --------------------------------------------------------------------------- the cube

# baft's built-in cube (docs/scene-format.md): faces in drawing order, vertices, default
# texcoords, outward normals.
CUBE_FACES = [
    ("top", [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)], [(0, 0), (0, 1), (1, 1), (1, 0)], (0, 1, 0)),
    ("right", [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)], [(0, 0), (0, 1), (1, 1), (1, 0)], (1, 0, 0)),
    ("front", [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)], [(0, 0), (1, 0), (1, 1), (0, 1)], (0, 0, 1)),
    ("back", [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)], [(0, 0), (1, 0), (1, 1), (0, 1)], (0, 0, -1)),
    ("left", [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)], [(0, 0), (1, 0), (1, 1), (0, 1)], (-1, 0, 0)),
    ("bottom", [(-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1)], [(0, 0), (0, 1), (1, 1), (1, 0)], (0, -1, 0)),
]

# The textbook cube of cube_t0 (examples/reference/cube_t0.toml).
TEXTBOOK_TEXTURES = {
    "checkerboard": dict(procedural="checkerboard", filter="nearest"),
    "mandrill": dict(file="assets/textures/mandrill.bmp", format="rgb", filter="nearest"),
    "fake_sphere": dict(procedural="fake_sphere", filter="nearest"),
    "earth": dict(file="assets/reference/earth.png", format="rgb", filter="nearest"),
}
TEXTBOOK_FACES = {
    "top": dict(texture="checkerboard", texcoords=[(-1, -1), (-1, 2), (2, 2), (2, -1)]),
    "right": dict(texture="mandrill", texcoords=[(0, 0), (0, 2), (2, 2), (2, 0)]),
    "front": dict(texture="fake_sphere"),
    "back": dict(texture="earth"),
    "left": dict(texture="checkerboard"),
    "bottom": dict(texture="mandrill"),
}

# --------------------------------------------------------------------------- GL side

ENUM = {
    "nearest": "GL_NEAREST", "linear": "GL_LINEAR",
    "nearest_mipmap_nearest": "GL_NEAREST_MIPMAP_NEAREST", "linear_mipmap_nearest": "GL_LINEAR_MIPMAP_NEAREST",
    "nearest_mipmap_linear": "GL_NEAREST_MIPMAP_LINEAR", "linear_mipmap_linear": "GL_LINEAR_MIPMAP_LINEAR",
    "repeat": "GL_REPEAT", "clamp": "GL_CLAMP", "clamp_to_edge": "GL_CLAMP_TO_EDGE",
    "clamp_to_border": "GL_CLAMP_TO_BORDER", "mirrored_repeat": "GL_MIRRORED_REPEAT",
    "replace": "GL_REPLACE", "modulate": "GL_MODULATE", "decal": "GL_DECAL", "blend": "GL_BLEND", "add": "GL_ADD",
    "never": "GL_NEVER", "less": "GL_LESS", "equal": "GL_EQUAL", "lequal": "GL_LEQUAL", "greater": "GL_GREATER",
    "notequal": "GL_NOTEQUAL", "gequal": "GL_GEQUAL", "always": "GL_ALWAYS",
    "front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK",
    "ccw": "GL_CCW", "cw": "GL_CW", "smooth": "GL_SMOOTH", "flat": "GL_FLAT",
    "triangles": "GL_TRIANGLES", "triangle_strip": "GL_TRIANGLE_STRIP", "triangle_fan": "GL_TRIANGLE_FAN",
    "quads": "GL_QUADS", "quad_strip": "GL_QUAD_STRIP", "polygon": "GL_POLYGON",
    "zero": "GL_ZERO", "one": "GL_ONE", "src_color": "GL_SRC_COLOR", "one_minus_src_color": "GL_ONE_MINUS_SRC_COLOR",
    "src_alpha": "GL_SRC_ALPHA", "one_minus_src_alpha": "GL_ONE_MINUS_SRC_ALPHA", "dst_color": "GL_DST_COLOR",
    "one_minus_dst_color": "GL_ONE_MINUS_DST_COLOR", "dst_alpha": "GL_DST_ALPHA",
    "one_minus_dst_alpha": "GL_ONE_MINUS_DST_ALPHA", "constant_color": "GL_CONSTANT_COLOR",
    "one_minus_constant_color": "GL_ONE_MINUS_CONSTANT_COLOR",
    "rgb": "rgb", "rgba": "rgba", "luminance": "luminance",
}

MIPMAP_FILTERS = {"nearest_mipmap_nearest", "linear_mipmap_nearest", "nearest_mipmap_linear", "linear_mipmap_linear"}


def tex_params(t):
    """Resolved sampling parameters of a texture description (GL defaults otherwise)."""
    mag = t.get("mag_filter", t.get("filter", "linear"))
    mn = t.get("min_filter", t.get("filter", "nearest_mipmap_linear"))
    ws = t.get("wrap_s", t.get("wrap", "repeat"))
    wt = t.get("wrap_t", t.get("wrap", "repeat"))
    return mag, mn, ws, wt


def steps_at_frame(steps, frame):
    out = []
    for s in steps:
        s = dict(s)
        if "speed" in s:
            s["rotate"] = s["rotate"] + frame * s.pop("speed")
        if "velocity" in s:
            v = s.pop("velocity")
            s["translate"] = [a + frame * b for a, b in zip(s["translate"], v)]
        out.append(s)
    return out


def gl_steps(steps, frame, out):
    for s in steps_at_frame(steps, frame):
        if "translate" in s:
            out.append(f"glTranslated {garr(s['translate'])}")
        elif "rotate" in s:
            out.append(f"glRotated {num(s['rotate'])} {garr(s['axis'])}")
        elif "scale" in s:
            sc = s["scale"]
            sc = [sc] * 3 if not isinstance(sc, (list, tuple)) else sc
            out.append(f"glScaled {garr(sc)}")
        else:
            raise ValueError(s)


def gl_bool(name, on, out):
    out.append(f"{'glEnable' if on else 'glDisable'} {name}")


def to_gl(sc):
    o = []
    frame = sc.get("frame", 0)
    o.append(f"# {sc['name']}: {sc['title']}")
    for line in sc.get("notes", []):
        o.append(f"# {line}")
    o.append(f"# Pair of tests/scenes/{sc['name']}.toml (generated by tests/oracle/make_scenes.py)."
             + (f" Pose of frame {frame}." if frame else ""))
    w, h = sc.get("size", (W, H))
    o.append(f"size {w} {h}")
    o.append(f"glClearColor {garr(sc['background'])} 1")
    # textures: one object each, numbered in definition order
    tex_ids = {}
    for k, (name, t) in enumerate(sc.get("textures", {}).items(), start=1):
        tex_ids[name] = k
        mag, mn, ws, wt = tex_params(t)
        tg = "GL_TEXTURE_CUBE_MAP" if "cube" in t else "GL_TEXTURE_2D"
        o.append(f"# texture {k}: {name}" + (" (cube map)" if "cube" in t else ""))
        o.append(f"glBindTexture {tg} {k}")
        o.append(f"glTexParameteri {tg} GL_TEXTURE_WRAP_S {ENUM[ws]}")
        o.append(f"glTexParameteri {tg} GL_TEXTURE_WRAP_T {ENUM[wt]}")
        if "cube" in t:
            # baft has no wrap_r: r never selects a texel of a cube face (GL 1.5 3.8.6)
            o.append(f"glTexParameteri {tg} GL_TEXTURE_WRAP_R {ENUM[wt]}")
        o.append(f"glTexParameteri {tg} GL_TEXTURE_MAG_FILTER {ENUM[mag]}")
        o.append(f"glTexParameteri {tg} GL_TEXTURE_MIN_FILTER {ENUM[mn]}")
        o.append(f"glTexParameterfv {tg} GL_TEXTURE_BORDER_COLOR {garr(rgba(t.get('border_color', (0, 0, 0, 0))))}")
        if "lod_bias" in t:
            o.append(f"glTexParameterf {tg} GL_TEXTURE_LOD_BIAS {num(t['lod_bias'])}")
        if "min_lod" in t:
            o.append(f"glTexParameterf {tg} GL_TEXTURE_MIN_LOD {num(t['min_lod'])}")
        if "max_lod" in t:
            o.append(f"glTexParameterf {tg} GL_TEXTURE_MAX_LOD {num(t['max_lod'])}")
        fmt = t.get("format", "rgb")
        if "cube" in t:
            # faces top row first (fileorder): GL's cube-face orientation, baft's `cube` rule
            for face, target in CUBE_TARGETS:
                o.append(f"teximage {target} 0 ../../../{t['cube'][face]} fileorder {fmt}")
                if mn in MIPMAP_FILTERS:
                    o.append(f"mipmaps_box {target}")
        elif "procedural" in t:
            o.append(f"teximage_{t['procedural'].replace('_', '')} GL_TEXTURE_2D {fmt}")
        else:
            o.append(f"teximage GL_TEXTURE_2D 0 ../../../{t['file']} bottomup {fmt}")
        if mn in MIPMAP_FILTERS and "cube" not in t:
            o.append("mipmaps_box GL_TEXTURE_2D")
    if any("cube" in t for t in sc.get("textures", {}).values()):
        o.append("glDisable GL_TEXTURE_CUBE_MAP_SEAMLESS   # baft's seamless = false")
    # camera
    cam = sc["camera"]
    o.append("glMatrixMode GL_PROJECTION")
    o.append("glLoadIdentity")
    if "perspective" in cam:
        fovy, near, far = cam["perspective"]
        o.append(f"gluPerspective {num(fovy)} {w}/{h} {num(near)} {num(far)}")
    elif "frustum" in cam:
        o.append(f"glFrustum {garr(cam['frustum'])}")
    elif "ortho" in cam:
        o.append(f"glOrtho {garr(cam['ortho'])}")
    o.append("glMatrixMode GL_MODELVIEW")
    o.append("glLoadIdentity")
    if "look_at" in cam:
        eye, center, up = cam["look_at"]
        o.append(f"gluLookAt {garr(eye)}  {garr(center)}  {garr(up)}")
    gl_steps(cam.get("transform", []), frame, o)
    # light model and lights (modelview = the view)
    lights = sc.get("lights", [])
    if lights:
        lm = sc["lighting"]
        o.append("# light model and lights, specified with the view on the modelview stack")
        o.append(f"glLightModelfv GL_LIGHT_MODEL_AMBIENT {garr(rgba(lm['ambient']))}")
        o.append(f"glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER {int(lm['local_viewer'])}")
        o.append(f"glLightModeli GL_LIGHT_MODEL_TWO_SIDE {int(lm['two_side'])}")
        o.append("glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL "
                 + ("GL_SEPARATE_SPECULAR_COLOR" if lm["separate_specular"] else "GL_SINGLE_COLOR"))
        for i, L in enumerate(lights):
            n = f"GL_LIGHT{i}"
            if L["type"] == "directional":
                o.append(f"glLightfv {n} GL_POSITION {garr(L['direction'])} 0")
            else:
                o.append(f"glLightfv {n} GL_POSITION {garr(L['position'])} 1")
            o.append(f"glLightfv {n} GL_AMBIENT {garr(rgba(L['ambient']))}")
            o.append(f"glLightfv {n} GL_DIFFUSE {garr(rgba(L['diffuse']))}")
            o.append(f"glLightfv {n} GL_SPECULAR {garr(rgba(L['specular']))}")
            att = L.get("attenuation", (1, 0, 0))
            o.append(f"glLightf {n} GL_CONSTANT_ATTENUATION {num(att[0])}")
            o.append(f"glLightf {n} GL_LINEAR_ATTENUATION {num(att[1])}")
            o.append(f"glLightf {n} GL_QUADRATIC_ATTENUATION {num(att[2])}")
            if L["type"] == "spot":
                o.append(f"glLightfv {n} GL_SPOT_DIRECTION {garr(L['spot_direction'])}")
                o.append(f"glLightf {n} GL_SPOT_EXPONENT {num(L['spot_exponent'])}")
                o.append(f"glLightf {n} GL_SPOT_CUTOFF {num(L['spot_cutoff'])}")
            else:
                o.append(f"glLightf {n} GL_SPOT_CUTOFF 180")
            o.append(f"glEnable {n}")
    o.append("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT")
    mats = sc.get("materials", {})
    for ob in sc["objects"]:
        o.append("")
        o.append(f"# object {ob['name']}")
        tex = ob.get("texture")
        uses_tex = tex is not None or any(b.get("texture") for b in ob.get("blocks", [])) or (
            "cube" in ob and any(f.get("texture") for f in ob["cube"].get("faces", {}).values()))
        if uses_units(sc):
            gl_units(sc, ob, uses_tex, tex_ids, o)
        else:
            gl_bool("GL_TEXTURE_2D", uses_tex, o)
            o.append(f"glTexEnvi GL_TEXTURE_ENV GL_TEXTURE_ENV_MODE {ENUM[ob.get('texture_env', 'modulate')]}")
            o.append(f"glTexEnvfv GL_TEXTURE_ENV GL_TEXTURE_ENV_COLOR {garr(rgba(ob.get('env_color', (0, 0, 0, 0))))}")
        lit = ob.get("lighting", False)
        gl_bool("GL_LIGHTING", lit, o)
        if lit:
            for face, mname in (("GL_FRONT", ob["material"]), ("GL_BACK", ob.get("back_material", ob["material"]))):
                m = mats[mname]
                for key, pname in (("ambient", "GL_AMBIENT"), ("diffuse", "GL_DIFFUSE"),
                                   ("specular", "GL_SPECULAR"), ("emission", "GL_EMISSION")):
                    o.append(f"glMaterialfv {face} {pname} {garr(rgba(m[key]))}")
                o.append(f"glMaterialf {face} GL_SHININESS {num(m['shininess'])}")
        o.append(f"glShadeModel {ENUM[ob.get('shading', 'smooth')]}")
        gl_bool("GL_NORMALIZE", ob.get("normalize", True), o)
        gl_bool("GL_DEPTH_TEST", ob.get("depth_test", True), o)
        o.append(f"glDepthFunc {ENUM[ob.get('depth_func', 'less')]}")
        o.append(f"glDepthMask {'GL_TRUE' if ob.get('depth_write', True) else 'GL_FALSE'}")
        cull = ob.get("cull", "none")
        gl_bool("GL_CULL_FACE", cull != "none", o)
        if cull != "none":
            o.append(f"glCullFace {ENUM[cull]}")
        o.append(f"glFrontFace {ENUM[ob.get('front_face', 'ccw')]}")
        po = ob.get("polygon_offset")
        gl_bool("GL_POLYGON_OFFSET_FILL", po is not None, o)
        if po is not None:
            o.append(f"glPolygonOffset {garr(po)}")
        bl = ob.get("blend")
        gl_bool("GL_BLEND", bl is not None, o)
        if bl is not None:
            o.append(f"glBlendFunc {ENUM[bl['src']]} {ENUM[bl['dst']]}")
            if "color" in bl:
                o.append(f"glBlendColor {garr(rgba(bl['color']))}")
        at = ob.get("alpha_test")
        gl_bool("GL_ALPHA_TEST", at is not None, o)
        if at is not None:
            o.append(f"glAlphaFunc {ENUM[at[0]]} {num(at[1])}")
        o.append("glPushMatrix")
        gl_steps(ob.get("transform", []), frame, o)
        color = rgba(ob.get("color", (1, 1, 1, 1)))
        nu = 1 + len(ob.get("units", []))
        textures = sc.get("textures", {})

        def bind(t):
            o.append(f"glBindTexture {'GL_TEXTURE_CUBE_MAP' if 'cube' in textures[t] else 'GL_TEXTURE_2D'} {tex_ids[t]}")
        if "shape" in ob:
            kind, params = ob["shape"]
            assert all(u.get("texgen") for u in ob.get("units", [])), "glscript's mesh gives unit 0's texcoords only"
            if tex is not None:
                bind(tex)
            o.append(f"glColor4f {garr(color)}")
            o.append("glNormal3f 0 0 1")
            o.append("glTexCoord4f 0 0 0 1")
            mesh_file, texcoords = shape_obj(kind, params)
            o.append(f"mesh ../models/{mesh_file} normals" + (" texcoords" if texcoords else "")
                     + f"   # baft's built-in {kind} " + " ".join(f"{k}={v}" for k, v in params.items()))
        if "cube" in ob:
            cube = ob["cube"]
            half = cube.get("half", 1.0)
            faces = cube.get("faces", {})
            for fname, verts, tcs, normal in CUBE_FACES:
                f = faces.get(fname, {})
                t = f.get("texture", tex)
                if t is not None:
                    bind(t)
                tcs = f.get("texcoords", tcs)
                o.append(f"glColor4f {garr(color)}")
                o.append(f"glNormal3f {garr(normal)}")
                o.append(f"glBegin GL_QUADS   # {fname}")
                for v, tc in zip(verts, tcs):
                    gl_texcoord(tc, nu, o)
                    o.append(f"glVertex3f {garr([half * c for c in v])}")
                o.append("glEnd")
        for b in ob.get("blocks", []):
            t = b.get("texture", tex)
            if t is not None:
                bind(t)
            o.append(f"glColor4f {garr(rgba(b.get('color', color)))}")
            o.append(f"glNormal3f {garr(b.get('normal', (0, 0, 1)))}")
            tc = list(b.get("texcoord", (0, 0, 0, 1)))
            tc = tc + [0.0, 1.0][len(tc) - 2:] if len(tc) < 4 else tc
            gl_texcoord(tc, nu, o)
            o.append(f"glBegin {ENUM[b['primitive']]}")
            for v in b["vertices"]:
                if "color" in v:
                    o.append(f"glColor4f {garr(rgba(v['color']))}")
                if "normal" in v:
                    o.append(f"glNormal3f {garr(v['normal'])}")
                if "texcoord" in v:
                    gl_texcoord(v["texcoord"], nu, o)
                p = v["position"]
                o.append(f"glVertex{len(p)}f {garr(p)}")
            o.append("glEnd")
        o.append("glPopMatrix")
    return "\n".join(o) + "\n"


CUBE_TARGETS = [("posx", "GL_TEXTURE_CUBE_MAP_POSITIVE_X"), ("negx", "GL_TEXTURE_CUBE_MAP_NEGATIVE_X"),
                ("posy", "GL_TEXTURE_CUBE_MAP_POSITIVE_Y"), ("negy", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y"),
                ("posz", "GL_TEXTURE_CUBE_MAP_POSITIVE_Z"), ("negz", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z")]
TEXGEN_ENUM = {"object_linear": "GL_OBJECT_LINEAR", "eye_linear": "GL_EYE_LINEAR", "sphere_map": "GL_SPHERE_MAP",
               "reflection_map": "GL_REFLECTION_MAP", "normal_map": "GL_NORMAL_MAP"}
DEFAULT_PLANES = {"s": (1, 0, 0, 0), "t": (0, 1, 0, 0), "r": (0, 0, 0, 0), "q": (0, 0, 0, 0)}


def uses_units(sc):
    """Scenes with texgen, texture matrices, cube maps or several units get the full
    per-unit texture state on the GL side (other scenes keep their older, shorter form)."""
    return any("cube" in t for t in sc.get("textures", {}).values()) or any(
        k in ob for ob in sc["objects"] for k in ("texgen", "texture_matrix", "units"))


def texgen_modes(tg):
    """The generated mode of s, t, r, q (None: the vertex's own coordinate)."""
    if tg is None:
        return dict.fromkeys("strq")
    if "mode" in tg:
        m = tg["mode"]
        return {"s": m, "t": m, "r": None if m == "sphere_map" else m, "q": None}
    return {c: tg.get(c) for c in "strq"}


def gl_texcoord(tc, units, out):
    """A texture coordinate: glTexCoord, or the same glMultiTexCoord for every unit (baft's
    units without texgen read unit 0's coordinates)."""
    n = len(tc)
    if units == 1:
        out.append(f"glTexCoord{n}f {garr(tc)}")
    else:
        for k in range(units):
            out.append(f"glMultiTexCoord{n}f GL_TEXTURE{k} {garr(tc)}")


def gl_units(sc, ob, uses_tex, tex_ids, o):
    """The complete state of every texture unit the scene uses, for this object: target
    enables, binding, environment, texgen (modes, planes, enables) and texture matrix."""
    textures = sc.get("textures", {})
    n = max(1 + len(x.get("units", [])) for x in sc["objects"])
    units = [dict(texture=ob.get("texture"), env=ob.get("texture_env", "modulate"), env_color=ob.get("env_color"),
                  texgen=ob.get("texgen"), texture_matrix=ob.get("texture_matrix"))] + ob.get("units", [])
    for k in range(n):
        u = units[k] if k < len(units) else {}
        t = u.get("texture")
        cube = t is not None and "cube" in textures[t]
        o.append(f"glActiveTexture GL_TEXTURE{k}")
        gl_bool("GL_TEXTURE_2D", (uses_tex if k == 0 else t is not None) and not cube, o)
        gl_bool("GL_TEXTURE_CUBE_MAP", cube, o)
        if k > 0 and t is not None:
            o.append(f"glBindTexture {'GL_TEXTURE_CUBE_MAP' if cube else 'GL_TEXTURE_2D'} {tex_ids[t]}")
        o.append(f"glTexEnvi GL_TEXTURE_ENV GL_TEXTURE_ENV_MODE {ENUM[u.get('env') or 'modulate']}")
        o.append(f"glTexEnvfv GL_TEXTURE_ENV GL_TEXTURE_ENV_COLOR {garr(rgba(u.get('env_color') or (0, 0, 0, 0)))}")
        tg = u.get("texgen")
        planes = (tg or {}).get("planes", {})
        for c, m in texgen_modes(tg).items():
            C = c.upper()
            if m is not None:
                o.append(f"glTexGeni GL_{C} GL_TEXTURE_GEN_MODE {TEXGEN_ENUM[m]}")
                p = planes.get(c, DEFAULT_PLANES[c])
                if m == "object_linear":
                    o.append(f"glTexGenfv GL_{C} GL_OBJECT_PLANE {garr(p)}")
                elif m == "eye_linear":
                    # baft's space = "eye": the plane is in eye coordinates, i.e. given to GL
                    # while the modelview matrix is the identity
                    o += ["glPushMatrix", "glLoadIdentity", f"glTexGenfv GL_{C} GL_EYE_PLANE {garr(p)}", "glPopMatrix"]
            gl_bool(f"GL_TEXTURE_GEN_{C}", m is not None, o)
        o += ["glMatrixMode GL_TEXTURE", "glLoadIdentity"]
        gl_steps(u.get("texture_matrix") or [], 0, o)
        o.append("glMatrixMode GL_MODELVIEW")
    o.append("glActiveTexture GL_TEXTURE0")


# --------------------------------------------------------------------------- baft's shapes as OBJ files
# glscript draws baft's built-in sphere and torus from OBJ files written here with the
# vertices of crates/baft/src/mesh/shapes.rs (same formulas in double, rounded to float;
# rows i = 0..stacks, columns j = 0..slices, each cell (a, b, c), (a, c, d)).
MODELS_DIR = ROOT / "tests/oracle/models"


def f32(x):
    import numpy as np
    return str(np.float32(x))


def shape_vertices(kind, p):
    verts = []  # (position, normal, texcoord)
    if kind == "sphere":
        rad = math.pi / 180.0
        r = p.get("radius", 1.0)
        ta, tb = 0.0 * rad, 360.0 * rad
        pa, pb = -90.0 * rad, 90.0 * rad
        rows, cols = p.get("stacks", 24), p.get("slices", 48)
        for i in range(rows + 1):
            for j in range(cols + 1):
                phi = pa + (pb - pa) * i / rows
                theta = ta + (tb - ta) * j / cols
                n = (-math.sin(theta) * math.cos(phi), math.sin(phi), -math.cos(theta) * math.cos(phi))
                verts.append(([c * r for c in n], n, ((theta - ta) / (tb - ta), (phi - pa) / (pb - pa))))
        south, north = min(pa, pb) <= -math.pi / 2, max(pa, pb) >= math.pi / 2

        def keep(i, second):
            return not ((i == 0 and not second and south) or (i == rows - 1 and second and north))
    elif kind == "torus":
        R, r = p.get("major", 1.0), p.get("minor", 0.35)
        rows, cols = p.get("stacks", 24), p.get("slices", 48)
        for i in range(rows + 1):
            for j in range(cols + 1):
                u = 2 * math.pi * j / cols
                v = 2 * math.pi * i / rows
                su, cu, sv, cv = math.sin(u), math.cos(u), math.sin(v), math.cos(v)
                verts.append((((R + r * cv) * cu, (R + r * cv) * su, r * sv), (cv * cu, cv * su, sv), (j / cols, i / rows)))

        def keep(i, second):
            return True
    else:
        raise ValueError(kind)
    faces = []
    for i in range(rows):
        for j in range(cols):
            a, b, c, d = i * (cols + 1) + j, i * (cols + 1) + j + 1, (i + 1) * (cols + 1) + j + 1, (i + 1) * (cols + 1) + j
            for second, tri in ((False, (a, b, c)), (True, (a, c, d))):
                if keep(i, second):
                    faces.append(tri)
    return verts, faces


def shape_obj(kind, params, write=False):
    """The OBJ file of a baft shape (written when `write`); returns (file name, has texcoords)."""
    texcoords = kind == "sphere"
    name = f"baft_{kind}_{params.get('slices', 48)}x{params.get('stacks', 24)}.obj"
    if write:
        verts, faces = shape_vertices(kind, params)
        lines = [f"# baft's built-in {kind} {params} (crates/baft/src/mesh/shapes.rs), written by tests/oracle/make_scenes.py"]
        lines += ["v " + " ".join(f32(c) for c in v[0]) for v in verts]
        lines += ["vn " + " ".join(f32(c) for c in v[1]) for v in verts]
        if texcoords:
            lines += ["vt " + " ".join(f32(c) for c in v[2]) for v in verts]
            lines += ["f " + " ".join(f"{k + 1}/{k + 1}/{k + 1}" for k in f) for f in faces]
        else:
            lines += ["f " + " ".join(f"{k + 1}//{k + 1}" for k in f) for f in faces]
        (MODELS_DIR / name).write_text("\n".join(lines) + "\n")
    return name, texcoords


# --------------------------------------------------------------------------- TOML side


def tstr(s):
    return '"' + s + '"'


def tsteps(steps):
    items = []
    for s in steps:
        if "translate" in s:
            e = f"{{ translate = {tarr(s['translate'])}"
            if "velocity" in s:
                e += f", velocity = {tarr(s['velocity'])}"
        elif "rotate" in s:
            e = f"{{ rotate = {num(s['rotate'])}, axis = {tarr(s['axis'])}"
            if "speed" in s:
                e += f", speed = {num(s['speed'])}"
        elif "scale" in s:
            sc = s["scale"]
            e = f"{{ scale = {tarr(sc) if isinstance(sc, (list, tuple)) else num(sc)}"
        e += " }"
        items.append(e)
    if not items:
        return "[]"
    return "[\n" + "".join(f"    {i},\n" for i in items) + "]"


def to_toml(sc):
    o = []
    frame = sc.get("frame", 0)
    o.append(f"# {sc['name']} — {sc['title']}")
    for line in sc.get("notes", []):
        o.append(f"# {line}")
    o.append(f"# Pair of tests/oracle/scripts/{sc['name']}.gl (oracle: tests/reference/oracle/{sc['name']}.png);")
    o.append("# generated by tests/oracle/make_scenes.py.")
    if frame:
        o.append(f"# Animated: render frame {frame} (`baft render --frame {frame}`); the oracle shows that pose.")
        o.append(f"# oracle-frame = {frame}")
    w, h = sc.get("size", (W, H))
    o.append("")
    o.append("[output]")
    o.append(f"size = [{w}, {h}]")
    o.append(f"background = {tarr(sc['background'])}")
    o.append("")
    cam = sc["camera"]
    o.append("[camera]")
    if "perspective" in cam:
        fovy, near, far = cam["perspective"]
        o.append(f"perspective = {{ fovy = {num(fovy)}, aspect = {repr(w / h)}, near = {num(near)}, far = {num(far)} }}")
    for kind in ("frustum", "ortho"):
        if kind in cam:
            l, r, b, t, n, f = cam[kind]
            o.append(f"{kind} = {{ left = {num(l)}, right = {num(r)}, bottom = {num(b)}, top = {num(t)}, "
                     f"near = {num(n)}, far = {num(f)} }}")
    if "look_at" in cam:
        eye, center, up = cam["look_at"]
        o.append(f"look_at = {{ eye = {tarr(eye)}, center = {tarr(center)}, up = {tarr(up)} }}")
    if cam.get("transform"):
        o.append(f"transform = {tsteps(cam['transform'])}")
    lights = sc.get("lights", [])
    if lights:
        lm = sc["lighting"]
        o.append("")
        o.append("[lighting]")
        o.append(f"ambient = {tarr(rgba(lm['ambient']))}")
        o.append(f"local_viewer = {str(lm['local_viewer']).lower()}")
        o.append(f"two_side = {str(lm['two_side']).lower()}")
        o.append(f"separate_specular = {str(lm['separate_specular']).lower()}")
        for L in lights:
            o.append("")
            o.append("[[lights]]")
            o.append(f"type = {tstr(L['type'])}")
            if L["type"] == "directional":
                o.append(f"direction = {tarr(L['direction'])}")
            else:
                o.append(f"position = {tarr(L['position'])}")
            o.append('space = "world"')
            o.append(f"ambient = {tarr(rgba(L['ambient']))}")
            o.append(f"diffuse = {tarr(rgba(L['diffuse']))}")
            o.append(f"specular = {tarr(rgba(L['specular']))}")
            if L["type"] != "directional":
                o.append(f"attenuation = {tarr(L.get('attenuation', (1, 0, 0)))}")
            if L["type"] == "spot":
                o.append(f"spot_direction = {tarr(L['spot_direction'])}")
                o.append(f"spot_exponent = {num(L['spot_exponent'])}")
                o.append(f"spot_cutoff = {num(L['spot_cutoff'])}")
    for name, m in sc.get("materials", {}).items():
        o.append("")
        o.append(f"[materials.{name}]")
        for key in ("ambient", "diffuse", "specular", "emission"):
            o.append(f"{key} = {tarr(rgba(m[key]))}")
        o.append(f"shininess = {num(m['shininess'])}")
    for name, t in sc.get("textures", {}).items():
        mag, mn, ws, wt = tex_params(t)
        o.append("")
        o.append(f"[textures.{name}]")
        if "cube" in t:
            o.append("cube = { " + ", ".join(f"{face} = {tstr('../../' + t['cube'][face])}" for face, _ in CUBE_TARGETS) + " }")
            o.append("seamless = false")
        elif "procedural" in t:
            o.append(f"procedural = {tstr(t['procedural'])}")
            o.append("size = [64, 64]")
        else:
            o.append(f"file = {tstr('../../' + t['file'])}")
        o.append(f"format = {tstr(t.get('format', 'rgb'))}")
        o.append(f"wrap_s = {tstr(ws)}")
        o.append(f"wrap_t = {tstr(wt)}")
        o.append(f"mag_filter = {tstr(mag)}")
        o.append(f"min_filter = {tstr(mn)}")
        o.append(f"mipmaps = {tstr('box' if mn in MIPMAP_FILTERS else 'none')}")
        o.append(f"border_color = {tarr(rgba(t.get('border_color', (0, 0, 0, 0))))}")
        for key in ("lod_bias", "min_lod", "max_lod"):
            if key in t:
                o.append(f"{key} = {num(t[key])}")
    for ob in sc["objects"]:
        o.append("")
        o.append("[[objects]]")
        o.append(f"name = {tstr(ob['name'])}")
        if ob.get("transform"):
            o.append(f"transform = {tsteps(ob['transform'])}")
        if ob.get("texture"):
            o.append(f"texture = {tstr(ob['texture'])}")
        o.append(f"texture_env = {tstr(ob.get('texture_env', 'modulate'))}")
        o.append(f"env_color = {tarr(rgba(ob.get('env_color', (0, 0, 0, 0))))}")
        lit = ob.get("lighting", False)
        o.append(f"lighting = {str(lit).lower()}")
        if lit:
            o.append(f"material = {tstr(ob['material'])}")
            o.append(f"back_material = {tstr(ob.get('back_material', ob['material']))}")
        o.append(f"color = {tarr(rgba(ob.get('color', (1, 1, 1, 1))))}")
        o.append(f"shading = {tstr(ob.get('shading', 'smooth'))}")
        o.append(f"normalize = {str(ob.get('normalize', True)).lower()}")
        o.append(f"depth_test = {str(ob.get('depth_test', True)).lower()}")
        o.append(f"depth_func = {tstr(ob.get('depth_func', 'less'))}")
        o.append(f"depth_write = {str(ob.get('depth_write', True)).lower()}")
        o.append(f"cull = {tstr(ob.get('cull', 'none'))}")
        o.append(f"front_face = {tstr(ob.get('front_face', 'ccw'))}")
        if ob.get("polygon_offset") is not None:
            o.append(f"polygon_offset = {tarr(ob['polygon_offset'])}")
        bl = ob.get("blend")
        if bl is not None:
            e = f"blend = {{ src = {tstr(bl['src'])}, dst = {tstr(bl['dst'])}"
            if "color" in bl:
                e += f", color = {tarr(rgba(bl['color']))}"
            o.append(e + " }")
        at = ob.get("alpha_test")
        if at is not None:
            o.append(f"alpha_test = {{ func = {tstr(at[0])}, reference = {num(at[1])} }}")
        if ob.get("texgen"):
            o.append(f"texgen = {ttexgen(ob['texgen'])}")
        if ob.get("texture_matrix"):
            o.append(f"texture_matrix = {tsteps(ob['texture_matrix'])}")
        if "shape" in ob:
            kind, params = ob["shape"]
            o.append(f"{kind} = {{ " + ", ".join(f"{k} = {v if isinstance(v, int) else num(v)}" for k, v in params.items()) + " }")
            o.append('normals = "file"')
        if "cube" in ob:
            cube = ob["cube"]
            o.append("")
            o.append("[objects.cube]")
            o.append(f"half = {num(cube.get('half', 1.0))}")
            faces = cube.get("faces", {})
            if faces:
                o.append("")
                o.append("[objects.cube.faces]")
                for fname, f in faces.items():
                    parts = []
                    if "texture" in f:
                        parts.append(f"texture = {tstr(f['texture'])}")
                    if "texcoords" in f:
                        parts.append("texcoords = [" + ", ".join(tarr(tc) for tc in f["texcoords"]) + "]")
                    o.append(f"{fname} = {{ " + ", ".join(parts) + " }")
        for b in ob.get("blocks", []):
            o.append("")
            o.append("[[objects.blocks]]")
            o.append(f"primitive = {tstr(b['primitive'])}")
            if b.get("texture"):
                o.append(f"texture = {tstr(b['texture'])}")
            for key in ("color", "normal", "texcoord"):
                if key in b:
                    o.append(f"{key} = {tarr(rgba(b[key]) if key == 'color' else b[key])}")
            o.append("vertices = [")
            for v in b["vertices"]:
                parts = []
                for key in ("position", "normal", "texcoord", "color"):
                    if key in v:
                        parts.append(f"{key} = {tarr(rgba(v[key]) if key == 'color' else v[key])}")
                o.append("    { " + ", ".join(parts) + " },")
            o.append("]")
        for u in ob.get("units", []):
            o.append("")
            o.append("[[objects.units]]")
            o.append(f"texture = {tstr(u['texture'])}")
            o.append(f"env = {tstr(u.get('env', 'modulate'))}")
            o.append(f"env_color = {tarr(rgba(u.get('env_color', (0, 0, 0, 0))))}")
            if u.get("texgen"):
                o.append(f"texgen = {ttexgen(u['texgen'])}")
            if u.get("texture_matrix"):
                o.append(f"texture_matrix = {tsteps(u['texture_matrix'])}")
    return "\n".join(o) + "\n"


def ttexgen(tg):
    """Always space = "eye": GL's eye-space vectors, and eye planes in eye coordinates."""
    parts = [f"mode = {tstr(tg['mode'])}"] if "mode" in tg else [f"{c} = {tstr(tg[c])}" for c in "strq" if c in tg]
    parts.append('space = "eye"')
    if tg.get("planes"):
        parts.append("planes = { " + ", ".join(f"{c} = {tarr(p)}" for c, p in tg["planes"].items()) + " }")
    return "{ " + ", ".join(parts) + " }"


# --------------------------------------------------------------------------- geometry helpers


def quad(p0, p1, p2, p3, t0=(0, 0), t1=(1, 0), t2=(1, 1), t3=(0, 1), colors=None, **kw):
    vs = []
    for k, (p, t) in enumerate(zip((p0, p1, p2, p3), (t0, t1, t2, t3))):
        v = {"position": list(p)}
        if t is not None:
            v["texcoord"] = list(t)
        if colors is not None:
            v["color"] = list(colors[k])
        vs.append(v)
    return dict(primitive="quads", vertices=vs, **kw)


def rect(x0, y0, x1, y1, z=0.0, tc=((0, 0), (1, 1)), colors=None, **kw):
    """Axis-aligned quad in the xy-plane, counter-clockwise from (x0, y0)."""
    (s0, t0), (s1, t1) = tc
    return quad((x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z),
                (s0, t0), (s1, t0), (s1, t1), (s0, t1), colors=colors, **kw)


def grid(n, size, height=None, texcoords=False):
    """An n x n grid of cells on the xz-plane (x, z in [-size, size]), two triangles per
    cell, counter-clockwise seen from +y, with per-vertex normals of the height field
    y = height(x, z) (a function returning (y, dy/dx, dy/dz)), as one GL_TRIANGLES block."""
    def vert(i, j):
        x = -size + 2 * size * i / n
        z = -size + 2 * size * j / n
        y, dx, dz = height(x, z) if height else (0.0, 0.0, 0.0)
        nx, ny, nz = -dx, 1.0, -dz
        ln = math.sqrt(nx * nx + ny * ny + nz * nz)
        v = {"position": [x, y, z], "normal": [nx / ln, ny / ln, nz / ln]}
        if texcoords:
            v["texcoord"] = [i / n, 1 - j / n]
        return v
    vs = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = vert(i, j), vert(i, j + 1), vert(i + 1, j + 1), vert(i + 1, j)
            vs += [a, b, c, a, c, d]
    return dict(primitive="triangles", vertices=vs)


def wave(x, z):
    k = 1.3
    return (0.3 * math.sin(k * x) * math.cos(k * z),
            0.3 * k * math.cos(k * x) * math.cos(k * z),
            -0.3 * k * math.sin(k * x) * math.sin(k * z))


ORTHO2D = dict(ortho=(0, W, 0, H, -1, 1))
FLOOR_CAM = dict(perspective=(60, 0.5, 100), look_at=((0, 1.6, 3.2), (0, -1, -2.5), (0, 1, 0)))
LIT_CAM = dict(perspective=(45, 1, 30), look_at=((0, 3.2, 4.8), (0, -0.2, 0), (0, 1, 0)))


def floor_quad(tmax=(-1, 2), x=3.0, z0=1.4, z1=-6.0, y=-1.0):
    a, b = tmax
    return quad((-x, y, z0), (x, y, z0), (x, y, z1), (-x, y, z1), (a, a), (b, a), (b, b), (a, b))


def far_floor(x0, x1, s0, s1):
    """The reference floor (floor.c): z 2..-40, 20 repeats over 40 units."""
    return quad((x0, -1, 2), (x1, -1, 2), (x1, -1, -40), (x0, -1, -40), (s0, 0), (s1, 0), (s1, 20), (s0, 20))


REF_FLOOR_CAM = dict(perspective=(60, 0.5, 100), look_at=((0, 0.5, 3), (0, -1, -10), (0, 1, 0)))

MAT_WHITE = dict(ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8), specular=(0.9, 0.9, 0.9),
                 emission=(0, 0, 0), shininess=24)
MODEL_PLAIN = dict(ambient=(0.1, 0.1, 0.1), local_viewer=False, two_side=False, separate_specular=False)


def light(type_, **kw):
    L = dict(type=type_, ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(1, 1, 1))
    L.update(kw)
    return L


# --------------------------------------------------------------------------- scenes

SCENES = []


def scene(**kw):
    SCENES.append(kw)


# 1. the textbook cube at two more poses ------------------------------------------------
scene(name="cube_pose_a", title="the textbook cube (DECAL, NEAREST) at xAngle 20, yAngle -50",
      notes=["Same textures and face texcoords as cube_t0 (examples/reference/cube_t0.toml)."],
      background=(1, 1, 1), camera=dict(perspective=(60, 1, 30), transform=[dict(translate=(0, 0, -4))]),
      textures=TEXTBOOK_TEXTURES,
      objects=[dict(name="cube", texture_env="decal", cube=dict(faces=TEXTBOOK_FACES),
                    transform=[dict(rotate=20, axis=(1, 0, 0)), dict(rotate=-50, axis=(0, 1, 0))])])

scene(name="cube_pose_b_frame20",
      title="the textbook cube at xAngle -35, yAngle 140, reached by animation",
      notes=["xAngle starts at 25 with speed -3, yAngle at 0 with speed 7: frame 20 is (-35, 140)."],
      frame=20, background=(1, 1, 1), camera=dict(perspective=(60, 1, 30), transform=[dict(translate=(0, 0, -4))]),
      textures=TEXTBOOK_TEXTURES,
      objects=[dict(name="cube", texture_env="decal", cube=dict(faces=TEXTBOOK_FACES),
                    transform=[dict(rotate=25, axis=(1, 0, 0), speed=-3), dict(rotate=0, axis=(0, 1, 0), speed=7)])])

# 2. clipping -------------------------------------------------------------------------------
INSIDE_TEX = {
    "checker": dict(procedural="checkerboard", mag_filter="linear", min_filter="linear"),
    "sphere": dict(procedural="fake_sphere", mag_filter="linear", min_filter="linear"),
    "mandrill": dict(file="assets/textures/mandrill.bmp", format="rgb", mag_filter="linear",
                     min_filter="linear_mipmap_linear"),
}
scene(name="inside_cube", title="the camera inside a textured cube (half 2), near plane 0.1: the walls cross the near plane and are clipped",
      background=(1, 0, 1), camera=dict(perspective=(100, 0.1, 10),
                                        look_at=((0.3, -0.2, 0.5), (1.5, 0.4, -1.0), (0, 1, 0))),
      textures=INSIDE_TEX,
      objects=[dict(name="room", texture_env="replace",
                    cube=dict(half=2.0, faces={"top": dict(texture="sphere"), "right": dict(texture="mandrill"),
                                               "front": dict(texture="checker"), "back": dict(texture="checker"),
                                               "left": dict(texture="mandrill"), "bottom": dict(texture="sphere")}))])

scene(name="triangle_behind_eye",
      title="big textured triangles with vertices behind the eye (eye-space z > 0), perspective",
      notes=["The floor triangle's two near vertices and the wall triangle's first vertex lie behind the eye."],
      background=(0.4, 0.6, 0.9), camera=dict(perspective=(60, 0.5, 100),
                                              look_at=((0, 0.5, 3), (0, -1, -10), (0, 1, 0))),
      textures={"checker": dict(procedural="checkerboard", mag_filter="linear", min_filter="linear_mipmap_linear"),
                "sphere": dict(procedural="fake_sphere", mag_filter="linear", min_filter="linear")},
      objects=[dict(name="floor", texture="checker", texture_env="replace",
                    blocks=[dict(primitive="triangles", vertices=[
                        dict(position=[-12, -1, 8], texcoord=[0, 0]),
                        dict(position=[12, -1, 8], texcoord=[12, 0]),
                        dict(position=[0, -1, -30], texcoord=[6, 19])])]),
               dict(name="wall", texture="sphere", texture_env="replace",
                    blocks=[dict(primitive="triangles", vertices=[
                        dict(position=[2.5, -1, 7], texcoord=[0, 0]),
                        dict(position=[2.5, -1, -6], texcoord=[6, 0]),
                        dict(position=[2.5, 3, -6], texcoord=[6, 2])])])])

# 3. texture environments -------------------------------------------------------------------
MANDRILL_LIN = dict(file="assets/textures/mandrill.bmp", format="rgb", mag_filter="linear", min_filter="linear")
RGBA_LIN = dict(file="assets/textures/generated/rgba_disc.png", format="rgba", mag_filter="linear", min_filter="linear")
LUM_LIN = dict(file="assets/textures/generated/luminance_rings.png", format="luminance", mag_filter="linear",
               min_filter="linear")
SUB = ((0.25, 0.3), (0.5, 0.55))  # 128 x 128 mandrill texels: magnified on these quads
# Corner colours of the vertex-coloured quads. They are an affine function of the position
# (c0 + c2 = c1 + c3), so the gradient does not depend on the diagonal a quad is split
# along: llvmpipe splits a GL_QUADS quad as (0,1,2),(0,2,3) when it lies inside the view
# volume but as (0,1,3),(1,2,3) when it has to be clipped (README, "Observed").
CORNERS = [(1, 0.2, 0.2), (0.2, 0.6, 0.2), (0.2, 1, 1), (1, 0.6, 1)]

scene(name="texenv_modulate_colors",
      title="MODULATE of an RGB texture by a smooth per-vertex colour gradient, on a quad in perspective",
      background=(0.1, 0.1, 0.1), camera=dict(perspective=(50, 1, 20), look_at=((0, 0.6, 3), (0, 0, 0), (0, 1, 0))),
      textures={"mandrill": MANDRILL_LIN},
      objects=[dict(name="quad", texture="mandrill", texture_env="modulate",
                    transform=[dict(rotate=-55, axis=(1, 0, 0)), dict(rotate=15, axis=(0, 0, 1))],
                    blocks=[quad((-1.5, -1.2, 0), (1.5, -1.2, 0), (1.5, 1.2, 0), (-1.5, 1.2, 0),
                                 (0.25, 0.3), (0.5, 0.3), (0.5, 0.55), (0.25, 0.55), colors=CORNERS)])])

scene(name="texenv_blend", title="BLEND with an env colour on an RGB and on a luminance texture, with vertex colours",
      background=(0.3, 0.3, 0.3), camera=ORTHO2D,
      textures={"mandrill": MANDRILL_LIN, "rings": LUM_LIN},
      objects=[dict(name="rgb", texture="mandrill", texture_env="blend", env_color=(0.1, 0.5, 1.0, 1), depth_test=False,
                    blocks=[rect(12, 40, 156, 200, tc=SUB, colors=CORNERS)]),
               dict(name="luminance", texture="rings", texture_env="blend", env_color=(1.0, 0.6, 0.0, 1),
                    depth_test=False, blocks=[rect(164, 40, 308, 200, colors=CORNERS)])])

scene(name="texenv_add", title="ADD of RGB, luminance and RGBA textures to vertex colours (sums clamp at 1)",
      background=(0, 0, 0), camera=ORTHO2D,
      textures={"mandrill": MANDRILL_LIN, "rings": LUM_LIN, "disc": RGBA_LIN},
      objects=[dict(name="rgb", texture="mandrill", texture_env="add", depth_test=False,
                    blocks=[rect(8, 60, 104, 180, tc=SUB, colors=[(0.5, 0, 0), (0, 0.5, 0), (0, 0, 0.5), (0.4, 0.4, 0.4)])]),
               dict(name="luminance", texture="rings", texture_env="add", depth_test=False,
                    blocks=[rect(112, 60, 208, 180, colors=[(0.6, 0, 0), (0, 0.3, 0), (0, 0, 0.6), (0, 0, 0)])]),
               dict(name="rgba", texture="disc", texture_env="add", depth_test=False,
                    blend=dict(src="src_alpha", dst="one_minus_src_alpha"),
                    blocks=[rect(216, 60, 312, 180, colors=[(0.3, 0, 0, 1), (0, 0.3, 0, 0.5), (0, 0, 0.3, 1), (0.2, 0.2, 0.2, 0.8)])])])

CHECK_BG = dict(name="background", texture="checker", texture_env="replace", depth_test=False,
                blocks=[rect(0, 0, W, H, tc=((0, 0), (5, 3.75)))])
scene(name="texenv_rgba_blend",
      title="REPLACE and MODULATE with an RGBA texture, blended (src_alpha, one_minus_src_alpha) over a background",
      background=(0, 0, 0), camera=ORTHO2D,
      textures={"checker": dict(procedural="checkerboard", filter="nearest"), "disc": RGBA_LIN},
      objects=[CHECK_BG,
               dict(name="replace", texture="disc", texture_env="replace", depth_test=False,
                    blend=dict(src="src_alpha", dst="one_minus_src_alpha"), blocks=[rect(12, 40, 156, 200)]),
               dict(name="modulate", texture="disc", texture_env="modulate", depth_test=False,
                    blend=dict(src="src_alpha", dst="one_minus_src_alpha"),
                    blocks=[rect(164, 40, 308, 200, colors=[(1, 1, 1, 1), (1, 0.3, 0.3, 0.6), (0.3, 1, 1, 1), (1, 1, 0.2, 0.3)])])])

scene(name="texenv_decal_rgba", title="DECAL with an RGBA texture over vertex colours (and with an RGB texture)",
      background=(0.2, 0.2, 0.2), camera=ORTHO2D,
      textures={"disc": RGBA_LIN, "mandrill": MANDRILL_LIN},
      objects=[dict(name="rgba", texture="disc", texture_env="decal", depth_test=False,
                    blocks=[rect(12, 40, 156, 200, colors=CORNERS)]),
               dict(name="rgb", texture="mandrill", texture_env="decal", depth_test=False,
                    blocks=[rect(164, 40, 308, 200, tc=SUB, colors=CORNERS)])])

# 4. wrap and filter modes in perspective -----------------------------------------------------
CHECK_LIN = dict(procedural="checkerboard", mag_filter="linear", min_filter="linear")
scene(name="wrap_clamp_linear", title="GL_CLAMP with LINEAR on a floor in perspective: edge texels blend with the border colour",
      background=(0.4, 0.6, 0.9), camera=FLOOR_CAM,
      textures={"t": dict(CHECK_LIN, wrap="clamp", border_color=(1, 0, 0, 1))},
      objects=[dict(name="floor", texture="t", texture_env="replace", blocks=[floor_quad()])])

scene(name="wrap_clamp_to_border", title="CLAMP_TO_BORDER with a border colour, LINEAR, on a floor in perspective",
      background=(0.4, 0.6, 0.9), camera=FLOOR_CAM,
      textures={"t": dict(procedural="fake_sphere", mag_filter="linear", min_filter="linear",
                          wrap="clamp_to_border", border_color=(0.1, 0.8, 0.3, 1))},
      objects=[dict(name="floor", texture="t", texture_env="replace", blocks=[floor_quad()])])

scene(name="wrap_mirrored_linear", title="MIRRORED_REPEAT with LINEAR on a floor in perspective",
      background=(0.4, 0.6, 0.9), camera=FLOOR_CAM,
      textures={"t": dict(MANDRILL_LIN, wrap="mirrored_repeat")},
      objects=[dict(name="floor", texture="t", texture_env="replace", blocks=[floor_quad((-0.75, 0.75))])])

scene(name="wrap_mixed_st", title="different wrap_s and wrap_t: s CLAMP_TO_EDGE and t REPEAT (left), s MIRRORED_REPEAT and t CLAMP_TO_BORDER (right)",
      background=(0.4, 0.6, 0.9), camera=FLOOR_CAM,
      textures={"a": dict(CHECK_LIN, wrap_s="clamp_to_edge", wrap_t="repeat", border_color=(1, 0, 0, 1)),
                "b": dict(procedural="fake_sphere", mag_filter="linear", min_filter="linear",
                          wrap_s="mirrored_repeat", wrap_t="clamp_to_border", border_color=(1, 0.5, 0, 1))},
      objects=[dict(name="left", texture="a", texture_env="replace",
                    blocks=[quad((-3, -1, 1.4), (0, -1, 1.4), (0, -1, -6), (-3, -1, -6), (-1, -1), (2, -1), (2, 2), (-1, 2))]),
               dict(name="right", texture="b", texture_env="replace",
                    blocks=[quad((0, -1, 1.4), (3, -1, 1.4), (3, -1, -6), (0, -1, -6), (-1, -1), (2, -1), (2, 2), (-1, 2))])])

MANDRILL_MIP = dict(file="assets/textures/mandrill.bmp", format="rgb", mag_filter="linear")
for filt, tex in (("nearest_mipmap_nearest", MANDRILL_MIP), ("linear_mipmap_nearest", MANDRILL_MIP),
                  ("nearest_mipmap_linear", dict(procedural="checkerboard", mag_filter="nearest"))):
    scene(name=f"mip_{filt}", title=f"{filt.upper()} with box mipmaps on the reference floor (floor.c) at 320x240",
          background=(0.4, 0.6, 0.9), camera=REF_FLOOR_CAM,
          textures={"t": dict(tex, min_filter=filt)},
          objects=[dict(name="floor", texture="t", texture_env="replace", blocks=[far_floor(-20, 20, 0, 20)])])

scene(name="mip_lod_bias_clamp",
      title="texture-object LOD bias (left, +1.5) and min/max LOD clamps (right, [1, 2.5]), trilinear",
      notes=["glTexParameterf(GL_TEXTURE_LOD_BIAS) is the texture object's bias (GL 1.4)."],
      background=(0.4, 0.6, 0.9), camera=REF_FLOOR_CAM,
      textures={"bias": dict(MANDRILL_MIP, min_filter="linear_mipmap_linear", lod_bias=1.5),
                "clamp": dict(MANDRILL_MIP, min_filter="linear_mipmap_linear", min_lod=1.0, max_lod=2.5)},
      objects=[dict(name="bias", texture="bias", texture_env="replace", blocks=[far_floor(-20, 0, 0, 10)]),
               dict(name="clamp", texture="clamp", texture_env="replace", blocks=[far_floor(0, 20, 10, 20)])])

# 5. lighting ---------------------------------------------------------------------------------
scene(name="light_directional_grid",
      title="per-vertex lighting of an 8x8 wavy triangle grid by a directional light (Gouraud), plus a lit cube",
      background=(0.05, 0.05, 0.1), camera=LIT_CAM, lighting=MODEL_PLAIN,
      lights=[light("directional", direction=(-0.5, 1.0, 0.7), diffuse=(1, 0.95, 0.9), specular=(1, 1, 1))],
      materials={"white": MAT_WHITE,
                 "blue": dict(ambient=(0.1, 0.1, 0.3), diffuse=(0.3, 0.4, 0.9), specular=(0.6, 0.6, 0.6),
                              emission=(0, 0, 0), shininess=10)},
      objects=[dict(name="grid", lighting=True, material="white", blocks=[grid(8, 2.0, wave)]),
               dict(name="cube", lighting=True, material="blue",
                    transform=[dict(translate=(1.2, 0.9, 0.6)), dict(rotate=30, axis=(0, 1, 0)),
                               dict(rotate=20, axis=(1, 0, 0)), dict(scale=0.4)], cube=dict())])

scene(name="light_point_attenuation", title="a point light with attenuation (1, 0.5, 0.25) over a flat 8x8 triangle grid",
      background=(0, 0, 0), camera=LIT_CAM, lighting=dict(MODEL_PLAIN, ambient=(0.05, 0.05, 0.05)),
      lights=[light("point", position=(0.6, 0.8, 0.4), diffuse=(1, 0.9, 0.7), specular=(1, 1, 1),
                    attenuation=(1.0, 0.5, 0.25))],
      materials={"white": MAT_WHITE},
      objects=[dict(name="grid", lighting=True, material="white", blocks=[grid(8, 2.0)])])

scene(name="light_spot", title="a spot light (cutoff 30, exponent 8) over a flat 12x12 triangle grid, plus a point light",
      background=(0, 0, 0), camera=LIT_CAM, lighting=dict(MODEL_PLAIN, ambient=(0.05, 0.05, 0.05)),
      lights=[light("spot", position=(-0.5, 1.8, 0.3), spot_direction=(0.3, -1.0, -0.2), spot_exponent=8,
                    spot_cutoff=30, diffuse=(1, 1, 0.8), specular=(0.5, 0.5, 0.5), ambient=(0.05, 0, 0)),
              light("point", position=(1.8, 0.5, 1.5), diffuse=(0, 0.2, 0.6), specular=(0, 0, 0),
                    attenuation=(1.0, 0.0, 0.3))],
      materials={"white": MAT_WHITE},
      objects=[dict(name="grid", lighting=True, material="white", blocks=[grid(12, 2.0)])])

scene(name="light_flat_smooth", title="the same wavy grid smooth-shaded (left) and flat-shaded (right)",
      background=(0.05, 0.05, 0.1), camera=dict(perspective=(45, 1, 30), look_at=((0, 3.6, 4.2), (0, -0.4, 0), (0, 1, 0))),
      lighting=MODEL_PLAIN,
      lights=[light("directional", direction=(-0.4, 1.0, 0.8), specular=(1, 1, 1)),
              light("point", position=(1.5, 1.0, 1.0), diffuse=(0.6, 0.2, 0.1), specular=(0.3, 0.3, 0.3))],
      materials={"white": MAT_WHITE},
      objects=[dict(name="smooth", lighting=True, material="white", shading="smooth",
                    transform=[dict(translate=(-1.3, 0, 0)), dict(scale=0.6)], blocks=[grid(8, 2.0, wave)]),
               dict(name="flat", lighting=True, material="white", shading="flat",
                    transform=[dict(translate=(1.3, 0, 0)), dict(scale=0.6)], blocks=[grid(8, 2.0, wave)])])

scene(name="light_separate_specular",
      title="GL_SEPARATE_SPECULAR_COLOR with MODULATE on a checkerboard-textured lit wavy grid",
      notes=["The highlight is added after texturing, so it is white on black checks as well."],
      background=(0.05, 0.05, 0.1), camera=LIT_CAM, lighting=dict(MODEL_PLAIN, separate_specular=True),
      lights=[light("directional", direction=(0.3, 1.0, 1.2), specular=(1, 1, 1))],
      materials={"shiny": dict(ambient=(0.3, 0.3, 0.3), diffuse=(0.9, 0.9, 0.9), specular=(1, 1, 1),
                               emission=(0, 0, 0), shininess=12)},
      textures={"checker": dict(procedural="checkerboard", mag_filter="linear", min_filter="linear_mipmap_linear")},
      objects=[dict(name="grid", lighting=True, material="shiny", texture="checker", texture_env="modulate",
                    blocks=[grid(8, 2.0, wave, texcoords=True)])])


def cylinder(n_around, n_up, radius, y0, y1, a0, a1, texcoords=False):
    """Part of a cylinder about the y axis, angles a0..a1 (degrees, from +z towards +x),
    outward normals, counter-clockwise seen from outside; texcoords (2i/n_around, j/n_up)."""
    vs = []
    def v(i, j):
        a = math.radians(a0 + (a1 - a0) * i / n_around)
        y = y0 + (y1 - y0) * j / n_up
        out = {"position": [radius * math.sin(a), y, radius * math.cos(a)],
               "normal": [math.sin(a), 0.0, math.cos(a)]}
        if texcoords:
            out["texcoord"] = [2.0 * i / n_around, j / n_up]
        return out
    for j in range(n_up):
        for i in range(n_around):
            p, q, r, s = v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)
            vs += [p, q, r, p, r, s]
    return dict(primitive="triangles", vertices=vs)


scene(name="light_two_sided", title="two-sided lighting: a 3/4 cylinder shows its inside lit with the back material",
      background=(0.1, 0.1, 0.1), camera=dict(perspective=(45, 1, 30), look_at=((0.8, 2.6, 4.2), (0, 0, 0), (0, 1, 0))),
      lighting=dict(MODEL_PLAIN, two_side=True),
      lights=[light("directional", direction=(0.4, 0.8, 1.0), specular=(1, 1, 1)),
              light("point", position=(0.0, 0.8, 0.0), diffuse=(0.5, 0.5, 0.5), specular=(0, 0, 0))],
      materials={"outside": dict(ambient=(0.2, 0.2, 0.2), diffuse=(0.2, 0.5, 0.9), specular=(0.8, 0.8, 0.8),
                                 emission=(0, 0, 0), shininess=20),
                 "inside": dict(ambient=(0.3, 0.1, 0.1), diffuse=(0.9, 0.3, 0.1), specular=(0, 0, 0),
                                emission=(0, 0, 0), shininess=1)},
      objects=[dict(name="cylinder", lighting=True, material="outside", back_material="inside",
                    blocks=[cylinder(18, 4, 1.2, -1.0, 1.0, 80, 350)])])

scene(name="light_two_sided_textured",
      title="two-sided lighting with a MODULATEd texture: back faces keep their texture coordinates",
      notes=["regression: baft once overwrote texture unit 0's coordinates with the back colours"],
      background=(0.1, 0.1, 0.1), camera=dict(perspective=(45, 1, 30), look_at=((0.8, 2.6, 4.2), (0, 0, 0), (0, 1, 0))),
      lighting=dict(MODEL_PLAIN, two_side=True),
      lights=[light("directional", direction=(0.4, 0.8, 1.0), specular=(1, 1, 1)),
              light("point", position=(0.0, 0.8, 0.0), diffuse=(0.5, 0.5, 0.5), specular=(0, 0, 0))],
      materials={"outside": dict(ambient=(0.2, 0.2, 0.2), diffuse=(0.6, 0.8, 0.9), specular=(0.8, 0.8, 0.8),
                                 emission=(0, 0, 0), shininess=20),
                 "inside": dict(ambient=(0.3, 0.2, 0.2), diffuse=(0.9, 0.6, 0.4), specular=(0, 0, 0),
                                emission=(0, 0, 0), shininess=1)},
      textures={"checker": dict(procedural="checkerboard", mag_filter="linear", min_filter="linear_mipmap_linear")},
      objects=[dict(name="cylinder", lighting=True, material="outside", back_material="inside",
                    texture="checker", texture_env="modulate",
                    blocks=[cylinder(18, 4, 1.2, -1.0, 1.0, 80, 350, texcoords=True)])])

scene(name="light_local_viewer",
      title="GL_LIGHT_MODEL_LOCAL_VIEWER: a directional light's highlight moves across a flat 8x8 grid and a cube",
      background=(0, 0, 0.05), camera=LIT_CAM, lighting=dict(MODEL_PLAIN, local_viewer=True),
      lights=[light("directional", direction=(0.0, 1.0, -0.3), diffuse=(0.5, 0.5, 0.5), specular=(1, 1, 1))],
      materials={"white": dict(MAT_WHITE, shininess=30),
                 "red": dict(ambient=(0.2, 0.05, 0.05), diffuse=(0.7, 0.1, 0.1), specular=(1, 1, 1),
                             emission=(0, 0, 0), shininess=16)},
      objects=[dict(name="grid", lighting=True, material="white", blocks=[grid(8, 2.0)]),
               dict(name="cube", lighting=True, material="red",
                    transform=[dict(translate=(-1.0, 0.5, 0.8)), dict(rotate=40, axis=(0, 1, 0)), dict(scale=0.5)],
                    cube=dict())])

# 6. fragment state ---------------------------------------------------------------------------
FS_CAM = dict(perspective=(45, 1, 30), look_at=((0, 0.5, 6), (0, 0, 0), (0, 1, 0)))
scene(name="depth_funcs", title="depth functions LESS, GREATER, EQUAL, ALWAYS, NEVER and a depth mask (depth cleared to 1)",
      notes=["B (GREATER) shows only where it lies behind A; C redraws A's geometry with EQUAL;",
             "E lies behind D, which does not write depth; F (ALWAYS) is far behind but drawn last;",
             "G (NEVER) covers everything and draws nothing."],
      background=(0.2, 0.2, 0.2), camera=FS_CAM,
      textures={"checker": dict(procedural="checkerboard", filter="nearest")},
      objects=[dict(name="A less", color=(0.9, 0.2, 0.2),
                    blocks=[quad((-2.2, -1.2, 0.8), (0.6, -1.2, -0.8), (0.6, 1.2, -0.8), (-2.2, 1.2, 0.8), None, None, None, None)]),
               dict(name="B greater", color=(0.2, 0.9, 0.2), depth_func="greater",
                    blocks=[quad((-2.2, -0.8, -0.8), (0.6, -0.8, 0.6), (0.6, 1.6, 0.6), (-2.2, 1.6, -0.8), None, None, None, None)]),
               dict(name="C equal", texture="checker", texture_env="modulate", color=(1, 0.6, 0.6), depth_func="equal",
                    blocks=[quad((-2.2, -1.2, 0.8), (0.6, -1.2, -0.8), (0.6, 1.2, -0.8), (-2.2, 1.2, 0.8),
                                 (0, 0), (2, 0), (2, 2), (0, 2))]),
               dict(name="D no depth write", color=(0.2, 0.4, 1.0), depth_write=False,
                    blocks=[rect(0.9, -1.5, 2.4, 0.2, z=0.5, tc=((0, 0), (1, 1)))]),
               dict(name="E behind D", color=(1.0, 0.9, 0.2),
                    blocks=[rect(1.4, -1.0, 2.9, 0.8, z=-0.5, tc=((0, 0), (1, 1)))]),
               dict(name="F always", color=(0.8, 0.3, 0.9), depth_func="always",
                    blocks=[rect(-0.5, -2.0, 1.2, -1.0, z=-6.0, tc=((0, 0), (1, 1)))]),
               dict(name="G never", color=(1, 1, 1), depth_func="never",
                    blocks=[rect(-5, -4, 5, 4, z=2.0, tc=((0, 0), (1, 1)))])])

scene(name="polygon_offset", title="polygon offset on coplanar quads: slope factor on a tilted floor, units on a wall",
      notes=["On the floor: the decal (offset -1, -1) wins over the floor, the quad with offset (1, 1) loses.",
             "On the wall facing the eye (no slope): units -4 win, units +4 lose."],
      background=(0.3, 0.3, 0.35), camera=dict(perspective=(50, 1, 30), look_at=((0, 1.5, 4), (0, -0.5, -1), (0, 1, 0))),
      textures={"checker": dict(procedural="checkerboard", filter="nearest"),
                "sphere": dict(procedural="fake_sphere", filter="linear")},
      objects=[dict(name="floor", texture="checker", texture_env="replace",
                    blocks=[quad((-3, -1, 2), (3, -1, 2), (3, -1, -4), (-3, -1, -4), (0, 0), (3, 0), (3, 3), (0, 3))]),
               dict(name="decal", texture="sphere", texture_env="replace", polygon_offset=(-1.0, -1.0),
                    blocks=[quad((-2.5, -1, 1), (-0.3, -1, 1), (-0.3, -1, -3), (-2.5, -1, -3))]),
               dict(name="hidden", color=(1, 0, 0), polygon_offset=(1.0, 1.0),
                    blocks=[quad((0.3, -1, 1), (2.5, -1, 1), (2.5, -1, -3), (0.3, -1, -3), None, None, None, None)]),
               dict(name="wall", color=(0.2, 0.5, 0.8),
                    blocks=[rect(-3, -1, 3, 2, z=-4, tc=((0, 0), (1, 1)))]),
               dict(name="wall decal", color=(1, 1, 0.2), polygon_offset=(0.0, -4.0),
                    blocks=[rect(-2.5, 0.2, -0.3, 1.6, z=-4, tc=((0, 0), (1, 1)))]),
               dict(name="wall hidden", color=(1, 0, 1), polygon_offset=(0.0, 4.0),
                    blocks=[rect(0.3, 0.2, 2.5, 1.6, z=-4, tc=((0, 0), (1, 1)))])])

CULL_TEX = {"checker": dict(procedural="checkerboard", filter="nearest"),
            "sphere": dict(procedural="fake_sphere", filter="linear")}
CULL_FACES = {"top": dict(texture="sphere"), "front": dict(texture="sphere"), "left": dict(texture="sphere")}


def cull_cube(name, x, **kw):
    return dict(name=name, texture="checker", texture_env="replace",
                transform=[dict(translate=(x, 0, 0)), dict(rotate=25, axis=(1, 0, 0)), dict(rotate=35, axis=(0, 1, 0)),
                           dict(scale=0.55)],
                cube=dict(faces=CULL_FACES), **kw)


scene(name="cull_faces", title="face culling: back (outside shows), front (inside shows), cw front face + back, front_and_back",
      background=(0.35, 0.35, 0.4), camera=dict(perspective=(40, 1, 30), look_at=((0, 0.5, 7), (0, 0, 0), (0, 1, 0))),
      textures=CULL_TEX,
      objects=[cull_cube("cull back", -2.4, cull="back"), cull_cube("cull front", -0.8, cull="front"),
               cull_cube("cw, cull back", 0.8, cull="back", front_face="cw"),
               cull_cube("cull front_and_back", 2.4, cull="front_and_back")])

scene(name="alpha_test", title="alpha test GREATER 0.5 (left) and LESS 0.5 with blending (right) on an RGBA texture",
      notes=["NEAREST, so a fragment's alpha is a texel's exactly: under LINEAR, llvmpipe's 8-bit filter weights",
             "flip the test where the filtered alpha is within about 1/255 of 0.5."],
      background=(0, 0, 0), camera=dict(perspective=(45, 1, 20), look_at=((0, 0, 4), (0, 0, 0), (0, 1, 0))),
      textures={"checker": dict(procedural="checkerboard", filter="nearest"), "disc": dict(RGBA_LIN, mag_filter="nearest", min_filter="nearest")},
      objects=[dict(name="background", texture="checker", texture_env="replace",
                    blocks=[rect(-4, -3, 4, 3, z=-1, tc=((0, 0), (4, 3)))]),
               dict(name="greater", texture="disc", texture_env="replace", alpha_test=("greater", 0.5),
                    transform=[dict(translate=(-0.85, 0, 0)), dict(rotate=-25, axis=(0, 1, 0))],
                    blocks=[rect(-0.75, -0.75, 0.75, 0.75)]),
               dict(name="less+blend", texture="disc", texture_env="modulate", color=(1, 1, 1, 1),
                    alpha_test=("less", 0.5), blend=dict(src="src_alpha", dst="one_minus_src_alpha"),
                    transform=[dict(translate=(0.85, 0, 0)), dict(rotate=25, axis=(0, 1, 0))],
                    blocks=[rect(-0.75, -0.75, 0.75, 0.75)])])

ALPHA_FUNCS = ["greater", "gequal", "less", "lequal", "equal", "notequal"]
scene(name="alpha_test_reference_rounding",
      title="alpha test against 0.5 of fragment alphas 127/255, 128/255, 129/255 (rows, bottom up) with six functions (columns)",
      notes=["GL 1.5 4.1.4: ref is converted to fixed point like an A component (0.5 -> 128 of 255) and the",
             "fragment alpha is rounded to an integer, so alpha 128/255 equals the reference: GREATER and NOTEQUAL",
             "fail, LEQUAL and EQUAL pass. White where the test passes."],
      background=(0, 0, 0), camera=ORTHO2D,
      objects=[dict(name=f"{func} {k}", color=(1, 1, 1, k / 255), depth_test=False, alpha_test=(func, 0.5),
                    blocks=[rect(8 + 52 * i, 12 + 76 * r, 52 + 52 * i, 76 + 76 * r, tc=((0, 0), (1, 1)))])
               for r, k in enumerate((127, 128, 129)) for i, func in enumerate(ALPHA_FUNCS)])

scene(name="blend_funcs", title="blend functions over a coloured background: alpha, additive, multiply, constant colour, inverse",
      background=(0.5, 0.5, 0.5), camera=ORTHO2D,
      objects=[dict(name="background", depth_test=False,
                    blocks=[rect(0, 0, W, H, colors=[(0, 0, 0.4), (1, 0, 0.4), (1, 1, 0.4), (0, 1, 0.4)], tc=((0, 0), (1, 1)))]),
               dict(name="alpha", depth_test=False, color=(1, 1, 1, 0.6),
                    blend=dict(src="src_alpha", dst="one_minus_src_alpha"),
                    blocks=[rect(20, 130, 140, 220, colors=[(1, 1, 1, 0.0), (1, 1, 1, 1), (0, 0, 1, 0.5), (0, 0, 0, 0.8)], tc=((0, 0), (1, 1)))]),
               dict(name="additive", depth_test=False, color=(0.3, 0.3, 0.6),
                    blend=dict(src="one", dst="one"), blocks=[rect(100, 100, 220, 190, tc=((0, 0), (1, 1)))]),
               dict(name="multiply", depth_test=False, color=(0.9, 0.5, 0.2),
                    blend=dict(src="dst_color", dst="zero"), blocks=[rect(180, 130, 300, 220, tc=((0, 0), (1, 1)))]),
               dict(name="constant", depth_test=False, color=(1, 1, 1),
                    blend=dict(src="constant_color", dst="one_minus_constant_color", color=(0.2, 0.7, 0.4, 1)),
                    blocks=[rect(30, 20, 150, 110, tc=((0, 0), (1, 1)))]),
               dict(name="inverse", depth_test=False, color=(1, 1, 1),
                    blend=dict(src="one_minus_dst_color", dst="zero"),
                    blocks=[rect(170, 20, 290, 110, tc=((0, 0), (1, 1)))])])


# 7. primitives and projections -----------------------------------------------------------------
def prim_blocks(colors=False, affine_quads=True):
    """colors: per-vertex colours; affine_quads: the quad strip's and the polygon's colours
    are an affine function of the position (smooth shading must not depend on the split)."""
    def tc_of(x, y):
        return [(x + 2) / 2, (y + 1.5) / 2]

    def V(x, y, z=0.0, c=None, tc=None, affine=False):
        if affine:
            c = (0.5 + 0.25 * x, 0.5 + 0.3 * y, 0.6 - 0.2 * x)
        v = {"position": [x, y, z], "texcoord": tc if tc is not None else tc_of(x, y)}
        if colors:
            v["color"] = c
        return v
    pal = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0.5, 0)]
    # triangle strip: a zig-zag ribbon at the top left, bent in z (each triangle planar)
    strip = [V(-1.9 + 0.3 * k, 0.3 + 0.9 * (k % 2), 0.3 * math.sin(k), pal[k % 8]) for k in range(8)]
    # triangle fan: a hexagon around (1.0, 0.8)
    fan = [V(1.0, 0.8, 0.2, pal[6])] + [
        V(1.0 + 0.65 * math.cos(math.radians(60 * k + 10)), 0.8 + 0.55 * math.sin(math.radians(60 * k + 10)),
          0.0, pal[k % 6]) for k in range(7)]
    # quad strip: a planar band at the bottom left
    qs = []
    for k in range(5):
        x = -1.9 + 0.4 * k
        qs += [V(x, -1.3, 0.0, pal[(2 * k) % 8], affine=affine_quads),
               V(x, -0.3, 0.0, pal[(2 * k + 1) % 8], affine=affine_quads)]
    # polygon: a convex pentagon at the bottom right, tilted in a plane (texcoords affine)
    poly = []
    for k in range(5):
        a = math.radians(90 + 72 * k)
        x, y = 1.0 + 0.7 * math.cos(a), -0.75 + 0.6 * math.sin(a)
        poly.append(V(x, y, 0.25 * (x - 1.0), pal[k], affine=affine_quads))
    return [dict(primitive="triangle_strip", vertices=strip), dict(primitive="triangle_fan", vertices=fan),
            dict(primitive="quad_strip", vertices=qs), dict(primitive="polygon", vertices=poly)]


PRIM_TEX = {"checker": dict(procedural="checkerboard", filter="nearest")}
scene(name="prims_frustum", title="triangle strip, triangle fan, quad strip and polygon with texcoords, asymmetric glFrustum",
      background=(0.15, 0.15, 0.2), camera=dict(frustum=(-0.6, 0.4, -0.3, 0.45, 1.0, 20.0),
                                                transform=[dict(translate=(-0.35, 0.15, -4.2)), dict(rotate=-20, axis=(0, 1, 0)),
                                                           dict(rotate=15, axis=(1, 0, 0))]),
      textures=PRIM_TEX,
      objects=[dict(name="primitives", texture="checker", texture_env="modulate", color=(1, 1, 1),
                    blocks=prim_blocks())])

scene(name="prims_ortho", title="the same primitives with glOrtho, rotated, MODULATE with per-vertex colours",
      background=(0.15, 0.15, 0.2), camera=dict(ortho=(-2.4, 2.4, -1.8, 1.8, -5.0, 5.0),
                                                transform=[dict(rotate=-30, axis=(1, 0, 0)), dict(rotate=20, axis=(0, 1, 0))]),
      textures=PRIM_TEX,
      objects=[dict(name="primitives", texture="checker", texture_env="modulate", blocks=prim_blocks(colors=True))])

scene(name="prims_flat_colors", title="flat shading of strips, fans, quad strips and polygons: the provoking vertex's colour",
      background=(0.15, 0.15, 0.2), camera=dict(ortho=(-2.2, 2.2, -1.65, 1.65, -5.0, 5.0)),
      objects=[dict(name="primitives", shading="flat", blocks=[
          dict(b, vertices=[{k: v for k, v in vx.items() if k != "texcoord"} for vx in b["vertices"]])
          for b in prim_blocks(colors=True, affine_quads=False)])])



# 8. texgen, cube maps, texture matrices, multitexture ------------------------------------------
# Texgen is written with baft's space = "eye" (GL's eye-space vectors; eye planes in eye
# coordinates, given to GL with the identity modelview). The sphere and torus are baft's
# built-in shapes; glscript draws the same vertices from tests/oracle/models/baft_*.obj.
CASTLE = {f: f"assets/reference/cube_{f}.png" for f, _ in CUBE_TARGETS}
CASTLE_LIN = dict(cube=CASTLE, format="rgb", wrap="clamp_to_edge", mag_filter="linear", min_filter="linear")
CASTLE_MIP = dict(CASTLE_LIN, min_filter="linear_mipmap_linear")
ENV_CAM = dict(perspective=(40, 1, 100), look_at=((0, 0, 4), (0, 0, 0), (0, 1, 0)))
SPHERE = ("sphere", dict(slices=48, stacks=24))
TORUS = ("torus", dict(major=1.0, minor=0.35, slices=48, stacks=24))
MANDRILL_TRI = dict(file="assets/textures/mandrill.bmp", format="rgb", mag_filter="linear",
                    min_filter="linear_mipmap_linear")


def look_at_matrix(eye, center, up):
    """gluLookAt's matrix (double)."""
    import numpy as np
    eye, center, up = (np.array(v, dtype=float) for v in (eye, center, up))
    f = center - eye
    f /= np.linalg.norm(f)
    side = np.cross(f, up)
    side /= np.linalg.norm(side)
    u = np.cross(side, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = side, u, -f
    return m @ np.array([[1, 0, 0, -eye[0]], [0, 1, 0, -eye[1]], [0, 0, 1, -eye[2]], [0, 0, 0, 1]], dtype=float)


def eye_plane(world_plane, view):
    """A plane given in world coordinates, as GL stores it in eye coordinates: p · V⁻¹."""
    import numpy as np
    return [float(x) for x in np.array(world_plane, dtype=float) @ np.linalg.inv(view)]


scene(name="texgen_object_linear_cube",
      title="OBJECT_LINEAR texgen with non-default s and t planes on a rotated cube (mandrill, trilinear)",
      notes=["The planes replace the cube's own texture coordinates; they move with the cube."],
      background=(0.2, 0.25, 0.3), camera=dict(perspective=(40, 1, 30), look_at=((0, 0, 5.5), (0, 0, 0), (0, 1, 0))),
      textures={"mandrill": MANDRILL_TRI},
      objects=[dict(name="cube", texture="mandrill", texture_env="replace",
                    texgen=dict(s="object_linear", t="object_linear",
                                planes=dict(s=(0.35, 0.0, 0.3, 0.5), t=(-0.1, 0.45, 0.2, 0.5))),
                    transform=[dict(rotate=30, axis=(1, 0, 0)), dict(rotate=-40, axis=(0, 1, 0)),
                               dict(rotate=10, axis=(0, 0, 1))], cube=dict())])

EYE_LIN_LOOK = ((0, 2.0, 4.5), (0, -0.3, 0), (0, 1, 0))
EYE_LIN_VIEW = look_at_matrix(*EYE_LIN_LOOK)
EYE_LIN_PLANES = dict(s=eye_plane((0.5, 0, 0, 0), EYE_LIN_VIEW), t=eye_plane((0, 0, 0.5, 0.25), EYE_LIN_VIEW))
scene(name="texgen_eye_linear",
      title="EYE_LINEAR texgen (planes s = x/2, t = z/2 + 1/4 of the world, in eye coordinates) on a floor and a sphere",
      notes=["The eye planes are the world planes times the inverse view matrix, computed here in double:",
             "baft's texgen space = \"eye\" takes them as they are, and GL receives them with the identity modelview.",
             "Both objects have their own transforms, which eye-linear coordinates do not follow."],
      background=(0.4, 0.6, 0.9), camera=dict(perspective=(50, 1, 30), look_at=EYE_LIN_LOOK),
      textures={"checker": dict(procedural="checkerboard", mag_filter="linear", min_filter="linear_mipmap_linear")},
      objects=[dict(name="floor", texture="checker", texture_env="replace",
                    texgen=dict(s="eye_linear", t="eye_linear", planes=EYE_LIN_PLANES),
                    transform=[dict(rotate=25, axis=(0, 1, 0))],
                    blocks=[quad((-3, -1, 3), (3, -1, 3), (3, -1, -3), (-3, -1, -3), None, None, None, None)]),
               dict(name="sphere", texture="checker", texture_env="modulate", color=(1, 0.55, 0.5),
                    texgen=dict(s="eye_linear", t="eye_linear", planes=EYE_LIN_PLANES),
                    transform=[dict(translate=(0.4, 0, -0.3)), dict(rotate=70, axis=(1, 0, 0))], shape=SPHERE)])

scene(name="texgen_normal_map_torus",
      title="NORMAL_MAP texgen on s, t, r into the castle cube map (LINEAR, clamp to edge) on a rotated torus",
      background=(0, 0, 0), camera=ENV_CAM, textures={"castle": CASTLE_LIN},
      objects=[dict(name="torus", texture="castle", texture_env="replace", texgen=dict(mode="normal_map"),
                    transform=[dict(rotate=-55, axis=(1, 0, 0)), dict(rotate=20, axis=(0, 1, 0))], shape=TORUS)])

scene(name="cubemap_reflect_mipmap_sphere",
      title="REFLECTION_MAP into the castle cube map with LINEAR_MIPMAP_LINEAR and box mipmaps, on baft's built-in sphere",
      background=(0, 0, 0), camera=ENV_CAM, textures={"castle": CASTLE_MIP},
      objects=[dict(name="sphere", texture="castle", texture_env="replace", texgen=dict(mode="reflection_map"),
                    shape=SPHERE)])

scene(name="cubemap_reflect_mipmap_torus",
      title="REFLECTION_MAP into the castle cube map with LINEAR_MIPMAP_LINEAR and box mipmaps, on a rotated torus",
      background=(0, 0, 0), camera=ENV_CAM, textures={"castle": CASTLE_MIP},
      objects=[dict(name="torus", texture="castle", texture_env="replace", texgen=dict(mode="reflection_map"),
                    transform=[dict(rotate=-60, axis=(1, 0, 0)), dict(rotate=25, axis=(0, 0, 1))], shape=TORUS)])

scene(name="texmatrix_2d",
      title="a texture matrix (translate, rotate, scale, translate) on a mandrill quad in perspective, trilinear",
      notes=["texture matrix = T(0.5, 0.5) R(30, z) S(1.5, 2) T(-0.5, -0.4): applied to (s, t, 0, 1)."],
      background=(0.1, 0.1, 0.1), camera=dict(perspective=(50, 1, 20), look_at=((0, 0.6, 3), (0, 0, 0), (0, 1, 0))),
      textures={"mandrill": MANDRILL_TRI},
      objects=[dict(name="quad", texture="mandrill", texture_env="replace",
                    texture_matrix=[dict(translate=(0.5, 0.5, 0)), dict(rotate=30, axis=(0, 0, 1)),
                                    dict(scale=(1.5, 2.0, 1.0)), dict(translate=(-0.5, -0.4, 0))],
                    transform=[dict(rotate=-55, axis=(1, 0, 0)), dict(rotate=15, axis=(0, 0, 1))],
                    blocks=[quad((-1.5, -1.2, 0), (1.5, -1.2, 0), (1.5, 1.2, 0), (-1.5, 1.2, 0))])])

scene(name="texmatrix_reflection",
      title="a texture matrix (rotate, scale, translate) applied to REFLECTION_MAP vectors, castle cube map, sphere",
      notes=["texture matrix = R(35, y) S(1, 1.6, 1) T(0.25, 0, 0), applied to (rx, ry, rz, q = 1)."],
      background=(0, 0, 0), camera=ENV_CAM, textures={"castle": CASTLE_LIN},
      objects=[dict(name="sphere", texture="castle", texture_env="replace", texgen=dict(mode="reflection_map"),
                    texture_matrix=[dict(rotate=35, axis=(0, 1, 0)), dict(scale=(1.0, 1.6, 1.0)),
                                    dict(translate=(0.25, 0.0, 0.0))],
                    shape=SPHERE)])

EARTH_TRI = dict(file="assets/reference/earth.png", format="rgb", wrap_s="repeat", wrap_t="clamp_to_edge",
                 mag_filter="linear", min_filter="linear_mipmap_linear")
scene(name="multitex_earth_reflect_add",
      title="two units: the lit earth (MODULATE, unit 0) plus a REFLECTION_MAP castle cube map with ADD (unit 1), sphere",
      background=(0, 0, 0), camera=ENV_CAM, lighting=dict(MODEL_PLAIN, ambient=(0.05, 0.05, 0.05)),
      lights=[light("directional", direction=(-1, 1, 1), ambient=(0.1, 0.1, 0.1), diffuse=(0.7, 0.7, 0.7),
                    specular=(0, 0, 0))],
      materials={"earth": dict(ambient=(1, 1, 1), diffuse=(1, 1, 1), specular=(0, 0, 0), emission=(0, 0, 0), shininess=0)},
      textures={"earth": EARTH_TRI, "castle": CASTLE_LIN},
      objects=[dict(name="sphere", lighting=True, material="earth", texture="earth", texture_env="modulate",
                    units=[dict(texture="castle", env="add", texgen=dict(mode="reflection_map"))],
                    transform=[dict(rotate=15, axis=(1, 0, 0)), dict(rotate=-20, axis=(0, 1, 0))], shape=SPHERE)])

DISC_EDGE = dict(RGBA_LIN, wrap="clamp_to_edge")
scene(name="multitex_decal_object_linear",
      title="two units: unit 1 DECALs an RGBA disc with OBJECT_LINEAR coordinates over a lit, MODULATEd cube; "
            "a quad with unit 1 reading unit 0's coordinates",
      notes=["The quad's units share one set of texture coordinates (glMultiTexCoord to both units)."],
      background=(0.15, 0.15, 0.2), camera=dict(perspective=(40, 1, 30), look_at=((0, 0.8, 6), (0, 0, 0), (0, 1, 0))),
      lighting=MODEL_PLAIN,
      lights=[light("directional", direction=(0.3, 0.6, 1.0), ambient=(0.1, 0.1, 0.1), diffuse=(0.9, 0.9, 0.9),
                    specular=(0, 0, 0))],
      materials={"white": dict(ambient=(0.4, 0.4, 0.4), diffuse=(0.9, 0.9, 0.9), specular=(0, 0, 0),
                               emission=(0, 0, 0), shininess=0)},
      textures={"mandrill": MANDRILL_TRI, "disc": DISC_EDGE,
                "checker": dict(procedural="checkerboard", filter="nearest")},
      objects=[dict(name="cube", lighting=True, material="white", texture="mandrill", texture_env="modulate",
                    units=[dict(texture="disc", env="decal",
                                texgen=dict(s="object_linear", t="object_linear",
                                            planes=dict(s=(0.45, 0.0, 0.2, 0.5), t=(0.0, 0.45, -0.2, 0.5))))],
                    transform=[dict(translate=(-1.05, 0, 0)), dict(rotate=25, axis=(1, 0, 0)),
                               dict(rotate=-35, axis=(0, 1, 0)), dict(scale=0.75)], cube=dict()),
               dict(name="quad", texture="checker", texture_env="replace", units=[dict(texture="disc", env="decal")],
                    transform=[dict(translate=(1.1, 0, 0)), dict(rotate=-20, axis=(0, 1, 0))],
                    blocks=[rect(-0.8, -0.8, 0.8, 0.8, tc=((-0.25, -0.25), (1.25, 1.25)))])])

scene(name="texgen_sphere_map_torus",
      title="SPHERE_MAP texgen on a rotated torus with the mirror-ball photograph (trilinear, clamp to edge)",
      background=(0, 0, 0), camera=ENV_CAM,
      textures={"mirror_ball": dict(file="assets/reference/spheremap.png", format="rgb", wrap="clamp_to_edge",
                                    mag_filter="linear", min_filter="linear_mipmap_linear")},
      objects=[dict(name="torus", texture="mirror_ball", texture_env="replace", texgen=dict(mode="sphere_map"),
                    transform=[dict(rotate=-50, axis=(1, 0, 0)), dict(rotate=30, axis=(0, 1, 0))], shape=TORUS)])


def main(argv):
    names = set(argv)
    GL_DIR.mkdir(parents=True, exist_ok=True)
    TOML_DIR.mkdir(parents=True, exist_ok=True)
    for sc in SCENES:
        if names and sc["name"] not in names:
            continue
        for ob in sc["objects"]:
            if "shape" in ob:
                shape_obj(*ob["shape"], write=True)
        (GL_DIR / f"{sc['name']}.gl").write_text(to_gl(sc))
        (TOML_DIR / f"{sc['name']}.toml").write_text(to_toml(sc))
        print(sc["name"])


if __name__ == "__main__":
    main(sys.argv[1:])
