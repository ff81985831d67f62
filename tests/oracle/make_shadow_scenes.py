#!/usr/bin/env python3
"""Writes the shadow oracle pairs: tests/oracle/scripts/<name>.gl (glscript, real OpenGL) and
tests/scenes/<name>.toml (baft), from one description per scene, like make_scenes.py (whose
number formatting it uses), but with the passes of baft's shadows written out as GL calls:

    python3 tests/oracle/make_shadow_scenes.py            # every shadow pair
    python3 tests/oracle/make_shadow_scenes.py NAME ...   # only these

The GL side does exactly what crates/baft/src/scene/mod.rs (`draw_view`, `draw_planar_shadow`,
`shadow_buffer`) does:

* Shadow buffers (a light with `shadow = {...}`): for each such light, in light order, a depth
  pass into a size x size buffer (`size S S`, colour writes off, polygon offset = `bias`, every
  object), copied with glCopyTexImage2D(GL_DEPTH_COMPONENT) into texture object 1, 2, ...
  (NEAREST, CLAMP_TO_BORDER with border 1, COMPARE_R_TO_TEXTURE, LEQUAL, DEPTH_TEXTURE_MODE
  INTENSITY). Camera pass: (a) every object lit with the shadowed lights' diffuse and specular
  set to 0 (ambient kept); (b) per shadowed light, every object again with glBlendFunc(ONE, ONE),
  depth LEQUAL, no depth writes, global ambient 0, every light's ambient 0, the other lights'
  diffuse and specular 0, emission 0, and the depth texture on unit 0 (EYE_LINEAR world
  coordinates, texture matrix T(½)S(½)·P_light·V_light, MODULATE). The objects of these scenes are
  untextured and use GL_SINGLE_COLOR, so the compare result multiplies the whole lit colour,
  as baft's visibility does after the colour sum.
  The light's view: perspective kinds use the toml's explicit fovy, near, far, center and up
  (gluPerspective(fovy, 1, near, far), gluLookAt(light, center, up)). The directional kind
  (`kind = "ortho"`) has no explicit box in baft: `ortho_box` below recomputes baft's formula
  (bounding box of every object's world vertices -> centre, radius; eye = centre − dir·(2r+1);
  glOrtho(±(1.01r + 0.001), dist ∓ (1.01r + 0.001))) in float32 like baft, and writes the numbers.
* Projected shadows ([[planar_shadows]] k): stencil bits plane = 1 << 2k, shadow = 2 << 2k. The
  receiver marks its pixels (ALWAYS, ref plane, zpass REPLACE, write mask plane); after all
  objects, each caster is drawn through M = (p·s)I − s·pᵀ (glMultMatrixf after the view), unlit,
  untextured, depth LESS, no depth writes, polygon offset, stencil EQUAL plane (mask
  plane|shadow), zpass INVERT, write mask shadow: with `color` in that colour, without it with
  colour writes off, and then the receiver again with the light's diffuse and specular 0, depth
  LEQUAL, stencil EQUAL plane|shadow.
"""
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_scenes import GL_DIR, ROOT, TOML_DIR, garr, num, rgba, tarr, tstr  # noqa: E402

W, H = 320, 240
MESHES = "assets/reference/meshes"


def full(x):
    """A number written with every digit (matrices, computed boxes): strtof/strtod and TOML
    read the same double, and both sides round it to the same float."""
    x = float(x)
    return "0.0" if x == 0 else repr(x)


def farr(v):
    return " ".join(full(x) for x in v)


# --------------------------------------------------------------------------- geometry


def steps_matrix(steps):
    m = np.identity(4)
    for s in steps:
        if "translate" in s:
            t = np.identity(4)
            t[:3, 3] = s["translate"]
            m = m @ t
        elif "rotate" in s:
            a = np.asarray(s["axis"], float)
            x, y, z = a / np.linalg.norm(a)
            th = math.radians(s["rotate"])
            c, si = math.cos(th), math.sin(th)
            r = np.identity(4)
            r[:3, :3] = [[x * x * (1 - c) + c, x * y * (1 - c) - z * si, x * z * (1 - c) + y * si],
                         [y * x * (1 - c) + z * si, y * y * (1 - c) + c, y * z * (1 - c) - x * si],
                         [x * z * (1 - c) - y * si, y * z * (1 - c) + x * si, z * z * (1 - c) + c]]
            m = m @ r
        elif "scale" in s:
            sc = s["scale"]
            sc = [sc] * 3 if not isinstance(sc, (list, tuple)) else sc
            m = m @ np.diag(list(sc) + [1.0])
    return m


def obj_positions(path):
    out = []
    for line in (ROOT / path).read_text().splitlines():
        if line.startswith("v "):
            out.append([float(t) for t in line.split()[1:4]])
    return np.asarray(out, np.float32)


