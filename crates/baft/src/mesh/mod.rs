//! Geometry: built-in shapes with their texture coordinates.

pub mod shapes;
