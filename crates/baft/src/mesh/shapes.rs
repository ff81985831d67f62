//! Built-in shapes with their parametric texture mappings (digest §7, §9).
//!
//! * The **cube** (and any box) is the lecture's (digest §7): six quads with
//!   corners at ±`half`, drawn in the lecture's order, each face's vertices
//!   in the order the textbook program gives them, counter-clockwise seen
//!   from outside. The default texture coordinates of a face put (0, 0)…
//!   (1, 1) on it the way the textbook's coordinates do (its top face repeats
//!   them ×3 and its right face ×2, so the mandrill there appears turned by
//!   90°).
//! * The **cylinder**, **surface of revolution**, **cone** and **torus** have
//!   their axis along z, as the lecture writes `P(u, v) = (x(v) cos u, x(v)
//!   sin u, z(v))`; a scene turns them upright with a rotation.
//! * The **sphere** is y-up like the reference harness's: longitude θ = 0
//!   at −z turning through −x (θ = 90°), +z (180°) and +x (270°), so an
//!   equirectangular map (s = 0 at longitude −180°) shows Greenwich at +z
//!   and east to its right; latitude φ from −90° (south, t = 0) to 90°.
//!
//! Grids are generated as the reference harness generates them (SCENES.md
//! §2): vertex (i, j) of a `rows × cols` grid has index `i·(cols+1) + j`,
//! and cell (i, j) becomes triangles (a, b, c) and (a, c, d) with a = (i, j),
//! b = (i, j+1), c = (i+1, j+1), d = (i+1, j). The seam column is doubled
//! (j = 0 and j = cols at the same place, with s = 0 and s = 1), so no face
//! interpolates across the wrap-around. Values are computed in f64 and
//! rounded once.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::{DVec2, DVec3, Vec2, Vec3};

use super::{Corner, Face, Group, Mesh};

named_enum! {
    /// A face of the cube, in the lecture's drawing order.
    CubeFace {
        Top = "top",
        Right = "right",
        Front = "front",
        Back = "back",
        Left = "left",
        Bottom = "bottom",
    }
}

impl CubeFace {
    /// The outward normal.
    pub fn normal(self) -> Vec3 {
        match self {
            CubeFace::Top => Vec3::Y,
            CubeFace::Right => Vec3::X,
            CubeFace::Front => Vec3::Z,
            CubeFace::Back => Vec3::NEG_Z,
            CubeFace::Left => Vec3::NEG_X,
            CubeFace::Bottom => Vec3::NEG_Y,
        }
    }

    /// The four corners for a box of half-sizes `half` along x, y, z.
    pub fn corners(self, half: Vec3) -> [Vec3; 4] {
        let c: [[f32; 3]; 4] = match self {
            CubeFace::Top => [[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]],
            CubeFace::Right => [[1., -1., 1.], [1., -1., -1.], [1., 1., -1.], [1., 1., 1.]],
            CubeFace::Front => [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]],
            CubeFace::Back => [
                [1., -1., -1.],
                [-1., -1., -1.],
                [-1., 1., -1.],
                [1., 1., -1.],
            ],
            CubeFace::Left => [
                [-1., -1., -1.],
                [-1., -1., 1.],
                [-1., 1., 1.],
                [-1., 1., -1.],
            ],
            CubeFace::Bottom => [
                [-1., -1., 1.],
                [-1., -1., -1.],
                [1., -1., -1.],
                [1., -1., 1.],
            ],
        };
        c.map(|p| Vec3::from_array(p) * half)
    }

    /// The default texture coordinates of the four corners.
    pub fn texcoords(self) -> [Vec2; 4] {
        let t: [[f32; 2]; 4] = match self {
            CubeFace::Top | CubeFace::Right | CubeFace::Bottom => {
                [[0., 0.], [0., 1.], [1., 1.], [1., 0.]]
            }
            CubeFace::Front | CubeFace::Back | CubeFace::Left => {
                [[0., 0.], [1., 0.], [1., 1.], [0., 1.]]
            }
        };
        t.map(Vec2::from_array)
    }
}

/// Why a shape's parameters cannot make a mesh.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShapeError {
    #[error("`{key}` must be {rule}, not {value}")]
    Parameter {
        key: &'static str,
        rule: &'static str,
        value: f64,
    },
    #[error("a profile needs at least 2 points, not {0}")]
    ShortProfile(usize),
}