def object_positions(ob):
    if "mesh" in ob:
        return obj_positions(ob["mesh"])
    return np.asarray([v["position"] for b in ob["blocks"] for v in b["vertices"]], np.float32)


def bounds(objects):
    """baft's `caster_bounds`: the box of every object's world vertices, in float32."""
    lo = np.full(3, np.inf, np.float32)
    hi = np.full(3, -np.inf, np.float32)
    for ob in objects:
        m = steps_matrix(ob.get("transform", [])).astype(np.float32)
        p = object_positions(ob)
        p = (m @ np.c_[p, np.ones(len(p), np.float32)].T).T.astype(np.float32)
        p = (p[:, :3] / p[:, 3:]).astype(np.float32)
        lo = np.minimum(lo, p.min(axis=0))
        hi = np.maximum(hi, p.max(axis=0))
    centre = (np.float32(0.5) * (lo + hi)).astype(np.float32)
    d = (hi - lo).astype(np.float32)
    radius = max(np.float32(0.5) * np.float32(np.sqrt(np.float32(d @ d))), np.float32(1e-3))
    return centre, np.float32(radius)


def normalize32(v):
    v = np.asarray(v, np.float32)
    return (v / np.float32(np.sqrt(np.float32(v @ v)))).astype(np.float32)


def ortho_box(sc, L):
    """The directional light's view in baft's `shadow_buffer` (kind ortho, nothing explicit)."""
    centre, radius = bounds(sc["objects"])
    direction = -normalize32(L["direction"])
    eye = (centre - direction * np.float32(radius * np.float32(2.0) + np.float32(1.0))).astype(np.float32)
    up = (0.0, 1.0, 0.0)
    if np.linalg.norm(np.cross(direction, np.float32([0, 1, 0]))) < 1e-3:
        up = (0.0, 0.0, 1.0)
    c_e = (centre - eye).astype(np.float32)
    dist = float(np.float32(np.sqrt(np.float32(c_e @ c_e))))
    r = float(radius) * 1.01 + 1e-3
    near, far = max(dist - r, 1e-3), dist + r
    target = (eye + direction).astype(np.float32)
    return dict(eye=[float(x) for x in eye], center=[float(x) for x in target], up=up,
                ortho=(-r, r, -r, r, near, far))


def plane_matrix(L, point, normal):
    """M = (p·s) I − s pᵀ (crates/baft/src/shadow.rs `planar_shadow`), column-major."""
    s = np.asarray(list(L["direction"]) + [0.0] if L["type"] == "directional" else list(L["position"]) + [1.0])
    n = np.asarray(normal, float)
    p = np.append(n, -n @ np.asarray(point, float))
    m = (p @ s) * np.identity(4) - np.outer(s, p)
    return [m[r, c] for c in range(4) for r in range(4)]


# --------------------------------------------------------------------------- GL side


class GL:
    def __init__(self, sc):
        self.sc = sc
        self.o = []
        self.tex_ids = {}

    def __call__(self, line):
        self.o.append(line)

    def steps(self, steps):
        for s in steps:
            if "translate" in s:
                self(f"glTranslated {garr(s['translate'])}")
            elif "rotate" in s:
                self(f"glRotated {num(s['rotate'])} {garr(s['axis'])}")
            else:
                sc = s["scale"]
                sc = [sc] * 3 if not isinstance(sc, (list, tuple)) else sc
                self(f"glScaled {garr(sc)}")

    def geometry(self, ob, attrs):
        """Draws the object's vertices (attrs: with normals and texcoords, else positions only)."""
        if "mesh" in ob:
            extra = (" normals" + (" texcoords" if ob.get("texture") else "")) if attrs else ""
            self(f"mesh ../../../{ob['mesh']}{extra}")
            return
        for b in ob["blocks"]:
            self("glColor4f 1 1 1 1")
            self(f"glNormal3f {garr(b.get('normal', (0, 0, 1)))}")
            self("glTexCoord4f 0 0 0 1")
            self(f"glBegin GL_{b['primitive'].upper()}")
            for v in b["vertices"]:
                self(f"glVertex3f {garr(v['position'])}")
            self("glEnd")

    def material(self, ob, emission=True):
        m = self.sc["materials"][ob["material"]]
        for key, pname in (("ambient", "GL_AMBIENT"), ("diffuse", "GL_DIFFUSE"), ("specular", "GL_SPECULAR"),
                           ("emission", "GL_EMISSION")):
            c = rgba(m[key]) if (key != "emission" or emission) else (0, 0, 0, 1)
            self(f"glMaterialfv GL_FRONT_AND_BACK {pname} {garr(c)}")
        self(f"glMaterialf GL_FRONT_AND_BACK GL_SHININESS {num(m['shininess'])}")

    def lights(self, ambient_model, keep_ambient=True, dark=(), only=None):
        """Light model and light colours: lights in `dark` lose diffuse and specular; with
        `only`, every light loses its ambient part and all but `only` their diffuse and specular."""
        self(f"glLightModelfv GL_LIGHT_MODEL_AMBIENT {garr(rgba(ambient_model))}")
        for i, L in enumerate(self.sc["lights"]):
            n = f"GL_LIGHT{i}"
            zero = i in dark or (only is not None and i != only)
            amb = rgba(L["ambient"]) if keep_ambient and only is None else (0, 0, 0, 1)
            self(f"glLightfv {n} GL_AMBIENT {garr(amb)}")
            self(f"glLightfv {n} GL_DIFFUSE {garr((0, 0, 0, 1) if zero else rgba(L['diffuse']))}")
            self(f"glLightfv {n} GL_SPECULAR {garr((0, 0, 0, 1) if zero else rgba(L['specular']))}")


