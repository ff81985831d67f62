//! The specialised fragment paths against the per-pixel reference code:
//! random triangles under random fragment state, rendered by a renderer
//! with its fast paths on and by one with them off, must give the same
//! colour and depth buffers, bit for bit.
//!
//! The states cover what the fast path takes (one 2-D texture of any
//! format, size, wrap mode and filter, with or without mipmaps; every
//! environment mode; flat and smooth colours; the secondary colour of
//! separate-specular lighting; every depth function, with and without
//! writes; projective texture coordinates; triangles clipped by the near
//! plane and the sides) and, now and then, what sends a draw back to the
//! reference path (blending, alpha test, a colour mask), so that draws on
//! both paths meet in one frame.

use std::sync::{Arc, OnceLock};

use baft::light::{Light, LightModel, Lighting, Material};
use baft::pipeline::{
    AlphaTest, Blend, BlendFactor, Clear, CompareFunc, DepthState, DrawState, Frame, Primitive,
    Renderer, ShadeModel, Target, TexEnvMode, TextureUnit, Vertex,
};
use baft::texture::{Format, MagFilter, MinFilter, SamplerParams, TexImage, Texture, Wrap};
use baft::transform::perspective;
use glam::{Mat4, Vec3, Vec4};
use proptest::prelude::*;

/// Sizes that leave partial 4x2 blocks and a partial 16-row band.
const W: u32 = 45;
const H: u32 = 37;

fn renderers() -> &'static (Renderer, Renderer) {
    static RENDERERS: OnceLock<(Renderer, Renderer)> = OnceLock::new();
    RENDERERS.get_or_init(|| {
        let fast = Renderer::new(2).expect("a pool of two threads");
        let reference = Renderer::new(2)
            .expect("a pool of two threads")
            .with_fast_paths(false);
        (fast, reference)
    })
}

/// One triangle's corners: eye-space position, colour, (s, t, q), normal.
type Corner = ([f32; 3], [f32; 4], [f32; 3], [f32; 3]);

#[derive(Debug, Clone)]
struct Texel {
    width: u32,
    height: u32,
    texels: Vec<[u8; 4]>,
}

#[derive(Debug, Clone)]
struct UnitCase {
    format: Format,
    image: Texel,
    mipmaps: bool,
    sampler: SamplerParams,
    mode: TexEnvMode,
    env_color: [f32; 4],
    env_bias: f32,
    /// The texture matrix turns (s, t) by this many degrees.
    turn: f32,
}

#[derive(Debug, Clone)]
struct Case {
    clear_color: [f32; 4],
    clear_depth: f32,
    draws: Vec<DrawCase>,
}

#[derive(Debug, Clone)]
struct DrawCase {
    triangles: Vec<[Corner; 3]>,
    texture: Option<UnitCase>,
    shade: ShadeModel,
    lit: Option<bool>,
    depth: DepthState,
    /// 0: none; 1: blending; 2: alpha test; 3: colour mask.
    detour: u8,
}

fn unit() -> impl Strategy<Value = f32> {
    0.0f32..=1.0
}

fn color() -> impl Strategy<Value = [f32; 4]> {
    [unit(), unit(), unit(), unit()]
}

fn corner() -> impl Strategy<Value = Corner> {
    (
        [-4.0f32..4.0, -3.0f32..3.0, -9.0f32..0.3],
        color(),
        [-2.0f32..3.0, -2.0f32..3.0, 0.4f32..2.0],
        [-1.0f32..1.0, -1.0f32..1.0, 0.2f32..1.0],
    )
}

fn pick<T: Copy + std::fmt::Debug + 'static>(all: &'static [T]) -> impl Strategy<Value = T> {
    (0..all.len()).prop_map(move |i| all[i])
}