fn require(ok: bool, key: &'static str, rule: &'static str, value: f64) -> Result<(), ShapeError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ShapeError::Parameter { key, rule, value })
    }
}

fn require_count(n: u32, min: u32, key: &'static str) -> Result<(), ShapeError> {
    let rule = if min == 3 { "at least 3" } else { "at least 1" };
    require((min..=4096).contains(&n), key, rule, f64::from(n))
}

fn require_range(range: [f64; 2], key: &'static str) -> Result<(), ShapeError> {
    require(range[0].is_finite(), key, "a finite number", range[0])?;
    require(
        range[1] != range[0],
        key,
        "a range of two different values",
        range[1],
    )
}

/// Position, normal and texture coordinates of one grid vertex.
struct GridVertex {
    p: DVec3,
    n: DVec3,
    t: DVec2,
}

/// A `rows × cols` grid of cells from `vertex(i, j)` for i in 0..=rows, j in
/// 0..=cols; `keep(i, j, second)` says whether cell (i, j)'s first triangle
/// (a, b, c) or second (a, c, d) is made (the poles drop degenerate ones).
fn grid(
    name: &str,
    rows: u32,
    cols: u32,
    vertex: impl Fn(u32, u32) -> GridVertex,
    keep: impl Fn(u32, u32, bool) -> bool,
) -> Mesh {
    let mut mesh = Mesh {
        groups: vec![Group::named(name)],
        ..Mesh::default()
    };
    for i in 0..=rows {
        for j in 0..=cols {
            let v = vertex(i, j);
            mesh.positions.push(v.p.as_vec3());
            mesh.normals.push(v.n.as_vec3());
            mesh.texcoords.push(v.t.as_vec2());
        }
    }
    let index = |i: u32, j: u32| i * (cols + 1) + j;
    let corner = |k: u32| Corner {
        position: k,
        normal: Some(k),
        texcoord: Some(k),
    };
    for i in 0..rows {
        for j in 0..cols {
            let (a, b, c, d) = (
                index(i, j),
                index(i, j + 1),
                index(i + 1, j + 1),
                index(i + 1, j),
            );
            for (second, tri) in [(false, [a, b, c]), (true, [a, c, d])] {
                if keep(i, j, second) {
                    mesh.faces.push(Face {
                        corners: tri.map(corner).to_vec(),
                        normal: None,
                        group: 0,
                    });
                }
            }
        }
    }
    mesh
}

/// A disc of `slices` pie pieces at height `z` between angles `theta`,
/// normal ±z, texture coordinates a planar projection of the unit disc onto
/// [0, 1]².
fn disc(name: &str, radius: f64, z: f64, theta: [f64; 2], slices: u32, up: bool) -> Mesh {
    let mut mesh = Mesh {
        groups: vec![Group::named(name)],
        ..Mesh::default()
    };
    let normal = if up { DVec3::Z } else { DVec3::NEG_Z };
    mesh.normals.push(normal.as_vec3());
    mesh.positions.push(DVec3::new(0.0, 0.0, z).as_vec3());
    mesh.texcoords.push(Vec2::splat(0.5));
    for j in 0..=slices {
        let th = theta[0] + (theta[1] - theta[0]) * f64::from(j) / f64::from(slices);
        let (s, c) = th.sin_cos();
        mesh.positions
            .push(DVec3::new(radius * c, radius * s, z).as_vec3());
        mesh.texcoords
            .push(DVec2::new(0.5 + 0.5 * c, 0.5 + 0.5 * s).as_vec2());
    }
    let corner = |k: u32| Corner {
        position: k,
        normal: None,
        texcoord: Some(k),
    };
    for j in 1..=slices {
        // Counter-clockwise seen from the side the normal points to.
        let tri = if up { [0, j, j + 1] } else { [0, j + 1, j] };
        mesh.faces.push(Face {
            corners: tri.map(corner).to_vec(),
            normal: Some(0),
            group: 0,
        });
    }
    mesh
}