def light_view(sc, L):
    """gluPerspective/glOrtho arguments and gluLookAt of a shadowed light."""
    sh = L["shadow"]
    if sh["kind"] == "ortho":
        box = ortho_box(sc, L)
        return ("glOrtho " + farr(box["ortho"]),
                f"gluLookAt {farr(box['eye'])}  {farr(box['center'])}  {farr(box['up'])}", box)
    return (f"gluPerspective {num(sh['fovy'])} 1 {num(sh['near'])} {num(sh['far'])}",
            f"gluLookAt {garr(L['position'])}  {garr(sh['center'])}  {garr(sh['up'])}", None)


def to_gl(sc):
    g = GL(sc)
    g(f"# {sc['name']}: {sc['title']}")
    for line in sc.get("notes", []):
        g(f"# {line}")
    g(f"# Pair of tests/scenes/{sc['name']}.toml (generated by tests/oracle/make_shadow_scenes.py).")
    g(f"size {W} {H}")
    g("glEnable GL_DEPTH_TEST")
    g("glDepthFunc GL_LESS")
    g("glEnable GL_NORMALIZE")
    g("glShadeModel GL_SMOOTH")
    g("glDisable GL_CULL_FACE")
    objects = sc["objects"]
    shadowed = [i for i, L in enumerate(sc["lights"]) if "shadow" in L]
    # textures of the objects: 10, 11, ...
    for k, (name, t) in enumerate(sc.get("textures", {}).items(), start=10):
        g.tex_ids[name] = k
        g(f"# texture {k}: {name}")
        g(f"glBindTexture GL_TEXTURE_2D {k}")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_WRAP_S GL_REPEAT")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_WRAP_T GL_REPEAT")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MAG_FILTER GL_LINEAR")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MIN_FILTER GL_LINEAR_MIPMAP_LINEAR")
        g("glTexParameterfv GL_TEXTURE_2D GL_TEXTURE_BORDER_COLOR 0 0 0 0")
        g("teximage_checkerboard GL_TEXTURE_2D rgb")
        g("mipmaps_box GL_TEXTURE_2D")
    # depth passes
    for tex, li in enumerate(shadowed, start=1):
        L = sc["lights"][li]
        sh = L["shadow"]
        proj, look, _ = light_view(sc, L)
        g("")
        g(f"# shadow buffer of light {li}: depth from the light, polygon offset {garr(sh['bias'])}")
        g(f"size {sh['size']} {sh['size']}")
        g("glClear GL_DEPTH_BUFFER_BIT")
        g("glMatrixMode GL_PROJECTION")
        g("glLoadIdentity")
        g(proj)
        g("glMatrixMode GL_MODELVIEW")
        g("glLoadIdentity")
        g(look)
        g("glColorMask GL_FALSE GL_FALSE GL_FALSE GL_FALSE")
        g("glDisable GL_LIGHTING")
        g("glDisable GL_TEXTURE_2D")
        g("glEnable GL_POLYGON_OFFSET_FILL")
        g(f"glPolygonOffset {garr(sh['bias'])}")
        for ob in objects:
            g(f"# {ob['name']}")
            g("glPushMatrix")
            g.steps(ob.get("transform", []))
            g.geometry(ob, False)
            g("glPopMatrix")
        g("glDisable GL_POLYGON_OFFSET_FILL")
        g("glColorMask GL_TRUE GL_TRUE GL_TRUE GL_TRUE")
        g(f"glBindTexture GL_TEXTURE_2D {tex}")
        g(f"glCopyTexImage2D GL_TEXTURE_2D 0 GL_DEPTH_COMPONENT 0 0 {sh['size']} {sh['size']} 0")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MIN_FILTER GL_NEAREST")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_MAG_FILTER GL_NEAREST")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_WRAP_S GL_CLAMP_TO_BORDER")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_WRAP_T GL_CLAMP_TO_BORDER")
        g("glTexParameterfv GL_TEXTURE_2D GL_TEXTURE_BORDER_COLOR 1 1 1 1")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_COMPARE_MODE GL_COMPARE_R_TO_TEXTURE")
        g("glTexParameteri GL_TEXTURE_2D GL_TEXTURE_COMPARE_FUNC GL_LEQUAL")
        g("glTexParameteri GL_TEXTURE_2D GL_DEPTH_TEXTURE_MODE GL_INTENSITY")
    # camera
    cam = sc["camera"]
    g("")
    g("# the camera's view")
    g(f"size {W} {H}")
    g(f"glClearColor {garr(sc['background'])} 1")
    g("glClearStencil 0")
    g("glClear GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT")
    g("glMatrixMode GL_PROJECTION")
    g("glLoadIdentity")
    fovy, near, far = cam["perspective"]
    g(f"gluPerspective {num(fovy)} {W}/{H} {num(near)} {num(far)}")
    g("glMatrixMode GL_MODELVIEW")
    g("glLoadIdentity")
    eye, center, up = cam["look_at"]
    g(f"gluLookAt {garr(eye)}  {garr(center)}  {garr(up)}")
    lm = sc["lighting"]
    g("glLightModeli GL_LIGHT_MODEL_LOCAL_VIEWER 0")
    g("glLightModeli GL_LIGHT_MODEL_TWO_SIDE 0")
    g("glLightModeli GL_LIGHT_MODEL_COLOR_CONTROL GL_SINGLE_COLOR")
    for i, L in enumerate(sc["lights"]):
        n = f"GL_LIGHT{i}"
        if L["type"] == "directional":
            g(f"glLightfv {n} GL_POSITION {garr(L['direction'])} 0")
        else:
            g(f"glLightfv {n} GL_POSITION {garr(L['position'])} 1")
        att = L.get("attenuation", (1, 0, 0))
        g(f"glLightf {n} GL_CONSTANT_ATTENUATION {num(att[0])}")
        g(f"glLightf {n} GL_LINEAR_ATTENUATION {num(att[1])}")
        g(f"glLightf {n} GL_QUADRATIC_ATTENUATION {num(att[2])}")
        if L["type"] == "spot":
            g(f"glLightfv {n} GL_SPOT_DIRECTION {garr(L['spot_direction'])}")
            g(f"glLightf {n} GL_SPOT_EXPONENT {num(L['spot_exponent'])}")
            g(f"glLightf {n} GL_SPOT_CUTOFF {num(L['spot_cutoff'])}")
        else:
            g(f"glLightf {n} GL_SPOT_CUTOFF 180")
        g(f"glEnable {n}")
    g("glEnable GL_LIGHTING")
    planar = sc.get("planar_shadows", [])
    names = [ob["name"] for ob in objects]

    def draw_lit(ob, emission=True):
        t = ob.get("texture")
        if t:
            g(f"glBindTexture GL_TEXTURE_2D {g.tex_ids[t]}")
            g("glEnable GL_TEXTURE_2D")
            g("glTexEnvi GL_TEXTURE_ENV GL_TEXTURE_ENV_MODE GL_MODULATE")
        else:
            g("glDisable GL_TEXTURE_2D")
        g.material(ob, emission)
        g("glPushMatrix")
        g.steps(ob.get("transform", []))
        g.geometry(ob, True)
        g("glPopMatrix")

    g("")
    g("# (a) every object; the shadowed lights give their ambient part only"
      + ("; projected-shadow receivers mark the stencil" if planar else ""))
    g.lights(lm["ambient"], dark=shadowed)
    for i, ob in enumerate(objects):
        marks = sum(1 << (2 * k) for k, ps in enumerate(planar) if ps["receiver"] == ob["name"])
        g(f"# {ob['name']}")
        if marks:
            g("glEnable GL_STENCIL_TEST")
            g(f"glStencilFunc GL_ALWAYS {marks} 255")
            g("glStencilOp GL_KEEP GL_KEEP GL_REPLACE")
            g(f"glStencilMask {marks}")
        else:
            g("glDisable GL_STENCIL_TEST")
        draw_lit(ob)
    g("glDisable GL_STENCIL_TEST")
    g("glStencilMask 255")
    for k, ps in enumerate(planar):
        plane, shadow = 1 << (2 * k), 2 << (2 * k)
        L = sc["lights"][ps["light"]]
        m = plane_matrix(L, ps["plane"][0], ps["plane"][1])
        g("")
        g(f"# projected shadow {k} (light {ps['light']} onto {ps['receiver']}): stencil bits {plane} (plane) and {shadow} (shadow)")
        g("glDisable GL_LIGHTING")
        g("glDisable GL_TEXTURE_2D")
        g("glDepthFunc GL_LESS")
        g("glDepthMask GL_FALSE")
        g("glEnable GL_POLYGON_OFFSET_FILL")
        g(f"glPolygonOffset {garr(ps['offset'])}")
        g("glEnable GL_STENCIL_TEST")
        g(f"glStencilFunc GL_EQUAL {plane} {plane | shadow}")
        g("glStencilOp GL_KEEP GL_KEEP GL_INVERT")
        g(f"glStencilMask {shadow}")
        if "color" in ps:
            g(f"glColor4f {garr(rgba(ps['color']))}")
        else:
            g("glColorMask GL_FALSE GL_FALSE GL_FALSE GL_FALSE")
        for cname in ps["casters"]:
            ob = objects[names.index(cname)]
            g(f"# caster {cname}, through M = (p·s)I − s·pᵀ")
            g("glPushMatrix")
            g(f"glMultMatrixf {farr(m)}")
            g.steps(ob.get("transform", []))
            if "mesh" in ob:
                g(f"mesh ../../../{ob['mesh']}")
            else:
                raise ValueError("casters are meshes here")
            g("glPopMatrix")
        g("glDisable GL_POLYGON_OFFSET_FILL")
        g("glDepthMask GL_TRUE")
        g("glColorMask GL_TRUE GL_TRUE GL_TRUE GL_TRUE")
        g("glEnable GL_LIGHTING")
        if "color" not in ps:
            g(f"# the receiver again where it is shadowed: light {ps['light']}'s ambient part only")
            g(f"glStencilFunc GL_EQUAL {plane | shadow} {plane | shadow}")
            g("glStencilOp GL_KEEP GL_KEEP GL_KEEP")
            g("glStencilMask 255")
            g("glDepthFunc GL_LEQUAL")
            g.lights(lm["ambient"], dark=[ps["light"]])
            draw_lit(objects[names.index(ps["receiver"])])
            g("glDepthFunc GL_LESS")
            g.lights(lm["ambient"], dark=shadowed)
        g("glDisable GL_STENCIL_TEST")
        g("glStencilMask 255")
    for tex, li in enumerate(shadowed, start=1):
        L = sc["lights"][li]
        proj, look, _ = light_view(sc, L)
        g("")
        g(f"# (b) light {li}'s diffuse and specular light added where its shadow buffer sees the fragment")
        g.lights((0, 0, 0, 1), only=li)
        g("glEnable GL_BLEND")
        g("glBlendFunc GL_ONE GL_ONE")
        g("glDepthFunc GL_LEQUAL")
        g("glDepthMask GL_FALSE")
        for c, plane in zip("STRQ", ("1 0 0 0", "0 1 0 0", "0 0 1 0", "0 0 0 1")):
            g(f"glTexGeni GL_{c} GL_TEXTURE_GEN_MODE GL_EYE_LINEAR")
            g(f"glTexGenfv GL_{c} GL_EYE_PLANE {plane}   # under the view: world coordinates")
            g(f"glEnable GL_TEXTURE_GEN_{c}")
        g("glMatrixMode GL_TEXTURE")
        g("glLoadIdentity")
        g("glTranslated 0.5 0.5 0.5")
        g("glScaled 0.5 0.5 0.5")
        g(proj)
        g(look)
        g("glMatrixMode GL_MODELVIEW")
        g(f"glBindTexture GL_TEXTURE_2D {tex}")
        g("glEnable GL_TEXTURE_2D")
        g("glTexEnvi GL_TEXTURE_ENV GL_TEXTURE_ENV_MODE GL_MODULATE")
        for ob in objects:
            assert not ob.get("texture"), "shadow-buffer scenes keep objects untextured"
            g(f"# {ob['name']}")
            g.material(ob, emission=False)
            g("glPushMatrix")
            g.steps(ob.get("transform", []))
            g.geometry(ob, True)
            g("glPopMatrix")
        for c in "STRQ":
            g(f"glDisable GL_TEXTURE_GEN_{c}")
        g("glMatrixMode GL_TEXTURE")
        g("glLoadIdentity")
        g("glMatrixMode GL_MODELVIEW")
        g("glDisable GL_TEXTURE_2D")
        g("glDisable GL_BLEND")
        g("glDepthFunc GL_LESS")
        g("glDepthMask GL_TRUE")
    return "\n".join(g.o) + "\n"


