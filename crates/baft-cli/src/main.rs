//! The `baft` command: renders scene files to PNG.
//!
//! `main` only calls [`run`] and maps its result to an exit code; every
//! error is printed as one sentence on standard error.

use std::path::PathBuf;
use std::process::ExitCode;

use baft::Renderer;
use baft::scene::{RenderOptions, Scene};
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "baft",
    version,
    about = "Renders scenes with the texture-mapping pipeline of fixed-function OpenGL, on the CPU",
    long_about = "baft (Persian for texture) renders scene files (TOML) through a complete \
                  fixed-function OpenGL 1.5 texturing pipeline: transforms, lighting, clipping, \
                  perspective-correct rasterization, wrap modes, filters and mipmaps, texture \
                  environments and the depth test. See docs/scene-format.md for the file format."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene to a PNG file.
    Render(RenderArgs),
    /// Render the six 90° views of a scene from a point, as a cube map's faces
    /// (posx.png … negz.png, top row first, the cube maps' convention).
    Cubemap(CubemapArgs),
}

#[derive(clap::Args)]
struct CubemapArgs {
    /// The scene file (TOML).
    scene: PathBuf,
    /// Where the camera stands, e.g. 0,1.5,0.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_point, allow_hyphen_values = true)]
    at: [f32; 3],
    /// The side of each face in pixels.
    #[arg(long, value_name = "N", default_value_t = 256)]
    size: u32,
    /// The directory to write posx.png … negz.png into (made if missing).
    #[arg(short, long, value_name = "DIR")]
    output: PathBuf,
    /// Objects (by name) not to draw, e.g. the mirror at that point.
    #[arg(long, value_name = "NAME")]
    hide: Vec<String>,
    /// Near and far distances of the six cameras.
    #[arg(long, value_name = "D", default_value_t = 0.05)]
    near: f64,
    #[arg(long, value_name = "D", default_value_t = 100.0)]
    far: f64,
    /// Animation frame to render.
    #[arg(long, value_name = "N", default_value_t = 0.0)]
    frame: f64,
    /// Worker threads (0: one per core).
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
}

fn parse_point(text: &str) -> Result<[f32; 3], String> {
    let parts: Vec<&str> = text.split(',').collect();
    let bad = || format!("`{text}` is not a point like 0,1.5,-2");
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut p = [0.0f32; 3];
    for (v, part) in p.iter_mut().zip(parts) {
        *v = part.trim().parse().map_err(|_| bad())?;
        if !v.is_finite() {
            return Err(bad());
        }
    }
    Ok(p)
}

#[derive(clap::Args)]
struct RenderArgs {
    /// The scene file (TOML).
    scene: PathBuf,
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
    /// Write a view of one stage instead of the picture: `shadow-map[=N]`, the
    /// depth buffer of the N-th shadowed light (0 if not given), near black,
    /// far white.
    #[arg(long, value_name = "VIEW")]
    view: Option<String>,
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{text}` is not a size like 640x480"))?;
    let side = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{text}` is not a size like 640x480"))
    };
    let (w, h) = (side(w)?, side(h)?);
    baft::pipeline::check_size(w, h).map_err(|e| e.to_string())?;
    Ok((w, h))
}

fn run(cli: Cli) -> baft::Result<()> {
    match cli.command {
        Command::Render(args) => render(args),
        Command::Cubemap(args) => cubemap(args),
    }
}

fn cubemap(args: CubemapArgs) -> baft::Result<()> {
    if !(1..=4096).contains(&args.size) {
        return Err(baft::Error::Limits(format!(
            "--size {} is not a face size baft renders (1 to 4096)",
            args.size
        )));
    }
    if !(args.near > 0.0 && args.far > args.near && args.far.is_finite()) {
        return Err(baft::Error::Parameter(format!(
            "--near {} and --far {} must satisfy 0 < near < far",
            args.near, args.far
        )));
    }
    let scene = Scene::load(&args.scene)?;
    for name in &args.hide {
        if !scene
            .objects
            .iter()
            .any(|o| o.name.as_deref() == Some(name))
        {
            return Err(baft::Error::Parameter(format!(
                "--hide {name}: {} has no object of that name",
                args.scene.display()
            )));
        }
    }
    let renderer = Renderer::new(args.threads)?;
    let faces = scene.render_cube(
        glam::Vec3::from_array(args.at),
        args.size,
        (args.near, args.far),
        &args.hide,
        finite("--frame", args.frame)?,
        &renderer,
    )?;
    std::fs::create_dir_all(&args.output).map_err(|e| baft::Error::Io {
        path: args.output.clone(),
        source: e,
    })?;
    for (face, image) in baft::texture::CubeFace::ALL.iter().zip(&faces) {
        let path = args.output.join(format!("{}.png", face.name()));
        baft::output::save_png_image(image, &path)?;
    }
    Ok(())
}

fn render(args: RenderArgs) -> baft::Result<()> {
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
    let options = RenderOptions {
        size: args.size,
        frame,
    };
    if let Some(view) = &args.view {
        let (name, arg) = view.split_once('=').unwrap_or((view.as_str(), ""));
        return match name {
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
                let picture = scene.shadow_map_view(light, &options, &renderer)?;
                baft::output::save_png_image(&picture, &args.output)
            }
            other => Err(baft::Error::Parameter(format!(
                "unknown view `{other}`; the views are: shadow-map[=LIGHT]"
            ))),
        };
    }
    let target = scene.render(&options, &renderer)?;
    baft::output::save_png(&target, &args.output)
}

fn finite(flag: &str, v: f64) -> baft::Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(baft::Error::Parameter(format!(
            "{flag} must be a finite number, not {v}"
        )))
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion)
                || matches!(
                    e.kind(),
                    ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
                )
            {
                let _ = e.print();
                return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
            }
            // One sentence, as for every other error: clap's first line.
            let text = e.to_string();
            let first = text.lines().next().unwrap_or_default();
            eprintln!(
                "baft: {}; see baft --help",
                first.trim_start_matches("error: ")
            );
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("baft: {e}");
            ExitCode::FAILURE
        }
    }
}