/// A cylinder of `radius` from angle θa to θb and height za to zb
/// (digest §9), with `slices` faces around.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylinder {
    pub radius: f64,
    /// θa, θb in radians.
    pub theta: [f64; 2],
    pub z: [f64; 2],
    pub slices: u32,
    /// Close the ends with discs.
    pub capped: bool,
}

impl Default for Cylinder {
    fn default() -> Self {
        Cylinder {
            radius: 1.0,
            theta: [0.0, TAU],
            z: [-1.0, 1.0],
            slices: 36,
            capped: false,
        }
    }
}

/// The cylinder with the lecture's mapping: face i's left edge at
/// `θ_i = θa + (θb − θa)·i/N`, `s = (θ − θa)/(θb − θa)`,
/// `t = (z − za)/(zb − za)`; `P = (r cos θ, r sin θ, z)`, normal
/// `(cos θ, sin θ, 0)`. Groups: `side`, and `bottom`, `top` if capped.
pub fn cylinder(c: &Cylinder) -> Result<Mesh, ShapeError> {
    require(c.radius > 0.0, "radius", "positive", c.radius)?;
    require_range(c.theta, "theta")?;
    require_range(c.z, "z")?;
    require_count(c.slices, 3, "slices")?;
    let [ta, tb] = c.theta;
    let [za, zb] = c.z;
    let n = f64::from(c.slices);
    let mut mesh = grid(
        "side",
        1,
        c.slices,
        |i, j| {
            let th = ta + (tb - ta) * f64::from(j) / n;
            let z = if i == 0 { za } else { zb };
            let (s, co) = th.sin_cos();
            GridVertex {
                p: DVec3::new(c.radius * co, c.radius * s, z),
                n: DVec3::new(co, s, 0.0),
                t: DVec2::new((th - ta) / (tb - ta), (z - za) / (zb - za)),
            }
        },
        |_, _, _| true,
    );
    if c.capped {
        mesh.append(disc(
            "bottom",
            c.radius,
            za.min(zb),
            c.theta,
            c.slices,
            false,
        ));
        mesh.append(disc("top", c.radius, za.max(zb), c.theta, c.slices, true));
    }
    Ok(mesh)
}

/// How a surface of revolution's t runs along its profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileT {
    /// `t = (z − z_min)/(z_max − z_min)`: the lecture's virtual cylinder.
    Height,
    /// t proportional to the distance along the profile.
    ArcLength,
}

/// A surface of revolution (digest §9): the profile `(x(v), z(v))` turned
/// about the z axis, `P(u, v) = (x(v) cos u, x(v) sin u, z(v))`.
#[derive(Clone, Debug, PartialEq)]
pub struct Revolution {
    /// Profile points `(x, z)`, listed from bottom to top for outward normals.
    pub profile: Vec<[f64; 2]>,
    /// The range of u in radians.
    pub theta: [f64; 2],
    pub slices: u32,
    pub t: ProfileT,
}

/// The surface of revolution mapped as on a virtual cylinder:
/// `s = (u − ua)/(ub − ua)` and t by [`ProfileT`]; face F_i has the corners
/// P(u_i, v_k), P(u_i+1, v_k), P(u_i+1, v_k+1), P(u_i, v_k+1). Normals are
/// the profile's (central differences along v) turned about the axis.
pub fn revolution(r: &Revolution) -> Result<Mesh, ShapeError> {
    let m = r.profile.len();
    if m < 2 {
        return Err(ShapeError::ShortProfile(m));
    }
    for p in &r.profile {
        require(p[0] >= 0.0, "profile", "points with x ≥ 0", p[0])?;
        require(p[1].is_finite(), "profile", "finite", p[1])?;
    }
    require_range(r.theta, "theta")?;
    require_count(r.slices, 3, "slices")?;
    let profile: Vec<DVec2> = r.profile.iter().map(|p| DVec2::new(p[0], p[1])).collect();
    let (zmin, zmax) = profile
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.y), b.max(p.y))
        });
    let mut arc = vec![0.0; m];
    for k in 1..m {
        arc[k] = arc[k - 1] + (profile[k] - profile[k - 1]).length();
    }
    let t_of = |k: usize| match r.t {
        ProfileT::Height if zmax > zmin => (profile[k].y - zmin) / (zmax - zmin),
        _ if arc[m - 1] > 0.0 => arc[k] / arc[m - 1],
        _ => k as f64 / (m - 1) as f64,
    };
    // The profile's outward normal (dz, −dx) at each point.
    let normal2 = |k: usize| {
        let d = profile[(k + 1).min(m - 1)] - profile[k.saturating_sub(1)];
        DVec2::new(d.y, -d.x).normalize_or_zero()
    };
    let [ta, tb] = r.theta;
    let n = f64::from(r.slices);
    Ok(grid(
        "surface",
        (m - 1) as u32,
        r.slices,
        |k, j| {
            let u = ta + (tb - ta) * f64::from(j) / n;
            let (s, c) = u.sin_cos();
            let (p, q) = (profile[k as usize], normal2(k as usize));
            GridVertex {
                p: DVec3::new(p.x * c, p.x * s, p.y),
                n: DVec3::new(q.x * c, q.x * s, q.y),
                t: DVec2::new((u - ta) / (tb - ta), t_of(k as usize)),
            }
        },
        |_, _, _| true,
    ))
}

