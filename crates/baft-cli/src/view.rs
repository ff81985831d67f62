//! `baft view`: a scene in a window, animated by the lecture's idle loop.

use std::path::PathBuf;

/// Show a scene in a window.
#[derive(clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
}

pub fn run(args: Args) -> baft::Result<()> {
    Err(baft::Error::Parameter(format!(
        "baft view {}: the window is not built yet",
        args.scene.display()
    )))
}
