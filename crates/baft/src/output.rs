//! Writing images: PNG encoding and atomic file replacement.
//!
//! An output file is never left half-written or clobbered by a failed run:
//! the bytes go to a temporary file in the same directory, which is renamed
//! over the destination only once complete (a rename within one file system
//! is atomic).

use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};
use crate::pipeline::Target;
use crate::texture::TexImage;

/// The colour buffer as an 8-bit RGB PNG, top row first, no gamma chunks.
pub fn encode_png(target: &Target) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let encoder = image::codecs::png::PngEncoder::new(&mut bytes);
    image::ImageEncoder::write_image(
        encoder,
        &target.to_rgb8(),
        target.width(),
        target.height(),
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| Error::image("<png>", e.to_string()))?;
    Ok(bytes)
}

/// Writes `bytes` to `path` atomically: all of it, or nothing changes.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = temporary_beside(path)?;
    tmp.write_all(bytes).map_err(|e| Error::io(path, e))?;
    persist(tmp, path)
}

/// A temporary file in `path`'s directory, for output that is written in
/// pieces: [`persist`] renames it over `path` once complete, and dropping
/// it before removes it.
pub fn temporary_beside(path: &Path) -> Result<tempfile::NamedTempFile> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    tempfile::Builder::new()
        .prefix(".baft-")
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(|e| Error::io(path, e))
}

/// Renames the complete temporary file `tmp` over `path`, flushed to disk
/// first. A temporary file is private (0600); the output gets the
/// permissions of the file it replaces, or the usual rw-r--r--.
pub fn persist(tmp: tempfile::NamedTempFile, path: &Path) -> Result<()> {
    let permissions = match std::fs::metadata(path) {
        Ok(m) => m.permissions(),
        Err(_) => default_permissions(),
    };
    tmp.as_file()
        .set_permissions(permissions)
        .map_err(|e| Error::io(path, e))?;
    tmp.as_file().sync_all().map_err(|e| Error::io(path, e))?;
    tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
    Ok(())
}

#[cfg(unix)]
fn default_permissions() -> std::fs::Permissions {
    use std::os::unix::fs::PermissionsExt;
    std::fs::Permissions::from_mode(0o644)
}

#[cfg(not(unix))]
fn default_permissions() -> std::fs::Permissions {
    tempfile::tempfile()
        .and_then(|f| f.metadata())
        .map(|m| m.permissions())
        .expect("a temporary file can be created")
}

/// An image's texels as an 8-bit RGB PNG, its row 0 first.
pub fn encode_png_image(image: &TexImage) -> Result<Vec<u8>> {
    let rgb: Vec<u8> = image
        .texels()
        .iter()
        .flat_map(|t| [t[0], t[1], t[2]])
        .collect();
    let mut bytes = Vec::new();
    let encoder = image::codecs::png::PngEncoder::new(&mut bytes);
    image::ImageEncoder::write_image(
        encoder,
        &rgb,
        image.width(),
        image.height(),
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| Error::image("<png>", e.to_string()))?;
    Ok(bytes)
}

/// Writes `image` as a PNG (its row 0 first) to `path` atomically.
pub fn save_png_image(image: &TexImage, path: &Path) -> Result<()> {
    write_atomic(path, &encode_png_image(image)?)
}

/// Encodes `target` as PNG and writes it to `path` atomically.
pub fn save_png(target: &Target, path: &Path) -> Result<()> {
    write_atomic(path, &encode_png(target)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_write_leaves_the_old_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.png");
        std::fs::write(&path, b"old").unwrap();
        write_atomic(&path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        let missing = dir.path().join("no-such-dir").join("out.png");
        assert!(write_atomic(&missing, b"x").is_err());
        let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(leftovers.len(), 1, "no temporary file is left behind");
    }

    #[test]
    fn png_round_trips() {
        let mut t = Target::new(3, 2).unwrap();
        t.clear_color(glam::Vec4::new(1.0, 0.5, 0.0, 1.0));
        let png = encode_png(&t).unwrap();
        let back = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!(back.dimensions(), (3, 2));
        assert_eq!(back.get_pixel(2, 1).0, [255, 128, 0]);
    }
}