/// A sphere, or the part of one between longitudes θa..θb and latitudes
/// φa..φb (digest §9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    pub radius: f64,
    /// Longitudes θa, θb in radians (the whole sphere: 0, 2π).
    pub theta: [f64; 2],
    /// Latitudes φa, φb in radians, within [−π/2, π/2].
    pub phi: [f64; 2],
    pub slices: u32,
    pub stacks: u32,
}

impl Default for Sphere {
    fn default() -> Self {
        Sphere {
            radius: 1.0,
            theta: [0.0, TAU],
            phi: [-FRAC_PI_2, FRAC_PI_2],
            slices: 48,
            stacks: 24,
        }
    }
}

/// The point of the unit sphere at longitude θ, latitude φ (y up, see the
/// module docs): `(−sin θ cos φ, sin φ, −cos θ cos φ)`.
fn on_sphere(theta: f64, phi: f64) -> DVec3 {
    DVec3::new(
        -theta.sin() * phi.cos(),
        phi.sin(),
        -theta.cos() * phi.cos(),
    )
}

/// The sphere with the lecture's mapping `(s, t) = ((θ − θa)/(θb − θa),
/// (φ − φa)/(φb − φa))`. Triangles that a pole collapses are left out.
pub fn sphere(sp: &Sphere) -> Result<Mesh, ShapeError> {
    require(sp.radius > 0.0, "radius", "positive", sp.radius)?;
    require_range(sp.theta, "theta")?;
    require_range(sp.phi, "phi")?;
    for v in sp.phi {
        require(
            v.abs() <= FRAC_PI_2 + 1e-9,
            "phi",
            "within [−90°, 90°]",
            v.to_degrees(),
        )?;
    }
    require_count(sp.slices, 3, "slices")?;
    require_count(sp.stacks, 1, "stacks")?;
    let [ta, tb] = sp.theta;
    let [pa, pb] = sp.phi;
    let (south, north) = (pa.min(pb) <= -FRAC_PI_2, pa.max(pb) >= FRAC_PI_2);
    let (rows, cols) = (sp.stacks, sp.slices);
    Ok(grid(
        "sphere",
        rows,
        cols,
        |i, j| {
            let phi = pa + (pb - pa) * f64::from(i) / f64::from(rows);
            let theta = ta + (tb - ta) * f64::from(j) / f64::from(cols);
            let n = on_sphere(theta, phi);
            GridVertex {
                p: n * sp.radius,
                n,
                t: DVec2::new((theta - ta) / (tb - ta), (phi - pa) / (pb - pa)),
            }
        },
        |i, _, second| !((i == 0 && !second && south) || (i == rows - 1 && second && north)),
    ))
}

