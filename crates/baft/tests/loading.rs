//! Image loading: every BMP layout the lecture's `readBMPFile` meets (and
//! the ones it does not), PNG, JPEG; rows land with t = 0 at the picture's
//! bottom.

use std::path::{Path, PathBuf};

use baft::texture::{Format, RowOrder, load_image};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The test picture, top row first as a viewer sees it.
const PICTURE: [[[u8; 3]; 3]; 2] = [
    [[255, 0, 0], [0, 255, 0], [0, 0, 255]],
    [[255, 255, 255], [0, 0, 0], [255, 255, 0]],
];

/// A BMP of `PICTURE`: `bits` 24, 32 or 8 (palettized), rows stored
/// bottom-up (positive height) or top-down (negative height).
fn bmp(bits: u16, top_down: bool) -> Vec<u8> {
    let (w, h) = (3i32, 2i32);
    let palette: Vec<[u8; 3]> = PICTURE.iter().flatten().copied().collect();
    let row_bytes = (w as usize * bits as usize).div_ceil(32) * 4;
    let palette_bytes = if bits == 8 { 4 * palette.len() } else { 0 };
    let offset = 14 + 40 + palette_bytes;
    let size = offset + row_bytes * h as usize;
    let mut b = Vec::new();
    b.extend_from_slice(b"BM");
    b.extend_from_slice(&(size as u32).to_le_bytes());
    b.extend_from_slice(&0u32.to_le_bytes());
    b.extend_from_slice(&(offset as u32).to_le_bytes());
    b.extend_from_slice(&40u32.to_le_bytes());
    b.extend_from_slice(&w.to_le_bytes());
    b.extend_from_slice(&(if top_down { -h } else { h }).to_le_bytes());
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&bits.to_le_bytes());
    b.extend_from_slice(&0u32.to_le_bytes()); // BI_RGB
    b.extend_from_slice(&((row_bytes * h as usize) as u32).to_le_bytes());
    b.extend_from_slice(&2835i32.to_le_bytes());
    b.extend_from_slice(&2835i32.to_le_bytes());
    let colours = if bits == 8 { palette.len() as u32 } else { 0 };
    b.extend_from_slice(&colours.to_le_bytes());
    b.extend_from_slice(&0u32.to_le_bytes());
    if bits == 8 {
        // Reversed, so that indices differ from positions.
        for [r, g, bl] in palette.iter().rev() {
            b.extend_from_slice(&[*bl, *g, *r, 0]);
        }
    }
    let file_rows: Vec<usize> = if top_down { vec![0, 1] } else { vec![1, 0] };
    for y in file_rows {
        let mut row = Vec::new();
        for (x, px) in PICTURE[y].iter().enumerate() {
            match bits {
                8 => row.push((palette.len() - 1 - (y * 3 + x)) as u8),
                24 => row.extend_from_slice(&[px[2], px[1], px[0]]),
                _ => row.extend_from_slice(&[px[2], px[1], px[0], 0]),
            }
        }
        row.resize(row_bytes, 0);
        b.extend_from_slice(&row);
    }
    b
}

fn check_bottom_up(path: &Path) {
    let (img, format) = load_image(path, RowOrder::BottomUp).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(format, Format::Rgb, "{}", path.display());
    assert_eq!((img.width(), img.height()), (3, 2));
    for (i, row) in [PICTURE[1], PICTURE[0]].iter().enumerate() {
        for (j, px) in row.iter().enumerate() {
            let t = img.texel(i as u32, j as u32);
            assert_eq!(
                [t[0], t[1], t[2], t[3]],
                [px[0], px[1], px[2], 255],
                "{} ({i}, {j})",
                path.display()
            );
        }
    }
}

#[test]
fn bmp_layouts_all_put_the_bottom_row_at_t_zero() {
    let dir = tempfile::tempdir().unwrap();
    for bits in [24, 32, 8] {
        for top_down in [false, true] {
            let path = dir.path().join(format!("p{bits}-{top_down}.bmp"));
            std::fs::write(&path, bmp(bits, top_down)).unwrap();
            check_bottom_up(&path);
        }
    }
}

#[test]
fn png_and_jpeg_load_with_their_channels() {
    let dir = tempfile::tempdir().unwrap();
    let rgb = image::RgbImage::from_fn(3, 2, |x, y| image::Rgb(PICTURE[y as usize][x as usize]));
    let path = dir.path().join("p.png");
    rgb.save(&path).unwrap();
    check_bottom_up(&path);

    let grey = image::GrayImage::from_fn(2, 2, |x, y| image::Luma([(x * 10 + y * 100) as u8]));
    let path = dir.path().join("g.png");
    grey.save(&path).unwrap();
    let (img, format) = load_image(&path, RowOrder::BottomUp).unwrap();
    assert_eq!(format, Format::Luminance);
    // Row 0 is the picture's bottom row (y = 1): L = 100 + 10x.
    assert_eq!(img.texel(0, 1), [110, 110, 110, 255]);

    let rgba = image::RgbaImage::from_fn(1, 1, |_, _| image::Rgba([1, 2, 3, 4]));
    let path = dir.path().join("a.png");
    rgba.save(&path).unwrap();
    let (img, format) = load_image(&path, RowOrder::TopDown).unwrap();
    assert_eq!((format, img.texel(0, 0)), (Format::Rgba, [1, 2, 3, 4]));

    let (img, format) = load_image(
        &repo().join("assets/textures/earth.jpg"),
        RowOrder::BottomUp,
    )
    .unwrap();
    assert_eq!(
        (format, img.width(), img.height()),
        (Format::Rgb, 2048, 1024)
    );
}

/// The shared assets hold the mandrill twice, as the textbook's BMP and as a
/// PNG with the same pixels (assets/SOURCES.md): they must load the same.
#[test]
fn the_mandrill_bmp_and_png_are_the_same_texture() {
    let bmp = load_image(
        &repo().join("assets/textures/mandrill.bmp"),
        RowOrder::BottomUp,
    )
    .unwrap();
    let png_path = repo().join("assets/textures/mandrill.png");
    let png = load_image(&png_path, RowOrder::BottomUp).unwrap();
    assert_eq!(bmp, png);
}

#[test]
fn mip_levels_from_files_must_halve() {
    use baft::texture::{TexImage, Texture};
    let level = |w, h| TexImage::filled(w, h, [9, 9, 9, 255]).unwrap();
    assert!(
        Texture::from_levels(
            Format::Rgb,
            vec![level(8, 4), level(4, 2), level(2, 1), level(1, 1)]
        )
        .is_ok()
    );
    let err = Texture::from_levels(Format::Rgb, vec![level(8, 4), level(4, 4)]).unwrap_err();
    assert!(err.to_string().contains("must be 4x2"), "{err}");
}