fn texels() -> impl Strategy<Value = Texel> {
    (1u32..=12, 1u32..=12).prop_flat_map(|(width, height)| {
        proptest::collection::vec(any::<[u8; 4]>(), (width * height) as usize).prop_map(
            move |texels| Texel {
                width,
                height,
                texels,
            },
        )
    })
}

fn sampler() -> impl Strategy<Value = SamplerParams> {
    (
        pick(Wrap::ALL),
        pick(Wrap::ALL),
        pick(MagFilter::ALL),
        pick(MinFilter::ALL),
        color(),
        -2.0f32..2.0,
    )
        .prop_map(
            |(wrap_s, wrap_t, mag_filter, min_filter, border, lod_bias)| SamplerParams {
                wrap_s,
                wrap_t,
                mag_filter,
                min_filter,
                border_color: border,
                lod_bias,
                ..SamplerParams::default()
            },
        )
}

const FORMATS: &[Format] = &[
    Format::Rgb,
    Format::Rgba,
    Format::Luminance,
    Format::LuminanceAlpha,
    Format::Alpha,
    Format::Intensity,
];

fn draw_case() -> impl Strategy<Value = DrawCase> {
    let texture = (
        pick(FORMATS),
        texels(),
        any::<bool>(),
        sampler(),
        pick(TexEnvMode::ALL),
        color(),
        -1.0f32..1.0,
        0.0f32..360.0,
    )
        .prop_filter("DECAL is defined for RGB and RGBA only", |t| {
            t.4 != TexEnvMode::Decal || matches!(t.0, Format::Rgb | Format::Rgba)
        })
        .prop_map(
            |(format, image, mipmaps, sampler, mode, env_color, env_bias, turn)| UnitCase {
                format,
                image,
                mipmaps,
                sampler,
                mode,
                env_color,
                env_bias,
                turn,
            },
        );
    (
        proptest::collection::vec([corner(), corner(), corner()], 1..4),
        proptest::option::weighted(0.85, texture),
        prop_oneof![Just(ShadeModel::Smooth), Just(ShadeModel::Flat)],
        proptest::option::weighted(0.3, any::<bool>()),
        (any::<bool>(), pick(CompareFunc::ALL), any::<bool>()),
        prop_oneof![6 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8), 1 => Just(3u8)],
    )
        .prop_map(
            |(triangles, texture, shade, lit, (test, func, write), detour)| DrawCase {
                triangles,
                texture,
                shade,
                lit,
                depth: DepthState { test, func, write },
                detour,
            },
        )
}

fn case() -> impl Strategy<Value = Case> {
    (
        color(),
        prop_oneof![Just(1.0f32), 0.0f32..1.0],
        proptest::collection::vec(draw_case(), 1..4),
    )
        .prop_map(|(clear_color, clear_depth, draws)| Case {
            clear_color,
            clear_depth,
            draws,
        })
}

fn state(draw: &DrawCase) -> DrawState {
    let mut state = DrawState::new(W, H);
    state.projection = perspective(60.0, f64::from(W) / f64::from(H), 0.5, 10.0).unwrap();
    state.shade_model = draw.shade;
    state.depth = draw.depth;
    state.normalize = true;
    if let Some(separate_specular) = draw.lit {
        let material = Material {
            specular: Vec4::new(0.9, 0.8, 0.7, 1.0),
            shininess: 20.0,
            ..Material::default()
        };
        state.lighting = Some(Lighting {
            lights: vec![Light::light0()],
            model: LightModel {
                separate_specular,
                ..LightModel::default()
            },
            front: material,
            back: material,
        });
    }
    if let Some(u) = &draw.texture {
        let level0 = TexImage::new(u.image.width, u.image.height, u.image.texels.clone()).unwrap();
        let mut texture = Texture::new(u.format, level0);
        if u.mipmaps {
            texture = texture.with_box_mipmaps();
        }
        let mut unit = TextureUnit::new(Arc::new(texture), u.sampler);
        unit.env.mode = u.mode;
        unit.env.color = Vec4::from_array(u.env_color);
        unit.env.lod_bias = u.env_bias;
        unit.matrix = Mat4::from_rotation_z(u.turn.to_radians());
        state.textures.push(unit);
    }
    match draw.detour {
        1 => {
            state.blend = Some(Blend {
                src: BlendFactor::SrcAlpha,
                dst: BlendFactor::OneMinusSrcAlpha,
                color: Vec4::ZERO,
            })
        }
        2 => {
            state.alpha_test = Some(AlphaTest {
                func: CompareFunc::Greater,
                reference: 0.4,
            })
        }
        3 => state.color_mask = [true, false, true, true],
        _ => {}
    }
    state
}

