//! The `baft` command: renders scene files to PNG.
//!
//! `main` only calls [`run`] and maps its result to an exit code; every
//! error is printed as one sentence on standard error.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod animate;
mod bench;
mod cubemap;
mod explain;
mod render;
mod view;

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
    Render(render::Args),
    /// Render the six 90° views of a scene from a point, as a cube map's faces
    /// (posx.png … negz.png, top row first, the cube maps' convention).
    Cubemap(cubemap::Args),
    /// Show a scene in a window, animated, with the lecture's keys.
    View(view::Args),
    /// Write an animation: a GIF, an APNG or a numbered PNG sequence.
    Animate(animate::Args),
    /// Time a scene frame after frame: frames/s, Mpixels/s and the time per stage.
    Bench(bench::Args),
    /// Draw one of the lecture's figures with baft's own pipeline.
    Explain(explain::Args),
}

/// Parses `WxH`.
pub(crate) fn parse_size(text: &str) -> Result<(u32, u32), String> {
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
        Command::Render(args) => render::run(args),
        Command::Cubemap(args) => cubemap::run(args),
        Command::View(args) => view::run(args),
        Command::Animate(args) => animate::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Explain(args) => explain::run(args),
    }
}

pub(crate) fn finite(flag: &str, v: f64) -> baft::Result<f64> {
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
