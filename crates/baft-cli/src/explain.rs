//! `baft explain FIGURE`: one of the lecture's figures, drawn by baft.

use std::path::PathBuf;

use baft::Renderer;
use baft::explain::Figure;

#[derive(clap::Args)]
pub struct Args {
    /// The figure: `perspective` (figures 4–5: perspective-correct | affine |
    /// difference), `g-of-f` (figures 7–8: g = f / lerp(b4/a4, 1, f) plotted,
    /// with dots measured from the rasterizer), `pipeline` (figure 10: one
    /// triangle through eye space, clipping, pixels and texturing),
    /// `subrect` (figure 11: sub-rectangles of texture space on polygons),
    /// `cube-layout` (figure 17: a cube map's six faces unfolded),
    /// `filtering` (figures 20–21: magnified and minified under NEAREST,
    /// LINEAR and trilinear mipmapping), `shadow-buffer` (figure 24: the
    /// camera's view and the light's depth buffer, D and d[i][j] marked).
    pub figure: String,
    /// Where to write the PNG (replaced atomically: never left half-written).
    #[arg(short, long, value_name = "OUT.png")]
    output: PathBuf,
    /// Worker threads (0: one per core). The figure is the same for any number.
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
}

pub fn run(args: Args) -> baft::Result<()> {
    let figure = Figure::parse(&args.figure).ok_or_else(|| {
        baft::Error::Parameter(format!(
            "unknown figure `{}`; the figures are: {}",
            args.figure,
            Figure::NAMES.join(", ")
        ))
    })?;
    let renderer = Renderer::new(args.threads)?;
    let picture = baft::explain::draw(figure, &renderer)?;
    baft::output::save_png_image(&picture, &args.output)
}