fn record(case: &Case, frame: &mut Frame) {
    frame.clear(Clear::color_and_depth(
        Vec4::from_array(case.clear_color),
        case.clear_depth,
    ));
    for draw in &case.draws {
        let state = state(draw);
        let vertices: Vec<Vertex> = draw
            .triangles
            .iter()
            .flatten()
            .map(|&(p, c, [s, t, q], n)| {
                let mut v = Vertex::new(p[0], p[1], p[2])
                    .color(Vec4::from_array(c))
                    .normal(Vec3::from_array(n));
                v.texcoords[0] = Vec4::new(s * q, t * q, 0.0, q);
                v
            })
            .collect();
        frame.draw(&state, Primitive::Triangles, &vertices);
    }
}

fn render(renderer: &Renderer, case: &Case) -> Target {
    let mut target = Target::new(W, H).unwrap();
    let mut frame = Frame::for_target(&target);
    record(case, &mut frame);
    renderer.render(&frame, &mut target).unwrap();
    target
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn fast_paths_draw_what_the_reference_path_draws(case in case()) {
        let (fast, reference) = renderers();
        let ours = render(fast, &case);
        let theirs = render(reference, &case);
        for y in 0..H {
            for x in 0..W {
                prop_assert_eq!(
                    ours.pixel(x, y), theirs.pixel(x, y),
                    "colour at ({}, {}) (row from the top)", x, y
                );
                prop_assert_eq!(
                    ours.depth_at(x, y).to_bits(), theirs.depth_at(x, y).to_bits(),
                    "depth at ({}, {})", x, y
                );
            }
        }
    }
}

/// The property above would hold trivially if nothing were drawn: a fixed
/// case that must cover pixels, through the fast path, with a texture.
#[test]
fn the_fixed_case_draws_something() {
    let texel = Texel {
        width: 2,
        height: 2,
        texels: vec![
            [255, 0, 0, 255],
            [0, 255, 0, 255],
            [0, 0, 255, 255],
            [255; 4],
        ],
    };
    let draw = DrawCase {
        triangles: vec![[
            (
                [-3.0, -2.0, -4.0],
                [1.0; 4],
                [0.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
            ),
            (
                [3.0, -2.0, -4.0],
                [1.0; 4],
                [1.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
            ),
            ([0.0, 2.0, -4.0], [1.0; 4], [0.5, 1.0, 1.0], [0.0, 0.0, 1.0]),
        ]],
        texture: Some(UnitCase {
            format: Format::Rgba,
            image: texel,
            mipmaps: true,
            sampler: SamplerParams::default(),
            mode: TexEnvMode::Modulate,
            env_color: [0.0; 4],
            env_bias: 0.0,
            turn: 0.0,
        }),
        shade: ShadeModel::Smooth,
        lit: None,
        depth: DepthState::default(),
        detour: 0,
    };
    let case = Case {
        clear_color: [0.0; 4],
        clear_depth: 1.0,
        draws: vec![draw],
    };
    let (fast, reference) = renderers();
    let ours = render(fast, &case);
    let drawn = ours.pixels().iter().filter(|p| p[3] == 255).count();
    assert!(drawn > 200, "only {drawn} pixels drawn");
    assert_eq!(ours.pixels(), render(reference, &case).pixels());
}
