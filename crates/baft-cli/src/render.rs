//! `baft render`: one frame of a scene to a PNG file.

use std::path::PathBuf;

use baft::Renderer;
use baft::pipeline::FragmentView;
use baft::scene::{RenderOptions, Scene};

use crate::{finite, parse_size};

#[derive(clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// Where to write the PNG (replaced atomically: never left half-written).
    #[arg(short, long, value_name = "OUT.png")]
    output: PathBuf,
    /// Image size, overriding the scene's, e.g. 1920x1080.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Animation frame to render (animated transforms advance by their rate per frame).
    #[arg(long, value_name = "N", conflicts_with = "time")]
    frame: Option<f64>,
    /// Animation time in seconds (frame = time × the scene's fps).
    #[arg(long, value_name = "T")]
    time: Option<f64>,
    /// Worker threads (0: one per core). The image is the same for any number.
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
    /// Write a view of one stage instead of the picture: `uv` (texture
    /// coordinates' fractions as red and green), `mip` (the mip level each
    /// pixel reads, as colour bands), `affine` (the picture with texture
    /// coordinates interpolated linearly on the screen: the lecture's
    /// figure 4), `overdraw` (fragments per pixel, hidden ones too),
    /// `normals` (the eye-space normal as (n + 1)/2 in RGB), `wireframe`
    /// (the triangles' edges over the picture, yellow, and the edges
    /// clipping made, magenta), `tiles` (the
    /// bands of rows tinted by the thread that rendered each),
    /// `depth` (eye distance, near black, far light grey),
    /// `shadow-map[=N]` (the depth buffer of
    /// the N-th shadowed light, 0 if not given, near black, far white).
    #[arg(long, value_name = "VIEW")]
    view: Option<String>,
}

pub fn run(args: Args) -> baft::Result<()> {
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if ext.as_deref() != Some("png") {
        return Err(baft::Error::Parameter(format!(
            "cannot write {}: baft render writes PNG files (name the output *.png)",
            args.output.display()
        )));
    }
    let scene = Scene::load(&args.scene)?;
    let frame = match (args.frame, args.time) {
        (Some(f), _) => finite("--frame", f)?,
        (None, Some(t)) => scene.frame_at(finite("--time", t)?),
        (None, None) => 0.0,
    };
    let renderer = Renderer::new(args.threads)?;
    let mut options = RenderOptions {
        size: args.size,
        frame,
        ..RenderOptions::default()
    };
    if let Some(view) = &args.view {
        let (name, arg) = view.split_once('=').unwrap_or((view.as_str(), ""));
        if let Some(fragment_view) = FragmentView::parse(name) {
            if !arg.is_empty() {
                return Err(baft::Error::Parameter(format!(
                    "--view {view}: the {name} view takes no argument"
                )));
            }
            options.view = Some(fragment_view);
        } else if name == "tiles" && arg.is_empty() {
            options.tiles = true;
        } else {
            return shadow_map_or_unknown(&scene, &options, &renderer, view, &args.output);
        }
    }
    let target = scene.render(&options, &renderer)?;
    baft::output::save_png(&target, &args.output)
}

/// `--view depth`, `--view shadow-map[=LIGHT]`, or the error of a view
/// baft does not have.
fn shadow_map_or_unknown(
    scene: &Scene,
    options: &RenderOptions,
    renderer: &Renderer,
    view: &str,
    output: &std::path::Path,
) -> baft::Result<()> {
    let (name, arg) = view.split_once('=').unwrap_or((view, ""));
    match name {
        "depth" => {
            if !arg.is_empty() {
                return Err(baft::Error::Parameter(format!(
                    "--view {view}: the depth view takes no argument"
                )));
            }
            let picture = scene.depth_view(options, renderer)?;
            baft::output::save_png_image(&picture, output)
        }
        "shadow-map" => {
            let light = if arg.is_empty() {
                0
            } else {
                arg.parse::<usize>().map_err(|_| {
                    baft::Error::Parameter(format!(
                        "--view shadow-map={arg}: the light is a number, the index of a shadowed light"
                    ))
                })?
            };
            let picture = scene.shadow_map_view(light, options, renderer)?;
            baft::output::save_png_image(&picture, output)
        }
        other => Err(baft::Error::Parameter(format!(
            "unknown view `{other}`; the views are: {}, tiles, depth, shadow-map[=LIGHT]",
            FragmentView::NAMES.join(", ")
        ))),
    }
}
