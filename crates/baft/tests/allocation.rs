//! A steady-state frame allocates nothing: once a [`Frame`], a [`Target`]
//! and a [`Renderer`] have grown to a frame's size, recording the same
//! draws again (new matrices, new poses) and rendering them does not touch
//! the heap — vertex processing, clipping, setup, binning, the shaders and
//! samplers prepared per draw, rasterization, on every thread; a shared
//! mesh (`Frame::draw_shared`) and the RGB resolve (`Renderer::write_rgb8`)
//! included.
//!
//! The global allocator of this test binary counts every allocation and
//! reallocation; the file holds a single test, so that nothing else runs
//! while it counts.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use baft::light::{Light, LightModel, Lighting, Material};
use baft::pipeline::{
    Blend, BlendFactor, Clear, DepthState, DrawState, Frame, Primitive, Renderer, ShadeModel,
    Target, TexEnvMode, TextureUnit, Vertex,
};
use baft::texture::{Format, MinFilter, SamplerParams, TexImage, Texture};
use baft::transform::{perspective, rotation, translation};
use glam::{Vec3, Vec4};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is passed on unchanged to the system allocator; the
// counter is only an atomic increment beside it.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract is the system allocator's.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const W: u32 = 320;
const H: u32 = 200;

/// A sphere-ish fan of lit, textured triangles around the z axis, and a
/// textured quad: enough triangles to fill several setup jobs and bands.
fn vertices() -> (Vec<Vertex>, Vec<Vertex>) {
    let mut fan = Vec::new();
    let n = 600;
    for k in 0..n {
        let a = |k: u32| f64::from(k) / f64::from(n) * std::f64::consts::TAU;
        let (a0, a1) = (a(k), a(k + 1));
        let corner = |a: f64, r: f32| {
            let (x, y) = ((a.cos() as f32) * r, (a.sin() as f32) * r);
            Vertex::new(x, y, 0.3 - r * 0.3)
                .normal(Vec3::new(x, y, 1.0).normalize())
                .tex(x * 2.0, y * 2.0)
        };
        fan.extend([corner(a0, 0.0), corner(a0, 1.0), corner(a1, 1.0)]);
    }
    let quad = [(-1.5, -1.0), (1.5, -1.0), (1.5, 1.0), (-1.5, 1.0)]
        .map(|(x, y)| Vertex::new(x, y, -0.5).tex(x, y))
        .to_vec();
    (fan, quad)
}

/// The states of frame `k`: a DECAL quad with NEAREST, a lit trilinear
/// MODULATE fan with the separate specular colour, the same fan again
/// blended and lit per pixel (the reference fragment path).
fn states(texture: &Arc<Texture>, k: u32) -> [DrawState; 3] {
    let mut base = DrawState::new(W, H);
    base.projection = perspective(50.0, f64::from(W) / f64::from(H), 0.5, 20.0).unwrap();
    base.modelview = translation([0.0, 0.0, -4.0]) * rotation(f64::from(k) * 7.0, [0.3, 1.0, 0.0]);
    base.depth = DepthState {
        test: true,
        ..DepthState::default()
    };
    let mut quad = base.clone();
    let nearest = SamplerParams {
        min_filter: MinFilter::Nearest,
        ..SamplerParams::default()
    };
    quad.textures
        .push(TextureUnit::new(texture.clone(), nearest));
    quad.textures[0].env.mode = TexEnvMode::Decal;

    let mut lit = base.clone();
    lit.normalize = true;
    let material = Material {
        specular: Vec4::splat(0.8),
        shininess: 30.0,
        ..Material::default()
    };
    lit.lighting = Some(Lighting {
        lights: vec![Light::light0(), Light::light0()],
        model: LightModel {
            separate_specular: true,
            ..LightModel::default()
        },
        front: material,
        back: material,
    });
    let trilinear = SamplerParams {
        min_filter: MinFilter::LinearMipmapLinear,
        ..SamplerParams::default()
    };
    lit.textures
        .push(TextureUnit::new(texture.clone(), trilinear));

    let mut blended = lit.clone();
    blended.shade_model = ShadeModel::PerPixel;
    blended.blend = Some(Blend {
        src: BlendFactor::SrcAlpha,
        dst: BlendFactor::OneMinusSrcAlpha,
        color: Vec4::ZERO,
    });
    [quad, lit, blended]
}

/// Records and renders frame `k`.
fn frame_k(
    renderer: &Renderer,
    frame: &mut Frame,
    target: &mut Target,
    states: &[DrawState; 3],
    (fan, quad, shared): (&[Vertex], &[Vertex], &Arc<[Vertex]>),
    image: &mut Vec<u8>,
) {
    frame.reset(W, H).unwrap();
    frame.clear(Clear::color_and_depth(Vec4::new(0.1, 0.2, 0.3, 1.0), 1.0));
    frame.draw(&states[0], Primitive::Quads, quad);
    frame.draw(&states[1], Primitive::Triangles, fan);
    // A mesh shared with the frame, as a scene's are.
    frame.draw_shared(&states[2], Primitive::Triangles, shared);
    renderer.render(frame, target).unwrap();
    renderer.write_rgb8(target, image);
}

#[test]
fn steady_state_frames_allocate_nothing() {
    let texels = (0..64 * 64)
        .map(|i| [(i * 7) as u8, (i / 64 * 4) as u8, (i % 64 * 4) as u8, 255])
        .collect();
    let image = TexImage::new(64, 64, texels).unwrap();
    let texture = Arc::new(Texture::new(Format::Rgb, image).with_box_mipmaps());
    let (fan, quad) = vertices();
    let shared: Arc<[Vertex]> = fan.clone().into();
    let mut image = Vec::new();
    // The states are made before counting: they are the application's.
    let all: Vec<[DrawState; 3]> = (0..8).map(|k| states(&texture, k)).collect();
    for threads in [1, 2] {
        let renderer = Renderer::new(threads).unwrap();
        let mut frame = Frame::new(W, H).unwrap();
        let mut target = Target::new(W, H).unwrap();
        let mut all_poses = |frame: &mut Frame, target: &mut Target| {
            for states in &all {
                frame_k(
                    &renderer,
                    frame,
                    target,
                    states,
                    (&fan, &quad, &shared),
                    &mut image,
                );
            }
        };
        // A first pass grows the working memory to what these poses need
        // (bins and triangle lists hold as many as the busiest pose makes);
        // a second pass over them must then allocate nothing.
        all_poses(&mut frame, &mut target);
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        all_poses(&mut frame, &mut target);
        let n = ALLOCATIONS.load(Ordering::Relaxed) - before;
        assert_eq!(n, 0, "{n} allocations in 8 frames on {threads} threads");
        // Something was drawn (the frames were not empty by mistake).
        let drawn = target
            .pixels()
            .iter()
            .filter(|p| **p != target.pixel(0, 0))
            .count();
        assert!(drawn > 10_000, "{drawn} pixels drawn");
    }
    // The counter counts: a new target allocates its buffers.
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let _ = Target::new(64, 64).unwrap();
    assert!(ALLOCATIONS.load(Ordering::Relaxed) > before);
}
