//! Pipeline behaviour through the public API: degenerate input, flat
//! shading's provoking vertex, per-pixel lighting.

use glam::{Vec3, Vec4};

use baft::light::{Light, LightModel, Lighting, Material};
use baft::pipeline::{DrawState, Frame, Primitive, Renderer, ShadeModel, Target, Vertex};
use baft::transform;

const W: u32 = 64;
const H: u32 = 64;

fn ortho_state() -> DrawState {
    let mut s = DrawState::new(W, H);
    s.projection = transform::ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).unwrap();
    s
}

fn render(draws: &[(DrawState, Primitive, Vec<Vertex>)]) -> Target {
    let mut target = Target::new(W, H).unwrap();
    target.clear_color(Vec4::new(0.0, 0.0, 0.0, 1.0));
    let mut frame = Frame::for_target(&target);
    for (state, primitive, vertices) in draws {
        frame.draw(state, *primitive, vertices);
    }
    Renderer::new(1)
        .unwrap()
        .render(&frame, &mut target)
        .unwrap();
    target
}

/// Pixel at window coordinates (x, y), y up as in GL.
fn at(t: &Target, x: u32, y: u32) -> [u8; 4] {
    t.pixel(x, H - 1 - y)
}

#[test]
fn non_finite_vertices_drop_only_their_triangles() {
    let v = |x: f32, y: f32| Vertex::new(x, y, 0.0);
    let tris = vec![
        v(0.0, 0.0),
        v(f32::NAN, 0.0),
        v(0.0, 30.0),
        v(32.0, 32.0),
        v(64.0, 32.0),
        v(64.0, 64.0),
        v(f32::INFINITY, 1.0),
        v(2.0, f32::NEG_INFINITY),
        v(3.0, 3.0),
    ];
    let t = render(&[(ortho_state(), Primitive::Triangles, tris)]);
    assert_eq!(
        at(&t, 60, 40),
        [255, 255, 255, 255],
        "the finite triangle is drawn"
    );
    assert_eq!(at(&t, 2, 10), [0, 0, 0, 255], "the NaN triangle is not");
}

#[test]
fn flat_shading_takes_the_provoking_vertex_colour() {
    let colours = [
        Vec4::X.with_w(1.0),
        Vec4::Y.with_w(1.0),
        Vec4::Z.with_w(1.0),
        Vec4::ONE,
    ];
    let corners = [(4.0, 4.0), (60.0, 4.0), (60.0, 60.0), (4.0, 60.0)];
    let quad: Vec<Vertex> = corners
        .iter()
        .zip(colours)
        .map(|(&(x, y), c)| Vertex::new(x, y, 0.0).color(c))
        .collect();
    let mut flat = ortho_state();
    flat.shade_model = ShadeModel::Flat;
    // GL 1.5 table 2.11: a quad takes its last vertex's colour, a polygon its first.
    let t = render(&[(flat.clone(), Primitive::Quads, quad.clone())]);
    assert_eq!(at(&t, 10, 50), [255, 255, 255, 255]);
    assert_eq!(at(&t, 50, 10), [255, 255, 255, 255]);
    let t = render(&[(flat.clone(), Primitive::Polygon, quad.clone())]);
    assert_eq!(at(&t, 10, 50), [255, 0, 0, 255]);
    assert_eq!(at(&t, 50, 10), [255, 0, 0, 255]);
    // Smooth shading interpolates within each triangle: the centre lies on
    // the split diagonal v0–v2, halfway between red and blue.
    let t = render(&[(ortho_state(), Primitive::Quads, quad)]);
    let c = at(&t, 32, 32);
    assert!(
        c[0].abs_diff(128) <= 4 && c[1] <= 1 && c[2].abs_diff(128) <= 4,
        "{c:?}"
    );
}

fn lit(shade_model: ShadeModel, light: Light, material: Material) -> DrawState {
    let mut s = DrawState::new(W, H);
    s.projection = transform::perspective(60.0, 1.0, 0.5, 10.0).unwrap();
    s.modelview = transform::translation([0.0, 0.0, -2.0]);
    s.shade_model = shade_model;
    s.normalize = true;
    s.lighting = Some(Lighting {
        lights: vec![light],
        model: LightModel {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            ..LightModel::default()
        },
        front: material,
        back: material,
    });
    s
}

fn big_quad() -> Vec<Vertex> {
    [(-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)]
        .iter()
        .map(|&(x, y)| Vertex::new(x, y, 0.0).normal(Vec3::Z))
        .collect()
}

#[test]
fn per_pixel_lighting_equals_gouraud_where_lighting_is_linear() {
    // A directional light and no specular: the colour is constant over the
    // plane, so both shadings give the same image.
    let light = Light {
        diffuse: Vec4::splat(0.7),
        position: Vec4::new(0.3, 0.4, 1.0, 0.0),
        ..Light::DEFAULT
    };
    let m = Material::default();
    let a = render(&[(
        lit(ShadeModel::Smooth, light, m),
        Primitive::Quads,
        big_quad(),
    )]);
    let b = render(&[(
        lit(ShadeModel::PerPixel, light, m),
        Primitive::Quads,
        big_quad(),
    )]);
    for (p, q) in a.pixels().iter().zip(b.pixels()) {
        for c in 0..3 {
            assert!(p[c].abs_diff(q[c]) <= 1, "{p:?} vs {q:?}");
        }
    }
    assert_ne!(at(&a, 32, 32), [0, 0, 0, 255]);
}

#[test]
fn per_pixel_lighting_finds_the_highlight_gouraud_misses() {
    // A point light just in front of the quad's centre, far from every vertex.
    let light = Light {
        diffuse: Vec4::new(0.0, 0.0, 0.0, 1.0),
        specular: Vec4::ONE,
        position: Vec4::new(0.0, 0.0, -1.5, 1.0),
        ..Light::DEFAULT
    };
    let m = Material {
        specular: Vec4::ONE,
        shininess: 64.0,
        ..Material::default()
    };
    let gouraud = render(&[(
        lit(ShadeModel::Smooth, light, m),
        Primitive::Quads,
        big_quad(),
    )]);
    let phong = render(&[(
        lit(ShadeModel::PerPixel, light, m),
        Primitive::Quads,
        big_quad(),
    )]);
    assert!(at(&phong, 32, 32)[0] > 200, "{:?}", at(&phong, 32, 32));
    assert!(at(&gouraud, 32, 32)[0] < 20, "{:?}", at(&gouraud, 32, 32));
}