# --------------------------------------------------------------------------- TOML side


def tsteps(steps):
    items = []
    for s in steps:
        if "translate" in s:
            items.append(f"{{ translate = {tarr(s['translate'])} }}")
        elif "rotate" in s:
            items.append(f"{{ rotate = {num(s['rotate'])}, axis = {tarr(s['axis'])} }}")
        else:
            sc = s["scale"]
            items.append(f"{{ scale = {tarr(sc) if isinstance(sc, (list, tuple)) else num(sc)} }}")
    return "[" + ", ".join(items) + "]"


def to_toml(sc):
    o = [f"# {sc['name']} — {sc['title']}"]
    for line in sc.get("notes", []):
        o.append(f"# {line}")
    o.append(f"# Pair of tests/oracle/scripts/{sc['name']}.gl (oracle: tests/reference/oracle/{sc['name']}.png);")
    o.append("# generated by tests/oracle/make_shadow_scenes.py.")
    for i, L in enumerate(sc["lights"]):
        if L.get("shadow", {}).get("kind") == "ortho":
            box = ortho_box(sc, L)
            o.append(f"# Light {i}'s ortho shadow view, as baft computes it from the scene's bounds (the script")
            o.append(f"# writes it out): eye {[round(x, 6) for x in box['eye']]}, glOrtho ±{box['ortho'][1]:.6f}, "
                     f"near {box['ortho'][4]:.6f}, far {box['ortho'][5]:.6f}.")
    o += ["", "[output]", f"size = [{W}, {H}]", f"background = {tarr(sc['background'])}", "", "[camera]"]
    fovy, near, far = sc["camera"]["perspective"]
    o.append(f"perspective = {{ fovy = {num(fovy)}, aspect = {repr(W / H)}, near = {num(near)}, far = {num(far)} }}")
    eye, center, up = sc["camera"]["look_at"]
    o.append(f"look_at = {{ eye = {tarr(eye)}, center = {tarr(center)}, up = {tarr(up)} }}")
    lm = sc["lighting"]
    o += ["", "[lighting]", f"ambient = {tarr(rgba(lm['ambient']))}", "local_viewer = false", "two_side = false",
          "separate_specular = false"]
    for L in sc["lights"]:
        o += ["", "[[lights]]", f"type = {tstr(L['type'])}"]
        if L["type"] == "directional":
            o.append(f"direction = {tarr(L['direction'])}")
        else:
            o.append(f"position = {tarr(L['position'])}")
        o.append('space = "world"')
        for key in ("ambient", "diffuse", "specular"):
            o.append(f"{key} = {tarr(rgba(L[key]))}")
        if L["type"] != "directional":
            o.append(f"attenuation = {tarr(L.get('attenuation', (1, 0, 0)))}")
        if L["type"] == "spot":
            o.append(f"spot_direction = {tarr(L['spot_direction'])}")
            o.append(f"spot_exponent = {num(L['spot_exponent'])}")
            o.append(f"spot_cutoff = {num(L['spot_cutoff'])}")
        sh = L.get("shadow")
        if sh:
            parts = [f"size = {sh['size']}", f"kind = {tstr(sh['kind'])}"]
            if sh["kind"] == "perspective":
                parts += [f"fovy = {num(sh['fovy'])}", f"near = {num(sh['near'])}", f"far = {num(sh['far'])}",
                          f"center = {tarr(sh['center'])}", f"up = {tarr(sh['up'])}"]
            parts += [f"bias = {tarr(sh['bias'])}", "pcf = 1"]
            o.append("shadow = { " + ", ".join(parts) + " }")
    for name, m in sc["materials"].items():
        o += ["", f"[materials.{name}]"]
        for key in ("ambient", "diffuse", "specular", "emission"):
            o.append(f"{key} = {tarr(rgba(m[key]))}")
        o.append(f"shininess = {num(m['shininess'])}")
    for name in sc.get("textures", {}):
        o += ["", f"[textures.{name}]", 'procedural = "checkerboard"', "size = [64, 64]", 'format = "rgb"',
              'wrap_s = "repeat"', 'wrap_t = "repeat"', 'mag_filter = "linear"', 'min_filter = "linear_mipmap_linear"',
              'mipmaps = "box"', "border_color = [0.0, 0.0, 0.0, 0.0]"]
    for ob in sc["objects"]:
        o += ["", "[[objects]]", f"name = {tstr(ob['name'])}"]
        if "mesh" in ob:
            o.append(f"mesh = {{ file = {tstr('../../' + ob['mesh'])}, materials = false }}")
            o.append('normals = "file"')
        if ob.get("transform"):
            o.append(f"transform = {tsteps(ob['transform'])}")
        if ob.get("texture"):
            o.append(f"texture = {tstr(ob['texture'])}")
            o.append('texture_env = "modulate"')
        o += ["lighting = true", f"material = {tstr(ob['material'])}", 'shading = "smooth"', "normalize = true",
              "depth_test = true", 'depth_func = "less"', "depth_write = true", 'cull = "none"']
        for b in ob.get("blocks", []):
            o += ["", "[[objects.blocks]]", f"primitive = {tstr(b['primitive'])}",
                  f"normal = {tarr(b.get('normal', (0, 0, 1)))}", "vertices = ["]
            o += [f"    {{ position = {tarr(v['position'])} }}," for v in b["vertices"]]
            o.append("]")
    for ps in sc.get("planar_shadows", []):
        o += ["", "[[planar_shadows]]", f"light = {ps['light']}", f"receiver = {tstr(ps['receiver'])}",
              "casters = [" + ", ".join(tstr(c) for c in ps["casters"]) + "]",
              f"plane = {{ point = {tarr(ps['plane'][0])}, normal = {tarr(ps['plane'][1])} }}"]
        if "color" in ps:
            o.append(f"color = {tarr(ps['color'])}")
        o.append(f"offset = {tarr(ps['offset'])}")
    return "\n".join(o) + "\n"