/// The whole sphere as eight triangular patches, one per octant (digest §9,
/// figure 14b), each its own group (`north_0` … `north_3`, `south_0` …
/// `south_3`; quadrant q spans longitudes q·90° to (q+1)·90°) so each takes
/// its own texture. A patch's texture is the triangle (0, 0), (1, 0),
/// (½, 1) of texture space: its equator edge along t = 0, its pole at the
/// apex, `t = |φ|/90°`, `s = ½ + (θ' − ½)(1 − t)` with θ' the longitude
/// across the quadrant from 0 to 1.
pub fn octant_sphere(radius: f64, subdivisions: u32) -> Result<Mesh, ShapeError> {
    require(radius > 0.0, "radius", "positive", radius)?;
    require_count(subdivisions, 1, "subdivisions")?;
    let n = subdivisions;
    let mut mesh = Mesh::default();
    for (hemisphere, sign) in [("north", 1.0), ("south", -1.0)] {
        for q in 0..4 {
            let theta0 = f64::from(q) * FRAC_PI_2;
            let mut patch = grid(
                &format!("{hemisphere}_{q}"),
                n,
                n,
                |i, j| {
                    let t = f64::from(i) / f64::from(n);
                    let across = f64::from(j) / f64::from(n);
                    let normal = on_sphere(theta0 + across * FRAC_PI_2, sign * t * FRAC_PI_2);
                    GridVertex {
                        p: normal * radius,
                        n: normal,
                        t: DVec2::new(0.5 + (across - 0.5) * (1.0 - t), t),
                    }
                },
                // The last row's second triangles collapse at the pole.
                |i, _, second| !(second && i == n - 1),
            );
            if sign < 0.0 {
                // Rows run towards the south pole: reverse the winding.
                for f in &mut patch.faces {
                    f.corners.reverse();
                }
            }
            mesh.append(patch);
        }
    }
    Ok(mesh)
}

/// A torus about the z axis: ring radius `major`, tube radius `minor`,
/// `P(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)`,
/// `(s, t) = (u/2π, v/2π)`.
pub fn torus(major: f64, minor: f64, slices: u32, stacks: u32) -> Result<Mesh, ShapeError> {
    require(major > 0.0, "major", "positive", major)?;
    require(minor > 0.0, "minor", "positive", minor)?;
    require_count(slices, 3, "slices")?;
    require_count(stacks, 3, "stacks")?;
    Ok(grid(
        "torus",
        stacks,
        slices,
        |i, j| {
            let u = TAU * f64::from(j) / f64::from(slices);
            let v = TAU * f64::from(i) / f64::from(stacks);
            let (su, cu) = u.sin_cos();
            let (sv, cv) = v.sin_cos();
            GridVertex {
                p: DVec3::new(
                    (major + minor * cv) * cu,
                    (major + minor * cv) * su,
                    minor * sv,
                ),
                n: DVec3::new(cv * cu, cv * su, sv),
                t: DVec2::new(
                    f64::from(j) / f64::from(slices),
                    f64::from(i) / f64::from(stacks),
                ),
            }
        },
        |_, _, _| true,
    ))
}

/// A cone about the z axis, base of `radius` at z = 0, apex at z = `height`,
/// mapped as on a virtual cylinder: `s = θ/2π`, `t = z/h`. Each slice's
/// apex is its own vertex, at the slice's middle s, so the texture does not
/// shear. Groups: `side`, and `bottom` if capped.
pub fn cone(radius: f64, height: f64, slices: u32, capped: bool) -> Result<Mesh, ShapeError> {
    require(radius > 0.0, "radius", "positive", radius)?;
    require(height > 0.0, "height", "positive", height)?;
    require_count(slices, 3, "slices")?;
    let mut mesh = Mesh {
        groups: vec![Group::named("side")],
        ..Mesh::default()
    };
    let slope = DVec2::new(height, radius).normalize();
    let at = |u: f64, apex: bool| {
        let (s, c) = u.sin_cos();
        let p = if apex {
            DVec3::new(0.0, 0.0, height)
        } else {
            DVec3::new(radius * c, radius * s, 0.0)
        };
        let n = DVec3::new(slope.x * c, slope.x * s, slope.y);
        (p, n)
    };
    let n = f64::from(slices);
    let mut push = |p: DVec3, normal: DVec3, t: DVec2| {
        mesh.positions.push(p.as_vec3());
        mesh.normals.push(normal.as_vec3());
        mesh.texcoords.push(t.as_vec2());
        mesh.positions.len() as u32 - 1
    };
    let base: Vec<u32> = (0..=slices)
        .map(|j| {
            let s = f64::from(j) / n;
            let (p, normal) = at(TAU * s, false);
            push(p, normal, DVec2::new(s, 0.0))
        })
        .collect();
    let apex: Vec<u32> = (0..slices)
        .map(|j| {
            let s = (f64::from(j) + 0.5) / n;
            let (p, normal) = at(TAU * s, true);
            push(p, normal, DVec2::new(s, 1.0))
        })
        .collect();
    let corner = |k: u32| Corner {
        position: k,
        normal: Some(k),
        texcoord: Some(k),
    };
    for j in 0..slices as usize {
        mesh.faces.push(Face {
            corners: [base[j], base[j + 1], apex[j]].map(corner).to_vec(),
            normal: None,
            group: 0,
        });
    }
    if capped {
        mesh.append(disc("bottom", radius, 0.0, [0.0, TAU], slices, false));
    }
    Ok(mesh)
}

