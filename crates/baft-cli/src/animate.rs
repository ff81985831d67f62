//! `baft animate`: frames of a scene to a GIF, an APNG or a PNG sequence.

use std::path::PathBuf;

/// Write an animation.
#[derive(clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
}

pub fn run(args: Args) -> baft::Result<()> {
    Err(baft::Error::Parameter(format!(
        "baft animate {}: not built yet",
        args.scene.display()
    )))
}