# --------------------------------------------------------------------------- scenes

CAM = dict(perspective=(45, 1, 30), look_at=((0, 4, 7), (0, 0.5, 0), (0, 1, 0)))
MODEL = dict(ambient=(0.05, 0.05, 0.05))
FLOOR = dict(name="floor", mesh=f"{MESHES}/floor_grid_16.obj", material="floor")
CUBE = dict(name="cube", mesh=f"{MESHES}/box_half0.5.obj", material="cube",
            transform=[dict(translate=(-1.0, 0.75, 0.4)), dict(rotate=35, axis=(0, 1, 0)),
                       dict(rotate=20, axis=(1, 0, 1))])
SPHERE = dict(name="sphere", mesh=f"{MESHES}/uv_sphere_48x24.obj", material="sphere",
              transform=[dict(translate=(1.0, 1.1, -0.3)), dict(scale=0.6)])
MATERIALS = {
    "floor": dict(ambient=(0.8, 0.8, 0.8), diffuse=(0.8, 0.8, 0.8), specular=(0, 0, 0), emission=(0, 0, 0),
                  shininess=0),
    "cube": dict(ambient=(0.9, 0.4, 0.2), diffuse=(0.9, 0.4, 0.2), specular=(0, 0, 0), emission=(0, 0, 0),
                 shininess=0),
    "sphere": dict(ambient=(0.3, 0.5, 0.9), diffuse=(0.3, 0.5, 0.9), specular=(0.6, 0.6, 0.6),
                   emission=(0, 0, 0), shininess=30),
}