/// A box of half-sizes `half` as a mesh of six groups named by
/// [`CubeFace`], with the cube's vertex order and default texture
/// coordinates (the lecture's virtual box with six textures).
pub fn box_mesh(half: Vec3) -> Mesh {
    let mut mesh = Mesh::default();
    for (k, &face) in CubeFace::ALL.iter().enumerate() {
        mesh.groups.push(Group::named(face.name()));
        mesh.normals.push(face.normal());
        let first = mesh.positions.len() as u32;
        mesh.positions.extend(face.corners(half));
        mesh.texcoords.extend(face.texcoords());
        mesh.faces.push(Face {
            corners: (first..first + 4)
                .map(|i| Corner {
                    position: i,
                    normal: None,
                    texcoord: Some(i),
                })
                .collect(),
            normal: Some(k as u32),
            group: k as u32,
        });
    }
    mesh
}

/// One degree in radians.
pub const DEGREE: f64 = PI / 180.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_wind_counter_clockwise_seen_from_outside() {
        for &face in CubeFace::ALL {
            let [a, b, c, d] = face.corners(Vec3::ONE);
            for n in [(b - a).cross(c - a), (c - a).cross(d - a)] {
                assert!(n.normalize().abs_diff_eq(face.normal(), 1e-6), "{face:?}");
            }
            assert!([a, b, c, d].iter().all(|p| p.dot(face.normal()) == 1.0));
        }
    }

    fn tri_texcoords(m: &Mesh) -> impl Iterator<Item = [Vec2; 3]> + '_ {
        m.faces
            .iter()
            .map(|f| [0, 1, 2].map(|k| m.texcoords[f.corners[k].texcoord.unwrap() as usize]))
    }

    #[test]
    fn cylinder_top_vertices_follow_the_lectures_formula() {
        // Face i's top-left vertex has ((2πi/N − θa)/(θb − θa), 1).
        let c = Cylinder {
            slices: 12,
            ..Cylinder::default()
        };
        let m = cylinder(&c).unwrap();
        let n = c.slices as usize;
        for i in 0..=n {
            let top = m.texcoords[(n + 1) + i];
            let expect = (TAU * i as f64 / n as f64 - c.theta[0]) / (c.theta[1] - c.theta[0]);
            assert!(
                (f64::from(top.x) - expect).abs() < 1e-6 && top.y == 1.0,
                "{i}: {top}"
            );
            let p = m.positions[(n + 1) + i];
            let angle = f64::from(p.y).atan2(f64::from(p.x)).rem_euclid(TAU);
            let want = (TAU * i as f64 / n as f64) % TAU;
            assert!((angle - want).abs() < 1e-5 || (angle - want).abs() > TAU - 1e-5);
        }
        // A part cylinder maps its own range onto [0, 1].
        let part = cylinder(&Cylinder {
            theta: [30.0 * DEGREE, 120.0 * DEGREE],
            z: [0.0, 3.0],
            slices: 9,
            ..Cylinder::default()
        })
        .unwrap();
        let (lo, hi) = part.bounds();
        assert!(lo.z == 0.0 && hi.z == 3.0);
        let s: Vec<f32> = part.texcoords.iter().map(|t| t.x).collect();
        assert!(s.iter().all(|v| (0.0..=1.0).contains(v)));
        assert_eq!(m.faces.len(), 2 * n);
        assert!(
            cylinder(&Cylinder { capped: true, ..c })
                .unwrap()
                .groups
                .len()
                == 3
        );
    }

    #[test]
    fn no_triangle_spans_a_seam() {
        let shapes = [
            cylinder(&Cylinder {
                capped: true,
                ..Cylinder::default()
            })
            .unwrap(),
            sphere(&Sphere::default()).unwrap(),
            torus(2.0, 0.5, 24, 12).unwrap(),
            cone(1.0, 2.0, 16, true).unwrap(),
            revolution(&Revolution {
                profile: vec![[0.0, 0.0], [1.0, 0.2], [0.4, 1.0], [0.8, 2.0]],
                theta: [0.0, TAU],
                slices: 20,
                t: ProfileT::Height,
            })
            .unwrap(),
            octant_sphere(1.0, 6).unwrap(),
        ];
        for m in &shapes {
            m.validate().unwrap();
            for t in tri_texcoords(m) {
                let span = t.iter().map(|v| v.x).fold(f32::MIN, f32::max)
                    - t.iter().map(|v| v.x).fold(f32::MAX, f32::min);
                assert!(span <= 0.5, "a face spans s by {span}: {t:?}");
            }
        }
    }

    #[test]
    fn sphere_coordinates_are_the_lectures_angles() {
        let sp = Sphere {
            theta: [20.0 * DEGREE, 200.0 * DEGREE],
            phi: [-30.0 * DEGREE, 60.0 * DEGREE],
            slices: 18,
            stacks: 9,
            radius: 2.0,
        };
        let m = sphere(&sp).unwrap();
        for (p, t) in m.positions.iter().zip(&m.texcoords) {
            let d = p.as_dvec3() / 2.0;
            let phi = d.y.clamp(-1.0, 1.0).asin();
            let theta = (-d.x).atan2(-d.z).rem_euclid(TAU);
            let s = (theta - sp.theta[0]) / (sp.theta[1] - sp.theta[0]);
            let tt = (phi - sp.phi[0]) / (sp.phi[1] - sp.phi[0]);
            assert!((f64::from(t.x) - s).abs() < 1e-5 && (f64::from(t.y) - tt).abs() < 1e-5);
        }
        // The whole sphere drops the triangles collapsed at the poles.
        let whole = sphere(&Sphere::default()).unwrap();
        assert_eq!(whole.faces.len(), 2 * 48 * 23);
        assert_eq!(whole.positions.len(), 25 * 49);
    }

    #[test]
    fn octants_are_triangles_in_texture_space_wound_outwards() {
        let m = octant_sphere(1.0, 4).unwrap();
        assert_eq!(m.groups.len(), 8);
        for f in &m.faces {
            let [a, b, c] = [0, 1, 2].map(|k| m.positions[f.corners[k].position as usize]);
            let n = (b - a).cross(c - a);
            assert!(n.dot(a + b + c) > 0.0, "outward winding");
            for k in 0..3 {
                let t = m.texcoords[f.corners[k].texcoord.unwrap() as usize];
                // Inside the triangle (0,0), (1,0), (½,1).
                assert!(t.y >= 0.0 && t.y <= 1.0 + 1e-6);
                assert!((t.x - 0.5).abs() <= 0.5 * (1.0 - t.y) + 1e-6, "{t}");
            }
        }
    }

    #[test]
    fn revolution_needs_a_profile_and_turns_it_about_z() {
        let r = Revolution {
            profile: vec![[1.0, 0.0], [1.0, 2.0]],
            theta: [0.0, TAU],
            slices: 8,
            t: ProfileT::Height,
        };
        let m = revolution(&r).unwrap();
        // A straight profile at x = 1 is the unit cylinder, normals outward.
        for (p, n) in m.positions.iter().zip(&m.normals) {
            assert!((p.truncate().length() - 1.0).abs() < 1e-6);
            assert!(n.abs_diff_eq(Vec3::new(p.x, p.y, 0.0), 1e-6));
        }
        let short = Revolution {
            profile: vec![[1.0, 0.0]],
            ..r
        };
        assert_eq!(revolution(&short), Err(ShapeError::ShortProfile(1)));
    }

    #[test]
    fn names_parse() {
        assert_eq!(CubeFace::parse("right"), Some(CubeFace::Right));
        assert_eq!(CubeFace::parse("up"), None);
    }
}
