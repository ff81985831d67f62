//! `baft cubemap`: the six 90° views of a scene from a point, as cube-map faces.

use std::path::PathBuf;

use baft::Renderer;
use baft::scene::Scene;

use crate::finite;

#[derive(clap::Args)]
pub struct Args {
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

pub fn run(args: Args) -> baft::Result<()> {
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