SCENES = []


def scene(**kw):
    SCENES.append(kw)


scene(name="shadow_spot_two_casters",
      title="shadow buffer of a spot light (cutoff 40, exponent 4) with an explicit aimed perspective view: "
            "fovy 84, near 3, far 11, center (0, 0.5, 0), up (0, 0, -1); a tilted cube and a specular sphere over the floor",
      notes=["Additive method (baft's): ambient pass, then the spot's diffuse + specular with blend ONE, ONE where",
             "the 512² depth buffer (polygon offset 2, 2; r/q <= d, NEAREST) sees the fragment."],
      background=(0.1, 0.1, 0.2), camera=CAM, lighting=MODEL, materials=MATERIALS,
      lights=[dict(type="spot", position=(2.5, 5.0, 3.0), spot_direction=(-2.5, -4.5, -3.0), spot_exponent=4,
                   spot_cutoff=40, ambient=(0.2, 0.2, 0.2), diffuse=(0.9, 0.9, 0.9), specular=(0.8, 0.8, 0.8),
                   shadow=dict(size=512, kind="perspective", fovy=84, near=3, far=11, center=(0, 0.5, 0),
                               up=(0, 0, -1), bias=(2, 2)))],
      objects=[FLOOR, CUBE, SPHERE])

scene(name="shadow_directional_ortho",
      title="shadow buffer of a directional light (ortho, fitted by baft to the scene's bounds): cube and sphere over the floor",
      notes=["baft fits the ortho box to the bounding box of every object's world vertices; the script carries the",
             "box make_shadow_scenes.py computed with baft's formula (in float32)."],
      background=(0.1, 0.1, 0.2), camera=CAM, lighting=MODEL, materials=MATERIALS,
      lights=[dict(type="directional", direction=(0.6, 1.0, 0.4), ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8),
                   specular=(0.8, 0.8, 0.8), shadow=dict(size=512, kind="ortho", bias=(2, 2)))],
      objects=[FLOOR, CUBE, SPHERE])

scene(name="shadow_two_lights",
      title="two shadowed lights (warm point light, cool spot light) plus an unshadowed directional fill light",
      notes=["Passes: everything lit by the fill light and the two lights' ambient parts; then each shadowed light's",
             "diffuse + specular added (ONE, ONE) where its own buffer sees the fragment."],
      background=(0.1, 0.1, 0.2), camera=CAM, lighting=MODEL, materials=MATERIALS,
      lights=[dict(type="point", position=(3.0, 6.0, 2.0), ambient=(0.1, 0.1, 0.1), diffuse=(0.6, 0.5, 0.3),
                   specular=(0.5, 0.4, 0.3),
                   shadow=dict(size=512, kind="perspective", fovy=60, near=2, far=20, center=(0, 0, 0),
                               up=(0, 1, 0), bias=(2, 2))),
              dict(type="spot", position=(-3.5, 4.5, 1.5), spot_direction=(3.5, -4.0, -1.5), spot_exponent=2,
                   spot_cutoff=45, ambient=(0.05, 0.05, 0.05), diffuse=(0.25, 0.35, 0.6), specular=(0.3, 0.3, 0.5),
                   shadow=dict(size=512, kind="perspective", fovy=92, near=2.5, far=14, center=(0, 0.5, 0),
                               up=(0, 1, 0), bias=(2, 2))),
              dict(type="directional", direction=(0.0, 1.0, 1.0), ambient=(0, 0, 0), diffuse=(0.15, 0.15, 0.15),
                   specular=(0, 0, 0))],
      objects=[FLOOR, CUBE, SPHERE])

CHECKER_FLOOR = dict(FLOOR, texture="checker")
scene(name="planar_stencil_overlap",
      title="projected shadow, stencil style (no colour): two overlapping casters over a checkerboard-textured floor; "
            "the floor is redrawn once per shadowed pixel with the light's ambient part only",
      notes=["Where the cube's and the sphere's projections overlap the floor must be as dark as in either alone."],
      background=(0.1, 0.1, 0.2), camera=CAM, lighting=MODEL, materials=MATERIALS,
      textures={"checker": {}},
      lights=[dict(type="point", position=(3.5, 5.0, 1.0), ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8),
                   specular=(0.5, 0.5, 0.5))],
      objects=[CHECKER_FLOOR,
               dict(CUBE, transform=[dict(translate=(0.3, 0.9, 0.3)), dict(rotate=25, axis=(0, 1, 0))]),
               dict(SPHERE, transform=[dict(translate=(1.2, 2.3, 0.5)), dict(scale=0.45)])],
      planar_shadows=[dict(light=0, receiver="floor", casters=["cube", "sphere"],
                           plane=((0, 0, 0), (0, 1, 0)), offset=(-1, -1))])


def wall_blocks():
    z = -2.5
    a, b, c, d = (-4, 0, z), (4, 0, z), (4, 3, z), (-4, 3, z)
    return [dict(primitive="triangles", normal=(0, 0, 1),
                 vertices=[dict(position=p) for p in (a, b, c, a, c, d)])]


scene(name="planar_directional_two_planes",
      title="projected shadows from a directional light (w = 0) onto the floor (in a colour) and onto a wall "
            "(stencil style: the wall redrawn with the light's ambient part only)",
      notes=["Two [[planar_shadows]]: stencil bits 1/2 for the floor, 4/8 for the wall."],
      background=(0.1, 0.1, 0.2), camera=CAM, lighting=MODEL,
      materials=dict(MATERIALS, wall=dict(ambient=(0.6, 0.7, 0.6), diffuse=(0.6, 0.7, 0.6), specular=(0, 0, 0),
                                          emission=(0, 0, 0), shininess=0)),
      lights=[dict(type="directional", direction=(-0.3, 0.6, 1.0), ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8),
                   specular=(0.6, 0.6, 0.6))],
      objects=[FLOOR, dict(name="wall", material="wall", blocks=wall_blocks()),
               dict(CUBE, transform=[dict(translate=(-0.8, 0.7, 0.3)), dict(rotate=35, axis=(0, 1, 0)),
                                     dict(rotate=20, axis=(1, 0, 1))]),
               dict(SPHERE, transform=[dict(translate=(1.2, 1.3, -1.2)), dict(scale=0.5)])],
      planar_shadows=[dict(light=0, receiver="floor", casters=["cube", "sphere"], plane=((0, 0, 0), (0, 1, 0)),
                           color=(0.12, 0.12, 0.15), offset=(-1, -1)),
                      dict(light=0, receiver="wall", casters=["cube", "sphere"], plane=((0, 0, -2.5), (0, 0, 1)),
                           offset=(-1, -1))])


def main(argv):
    names = set(argv)
    for sc in SCENES:
        if names and sc["name"] not in names:
            continue
        (GL_DIR / f"{sc['name']}.gl").write_text(to_gl(sc))
        (TOML_DIR / f"{sc['name']}.toml").write_text(to_toml(sc))
        print(sc["name"])


if __name__ == "__main__":
    main(sys.argv[1:])
